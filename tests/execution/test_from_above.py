"""A cup the side grasp cannot reach past its neighbours is taken from above: the
planner chooses grasp_from_above where every side approach is predicted blocked, sets
the cup down from above (held_from_above admits no other place), and the simulator
agrees: the cup ends upright on its coaster, nothing touched."""

from __future__ import annotations

import numpy as np
import pytest

from execution_tasks import taken_another_way, write_task
from oacplan.execution import RunOptions, run_task
from oacplan.world.frames import z_axis

pytestmark = pytest.mark.sim

# a cup at spot_d with a ball 8 cm beside it towards the robot and one 16 cm behind it:
# link 7 trails the side grasp's hand by 12-15 cm and meets one of them from every side
# the arm reaches (tuning seed 20 of the task generator)
BETWEEN = ("  coaster: {type: coaster, at: spot_c}\n  cup1: {type: cup, at: spot_d}\n"
           "  ball1: {type: ball, position: [0.605, 0.324]}\n"
           "  ball2: {type: ball, position: [0.548, 0.103]}\n")
GOAL = "  - (at cup1 coaster)\n  - hand_empty\n"


def test_a_cup_between_two_balls_is_taken_and_set_down_from_above(tmp_path):
    task = write_task(tmp_path, "between", BETWEEN, GOAL)
    # cup1 stands upright on the coaster, the hand empty; the side grasp was predicted
    # blocked (after every other approach)
    result = run_task(task, RunOptions(seed=0))
    starts = taken_another_way(result, "grasp_cup",
                               ["grasp_from_above_cup", "place_from_above_cup", "release"])
    assert [r["behaviour"] for r in starts] == ["grasp", "place", "release"]
    # the hand came down onto the cup: it pointed down when the fingers closed
    assert z_axis(np.array(starts[0]["goal"]["quaternion"]))[2] < -0.98
    ends = [r for r in result.records if r["record"] == "step_end"]
    assert all(r["min_clearance"] > 0.01 for r in ends)
