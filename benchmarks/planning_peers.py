"""Run the peer planners on PDDL files: pyperplan (as a library) and Fast Downward
(the build shipped in ``up-fast-downward``, through its driver script, i.e. as the
``up-fast-downward`` engine runs it, without the unified-planning layer around it)."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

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


def pyperplan(domain: str, problem: str, config: str):
    """(plan length or None, expanded, wall seconds) of pyperplan in this process."""
    from pyperplan import grounding
    from pyperplan.heuristics.lm_cut import LmCutHeuristic
    from pyperplan.heuristics.relaxation import hFFHeuristic
    from pyperplan.pddl.parser import Parser
    from pyperplan.search import astar_search, greedy_best_first_search

    start = time.perf_counter()
    parser = Parser(domain, problem)
    task = grounding.ground(parser.parse_problem(parser.parse_domain()))
    calls = [0]
    successors = task.get_successor_states

    def counted(state):
        calls[0] += 1
        return successors(state)

    task.get_successor_states = counted
    if config == "pyperplan GBFS+hFF":
        plan = greedy_best_first_search(task, hFFHeuristic(task))
    else:
        plan = astar_search(task, LmCutHeuristic(task))
    wall = time.perf_counter() - start
    return (None if plan is None else len(plan)), calls[0] + (plan is not None), wall
