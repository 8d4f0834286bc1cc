"""Greedy best-first search with hFF: eager, or lazy with preferred operators.

Eager (pyperplan's): every generated state is evaluated and queued by its own ``h``.

Lazy, or deferred evaluation (Richter & Helmert 2009, Fast Downward's ``lazy_greedy``):
a successor is queued by its *parent's* ``h`` and evaluated only when it is taken from
the queue, so the many successors never taken cost nothing.  Successors reached by a
preferred operator (one of the relaxed plan's operators applicable in the state, Hoffmann
& Nebel 2001 "helpful actions") go into a second queue as well; the two queues take turns,
and each time ``h`` improves the preferred queue gets 1000 extra turns (FD's boost).
Ties in the parent's ``h`` go to the operator adding more open goal facts, then first in
first out: on a plateau the successor that achieves a goal (pour into a cup) is
evaluated before its siblings that only move (carry the bottle on).  Neither variant is
optimal; the plan is what it finds first.
"""

from __future__ import annotations

import heapq
import math

from oacplan.planning.heuristics import FFHeuristic
from oacplan.planning.search.result import Limits, SearchResult, exhausted, finished
from oacplan.planning.task import Task

BOOST = 1000


def greedy_best_first(task: Task, heuristic: FFHeuristic, limits: Limits | None = None,
                      lazy: bool = True) -> SearchResult:
    if lazy:
        return _lazy(task, heuristic, limits or Limits())
    return _eager(task, heuristic, limits or Limits())


def _eager(task: Task, heuristic: FFHeuristic, limits: Limits) -> SearchResult:
    ops = task.operators
    h_root = heuristic(task.init)
    if h_root == math.inf:
        return exhausted(0)
    parent: dict = {task.init: None}
    heap = [(h_root, 0, task.init)]
    counter = expanded = generated = 0
    evaluated = 1
    while heap:
        _, _, state = heapq.heappop(heap)
        expanded += 1
        result = finished(task, state, parent, limits, expanded, generated, evaluated)
        if result:
            return result
        for o in task.applicable(state):
            succ = ops[o].apply(state)
            generated += 1
            if succ in parent:
                continue
            h = heuristic(succ)
            evaluated += 1
            parent[succ] = (state, o)
            if h < math.inf:
                counter += 1
                heapq.heappush(heap, (h, counter, succ))
    return exhausted(expanded)


def _lazy(task: Task, heuristic: FFHeuristic, limits: Limits) -> SearchResult:
    """Lazy GBFS.  A queue entry is a group: the successors of one state that add the
    same number of open goals, in operator order, under the key ``(h of the state,
    -goals added, counter)``; taking a successor advances the group in place (its key
    does not change, so the heap stays ordered), which is the order of one entry per
    successor at a fraction of the heap operations."""
    ops = task.operators
    goal_mask = task.goal_mask
    parent: dict = {}
    queues: tuple[list, list] = ([], [])  # (all successors, preferred successors)
    turns = [0, 0]  # the queue with fewer turns taken goes next (preferred on ties)
    best_h = math.inf
    counter = expanded = generated = evaluated = 0
    pending = (None, None)  # (parent state, operator) of the next state to evaluate
    pop, push = heapq.heappop, heapq.heappush
    while True:
        parent_state, o = pending
        state = task.init if o is None else ops[o].apply(parent_state)
        if state not in parent:
            parent[state] = None if o is None else (parent_state, o)
            h, preferred_ops = heuristic.evaluate(state)
            evaluated += 1
            if h < math.inf:
                expanded += 1
                result = finished(task, state, parent, limits, expanded, generated,
                                  evaluated)
                if result:
                    return result
                if h < best_h:
                    best_h = h
                    turns[1] -= BOOST
                successors = task.applicable(state)
                generated += len(successors)
                open_goals = goal_mask & ~state
                preferred = set(preferred_ops)
                # Ties in the parent's h go first to operators that achieve goals.
                groups: dict[int, tuple[list[int], list[int]]] = {}
                for succ_op in successors:
                    achieved = (ops[succ_op].add_mask & open_goals).bit_count()
                    group = groups.get(achieved)
                    if group is None:
                        group = groups[achieved] = ([], [])
                    group[0].append(succ_op)
                    if succ_op in preferred:
                        group[1].append(succ_op)
                for achieved in sorted(groups, reverse=True):
                    for k in (0, 1):
                        if groups[achieved][k]:
                            counter += 1
                            push(queues[k], (h, -achieved, counter,
                                             [state, groups[achieved][k], 0]))
        while True:
            if queues[1] and (not queues[0] or turns[1] <= turns[0]):
                k = 1
            elif queues[0]:
                k = 0
            else:
                return exhausted(expanded)
            turns[k] += 1
            top = queues[k][0][3]
            parent_state, members, i = top
            o = members[i]
            if i + 1 < len(members):
                top[2] = i + 1
            else:
                pop(queues[k])
            if ops[o].apply(parent_state) not in parent:
                pending = (parent_state, o)
                break
