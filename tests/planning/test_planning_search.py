"""Search against independent truth: pyperplan's optimal plan lengths and expansion
counts, breadth-first search, and the heuristics' bounds h_max <= LM-cut <= h*."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from oacplan.planning.grounding import ground
from oacplan.planning.heuristics import FFHeuristic, HMaxHeuristic, LmCutHeuristic
from oacplan.planning.pddl import read
from oacplan.planning.planner import PLANNERS, NoPlan, plan
from oacplan.planning.schema import ActionSchema, Atom, Domain, Predicate, Problem
from oacplan.planning.search import astar, breadth_first
from oacplan.planning.task import members
from planning_paths import IPC

# both need pyperplan, so they are imported after the skip when it is missing
pyperplan = pytest.importorskip("pyperplan", reason="pyperplan is in the bench extra")
from pyperplan.search import astar_search  # noqa: E402

from benchmarks.planning_peers import (  # noqa: E402
    from_pyperplan,
    pyperplan_search,
    pyperplan_task,
)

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


def reference_astar(peer_task, heuristic) -> tuple[int, int]:
    """(plan length, expanded) of A* written out here on pyperplan's ground task and
    heuristic, in the order oacplan documents: lowest f, then lowest h, then the most
    recently generated; re-opening; the goal state counted as expanded."""
    import heapq

    from pyperplan.search.searchspace import make_root_node

    def h(state):
        return heuristic(make_root_node(state))

    root = peer_task.initial_state
    g, depth, heap, counter, expanded = {root: 0}, {root: 0}, [(h(root), h(root), 0, 0, root)], 0, 0
    while heap:
        _, _, _, cost, state = heapq.heappop(heap)
        if g[state] != cost:
            continue
        expanded += 1
        if peer_task.goal_reached(state):
            return depth[state], expanded
        for _, succ in peer_task.get_successor_states(state):
            if cost + 1 < g.get(succ, float("inf")):
                g[succ], depth[succ] = cost + 1, depth[state] + 1
                counter += 1
                value = h(succ)
                heapq.heappush(heap, (cost + 1 + value, value, -counter, cost + 1, succ))
    return -1, expanded


@pytest.mark.parametrize("domain, task", SMALL)
def test_astar_hmax_expands_as_many_states_as_a_reference_on_pyperplans_task(domain, task):
    # Same ground task, same operator order, same documented order, and pyperplan's own
    # hmax (its values are unique): the counts must agree exactly, and the length with
    # pyperplan's A*.
    from pyperplan.heuristics.relaxation import hMaxHeuristic

    peer_task = pyperplan_task(*files(domain, task))
    ours = from_pyperplan(peer_task)
    peer_length, _ = pyperplan_search(peer_task, astar_search, hMaxHeuristic)
    result = astar(ours, HMaxHeuristic(ours))
    assert (len(result.plan), result.expanded) == \
        reference_astar(peer_task, hMaxHeuristic(peer_task))
    assert len(result.plan) == peer_length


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


def test_buffered_water_layout_needs_4n_plus_5_steps_as_fast_downward_finds(tmp_path):
    from benchmarks import planning_peers, water_serving

    if planning_peers.fast_downward_driver() is None:
        pytest.skip("Fast Downward is not installed")
    domain, problem = tmp_path / "d.pddl", tmp_path / "p.pddl"
    domain.write_text(water_serving.STRIPS_DOMAIN)
    problem.write_text(water_serving.problem(2, "buffered", strips=True))
    reference = planning_peers.fast_downward_run(str(domain), str(problem), "fd A*+LM-cut",
                                                 60)
    ours = plan(*read(domain, problem), "astar-lmcut")
    assert ours.cost == reference.cost == water_serving.optimal_length(2, "buffered") == 13
