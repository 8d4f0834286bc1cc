"""Run the peer planners on PDDL files: pyperplan (as a library) and Fast Downward
(the build shipped in ``up-fast-downward``, through its driver script, i.e. as the
``up-fast-downward`` engine runs it, without the unified-planning layer around it).

The one home of the peers' harness: ``benchmarks/planner_speed.py`` times them, the
planning tests (``tests/planning``) cross-check against them.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from oacplan.planning.schema import Atom
from oacplan.planning.task import Operator, Task, bits

# configuration -> (driver options, search options)
FD_SEARCHES = {
    "fd greedy FF": ([], ["--search", "lazy_greedy([ff()], preferred=[ff()])"]),
    "fd lama-first": (["--alias", "lama-first"], []),
    "fd A*+LM-cut": ([], ["--search", "astar(lmcut())"]),
}


def fast_downward_driver() -> Path | None:
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    driver = Path(spec.submodule_search_locations[0]) / "downward" / "fast-downward.py"
    return driver if driver.exists() else None


def fast_downward(domain: str, problem: str, config: str, timeout: float):
    """(plan length or None, expanded or None, wall seconds, status)."""
    driver = fast_downward_driver()
    if driver is None:
        return None, None, None, "not installed"
    with tempfile.TemporaryDirectory() as work:
        plan_file = Path(work) / "plan"
        driver_options, search_options = FD_SEARCHES[config]
        command = [sys.executable, str(driver), "--plan-file", str(plan_file),
                   *driver_options, domain, problem, *search_options]
        start = time.perf_counter()
        try:
            run = subprocess.run(command, capture_output=True, text=True, timeout=timeout,
                                 cwd=work)
        except subprocess.TimeoutExpired:
            return None, None, timeout, "timeout"
        wall = time.perf_counter() - start
        expanded = re.findall(r"Expanded (\d+) state", run.stdout)
        if not plan_file.exists():
            return None, int(expanded[-1]) if expanded else None, wall, "no plan"
        steps = [line for line in plan_file.read_text().splitlines()
                 if line.startswith("(")]
        return len(steps), int(expanded[-1]) if expanded else None, wall, "solved"


def pyperplan_task(domain: str, problem: str):
    """pyperplan's own ground task of a PDDL task."""
    from pyperplan import grounding
    from pyperplan.pddl.parser import Parser

    parser = Parser(domain, problem)
    return grounding.ground(parser.parse_problem(parser.parse_domain()))


def pyperplan_search(task, search, heuristic_class):
    """(plan length or None, expansions) of a pyperplan ``search`` on its ground ``task``;
    expansions counted by wrapping the successor generator, which pyperplan's searches
    call once per expanded non-goal state."""
    calls = [0]
    successors = task.get_successor_states

    def counted(state):
        calls[0] += 1
        return successors(state)

    task.get_successor_states = counted
    plan = search(task, heuristic_class(task))
    return (None if plan is None else len(plan)), calls[0] + (plan is not None)


def pyperplan(domain: str, problem: str, config: str):
    """(plan length or None, expanded, wall seconds) of pyperplan in this process,
    from reading the files to the plan."""
    from pyperplan.heuristics.lm_cut import LmCutHeuristic
    from pyperplan.heuristics.relaxation import hFFHeuristic
    from pyperplan.search import astar_search, greedy_best_first_search

    start = time.perf_counter()
    task = pyperplan_task(domain, problem)
    if config == "pyperplan GBFS+hFF":
        length, expanded = pyperplan_search(task, greedy_best_first_search, hFFHeuristic)
    else:
        length, expanded = pyperplan_search(task, astar_search, LmCutHeuristic)
    return length, expanded, time.perf_counter() - start


def _atom(text: str) -> Atom:
    name, *args = text.strip("()").split()
    return Atom(name, tuple(args))


def from_pyperplan(task) -> Task:
    """The same ground task (same facts, same operator order) as an oacplan Task, so
    both searches generate successors in the same order."""
    facts = sorted(task.facts)
    number = {f: i for i, f in enumerate(facts)}
    ops = [Operator(op.name, op.name.strip("()").split()[0],
                    tuple(op.name.strip("()").split()[1:]),
                    tuple(sorted(number[f] for f in op.preconditions)), (),
                    tuple(sorted(number[f] for f in op.add_effects)),
                    tuple(sorted(number[f] for f in op.del_effects)))
           for op in task.operators]
    return Task(task.name, [_atom(f) for f in facts], bits(number[f] for f in task.initial_state),
                tuple(sorted(number[f] for f in task.goals)), (), ops)
