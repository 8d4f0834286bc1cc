"""A* (Hart, Nilsson & Raphael 1968) with re-opening.

The open list is ordered by ``(f, h, -insertion counter)``: lowest ``f = g + h``, ties
to the lower ``h`` (nearer the goal), then last in first out: among states of equal f
and h the search goes deeper first, which on the plateaus of f that an admissible
heuristic leaves finds the goal sooner (Asai & Fukunaga 2016, "Tiebreaking strategies
for A* search").  Nothing depends on hash seeds.  A state reached again more cheaply is
re-opened, so the first goal expanded is optimal for any admissible heuristic, consistent
or not.

With ``canonical`` (see :mod:`oacplan.planning.symmetry`) every successor is replaced by
the representative of its symmetry orbit before duplicate detection; the returned plan
then consists of operators applied to representatives and must be lifted back.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable

from oacplan.planning.search.result import Limits, SearchResult, exhausted, finished
from oacplan.planning.task import Task


def astar(task: Task, heuristic: Callable[[int], float], limits: Limits | None = None,
          canonical: Callable[[int], int] | None = None) -> SearchResult:
    limits = limits or Limits()
    ops = task.operators
    root = canonical(task.init) if canonical else task.init
    h_root = heuristic(root)
    evaluated = 1
    if h_root == math.inf:
        return exhausted(0)
    g = {root: 0}
    h_of = {root: h_root}
    parent: dict = {root: None}
    heap = [(h_root, h_root, 0, 0, root)]
    counter = expanded = generated = 0
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        _, _, _, g_state, state = pop(heap)
        if g[state] != g_state:
            continue  # a cheaper path to it was found after this entry was pushed
        expanded += 1
        result = finished(task, state, parent, limits, expanded, generated, evaluated)
        if result:
            return result
        for o in task.applicable(state):
            op = ops[o]
            succ = op.apply(state)
            if canonical:
                succ = canonical(succ)
            generated += 1
            g_succ = g_state + op.cost
            if g_succ < g.get(succ, math.inf):
                h = h_of.get(succ)
                if h is None:
                    h = h_of[succ] = heuristic(succ)
                    evaluated += 1
                if h == math.inf:
                    continue
                g[succ] = g_succ
                parent[succ] = (state, o)
                counter += 1
                push(heap, (g_succ + h, h, -counter, g_succ, succ))
    return exhausted(expanded, "states (one per symmetry orbit)" if canonical else "states")
