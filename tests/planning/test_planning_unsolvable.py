"""Unsolvable tasks and limits: explained, and kept apart."""

from __future__ import annotations

import pytest

from benchmarks import water_serving
from oacplan.planning.pddl import parse_domain, parse_problem
from oacplan.planning.planner import PLANNERS, NoPlan, plan

KEYS = """(define (domain keys) (:requirements :strips :typing)
  (:types door)
  (:predicates (key) (open ?d - door) (locked ?d - door) (painted ?d - door))
  (:action unlock :parameters (?d - door) :precondition (and (key) (locked ?d))
    :effect (and (open ?d) (not (key)) (not (locked ?d)))))"""


def keys_problem(goal: str):
    domain = parse_domain(KEYS)
    return domain, parse_problem(f"(define (problem p) (:domain keys) (:objects d1 d2 - door)"
                                 f" (:init (key) (locked d1) (locked d2)) (:goal {goal}))",
                                 domain)


def failure(task, planner, **limits) -> NoPlan:
    with pytest.raises(NoPlan) as caught:
        plan(*task, planner, **limits)
    return caught.value


@pytest.mark.parametrize("planner", PLANNERS)
def test_goal_unreachable_in_the_relaxation_is_named(planner):
    error = failure(keys_problem("(and (open d1) (painted d2) (painted d1))"), planner)
    assert error.reason == "unsolvable" and error.expanded == 0
    assert error.message.endswith("relaxed reachability): (painted d2) (painted d1)")


@pytest.mark.parametrize("planner, symmetry, size", [
    ("bfs", False, "3 states"), ("astar-blind", False, "3 states"),
    ("astar-blind", True, "2 states (one per symmetry orbit)")])
def test_exhausted_state_space_is_proof_and_says_how_large(planner, symmetry, size):
    # One key, two doors: reachable ignoring deletes, not in fact.  The reachable
    # states are {init, d1 open, d2 open}; the doors are interchangeable, so there are
    # two orbits.
    error = failure(keys_problem("(and (open d1) (open d2))"), planner, symmetry=symmetry)
    assert error.reason == "unsolvable"
    assert f"search space exhausted after {size}:" in error.message


@pytest.mark.parametrize("planner", ["gbfs-ff", "astar-lmcut", "astar-hmax"])
def test_heuristic_dead_ends_still_end_in_proof(planner):
    error = failure(keys_problem("(and (open d1) (open d2))"), planner)
    assert error.reason == "unsolvable"
    assert "search space exhausted" in error.message


def test_limit_is_not_unsolvable():
    domain = parse_domain(water_serving.DOMAIN)
    task = domain, parse_problem(water_serving.problem(4), domain)
    error = failure(task, "astar-blind", max_expansions=50, symmetry=False)
    assert error.reason == "limit" and error.expanded == 50
    assert "expansion limit of 50 states" in error.message
    error = failure(task, "astar-blind", max_time=1e-9, symmetry=False)
    assert error.reason == "limit" and "time limit" in error.message
