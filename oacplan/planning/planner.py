"""The planner: lifted task in, validated plan out.

``plan(domain, problem)`` validates the task, grounds it, checks relaxed reachability of
the goal, searches with the chosen planner and simulates the plan on the lifted task
before returning it.  A task without a plan raises :class:`NoPlan`, which tells a task
proven unsolvable apart from a search that hit its limit.

Planners (``PLANNERS``):

``gbfs-ff`` (default)
    Greedy best-first, hFF, lazy evaluation, preferred operators, then plan
    shortcutting (:mod:`.shortcut`).  Fast, not optimal.
``gbfs-ff-eager``
    Greedy best-first, hFF, every successor evaluated (pyperplan's ``gbfs`` + ``hff``),
    then plan shortcutting.
``astar-lmcut``, ``astar-hmax``, ``astar-blind``
    A* with an admissible heuristic: optimal plans.  With ``symmetry=True`` (default)
    over orbit representatives of interchangeable objects (:mod:`.symmetry`).
``bfs``
    Breadth-first: fewest steps (optimal for unit costs); the heuristic-free reference.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from oacplan.planning.fact import Fact
from oacplan.planning.grounding import ground
from oacplan.planning.heuristics import (
    BlindHeuristic,
    FFHeuristic,
    HMaxHeuristic,
    LmCutHeuristic,
)
from oacplan.planning.heuristics.relaxation import unreachable_goals
from oacplan.planning.normalize import GOAL_ACTION
from oacplan.planning.planners import DEFAULT_PLANNER, OPTIMAL_PLANNERS, PLANNERS
from oacplan.planning.schema import Domain, Problem, validate
from oacplan.planning.search import Limits, astar, breadth_first, greedy_best_first
from oacplan.planning.search.result import LIMIT, SOLVED
from oacplan.planning.shortcut import shortcut
from oacplan.planning.symmetry import Symmetry, interchangeable_objects
from oacplan.planning.task import Task
from oacplan.planning.validation import validate_plan

_ASTAR: dict[str, Callable[[Task], Callable[[int], float]]] = {
    "astar-lmcut": LmCutHeuristic, "astar-hmax": HMaxHeuristic,
    "astar-blind": BlindHeuristic}
assert tuple(_ASTAR) == OPTIMAL_PLANNERS


class NoPlan(Exception):
    """No plan was returned.  ``reason`` is ``"unsolvable"`` (proven) or ``"limit"``."""

    def __init__(self, reason: str, message: str, expanded: int = 0):
        self.reason, self.message, self.expanded = reason, message, expanded
        super().__init__(message)


@dataclass(frozen=True)
class Step:
    """One plan step: the action (primitive) with its arguments, the ground facts it
    relies on (``conditions`` must hold, ``forbidden`` must not) and the facts it adds
    and deletes.  A fact is a tuple ``(predicate, *args)`` (:mod:`.fact`)."""

    action: str
    args: tuple[str, ...]
    conditions: tuple[Fact, ...]
    forbidden: tuple[Fact, ...]
    adds: tuple[Fact, ...]
    deletes: tuple[Fact, ...]

    def __str__(self) -> str:
        return "(" + " ".join((self.action, *self.args)) + ")"


@dataclass
class Plan:
    steps: list[Step]
    cost: int
    planner: str
    optimal: bool
    expanded: int
    generated: int
    evaluated: int
    time_s: float
    symmetry_classes: list[list[str]] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"plan": [str(s) for s in self.steps], "cost": self.cost,
                "expanded": self.expanded, "time_s": round(self.time_s, 6)}


def _steps(task: Task, plan: list[int], problem: Problem) -> list[Step]:
    """The plan's steps with the facts each relies on and changes in the state it is
    applied in (conditional effects as they fire); the compiled goal action dropped."""
    state = {(a.predicate, *a.args) for a in problem.init}
    steps = []
    for i in plan:
        action = task.operators[i].action
        assert action is not None  # grounding records every operator's ground action
        if action.schema == GOAL_ACTION:
            continue
        add, delete = action.fired(state)
        state = (state - delete) | add
        steps.append(Step(action.schema, action.printed_args, action.precondition,
                          action.negative_precondition,
                          tuple(f for f in action.add if f in add) +
                          tuple(sorted(add - set(action.add))),
                          tuple(f for f in action.delete if f in delete) +
                          tuple(sorted(delete - set(action.delete)))))
    return steps


def search(task: Task, planner: str = DEFAULT_PLANNER, limits: Limits | None = None,
           symmetry: Symmetry | None = None):
    """Run ``planner`` on a ground task; the :class:`SearchResult` (plan lifted)."""
    if planner not in PLANNERS:
        raise ValueError(f"planner: expected one of {', '.join(PLANNERS)}, got {planner!r}")
    if planner in _ASTAR:
        canonical = symmetry.canonical if symmetry else None
        result = astar(task, _ASTAR[planner](task), limits, canonical)
        if symmetry and result.status == SOLVED:
            result.plan = symmetry.lift(result.plan)
        return result
    if planner == "bfs":
        return breadth_first(task, limits)
    result = greedy_best_first(task, FFHeuristic(task), limits, lazy=planner == "gbfs-ff")
    if result.status == SOLVED:
        result.plan = shortcut(task, result.plan)
    return result


def plan(domain: Domain, problem: Problem, planner: str = DEFAULT_PLANNER,
         max_expansions: int | None = None, max_time: float | None = None,
         symmetry: bool = True) -> Plan:
    """A validated plan for ``problem``.

    Raises
    ------
    InputError
        The task does not fit together (:func:`oacplan.planning.schema.validate`).
    NoPlan
        Unsolvable (goal facts unreachable in the delete relaxation, or the reachable
        state space exhausted), or the expansion/time limit was hit.
    ValueError
        Unknown ``planner``.
    """
    if planner not in PLANNERS:
        raise ValueError(f"planner: expected one of {', '.join(PLANNERS)}, got {planner!r}")
    start = time.perf_counter()
    validate(domain, problem)
    task = ground(domain, problem)
    # Grounding ignored negative pre-conditions; operators whose negative conditions
    # can never hold are gone now, so the ground relaxation may prove more unreachable.
    unreachable = task.unreachable or [task.facts[g] for g in unreachable_goals(task)]
    if unreachable:
        facts = " ".join(str(a) for a in unreachable)
        raise NoPlan("unsolvable", "unsolvable: goal facts unreachable even when deletes "
                     f"are ignored (relaxed reachability): {facts}")
    classes: list[list[str]] = []
    sym = None
    # Objects are interchangeable only if no schema names them: not so once ADL is
    # compiled (quantifiers expand over the objects).
    strips = all(a.is_strips for a in domain.actions) and problem.goal_formula is None
    if symmetry and planner in _ASTAR and strips:
        classes = interchangeable_objects(domain, problem)
        try:
            sym = Symmetry(task, classes) if classes else None
        except ValueError:  # facts not closed under the renamings: search unreduced
            classes, sym = [], None
    limits = Limits(max_expansions, max_time, start)
    result = search(task, planner, limits, sym)
    if result.status != SOLVED:
        reason = "limit" if result.status == LIMIT else "unsolvable"
        raise NoPlan(reason, f"{reason}: {result.message}", result.expanded)
    steps = _steps(task, result.plan, problem)
    cost = validate_plan(domain, problem, [(s.action, s.args) for s in steps])
    unit = all(op.cost == 1 for op in task.operators if op.schema != GOAL_ACTION)
    return Plan(steps, cost, planner, planner in _ASTAR or (planner == "bfs" and unit),
                result.expanded, result.generated, result.evaluated,
                time.perf_counter() - start, classes)
