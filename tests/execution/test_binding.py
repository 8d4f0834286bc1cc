"""A step's tau: never faster than the arm can follow the taught speeds."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.execution.binding import shortest_tau
from oacplan.execution.parameters import SpeedLimits
from oacplan.oac.demonstration import Demonstration
from oacplan.world.frames import from_axis_angle


def _demo(duration: float, distance: float, angle: float) -> Demonstration:
    """A straight line and a turn about one axis, both at constant rate."""
    t = np.linspace(0.0, duration, 481)
    u = t / duration
    position = np.outer(u * distance, [1.0, 0.0, 0.0])
    axis = np.array([0.3, -0.2, 0.9])
    orientation = np.array([from_axis_angle(axis, a) for a in u * angle])
    return Demonstration(None, t, position, orientation, np.zeros_like(t))


@pytest.mark.parametrize("duration, distance, angle", [(2.0, 0.4, 3.0), (1.0, 3.0, 0.5),
                                                       (4.0, 0.1, 0.2)])
def test_the_shortest_tau_keeps_the_peak_speeds_within_the_limits(duration, distance, angle):
    # constant rates: distance / T and angle / T, run at tau scaled by T / tau
    limits = SpeedLimits()
    expected = max(distance / limits.max_speed, angle / limits.max_turn_rate)
    assert shortest_tau(_demo(duration, distance, angle)) == pytest.approx(expected, rel=1e-6)
