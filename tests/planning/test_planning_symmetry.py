"""Symmetry reduction: same optimal cost as the unreduced search, fewer states."""

from __future__ import annotations

import pytest
from hypothesis import given, settings

from benchmarks import water_serving
from oacplan.planning.grounding import ground
from oacplan.planning.pddl import parse_domain, parse_problem, read
from oacplan.planning.planner import NoPlan, plan
from oacplan.planning.symmetry import Symmetry, interchangeable_objects
from planning_paths import IPC
from test_planning_grounding import lifted_tasks


def water(n: int, layout: str = "free"):
    domain = parse_domain(water_serving.DOMAIN)
    return domain, parse_problem(water_serving.problem(n, layout), domain)


def test_cups_and_empty_spots_are_interchangeable():
    assert interchangeable_objects(*water(3)) == [["cup1", "cup2", "cup3"],
                                                  ["spot1", "spot2", "spot3"]]
    # used cups stand on different spots: swapping two of them alone is no symmetry
    assert interchangeable_objects(*water(4, "occupied")) == [["cup1", "cup2", "cup3",
                                                               "cup4"], ["spot3", "spot4"]]


@pytest.mark.parametrize("n, layout", [(2, "free"), (3, "free"), (2, "occupied")])
def test_reduction_keeps_the_optimal_cost_and_expands_fewer_states(n, layout):
    task = water(n, layout)
    reduced = plan(*task, "astar-lmcut")
    full = plan(*task, "astar-lmcut", symmetry=False)
    assert reduced.cost == full.cost == water_serving.optimal_length(n, layout)
    assert reduced.expanded < full.expanded


def test_canonical_state_is_in_the_orbit_and_orbit_invariant():
    domain, problem = water(3)
    task = ground(domain, problem)
    sym = Symmetry(task, interchangeable_objects(domain, problem))
    # grasp cup1 / grasp cup3 lead to symmetric states with one representative
    by_name = {op.name: op for op in task.operators}
    a = by_name["(grasp cup1 shelf)"].apply(task.init)
    b = by_name["(grasp cup3 shelf)"].apply(task.init)
    assert a != b and sym.canonical(a) == sym.canonical(b)
    assert sym.canonical(sym.canonical(a)) == sym.canonical(a)
    assert sym.canonical(a).bit_count() == a.bit_count()


def test_gripper_balls_symmetry_keeps_optimal_length():
    domain, problem = read(IPC / "gripper" / "domain.pddl", IPC / "gripper" / "task02.pddl")
    assert interchangeable_objects(domain, problem)
    assert plan(domain, problem, "astar-hmax").cost == 17  # pyperplan: 17 (search tests)


def cost_or_none(task, planner, symmetry):
    try:
        return plan(*task, planner, symmetry=symmetry).cost
    except NoPlan:
        return None


@settings(max_examples=40, deadline=None)
@given(lifted_tasks())
def test_reduced_search_cost_equals_breadth_first(task):
    assert cost_or_none(task, "astar-hmax", True) == cost_or_none(task, "bfs", False)
