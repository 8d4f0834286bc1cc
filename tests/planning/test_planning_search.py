"""Search against independent truth: pyperplan's optimal plan lengths and expansion
counts, breadth-first search, and the heuristics' bounds h_max <= LM-cut <= h*."""

from __future__ import annotations

import math

import pytest
from planning_paths import IPC
from hypothesis import given, settings
from hypothesis import strategies as st

from oacplan.planning.grounding import ground
from oacplan.planning.heuristics import FFHeuristic, HMaxHeuristic, LmCutHeuristic
from oacplan.planning.pddl import read
from oacplan.planning.planner import PLANNERS, NoPlan, plan
from oacplan.planning.schema import ActionSchema, Atom, Domain, Predicate, Problem
from oacplan.planning.search import astar, breadth_first
from oacplan.planning.task import members

pyperplan = pytest.importorskip("pyperplan", reason="pyperplan is in the bench extra")
from pyperplan.search import astar_search  # noqa: E402

from benchmarks.planning_peers import from_pyperplan, pyperplan_search, pyperplan_task  # noqa: E402

# Tasks pyperplan's A* + LM-cut solves in well under 2 s each.
SMALL = [("gripper", "task01"), ("blocks", "task04"), ("blocks", "task05"),
         ("blocks", "task06"), ("blocks", "task08")]


def files(domain: str, task: str) -> tuple[str, str]:
    return str(IPC / domain / "domain.pddl"), str(IPC / domain / f"{task}.pddl")


def simulate_in_pyperplan(peer_task, steps) -> bool:
    """Execute our plan with pyperplan's operators: an independent validator."""
    by_name = {op.name: op for op in peer_task.operators}
    state = peer_task.initial_state
    for step in steps:
        op = by_name[str(step)]
        if not op.applicable(state):
            return False
        state = op.apply(state)
    return peer_task.goal_reached(state)


@pytest.mark.parametrize("domain, task", SMALL)
def test_optimal_length_equals_pyperplan_astar_lmcut(domain, task):
    from pyperplan.heuristics.lm_cut import LmCutHeuristic as PeerLmCut

    peer_task = pyperplan_task(*files(domain, task))
    peer_length, _ = pyperplan_search(peer_task, astar_search, PeerLmCut)
    d, p = read(*files(domain, task))
    for planner in ("astar-lmcut", "astar-hmax"):
        result = plan(d, p, planner)
        assert len(result.steps) == result.cost == peer_length
        assert simulate_in_pyperplan(peer_task, result.steps)
    satisficing = plan(d, p, "gbfs-ff")
    assert len(satisficing.steps) >= peer_length
    assert simulate_in_pyperplan(peer_task, satisficing.steps)


@pytest.mark.parametrize("domain, task", SMALL)
def test_astar_hmax_expands_as_many_states_as_pyperplan(domain, task):
    # Same ground task, same operator order, same (f, h, FIFO) order, and hmax values
    # are unique: the counts must agree exactly.  (LM-cut values depend on how ties
    # between pre-conditions of equal hmax are broken; pyperplan breaks them by its
    # heap of mutable fact objects, so its LM-cut counts differ by a few percent.)
    from pyperplan.heuristics.relaxation import hMaxHeuristic

    peer_task = pyperplan_task(*files(domain, task))
    ours = from_pyperplan(peer_task)
    peer_length, peer_expanded = pyperplan_search(peer_task, astar_search, hMaxHeuristic)
    result = astar(ours, HMaxHeuristic(ours))
    assert (len(result.plan), result.expanded) == (peer_length, peer_expanded)


def optimal_cost(task, state) -> float:
    """h*(state) by breadth-first search (unit costs)."""
    saved = task.init
    task.init = state
    try:
        result = breadth_first(task)
    finally:
        task.init = saved
    return len(result.plan) if result.status == "solved" else math.inf


@pytest.mark.parametrize("domain, task", [("gripper", "task01"), ("blocks", "task04")])
def test_hmax_below_lmcut_below_true_cost(domain, task):
    t = ground(*read(*files(domain, task)))
    hmax, lmcut, ff = HMaxHeuristic(t), LmCutHeuristic(t), FFHeuristic(t)
    state, seen = t.init, []
    # a deterministic walk through the state space
    for k in range(25):
        seen.append(state)
        ops = t.applicable(state)
        state = t.operators[ops[(7 * k) % len(ops)]].apply(state)
    for s in seen:
        star = optimal_cost(t, s)
        assert hmax(s) <= lmcut(s) <= star
        assert ff(s) >= hmax(s)


# --- random propositional tasks: every optimal search agrees with breadth-first search

@st.composite
def strips_tasks(draw):
    n = draw(st.integers(2, 6))
    facts = [f"f{i}" for i in range(n)]
    subset = st.lists(st.sampled_from(facts), max_size=3, unique=True)
    actions = []
    for k in range(draw(st.integers(1, 7))):
        actions.append(ActionSchema(
            f"a{k}", (), tuple(Atom(f) for f in draw(subset)),
            tuple(Atom(f) for f in draw(st.lists(st.sampled_from(facts), max_size=1))),
            (), (), tuple(Atom(f) for f in draw(subset)),
            tuple(Atom(f) for f in draw(subset))))
    domain = Domain("random", predicates={f: Predicate(f) for f in facts}, actions=actions)
    init = {Atom(f) for f in draw(subset)}
    goal = [Atom(f) for f in draw(st.lists(st.sampled_from(facts), min_size=1, max_size=3,
                                           unique=True))]
    negative = [Atom(f) for f in draw(st.lists(st.sampled_from(facts), max_size=1))
                if Atom(f) not in goal]
    return domain, Problem("random", "random", {}, init, goal, negative)


def outcome(domain, problem, planner):
    try:
        return len(plan(domain, problem, planner).steps)
    except NoPlan as failure:
        assert failure.reason == "unsolvable"
        return None


@settings(max_examples=150, deadline=None)
@given(strips_tasks())
def test_optimal_planners_agree_with_breadth_first_search(task):
    domain, problem = task
    reference = outcome(domain, problem, "bfs")
    for planner in ("astar-blind", "astar-hmax", "astar-lmcut"):
        assert outcome(domain, problem, planner) == reference, planner
    for planner in ("gbfs-ff", "gbfs-ff-eager"):
        length = outcome(domain, problem, planner)
        assert (length is None) == (reference is None)
        assert length is None or length >= reference


def test_every_planner_is_listed():
    assert set(PLANNERS) == {"gbfs-ff", "gbfs-ff-eager", "astar-lmcut", "astar-hmax",
                             "astar-blind", "bfs"}
    assert members(0b1011) == [0, 1, 3]
