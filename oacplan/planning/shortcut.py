"""Plan shortcutting: a cheap post-processing of satisficing plans.

Let ``s_0 .. s_n`` be the states a plan passes through.  Walking the plan from the
front, at ``s_i`` every applicable operator ``o`` is tried; if its successor is a later
plan state ``s_j`` and ``cost(o)`` is below the cost of steps ``i+1 .. j``, the plan
jumps there with ``o`` (the farthest such ``j`` wins; a state that recurs is a loop and
is jumped over at no cost).  This is the one-step case of plan neighbourhood graph
search (Nakhost & Mueller 2010).  The result passes through a subsequence of the
original states and ends in the same goal state, so it is a plan again, never more
expensive; it is validated like every plan.  Greedy best-first with hFF often makes
such detours (e.g. carrying the bottle home between two cups, since the relaxed plan
counts ``(over bottle home)`` as already reached).
"""

from __future__ import annotations

from oacplan.planning.task import Task


def shortcut(task: Task, plan: list[int]) -> list[int]:
    ops = task.operators
    while True:
        states = [task.init]
        for o in plan:
            states.append(ops[o].apply(states[-1]))
        prefix = [0]
        for o in plan:
            prefix.append(prefix[-1] + ops[o].cost)
        last = {state: i for i, state in enumerate(states)}
        better: list[int] = []
        i = 0
        while i < len(plan):
            state = states[i]
            if last[state] > i:  # a loop: s_i recurs later
                i = last[state]
                continue
            best_j, best_op = i + 1, plan[i]
            for o in task.applicable(state):
                j = last.get(ops[o].apply(state))
                if j is not None and j > best_j and ops[o].cost < prefix[j] - prefix[i]:
                    best_j, best_op = j, o
            better.append(best_op)
            i = best_j
        if len(better) == len(plan) and better == plan:
            return plan
        plan = better
