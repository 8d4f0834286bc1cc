"""Run the peer planners on PDDL files: pyperplan (as a library) and Fast Downward
(the build shipped in ``up-fast-downward``, through its driver script, i.e. as the
``up-fast-downward`` engine runs it, without the unified-planning layer around it).

The one home of the peers' harness: ``benchmarks/planner_speed.py`` times them, the
planning tests (``tests/planning``) cross-check against them.
"""

from __future__ import annotations

import importlib.util
import json
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from oacplan.planning.schema import Atom
from oacplan.planning.task import Operator, Task, bits

# configuration -> (driver options, search options)
FD_SEARCHES = {
    "fd greedy FF": ([], ["--search", "lazy_greedy([ff()], preferred=[ff()])"]),
    "fd eager greedy FF": ([], ["--search", "eager_greedy([ff()])"]),
    "fd lama-first": (["--alias", "lama-first"], []),
    "fd A*+LM-cut": ([], ["--search", "astar(lmcut())"]),
    "fd A*+blind": ([], ["--search", "astar(blind())"]),
    # evaluates the initial state only (no plan has cost below 1): its h(init)
    "fd LM-cut h(init)": ([], ["--search", "astar(lmcut(), bound=1)"]),
}


def run_json_child(command: list[str], limit: float, cwd=None):
    """Run a planner's child process with a time limit; its last stdout line is JSON.

    Returns (result or None, wall s, exit code or None after a time-out, stderr's last
    line)."""
    start = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=limit,
                              cwd=cwd, check=False)
    except subprocess.TimeoutExpired:
        return None, limit, None, ""
    wall = time.perf_counter() - start
    if done.returncode != 0:
        return None, wall, done.returncode, (done.stderr.strip().splitlines() or ["?"])[-1]
    return json.loads(done.stdout.strip().splitlines()[-1]), wall, 0, ""


def fast_downward_driver() -> Path | None:
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    driver = Path(spec.submodule_search_locations[0]) / "downward" / "fast-downward.py"
    return driver if driver.exists() else None


def fast_downward(domain: str, problem: str, config: str, timeout: float):
    """(plan length or None, expanded or None, wall seconds, status)."""
    run = fast_downward_run(domain, problem, config, timeout)
    return (None if run.plan is None else len(run.plan)), run.expanded, run.wall, run.status


@dataclass
class FastDownwardRun:
    """What Fast Downward did: its plan (step texts as it prints them, lower case),
    the plan's cost, expansions, h(init) (as the search reports it) and wall time."""

    status: str
    plan: list[str] | None = None
    cost: int | None = None
    expanded: int | None = None
    initial_h: int | None = None
    wall: float | None = None


def fast_downward_run(domain: str, problem: str, config: str,
                      timeout: float) -> FastDownwardRun:
    driver = fast_downward_driver()
    if driver is None:
        return FastDownwardRun("not installed")
    with tempfile.TemporaryDirectory() as work:
        plan_file = Path(work) / "plan"
        driver_options, search_options = FD_SEARCHES[config]
        command = [sys.executable, str(driver), "--plan-file", str(plan_file),
                   *driver_options, str(Path(domain).resolve()),
                   str(Path(problem).resolve()), *search_options]
        start = time.perf_counter()
        try:
            run = subprocess.run(command, capture_output=True, text=True, timeout=timeout,
                                 cwd=work, check=False)
        except subprocess.TimeoutExpired:
            return FastDownwardRun("timeout", wall=timeout)
        wall = time.perf_counter() - start
        expanded = re.findall(r"Expanded (\d+) state", run.stdout)
        initial = re.findall(r"Initial heuristic value for \S+: (\d+)", run.stdout) or \
            re.findall(r"New best heuristic value for \S+: (\d+)", run.stdout)[:1]
        out = FastDownwardRun("no plan", expanded=int(expanded[-1]) if expanded else None,
                              initial_h=int(initial[0]) if initial else None, wall=wall)
        if plan_file.exists():
            text = plan_file.read_text()
            out.plan = [line.strip() for line in text.splitlines() if line.startswith("(")]
            cost = re.findall(r"; cost = (\d+)", text)
            out.cost = int(cost[0]) if cost else None
            out.status = "solved"
        return out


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


