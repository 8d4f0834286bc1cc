"""Minimum-jerk scripts against the closed form (Flash and Hogan 1985)."""

import numpy as np

from oacplan.world.frames import error_vector, from_axis_angle
from oacplan.world.scripted import Script, Waypoint, min_jerk


def test_profile_boundary_values():
    assert min_jerk(0.0) == (0.0, 0.0)
    assert min_jerk(1.0) == (1.0, 0.0)
    s, ds = min_jerk(0.5)
    assert s == 0.5 and ds == 1.875          # peak velocity of a min-jerk profile


def test_velocity_is_derivative_of_position():
    q0 = from_axis_angle([0, 0, 1], 0.0)
    q1 = from_axis_angle([0, 1, 0], 1.2)
    script = Script([0, 0, 0], q0, 0.08, [Waypoint(np.array([0.3, -0.1, 0.2]), q1, 0.0, 1.5)])
    h = 1e-6
    for t in (0.2, 0.75, 1.3):
        a, b = script(t - h), script(t + h)
        np.testing.assert_allclose(script(t).velocity, (b.position - a.position) / (2 * h),
                                   atol=1e-6)
        # angular velocity = rotation vector from a to b per time (about [0, 1, 0])
        np.testing.assert_allclose(script(t).angular_velocity,
                                   error_vector(b.orientation, a.orientation) / (2 * h), atol=1e-6)
    end = script(10.0)
    assert np.allclose(end.position, [0.3, -0.1, 0.2]) and end.opening == 0.0
    assert not end.velocity.any()
