"""Pastor et al. 2009, Fig. 13, third row: an obstacle moved into the way after the
movement started (``domains/moving_obstacle.yaml``).

The run with the obstacle coupling and the same run without it: the second is the
physical truth that the ball really came into the carried cup's way."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from oacplan.execution import RunOptions, run_task

TASK = Path(__file__).resolve().parents[2] / "domains" / "moving_obstacle.yaml"
BALL_RADIUS = 0.07
BALL_FROM, BALL_TO = np.array([0.64, -0.02]), np.array([0.45, 0.02])   # the task's motion


def _distance_to_ball_path(point) -> float:
    """Distance from ``point`` to the nearest centre the rolling ball passes through."""
    t = np.linspace(0.0, 1.0, 201)[:, None]
    centres = np.hstack([BALL_FROM + t * (BALL_TO - BALL_FROM), np.full_like(t, BALL_RADIUS)])
    return float(np.min(np.linalg.norm(centres - np.asarray(point), axis=1)))


@pytest.mark.sim
def test_without_the_coupling_the_carried_cup_hits_the_ball_that_rolled_in():
    result = run_task(TASK, RunOptions(seed=0, avoid=False, max_replans=0))
    collision = next(r for r in result.records if r["record"] == "collision")
    step = next(r for r in result.records
                if r["record"] == "step_start" and r["step"] == collision["step"])
    assert step["primitive"] == "place" and collision["part"] == "red_cup"
    assert collision["obstacle"] == "blue_ball"
    # the contact is on the ball's surface where it rolled to, not where it stood
    assert _distance_to_ball_path(collision["point"]) == pytest.approx(BALL_RADIUS, abs=0.004)
    assert np.linalg.norm(np.subtract(collision["point"][:2], BALL_FROM)) > BALL_RADIUS + 0.05
    assert not result.success


@pytest.mark.sim
def test_the_coupling_steers_hand_and_cup_around_it_and_the_cup_ends_on_the_coaster():
    result = run_task(TASK, RunOptions(seed=0))
    assert not [r for r in result.records if r["record"] == "collision"]
    place = next(r for r in result.records
                 if r["record"] == "step_end" and r["primitive"] == "place")
    assert place["outcome"] == "ok" and place["nearest_obstacle"] == "blue_ball"
    assert place["min_clearance"] > 0.01        # m: the arm, hand and cup kept away
    assert result.success and result.replans == 0
    assert result.goal == {"(at red_cup green_coaster)": True, "(hand_empty)": True}
