"""A goal that moves after the movement started (Pastor Fig. 13): the DMP follows it."""

from __future__ import annotations

import pytest

from execution_tasks import write_task
from oacplan.execution import RunOptions, run_task

pytestmark = pytest.mark.sim


def test_cup_lands_on_the_coaster_that_slid_away(tmp_path):
    task = write_task(
        tmp_path, "moving_coaster",
        "  cup: {type: cup, at: spot_a}\n  coaster: {type: coaster, at: spot_b}\n",
        "  - (at cup coaster)\n  - hand_empty\n",
        "simulation:\n  motions:\n    - {object: coaster, after: 2.5, move: [0.0, 0.03], "
        "duration: 1.5}\n")
    result = run_task(task, RunOptions(seed=0, max_replans=0))
    # the goal holds in the simulator: the cup stands on the coaster, which moved 3 cm
    assert result.success, result.reason
    place = next(r for r in result.records
                 if r["record"] == "step_start" and r["primitive"] == "place")
    end = next(r for r in result.records
               if r["record"] == "step_end" and r["primitive"] == "place")
    bound_y = place["goal"]["position"][1]         # bound before the coaster moved
    final_y = end["path"][-1][2]                    # where the hand set the cup down
    # the hand followed the goal for most of the coaster's 3 cm
    assert abs(bound_y - 0.15) < 0.01 and final_y - bound_y > 0.015
