"""The heuristics in C (when built) against independent truth: hmax equal to the
Python implementation's (unique values), LM-cut between hmax and h* (breadth-first
search) and, run on Fast Downward's own translation of a task, equal to Fast Downward's
LM-cut (same facts, same order, same tie-breaking); hFF at least hmax, 0 exactly in
goal states, and its preferred operators applicable."""

from __future__ import annotations

import random

import pytest

from oacplan.planning.grounding import ground
from oacplan.planning.heuristics import (
    FFHeuristic,
    HMaxHeuristic,
    LmCutHeuristic,
    relaxation,
)
from oacplan.planning.pddl import read
from oacplan.planning.search import breadth_first
from planning_paths import IPC


def test_without_the_c_extension_the_planner_finds_the_same_optimal_cost(monkeypatch):
    # The Python code paths (heuristics and successor generation) on their own.
    from oacplan.planning import task as task_module
    from oacplan.planning.planner import plan

    domain, problem = read(*files("gripper", "task01"))
    with_c = plan(domain, problem, "astar-lmcut").cost
    monkeypatch.setattr(task_module, "_Successors", None)
    monkeypatch.setattr(relaxation, "_Relaxation", None)
    pure = ground(domain, problem)
    assert pure._native is None and LmCutHeuristic(pure).native is None
    assert plan(domain, problem, "astar-lmcut").cost == with_c == 11  # pyperplan: 11
    assert plan(domain, problem, "gbfs-ff").cost >= 11


try:
    from oacplan.planning import _native as native
except ImportError:
    native = None  # type: ignore[assignment]
needs_c = pytest.mark.skipif(native is None, reason="the C extension is not built")

TASKS = [("gripper", "task01"), ("blocks", "task04"), ("logistics", "task01"),
         ("depot", "task01"), ("rovers", "task01"), ("elevators", "task01")]


def files(domain: str, task: str) -> tuple[str, str]:
    return str(IPC / domain / "domain.pddl"), str(IPC / domain / f"{task}.pddl")


def walk(task, steps: int, seed: int) -> list[int]:
    rnd, state, out = random.Random(seed), task.init, [task.init]
    for _ in range(steps):
        ops = task.applicable(state)
        if not ops:
            break
        state = task.operators[rnd.choice(ops)].apply(state)
        out.append(state)
    return out


def python_only(heuristic):
    heuristic.native = None
    return heuristic


@needs_c
@pytest.mark.parametrize("domain, name", TASKS)
def test_c_heuristics_against_python_hmax_and_each_other(domain, name):
    task = ground(*read(*files(domain, name)))
    hmax, hmax_py = HMaxHeuristic(task), python_only(HMaxHeuristic(task))
    lmcut, ff = LmCutHeuristic(task), FFHeuristic(task)
    assert hmax.native is not None
    for state in walk(task, 40, 1):
        h = hmax(state)
        assert h == hmax_py(state)
        assert h <= lmcut(state)
        value, preferred = ff.evaluate(state)
        assert h <= value and (value == 0) == task.is_goal(state)
        assert set(preferred) <= set(task.applicable(state))


@needs_c
@pytest.mark.parametrize("domain, name", [("gripper", "task01"), ("blocks", "task04")])
def test_lmcut_is_admissible(domain, name):
    task = ground(*read(*files(domain, name)))
    lmcut = LmCutHeuristic(task)
    for state in walk(task, 12, 2)[::3]:
        saved = task.init
        task.init = state
        try:
            exact = len(breadth_first(task).plan)
        finally:
            task.init = saved
        assert lmcut(state) <= exact


@needs_c
@pytest.mark.parametrize("domain, name", [("scanalyzer", "task03"), ("freecell", "task02"),
                                          ("rovers", "task01")])
def test_lmcut_on_fast_downwards_translation_equals_fast_downward(domain, name):
    peers = pytest.importorskip("benchmarks.planning_peers")
    if peers.fast_downward_driver() is None:
        pytest.skip("Fast Downward is not installed")
    sas = peers.fast_downward_translation(*files(domain, name))
    reference = peers.fast_downward_run(*files(domain, name), "fd LM-cut h(init)", 60)
    assert native is not None
    ours = native.Relaxation(sas.n_facts, sas.pre, sas.add, list(range(len(sas.pre))),
                             sas.cost, sas.goal)
    state = relaxation.state_bytes(sum(1 << f for f in sas.init), sas.n_facts)
    assert ours.lmcut(state) == reference.initial_h
