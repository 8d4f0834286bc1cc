"""Water serving, reduced to one cup: grasp, pour, retreat, release -- checked physically."""

from __future__ import annotations

from conftest import write_task
from oacplan.execution import RunOptions, run_task


def test_one_cup_is_filled_and_the_bottle_is_back_home(tmp_path):
    task = write_task(tmp_path, "serve_one",
                      "  bottle: {type: bottle, at: home, contains: water}\n"
                      "  cup1: {type: cup, at: spot_a}\n",
                      "  - (filled cup1)\n  - (at bottle home)\n  - hand_empty\n",
                      "simulation:\n  fill_share: 0.8\n")
    result = run_task(task, RunOptions(seed=0, max_replans=0))
    assert result.success, result.reason
    plan = next(r for r in result.records if r["record"] == "plan")
    assert [s.split()[0] for s in plan["steps"]] == ["(grasp_bottle", "(pour", "(retreat",
                                                     "(release"]
    # the facts are read in the simulator: >= 80 % of the particles rest in the cup,
    # the bottle stands upright within home's radius, no finger touches anything
    assert result.goal == {"(filled cup1)": True, "(at bottle home)": True,
                           "(hand_empty)": True}
    assert result.replans == 0
