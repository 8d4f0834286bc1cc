"""Ground actions ruled out for the planner: an exclusion holds, one made while an
obstacle stands at a place lapses when the obstacle has left it (every one of them,
for several), and a failed step is the same attempt only in the same state with its
objects where they stood."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from oacplan.execution.exclusions import Attempt, Exclusion, excluding, original_step
from oacplan.oac import load_task
from oacplan.planning.planner import NoPlan, plan
from oacplan.planning.schema import Atom

TASK = Path(__file__).resolve().parents[2] / "domains" / "pick_and_place.yaml"
GRASP = ("grasp_cup", ("red_cup", "spot_e"))
# the cup is also taken from above: an exclusion of both is "the only way gone"
ABOVE = ("grasp_from_above_cup", ("red_cup", "spot_e"))


def both(reason: str, *where) -> list[Exclusion]:
    """The side grasp and the grasp from above, excluded alike."""
    return [Exclusion(*GRASP, reason, *where), Exclusion(*ABOVE, reason, *where)]


@pytest.fixture(scope="module")
def task():
    return load_task(TASK)


def test_without_exclusions_the_task_is_its_own(task):
    assert excluding(task.domain, task.problem, []) == (task.domain, task.problem)


def test_an_exclusion_holds_and_the_only_way_is_gone(task):
    domain, problem = excluding(task.domain, task.problem,
                                both("it failed in this state before"))
    with pytest.raises(NoPlan):
        plan(domain, problem)


def test_an_exclusion_while_an_obstacle_stands_lapses_when_it_has_left(task):
    blocked = both("predicted to pass", "green_coaster", "spot_b")
    domain, problem = excluding(task.domain, task.problem, blocked)
    with pytest.raises(NoPlan):            # the coaster is at spot_b and cannot leave it
        plan(domain, problem)
    moved = replace(problem, init={a for a in problem.init
                                   if a != Atom("at", ("green_coaster", "spot_b"))})
    steps = [original_step(s) for s in plan(domain, moved).steps]
    assert (steps[0].action, steps[0].args) == GRASP      # the copy, named back


def test_a_grounding_ruled_out_for_good_has_no_copy_that_lifts_it(task):
    # blocked while the coaster stood at spot_b, then ruled out whatever stands where
    # (it ran into what it grasps): the coaster leaving spot_b no longer frees it
    exclusions = both("predicted to pass", "green_coaster", "spot_b") + \
        both("predicted to run into it")
    domain, problem = excluding(task.domain, task.problem, exclusions)
    moved = replace(problem, init={a for a in problem.init
                                   if a != Atom("at", ("green_coaster", "spot_b"))})
    with pytest.raises(NoPlan):
        plan(domain, moved)


def test_a_place_ruled_out_from_anywhere_is_not_tried_from_elsewhere(task):
    # ruled out from spot_e only, the planner sets the cup down elsewhere first and
    # places it from there; from anywhere (None), no place onto the coaster is left
    # (both ways of setting it down: from the side and from above)
    here = [Exclusion(a, ("red_cup", "spot_e", "green_coaster"), "blocked")
            for a in ("place_cup", "place_from_above_cup")]
    steps = plan(*excluding(task.domain, task.problem, here)).steps
    places = [s.args for s in steps if s.action.startswith("place")]
    assert len(places) == 2 and places[-1][1:] != ("spot_e", "green_coaster")
    anywhere = [Exclusion(a, ("red_cup", None, "green_coaster"), "blocked")
                for a in ("place_cup", "place_from_above_cup")]
    assert anywhere[0].describe() == "(place_cup red_cup * green_coaster)"
    with pytest.raises(NoPlan):
        plan(*excluding(task.domain, task.problem, anywhere))


def test_a_failed_attempt_repeats_only_with_its_objects_where_they_stood():
    state = frozenset({("hand_empty",), ("at", "cup", "spot_a")})
    attempt = Attempt(state, {"cup": (0.50, 0.00)})
    here = {"cup": (0.503, 0.002), "ball": (0.6, 0.1)}
    assert attempt.repeated_by(state, here, tolerance=0.005)
    nudged = {**here, "cup": (0.51, 0.00)}                 # 1 cm: another binding
    assert not attempt.repeated_by(state, nudged, tolerance=0.005)
    assert not attempt.repeated_by(state - {("hand_empty",)}, here, tolerance=0.005)


def test_an_exclusion_while_either_of_two_obstacles_stands_lapses_only_when_both_left(task):
    # blocked while the coaster stood at spot_b and, another time, while it stood at
    # spot_a: moved from one to the other it still blocks (one copy per condition
    # would have let the grasp through as soon as the coaster left spot_b)
    exclusions = both("predicted to pass", "green_coaster", "spot_b") + \
        both("predicted to pass", "green_coaster", "spot_a")
    domain, problem = excluding(task.domain, task.problem, exclusions)
    at_b = Atom("at", ("green_coaster", "spot_b"))
    moved = replace(problem, init=(problem.init - {at_b})
                    | {Atom("at", ("green_coaster", "spot_a"))})
    with pytest.raises(NoPlan):
        plan(domain, moved)
    gone = replace(problem, init=problem.init - {at_b})
    steps = [original_step(s) for s in plan(domain, gone).steps]
    assert (steps[0].action, steps[0].args) == GRASP
