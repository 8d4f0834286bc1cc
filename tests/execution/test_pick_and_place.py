"""The shipped pick-and-place (Pastor Fig. 13): the red cup onto the coaster that slides
away after the movement started, past the ball, checked in the simulator."""

from __future__ import annotations

from pathlib import Path

import pytest

from oacplan.execution import RunOptions, run_task

pytestmark = pytest.mark.sim

TASK = Path(__file__).resolve().parents[2] / "domains" / "pick_and_place.yaml"


def test_cup_on_the_moving_coaster_without_touching_the_ball():
    result = run_task(TASK, RunOptions(seed=0))
    assert result.success, result.reason
    assert result.goal == {"(at red_cup green_coaster)": True, "(hand_empty)": True}
    assert result.replans == 0
    assert not [r for r in result.records if r["record"] == "collision"]
    ends = [r for r in result.records if r["record"] == "step_end"]
    assert [r["primitive"] for r in ends] == ["grasp", "place", "release"]
    # the arm follows each movement: the grasp runs no faster than the arm turns the
    # hand (oacplan.execution.binding.shortest_tau; at its 2 s it lagged 14 cm behind)
    assert ends[0]["tau"] > 2.0
    assert all(r["tracking_error"]["max"] < 0.01 for r in ends)
    # FCL clearance between the arm (and the carried cup) and the ball, every sample
    for r in ends:
        assert r["min_clearance"] > 0.0
        assert all(c > 0.0 for _, c in r["clearance"])
    # the coaster moved 3 cm (+y) during the place: the hand set the cup down past
    # the coaster's start (0.15)
    assert ends[1]["path"][-1][2] > 0.165
