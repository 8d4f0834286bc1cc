"""Where a chain stopped before a blocked step ends: after the last step that leaves the
hand empty (the planner's own grounding of pick_and_place: grasp, place, release)."""

from __future__ import annotations

from pathlib import Path

from oacplan.execution.chains import _empty_handed
from oacplan.oac import load_task
from oacplan.planning.planner import plan

TASK = Path(__file__).resolve().parents[2] / "domains" / "pick_and_place.yaml"


def test_a_blocked_release_or_place_runs_nothing_of_the_pick_before_it():
    task = load_task(TASK)
    steps = plan(task.domain, task.problem).steps
    assert [s.action for s in steps] == ["grasp_cup", "place_cup", "release"]
    init = set(task.problem.init)
    init_tuples = {(a.predicate, *a.args) for a in init}
    # release blocked: grasp and place would leave the cup set down but held
    assert _empty_handed(steps[:2], init_tuples) == 0
    assert _empty_handed(steps[:1], init_tuples) == 0     # place blocked: nothing either
    assert _empty_handed(steps[:0], init_tuples) == 0     # grasp blocked
    # the whole pick runs where a later step is blocked
    assert _empty_handed(steps[:3], init_tuples) == 3


def test_a_chain_that_starts_holding_runs_its_prefix():
    task = load_task(TASK)
    steps = plan(task.domain, task.problem).steps
    holding = {("holding", "red_cup")}
    assert _empty_handed(steps[1:2], holding) == 1
