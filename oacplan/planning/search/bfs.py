"""Breadth-first search: fewest steps, no heuristic.  The independent reference the
heuristic searches are checked against in the tests (optimal for unit costs)."""

from __future__ import annotations

from collections import deque

from oacplan.planning.search.result import (
    LIMIT,
    SOLVED,
    Limits,
    SearchResult,
    exhausted,
    trace,
)
from oacplan.planning.task import Task


def breadth_first(task: Task, limits: Limits | None = None) -> SearchResult:
    limits = limits or Limits()
    ops = task.operators
    parent: dict = {task.init: None}
    if task.is_goal(task.init):
        return SearchResult(SOLVED, [], 0)
    queue = deque([task.init])
    expanded = generated = 0
    while queue:
        state = queue.popleft()
        expanded += 1
        why = limits.hit(expanded)
        if why:
            return SearchResult(LIMIT, expanded=expanded, generated=generated, message=why)
        for o in task.applicable(state):
            succ = ops[o].apply(state)
            generated += 1
            if succ not in parent:
                parent[succ] = (state, o)
                if task.is_goal(succ):
                    return SearchResult(SOLVED, trace(parent, succ), expanded, generated)
                queue.append(succ)
    return exhausted(expanded)
