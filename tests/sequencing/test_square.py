"""Pastor Fig. 5: one minimum-jerk primitive chained to the four corners of a square.
Earlier switching cuts the corners more, and the path never stops."""

from __future__ import annotations

import numpy as np
import pytest

from chains import CORNERS, DT, TAU, primitive
from oacplan.dmp import Sequencer

FRACTIONS = (0.9, 0.8, 0.7, 0.6, 0.5)


def corner_passage(dmp, fraction):
    seq = Sequencer()
    for corner in CORNERS:
        seq.append(dmp, goal=corner, switch_time=fraction * TAU)
    traj = seq.rollout(DT, start=[0.0, 0.0], duration=3 * fraction * TAU + 2 * TAU).trajectory
    distance = np.linalg.norm(traj.y[:, None] - CORNERS[None, :3], axis=2)
    closest = distance.argmin(axis=0)
    speed = np.linalg.norm(traj.yd, axis=1)
    return distance.min(axis=0), speed[closest.min():closest.max() + 1].min(), speed.max()


@pytest.mark.parametrize("formulation", ["schaal", "pastor"])
def test_earlier_switching_cuts_corners_more_and_never_stops(formulation):
    dmp = primitive(formulation)
    passages = [corner_passage(dmp, fraction) for fraction in FRACTIONS]
    distances = np.array([p[0] for p in passages])          # (fractions, corners)
    assert np.all(np.diff(distances, axis=0) > 0)           # every corner, every step
    for _, slowest, _ in passages:
        assert slowest > 0.01                               # m/s: no stop between corners
    if formulation == "schaal":                             # straight sides: no stop at all
        assert min(p[1] for p in passages) > 0.05


def test_switching_after_the_full_duration_stops_at_the_corners():
    """The reference case of section III-C: a DMP run to its end (phase 0.01) has almost
    stopped, so the chain halts at each corner and passes through it."""
    distance, slowest, fastest = corner_passage(primitive("schaal"), 1.0)
    assert distance.max() < 1e-3
    assert slowest < 1e-3 * fastest
