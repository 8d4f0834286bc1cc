"""Recovery and repositioning: a cup left standing at no named place is grasped again
from where it stands; one lying on its side is named in the reason; a grasp after a
release starts from the taught start posture (short physical runs)."""

from __future__ import annotations

import numpy as np
import pytest

from execution_tasks import ROOT
from oacplan.execution import RunOptions, run_task
from oacplan.execution.parameters import FaultParameters
from oacplan.execution.perturb import Fault

pytestmark = pytest.mark.sim


def test_cup_at_no_place_gets_a_place_and_the_replan_recovers(move_task):
    # After the release at spot_b someone moves the cup 7.5 cm towards spot_a: it
    # stands upright at no named place (each is 4 cm in radius).  The replan grasps it
    # from a place made where it stands and brings it back.
    fault = Fault("move", step=2, at=0.9, target="cup", offset=(0.0, -0.075))
    result = run_task(move_task, RunOptions(seed=0, faults=[fault]))
    replan = next(r for r in result.records if r["record"] == "replan")
    assert "(at cup cup_stands)" in replan["init"] and "(reachable cup_stands)" in replan["init"]
    plans = [r for r in result.records if r["record"] == "plan"]
    assert plans[1]["steps"][0] == "(grasp_cup cup cup_stands)"
    assert result.success and result.goal == {"(at cup spot_b)": True, "(hand_empty)": True}


def test_a_cup_lying_on_its_side_is_named_in_the_reason(move_task):
    fault = Fault("knock", step=2, at=0.9, target="cup")
    result = run_task(move_task, RunOptions(seed=0, faults=[fault]))
    assert not result.success and "cup lying at" in result.reason


def test_a_grasp_after_a_release_starts_from_the_taught_start_posture():
    # Swap the cups (9 steps): each grasp after a release would start 25 cm below the
    # posture the grasps were taught from, and replay their descent into the table
    # (the arm stopped following: a timeout).  The chain ends before such a grasp and
    # the hand goes to the start posture first.  Seed 1, randomized, with its push.
    result = run_task(ROOT / "domains/swap_coasters.yaml",
                      RunOptions(seed=1, randomize=True, perturb="push"))
    starts = [r for r in result.records if r["record"] == "step_start"]
    grasps = [r for r in starts if r["primitive"] == "grasp"]
    assert len(grasps) == 3
    taught = grasps[0]["start"]["position"][2]
    assert all(abs(g["start"]["position"][2] - taught) < 0.02 for g in grasps)
    assert result.success and result.replans == 0, result.reason


def test_a_drawn_move_during_the_reach_is_followed_by_the_grasp():
    # --perturb move, seed 10: 0.44 s into the grasp a person moves the cup 6 cm (onto free
    # table, the hand still far); perception re-binds the grasp's goal, the hand follows
    result = run_task(ROOT / "domains/pick_and_place.yaml", RunOptions(seed=10, perturb="move"))
    fault = next(r for r in result.records if r["record"] == "perturb")
    assert fault["fault"] == "move" and fault["target"] == "red_cup" and fault["step"] == 0
    # logged rounded
    assert np.hypot(*fault["offset"]) == pytest.approx(FaultParameters().move_distance, abs=1e-5)
    start = next(r for r in result.records
                 if r["record"] == "step_start" and r["primitive"] == "grasp")
    end = next(r for r in result.records
               if r["record"] == "step_end" and r["primitive"] == "grasp")
    assert fault["time"] < end["time"]
    followed = np.subtract(end["path"][-1][1:3], start["goal"]["position"][:2])
    np.testing.assert_allclose(followed, fault["offset"], atol=0.01)
    assert result.success and result.replans == 0
