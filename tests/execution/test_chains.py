"""Where a chain stopped before a blocked step ends: after the last step that leaves the
hand empty (the planner's own grounding of pick_and_place: grasp, place, release); a
place turned takes the grasp of its object along; a place whose object could not be
taken again from where it lands is ruled out from anywhere."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

from oacplan.execution.approaches import Approach
from oacplan.execution.chains import _empty_handed, _excluded, _trials
from oacplan.execution.parameters import ExecutionParameters
from oacplan.execution.prediction import StepGeometry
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


UNCOUPLED, LEFT, RIGHT = Approach(coupled=False), Approach(turn=40.0), Approach(turn=-120.0)


def _step(target=None, carried=None, turns_its_grasp=False):
    behaviour = SimpleNamespace(turns_its_grasp=turns_its_grasp,
                                approaches=lambda: (UNCOUPLED, LEFT, RIGHT))
    return SimpleNamespace(target=target, carried=carried, behaviour=behaviour)


def test_a_place_turned_takes_the_grasp_of_its_object_along():
    # plan steps 3, 4, 5: the grasp of cup1, one of cup2 (not this place's), the place
    chain = [_step(target="cup1"), _step(target="cup2"),
             _step(carried="cup1", turns_its_grasp=True)]
    assert list(_trials(chain, 2, 3)) == [{5: UNCOUPLED}, {3: LEFT, 5: LEFT},
                                            {3: RIGHT, 5: RIGHT}]
    # grasped before the chain: the place turns alone
    assert list(_trials(chain[1:], 1, 4)) == [{5: UNCOUPLED}, {5: LEFT}, {5: RIGHT}]


def test_a_grasp_turned_is_tried_alone_then_with_the_place_of_its_object():
    grasp, place = _step(target="cup1"), _step(carried="cup1", turns_its_grasp=True)
    release = _step(carried="cup1")
    # plan steps 2-7: grasp cup1, place it, release it; grasp it again, place, release
    chain = [grasp, place, release, grasp, place, release]
    assert list(_trials(chain, 0, 2)) == [{2: UNCOUPLED}, {2: LEFT}, {2: LEFT, 3: LEFT},
                                            {2: RIGHT}, {2: RIGHT, 3: RIGHT}]
    assert list(_trials(chain, 3, 2))[3:] == [{5: RIGHT}, {5: RIGHT, 6: RIGHT}]
    # placed in a later chain: the grasp turns alone
    assert list(_trials(chain[:1], 0, 2)) == [{2: UNCOUPLED}, {2: LEFT}, {2: RIGHT}]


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


def test_a_grasp_brought_back_may_graze_its_object_less_and_is_blocked_by_what_steered_it():
    # serve_far's bottle re-grasp beside cup3 (tuning seed 9): 13 mm from cup3, a
    # finger 5.3 mm into the bottle; steered 18 mm off and brought back, the bottle pushed
    # 5.5 mm before and 6.5 mm while it was, and the grasp closed 6.5 mm off
    taught = StepGeometry(3, margin=0.012, clearance=0.0134, obstacle="cup3", part="hand",
                          touch=-0.0053, touched_by="rightfinger", touch_margin=0.02)
    assert not taught.blocked
    corrected = ExecutionParameters().feasibility.corrected_touch_margin
    brought_back = replace(taught, correction=0.018, touch_margin=corrected)
    assert brought_back.blocked and brought_back.blocker == "cup3"
    assert not replace(brought_back, touch=-0.003).blocked
    # run into, not steered: no neighbour moved away would change it
    assert replace(taught, touch=-0.03).blocker is None


def test_a_step_the_arm_cannot_follow_is_blocked_by_no_obstacle():
    # the pour from the robot's right front to a cup at home (test_feasibility): the
    # twin trails it by 98 mm, with the cup 63 mm from the bottle
    pour = StepGeometry(1, margin=0.005, clearance=0.063, obstacle="cup", part="bottle",
                        lag=0.098, lag_angle=13.3, lag_limit=0.06)
    assert pour.trails and pour.blocked and pour.blocker is None
    assert "trail it by 98 mm" in pour.prediction()
    # trailing and too near the cup as well: moving the cup may help
    assert replace(pour, clearance=0.001).blocker == "cup"
    assert not replace(pour, lag=0.047).blocked


def test_a_step_down_onto_the_table_is_blocked_by_no_obstacle():
    # a grasp turned round to the far side: the wrist 3 mm over the table (test_feasibility)
    low = StepGeometry(0, margin=0.012, clearance=0.004, obstacle="cup2", part="hand",
                       table=0.003, table_part="link7", table_margin=0.005)
    assert low.rests and low.blocked and low.blocker is None    # moving cup2 cannot help
    assert low.prediction() == "bring its link7 down to 3 mm over the table"
    assert not replace(low, table=0.02, clearance=0.05).blocked