def validate_with_unified_planning(domain: str, problem: str, steps: list[str]) -> bool:
    """Whether the plan (step texts such as ``(move a b)``) is valid for the PDDL task,
    by unified-planning's sequential plan validator: an independent reader and
    semantics (ADL and action costs included)."""
    import unified_planning.shortcuts as up
    from unified_planning.io import PDDLReader

    up.get_environment().credits_stream = None
    reader = PDDLReader()
    task = reader.parse_problem(str(domain), str(problem))
    plan = reader.parse_plan_string(task, "\n".join(steps))
    with up.PlanValidator(problem_kind=task.kind) as validator:
        return validator.validate(task, plan).status.name == "VALID"


def pyperplan_plan(domain: str, problem: str, config: str) -> dict:
    """pyperplan's plan (step texts) or None and its h(init), for a child process."""
    from pyperplan.heuristics.lm_cut import LmCutHeuristic
    from pyperplan.heuristics.relaxation import hFFHeuristic
    from pyperplan.search import astar_search, greedy_best_first_search
    from pyperplan.search.searchspace import make_root_node

    task = pyperplan_task(domain, problem)
    heuristic_class = hFFHeuristic if config == "pyperplan GBFS+hFF" else LmCutHeuristic
    search = greedy_best_first_search if config == "pyperplan GBFS+hFF" else astar_search
    heuristic = heuristic_class(task)
    h_init = heuristic(make_root_node(task.initial_state))
    plan = search(task, heuristic)
    return {"plan": None if plan is None else [op.name for op in plan],
            "h_init": None if h_init == float("inf") else int(h_init)}


def valid_in_pyperplan(domain: str, problem: str, steps: list[str]) -> bool:
    """Whether the plan executes on pyperplan's ground task and reaches its goal."""
    task = pyperplan_task(domain, problem)
    by_name = {op.name: op for op in task.operators}
    state = task.initial_state
    for step in steps:
        op = by_name.get(step.lower())
        if op is None or not op.applicable(state):
            return False
        state = op.apply(state)
    return task.goal_reached(state)


@dataclass
class SasTask:
    """Fast Downward's translation of a task (its ``output.sas``) as STRIPS over the
    finite-domain facts ``var = value`` (numbered variable by variable): what its
    heuristics see, in its order."""

    n_facts: int
    pre: list[tuple[int, ...]]
    add: list[tuple[int, ...]]
    cost: list[int]
    goal: list[int]
    init: list[int]


def fast_downward_translation(domain: str, problem: str) -> SasTask:
    """Run Fast Downward's translator and read its output (unconditional effects only)."""
    driver = fast_downward_driver()
    if driver is None:
        raise RuntimeError("Fast Downward (up-fast-downward) is not installed")
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([sys.executable, str(driver), "--translate",
                        str(Path(domain).resolve()), str(Path(problem).resolve())],
                       capture_output=True, cwd=work, check=True)
        lines = iter((Path(work) / "output.sas").read_text().splitlines())
    while next(lines) != "end_metric":
        pass
    offsets = [0]
    for _ in range(int(next(lines))):
        next(lines), next(lines), next(lines)  # begin_variable, name, axiom layer
        size = int(next(lines))
        for _ in range(size + 1):  # the values' names, end_variable
            next(lines)
        offsets.append(offsets[-1] + size)
    for _ in range(int(next(lines))):  # mutex groups
        next(lines)
        for _ in range(int(next(lines)) + 1):
            next(lines)
    next(lines)  # begin_state
    init = [offsets[v] + int(next(lines)) for v in range(len(offsets) - 1)]
    next(lines), next(lines)  # end_state, begin_goal
    goal = []
    for _ in range(int(next(lines))):
        var, value = map(int, next(lines).split())
        goal.append(offsets[var] + value)
    next(lines)  # end_goal
    task = SasTask(offsets[-1], [], [], [], goal, init)
    for _ in range(int(next(lines))):
        next(lines), next(lines)  # begin_operator, name
        pre = []
        for _ in range(int(next(lines))):
            var, value = map(int, next(lines).split())
            pre.append(offsets[var] + value)
        add = []
        for _ in range(int(next(lines))):
            n_conditions, var, before, after = map(int, next(lines).split())
            if n_conditions:
                raise ValueError("conditional effects are not read")
            if before >= 0:
                pre.append(offsets[var] + before)
            add.append(offsets[var] + after)
        task.cost.append(int(next(lines)))
        next(lines)  # end_operator
        task.pre.append(tuple(pre))
        task.add.append(tuple(add))
    return task
