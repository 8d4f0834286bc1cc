"""Water serving, reduced to one cup: grasp, pour, retreat, release -- checked physically."""

from __future__ import annotations

import numpy as np
import pytest

from execution_tasks import ROOT, write_task
from oacplan.execution import RunOptions, run_task
from oacplan.execution.perturb import Fault
from oacplan.world.teacher import POUR_TILT

pytestmark = pytest.mark.sim

ONE_CUP = ("  bottle: {type: bottle, at: home, contains: water}\n"
           "  cup1: {type: cup, at: spot_a}\n",
           "  - (filled cup1)\n  - (at bottle home)\n  - hand_empty\n",
           "simulation:\n  fill_share: 0.15\n")


def test_one_cup_is_filled_and_the_bottle_is_back_home(tmp_path):
    task = write_task(tmp_path, "serve_one", *ONE_CUP)
    result = run_task(task, RunOptions(seed=0, max_replans=0))
    assert result.success, result.reason
    plan = next(r for r in result.records if r["record"] == "plan")
    assert [s.split()[0] for s in plan["steps"]] == ["(grasp_bottle", "(pour", "(retreat",
                                                     "(release"]
    # the facts are read in the simulator: >= 15 % of the particles rest in the cup
    # (the pour held until that and one more were in it or falling,
    # oacplan.execution.pouring),
    # the bottle stands upright within home's radius, no finger touches anything
    assert result.goal == {"(filled cup1)": True, "(at bottle home)": True,
                           "(hand_empty)": True}
    assert result.replans == 0


def test_a_bottle_turned_in_the_hand_is_poured_at_the_taught_tilt(tmp_path):
    """Moved 6 cm while the hand comes in, the bottle is grasped turned in the hand; the
    pour turns the hand by as much (oacplan.execution.pouring), so the bottle -- not
    the hand -- tilts as taught, and the water does not gush."""
    task = write_task(tmp_path, "serve_one", *ONE_CUP)
    fault = Fault("move", step=0, at=0.9, target="bottle", offset=(-0.056, -0.022))
    result = run_task(task, RunOptions(seed=0, max_replans=0, faults=[fault]))
    assert result.success, result.reason
    pour = next(r["pour"] for r in result.records
                if r["record"] == "step_end" and r["action"] == "pour")
    # what the grasp left, this test's case: 1.1 degrees (2.2 before the way back
    # followed the moved bottle, 3-5 before a grasp was brought back onto its grasp
    # point; 0.3 unmoved)
    assert pour["turned_in_hand"] > 0.8
    # the bottle's own tilt when the stream had given the target: at the taught full
    # tilt, less the bottle's sag in the fingers (uncorrected: 95.6-97.6 degrees)
    assert np.degrees(POUR_TILT) - 3.0 < pour["tilt_at_release"] < np.degrees(POUR_TILT)
    assert pour["poured"] <= 2 * pour["target"]


def test_the_shipped_water_serving_fills_all_three_cups_from_one_bottle():
    """Issue 6's acceptance: three partial pours from one bottle, checked physically."""
    result = run_task(ROOT / "domains" / "water_serving.yaml",
                      RunOptions(seed=0, max_replans=0))
    assert result.success, result.reason
    plan = next(r for r in result.records if r["record"] == "plan")
    assert [s.split()[0] for s in plan["steps"]] == ["(grasp_bottle", "(pour", "(pour",
                                                     "(pour", "(retreat", "(release"]
    # read in the simulator at the end: each cup holds at least the task's fill_share
    # (0.15: 6 of the 40 particles, oacplan.world.particles.count_inside, resting), so
    # no pour emptied the bottle into one cup; the bottle stands upright at home
    assert result.goal == {"(filled cup1)": True, "(filled cup2)": True,
                           "(filled cup3)": True, "(at bottle home)": True,
                           "(hand_empty)": True}
    assert result.replans == 0
    # each pour keeps clear of every cup, the one it pours into included (its carry,
    # chained from the previous pour, dips: oacplan.execution.binding)
    pours = [r for r in result.records if r["record"] == "step_start" and r["action"] == "pour"]
    assert all(set(r["obstacles"]) == {"cup1", "cup2", "cup3"} for r in pours)
    assert not [r for r in result.records if r["record"] == "collision"]
