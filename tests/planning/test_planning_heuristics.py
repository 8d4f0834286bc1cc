"""The heuristics in C (when built) against independent truth: hmax equal to the
Python implementation's (unique values), LM-cut between hmax and h* (breadth-first
search), equal to the Python twin's (the same tie-breaking) and, run on Fast Downward's
own translation of a task, equal to Fast Downward's LM-cut (same facts, same order,
same tie-breaking); hFF at least hmax, 0 exactly in goal states, and its preferred
operators applicable."""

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
from oacplan.planning.schema import Atom
from oacplan.planning.search import breadth_first
from oacplan.planning.task import Operator, Task, bits
from planning_paths import IPC, ROOT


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
@pytest.mark.parametrize("domain, name", TASKS)
def test_python_ff_equals_c_ff_with_its_preferred_operators(domain, name):
    # Equal supporters, so the same relaxed plan: GBFS then finds the same plan
    # whether or not the extension was compiled on this machine.
    task = ground(*read(*files(domain, name)))
    ff, ff_py = FFHeuristic(task), python_only(FFHeuristic(task))
    assert ff.native is not None
    for state in walk(task, 40, 2):
        assert ff.evaluate(state) == ff_py.evaluate(state)


def test_without_the_c_extension_the_shipped_tasks_have_the_same_plans(monkeypatch):
    from oacplan.oac import load_task
    from oacplan.planning import task as task_module
    from oacplan.planning.planner import plan

    tasks = [load_task(p) for p in sorted((ROOT / "domains").glob("*.yaml"))]
    with_c = [plan(t.domain, t.problem).steps for t in tasks]
    monkeypatch.setattr(task_module, "_Successors", None)
    monkeypatch.setattr(relaxation, "_Relaxation", None)
    assert [plan(t.domain, t.problem).steps for t in tasks] == with_c


def adl_files(task: str) -> tuple[str, str]:
    adl = ROOT / "tests" / "data" / "adl"
    return str(adl / f"{task}-domain.pddl"), str(adl / f"{task}-problem.pddl")


# besides TASKS: the other IPC tasks whose h(init) differed from Fast Downward's (issue
# 15), two where the goal zone's tie-breaking changes the estimate most, and two ADL tasks:
# conditional effects (briefcase: relaxed operators sharing a cost) and action costs
TWIN_TASKS = [files(*t) for t in TASKS] + [
    files(d, t) for d, t in [("depot", "task03"), ("pegsol", "task02"), ("transport", "task02"),
                             ("transport", "task03"), ("scanalyzer", "task03"),
                             ("freecell", "task03")]] + [
    adl_files("briefcase"), adl_files("roads")]


@needs_c
@pytest.mark.parametrize("domain, problem", TWIN_TASKS)
def test_python_lmcut_equals_c_lmcut(domain, problem):
    task = ground(*read(domain, problem))
    lmcut, lmcut_py = LmCutHeuristic(task), python_only(LmCutHeuristic(task))
    assert lmcut.native is not None
    for state in walk(task, 40, 3):
        assert lmcut(state) == lmcut_py(state)


def test_lmcut_border_tie_breaking_on_a_hand_made_task():
    # Facts s (initial), a, b, c, d; goal {a, d}; unit costs:
    #   o0: c -> d    o1: s -> a, b    o2: a, c -> b, d    o3: s -> c
    # The cheapest relaxed plan, {o1, o3, o0}, costs 3 = h+.  hmax(d) = 2, hmax(a) = 1.
    # Cut 1, for d: {o0, o2}, which then cost 0.  Now a and d both have hmax 1 and the
    # zero-cost goal operator takes a, on the border of the goal zone (o1 still costs
    # 1), not d: cut 2 {o1}, cut 3 {o3}, h = 3.  Taking d would lead the goal zone over
    # o0 and o2 to c and a at once: one cut {o1, o3}, h = 2.
    names = "sabcd"
    ops = [Operator(f"(o{i})", f"o{i}", (), pre, (), add, (), 1)
           for i, (pre, add) in enumerate([((3,), (4,)), ((0,), (1, 2)),
                                           ((1, 3), (2, 4)), ((0,), (3,))])]
    task = Task("border", [Atom(x) for x in names], bits([0]), (1, 4), (), ops)
    assert HMaxHeuristic(task)(task.init) == 2
    assert LmCutHeuristic(task)(task.init) == 3
    assert python_only(LmCutHeuristic(task))(task.init) == 3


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
@pytest.mark.parametrize("domain, name", [
    ("scanalyzer", "task03"), ("freecell", "task02"), ("freecell", "task03"),
    ("rovers", "task01"),
    # issue 15: on oacplan's grounding these differ from Fast Downward's h(init) only by
    # ties that follow the order of facts (Fast Downward's variable order): the initial
    # facts' (depot03, elevators01, transport02), the goal's (pegsol02), the
    # pre-conditions' (transport03)
    ("depot", "task03"), ("elevators", "task01"), ("pegsol", "task02"),
    ("transport", "task02"), ("transport", "task03")])
def test_lmcut_on_fast_downwards_translation_equals_fast_downward(domain, name):
    peers = pytest.importorskip("benchmarks.planning_peers")
    if peers.fast_downward_driver() is None:
        pytest.skip("Fast Downward is not installed")
    sas = peers.fast_downward_translation(*files(domain, name))
    reference = peers.fast_downward_run(*files(domain, name), "fd LM-cut h(init)", 60)
    ops = [Operator(f"(o{i})", "o", (), pre, (), add, (), cost)
           for i, (pre, add, cost) in enumerate(zip(sas.pre, sas.add, sas.cost, strict=True))]
    task = Task("sas", [Atom(f"f{i}") for i in range(sas.n_facts)], bits(sas.init),
                tuple(sas.goal), (), ops)
    lmcut = LmCutHeuristic(task)
    assert lmcut.native is not None
    assert lmcut(task.init) == reference.initial_h
    assert python_only(lmcut)(task.init) == reference.initial_h
