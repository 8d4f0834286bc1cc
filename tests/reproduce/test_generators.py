"""The example generators of Ude's experiments against analytic and numerical truth."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from oacplan.dmp import Trajectory
from oacplan.reproduce import reaching
from oacplan.reproduce._ballistic import GRAVITY, landing_point, release_speed
from oacplan.reproduce._minimum_jerk import minimum_jerk
from oacplan.reproduce._planar_arm import PlanarArm
from oacplan.reproduce._throw import BASKET_HEIGHT, RELEASE_FRACTION, Thrower
from oacplan.reproduce.throwing import release


def test_minimum_jerk_boundary_conditions_and_derivatives():
    t = np.linspace(0.0, 1.5, 3001)
    p, pd, pdd = minimum_jerk([0.0, 1.0], [2.0, -1.0], 1.2, t)
    np.testing.assert_allclose(p[0], [0.0, 1.0])
    np.testing.assert_allclose(p[t >= 1.2], np.tile([2.0, -1.0], ((t >= 1.2).sum(), 1)))
    np.testing.assert_allclose(pd[[0, -1]], 0.0, atol=1e-12)
    np.testing.assert_allclose(pdd[[0, -1]], 0.0, atol=1e-12)
    moving = slice(1, 2399)                      # inside (0, 1.2): smooth
    np.testing.assert_allclose(np.gradient(p, t, axis=0)[moving], pd[moving], atol=1e-5)
    np.testing.assert_allclose(np.gradient(pd, t, axis=0)[moving], pdd[moving], atol=1e-4)
    # Peak speed of the minimum-jerk profile: 15/8 of the mean speed, at mid-time.
    speed = np.linalg.norm(pd, axis=1)
    assert speed.max() == pytest.approx(15 / 8 * np.linalg.norm([2.0, -2.0]) / 1.2, rel=1e-6)


def test_arm_inverse_kinematics_and_joint_motion():
    arm = PlanarArm(reaching.LIMBS)
    points = reaching.grid(reaching.CORNERS, 0.05)
    theta = arm.inverse(points)
    np.testing.assert_allclose(arm.forward(theta), points, atol=1e-12)
    assert np.all(theta[:, 1] > 0)                       # one elbow branch throughout
    # Jacobian against central differences.
    h = 1e-6
    for q in theta[::17]:
        numeric = np.stack([(arm.forward(q + h * e) - arm.forward(q - h * e))[0] / (2 * h)
                            for e in np.eye(2)], axis=1)
        np.testing.assert_allclose(arm.jacobian(q)[0], numeric, atol=1e-8)
    # Joint velocities and accelerations are the derivatives of the joint path.
    for goal in (np.array([0.2, -0.5]), np.array([0.2, 0.0]), np.array([0.6, 0.3])):
        t, y, yd, ydd = reaching.example(arm, goal, dt=0.0005)
        np.testing.assert_allclose(np.gradient(y, t, axis=0)[2:-2], yd[2:-2], atol=1e-5)
        np.testing.assert_allclose(np.gradient(yd, t, axis=0)[2:-2], ydd[2:-2], atol=2e-3)
        assert t[-1] == pytest.approx(0.5 + np.linalg.norm(goal - reaching.START))
    with pytest.raises(ValueError, match="outside the arm's reach"):
        arm.inverse([[1.4, 0.0]])


def test_ballistic_landing_matches_numerical_flight():
    # Eq. 20 against integrating the flight (gravity only) until the ball is at the
    # landing height.
    position, velocity = np.array([0.3, -0.2, 1.1]), np.array([2.0, 1.0, 3.0])

    def fall(_, s):
        return np.r_[s[3:], 0.0, 0.0, -GRAVITY]

    def ground(_, s):
        return s[2] - 0.25
    ground.terminal, ground.direction = True, -1
    flight = solve_ivp(fall, (0, 10), np.r_[position, velocity], events=ground, rtol=1e-11,
                       atol=1e-12)
    np.testing.assert_allclose(landing_point(position, velocity, 0.25),
                               flight.y_events[0][0][:2], atol=1e-8)
    speed = release_speed(3.0, 1.0, np.radians(40))
    c, s = np.cos(np.radians(40)), np.sin(np.radians(40))
    landing = landing_point(np.array([0.0, 0.0, 1.0]), speed * np.array([c, 0.0, s]), 0.0)
    np.testing.assert_allclose(landing, [3.0, 0.0], atol=1e-12)


def test_example_throws_land_in_their_baskets():
    thrower = Thrower()
    for basket in (np.array([1.2, 0.1]), np.array([5.2, 2.1]), np.array([3.0, 1.3])):
        t, y, yd, ydd, release_time = thrower.example(basket, 0.0002)
        assert release_time == pytest.approx(RELEASE_FRACTION * t[-1])
        np.testing.assert_allclose(yd[[0, -1]], 0.0, atol=1e-9)
        np.testing.assert_allclose(ydd[[0, -1]], 0.0, atol=1e-6)
        np.testing.assert_allclose(np.gradient(y, t, axis=0)[2:-2], yd[2:-2], atol=1e-4)
        q_r, qd_r = thrower.release_state(basket)
        np.testing.assert_allclose(thrower.landing(q_r, qd_r), basket, atol=1e-9)
        # The sampled example passes the release state: interpolated at the release time.
        sampled = Trajectory(t, y, yd, ydd)
        q, qd = release(sampled, release_time)
        np.testing.assert_allclose(q, q_r, atol=1e-9)
        np.testing.assert_allclose(qd, qd_r, atol=1e-7)
        position, velocity = thrower.hand(q_r, qd_r)
        assert position[2] > BASKET_HEIGHT and velocity[2] > 0.0
        # Released in the vertical plane through the basket.
        for vector in (position, velocity):
            assert vector[0] * basket[1] - vector[1] * basket[0] == pytest.approx(0.0,
                                                                                  abs=1e-12)
