"""Where a chain stopped before a blocked step ends: after the last step that leaves the
hand empty (the planner's own grounding of pick_and_place: grasp, place, release); a
place turned takes the grasp of its object along; a place whose object could not be
taken again from where it lands is ruled out from anywhere."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

from oacplan.execution.approaches import Approach
from oacplan.execution.chains import _empty_handed, _excluded, _turned_with
from oacplan.execution.feasibility import StepGeometry
from oacplan.execution.parameters import ExecutionParameters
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


def test_a_place_turned_takes_the_grasp_of_its_object_along():
    grasp = SimpleNamespace(target="cup1", carried=None,
                            behaviour=SimpleNamespace(turns_its_grasp=False))
    other = SimpleNamespace(target="cup2", carried=None,
                            behaviour=SimpleNamespace(turns_its_grasp=False))
    place = SimpleNamespace(target=None, carried="cup1",
                            behaviour=SimpleNamespace(turns_its_grasp=True))
    # plan steps 3, 4, 5: the grasp of cup1, one of cup2 (not this place's), the place
    chain = [grasp, other, place]
    assert _turned_with(chain, 2, Approach(turn=40.0), 3) == {3: Approach(turn=40.0)}
    assert _turned_with(chain, 2, Approach(coupled=False), 3) == {}
    assert _turned_with(chain[1:], 1, Approach(turn=40.0), 4) == {}  # grasped before


def test_a_place_whose_object_cannot_be_taken_again_is_ruled_out_from_anywhere():
    retake = StepGeometry(6, margin=0.012, clearance=0.015, obstacle="cup3", part="hand",
                          arrival=0.05, tolerance=0.015)
    place = StepGeometry(4, margin=0.005, clearance=0.03, obstacle="cup3", part="bottle",
                         goal_distance=0.3, spoils=retake, spoiled_for="cup3")
    assert place.blocked and place.blocker == "cup3"
    bound = SimpleNamespace(args=("bottle", "home", "spot_b"), carried="bottle",
                            behaviour=SimpleNamespace(goal_alone=True),
                            movement=SimpleNamespace(goal={"position": SimpleNamespace(
                                variable="?to")}))
    run = SimpleNamespace(options=SimpleNamespace(parameters=ExecutionParameters()),
                          binder=SimpleNamespace(argument=lambda b, v: "spot_b"))
    # its object comes from home here, but it could not be taken from spot_b whatever
    # it came from (its own clearance, 30 cm from the goal, would rule out home alone)
    assert _excluded(run, bound, place) == ("bottle", None, "spot_b")
