"""Recovery after a failed step: a cup left standing at no named place is grasped again
from where it stands; one lying on its side is named in the reason (short physical
runs)."""

from __future__ import annotations

from oacplan.execution import RunOptions, run_task
from oacplan.execution.perturb import Fault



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
