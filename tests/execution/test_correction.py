"""The way back of a grasp brought back onto its grasp point (oacplan.execution.correction),
against its analytic form: minimum-jerk segments that start with the movement's velocity
and end at rest, and, when the point moves, end where the point is then."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.execution.correction import Correction

START = np.array([0.50, 0.10, 0.20])
VELOCITY = np.array([0.0, 0.05, -0.02])
VIA = np.array([0.48, 0.02, 0.15])
POINT = np.array([0.52, 0.0, 0.12])
DURATIONS = (0.5, 0.4)


def way(began: float = 1.0) -> Correction:
    return Correction(START, VELOCITY, (VIA,), POINT, DURATIONS, began)


def derivative(f, t: float, h: float = 1e-6) -> np.ndarray:
    return (f(t + h)[0] - f(t - h)[0]) / (2 * h)


def test_the_way_starts_with_the_movement_and_rests_at_the_via_point_and_the_point():
    c = way()
    assert np.allclose(c.at(1.0)[0], START, atol=1e-12)
    assert np.allclose(c.at(1.0)[1], VELOCITY, atol=1e-12)
    assert np.allclose(c.at(1.5)[0], VIA, atol=1e-12)
    assert np.allclose(c.at(1.5)[1], 0.0, atol=1e-12)
    assert np.allclose(c.at(1.9)[0], POINT, atol=1e-12)
    assert np.allclose(c.at(1.9)[1], 0.0, atol=1e-12)
    assert c.done(1.9) and not c.done(1.89)
    # the velocity is the position's derivative on each segment
    for t in (1.1, 1.3, 1.6, 1.8):
        assert np.allclose(c.at(t)[1], derivative(c.at, t), atol=1e-6)


def test_a_point_that_moved_is_followed_to_where_it_is_with_no_jump():
    c = way()
    moved = POINT + [0.006, -0.004, 0.0]    # a finger pushed the object 7 mm

    def following(t):
        return c.following(t, moved)

    # at the start the way is the unshifted one; at the end it rests on the moved point
    assert np.allclose(following(1.0)[0], START, atol=1e-12)
    assert np.allclose(following(1.0)[1], VELOCITY, atol=1e-12)
    assert np.allclose(following(1.9)[0], moved, atol=1e-12)
    assert np.allclose(following(1.9)[1], 0.0, atol=1e-12)
    # in between, the shift is taken in smoothly: the velocity is still the derivative
    for t in (1.2, 1.45, 1.55, 1.75):
        assert np.allclose(following(t)[1], derivative(following, t), atol=1e-6)
    # halfway through, half the shift (the minimum-jerk profile is symmetric)
    half = following(1.45)[0] - c.at(1.45)[0]
    assert np.allclose(half, 0.5 * (moved - POINT), atol=1e-12)
    # a point that stays is the way itself, exactly
    assert np.array_equal(c.following(1.3, POINT)[0], c.at(1.3)[0])


@pytest.mark.parametrize("t", [1.0, 1.5, 1.9])
def test_the_shift_is_bounded_by_how_far_the_point_moved(t):
    moved = POINT + [0.01, 0.0, 0.0]
    shift = way().following(t, moved)[0] - way().at(t)[0]
    assert 0.0 <= shift[0] <= 0.01 + 1e-12 and np.allclose(shift[1:], 0.0)
