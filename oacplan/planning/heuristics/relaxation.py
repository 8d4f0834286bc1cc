"""Delete-relaxation heuristics: hmax, hadd and hFF.

In the delete relaxation a fact once reached stays true.  With ``c(o)`` the operator
cost and ``s`` the state, the fact costs are the least fixpoint of::

    h(f) = 0                                        if f in s
    h(f) = min over o adding f of  c(o) + (+)_{p in pre(o)} h(p)   otherwise

where ``(+)`` is ``max`` for hmax (Bonet & Geffner 2001; admissible) and ``sum`` for
hadd (not admissible, better informed).  The estimate of a state is ``(+)`` over the
goal facts.  hFF (Hoffmann & Nebel 2001) extracts a relaxed plan by following, from the
goal facts backwards, the operator that gave each fact its hadd cost (its best
supporter), and sums the costs of the distinct operators in it; the operators of that
relaxed plan applicable in ``s`` are its *preferred operators*.

The fixpoint is computed by a generalised Dijkstra search over facts: an operator fires
when the last of its pre-conditions is settled, and the search stops once every goal
fact has been settled.
"""

from __future__ import annotations

import math

from oacplan.planning.task import Task, members

try:
    from oacplan.planning._native import Relaxation as _Relaxation
except ImportError:  # not compiled: the Python code below runs instead
    _Relaxation = None  # type: ignore[assignment,misc]

INF = math.inf


class RelaxedTask:
    """The delete relaxation of a task as flat lists: one relaxed operator per
    operator (its pre-conditions and adds) and one per conditional effect (the
    operator's pre-conditions and the effect's condition, and the effect's adds), each
    knowing the operator it comes from (``owner``) and costing what that operator costs.
    """

    def __init__(self, task: Task) -> None:
        self.n_facts = len(task.facts)
        self.pre: list[tuple[int, ...]] = []
        self.add: list[tuple[int, ...]] = []
        self.owner: list[int] = []
        for i, op in enumerate(task.operators):
            self.pre.append(op.pre)
            self.add.append(op.add)
            self.owner.append(i)
            for e in op.effects:
                self.pre.append(tuple(sorted(set(op.pre) | set(e.condition))))
                self.add.append(e.add)
                self.owner.append(i)
        self.conditional = len(self.owner) > len(task.operators)
        self.op_cost = [op.cost for op in task.operators]
        self.cost = [self.op_cost[o] for o in self.owner]
        self.n_pre = [len(p) for p in self.pre]
        self.users: list[list[int]] = [[] for _ in task.facts]
        for r, pre in enumerate(self.pre):
            for f in pre:
                self.users[f].append(r)
        self.no_pre = [r for r, pre in enumerate(self.pre) if not pre]
        self.goal = task.goal
        self.goal_mask = task.goal_mask

    def explore(self, state: int, use_max: bool):
        """Fact costs and best supporters (None for facts in ``state``/unreached).

        A bucket queue stands in for the priority queue: costs are non-negative
        integers, so the facts are settled bucket by bucket in cost order, each bucket
        a stack (the last fact reached at a cost settles first, as in Fast Downward
        and the C code): a supporter is the first operator to reach a fact at its
        cost, so the order decides between equal ones, and with it the relaxed plan,
        the preferred operators and the plan the search finds.
        """
        cost = [INF] * self.n_facts
        supporter: list[int | None] = [None] * self.n_facts
        unsat = self.n_pre[:]
        acc = self.cost[:]  # hadd: c(o) + sum of the pre-condition costs settled so far
        op_cost, add, users = self.cost, self.add, self.users
        true = members(state)
        for f in true:
            cost[f] = 0
        buckets: list[list[int]] = [true]
        for o in self.no_pre:
            v = acc[o]
            for g in add[o]:
                if v < cost[g]:
                    cost[g], supporter[g] = v, o
                    while len(buckets) <= v:
                        buckets.append([])
                    buckets[v].append(g)
        left = len(self.goal) - (state & self.goal_mask).bit_count()
        goal_bits = self.goal_mask
        level = 0
        while level < len(buckets) and left:
            bucket = buckets[level]
            while bucket:  # zero-cost operators may push onto this bucket
                f = bucket.pop()
                if cost[f] != level:
                    continue  # settled earlier at a lower cost
                if goal_bits >> f & 1 and level:
                    left -= 1
                for o in users[f]:
                    if use_max:
                        v = op_cost[o] + level  # the last pre-condition settled is the max
                    else:
                        v = acc[o] + level
                        acc[o] = v
                    unsat[o] -= 1
                    if not unsat[o]:
                        for g in add[o]:
                            if v < cost[g]:
                                cost[g], supporter[g] = v, o
                                while len(buckets) <= v:
                                    buckets.append([])
                                buckets[v].append(g)
            level += 1
        return cost, supporter


def native(relaxed: RelaxedTask):
    """The C implementation over ``relaxed`` (:mod:`._relaxation`), or None where it
    is not built: the heuristics then run the Python code of this module."""
    if _Relaxation is None:
        return None
    return _Relaxation(relaxed.n_facts, relaxed.pre, relaxed.add, relaxed.owner,
                       relaxed.op_cost, relaxed.goal)


def state_bytes(state: int, n_facts: int) -> bytes:
    """The bitset as the C code reads it."""
    return state.to_bytes((n_facts + 8) // 8, "little")


class HMaxHeuristic:
    def __init__(self, task: Task) -> None:
        self.relaxed = RelaxedTask(task)
        self.native = native(self.relaxed)

    def __call__(self, state: int) -> float:
        if self.native is not None:
            h = self.native.hmax(state_bytes(state, self.relaxed.n_facts))
            return INF if h < 0 else h
        cost, _ = self.relaxed.explore(state, True)
        return max((cost[g] for g in self.relaxed.goal), default=0)


class HAddHeuristic:
    def __init__(self, task: Task) -> None:
        self.relaxed = RelaxedTask(task)

    def __call__(self, state: int) -> float:
        cost, _ = self.relaxed.explore(state, False)
        return sum(cost[g] for g in self.relaxed.goal)


class FFHeuristic:
    """hFF with preferred operators (see the module docstring)."""

    def __init__(self, task: Task) -> None:
        self.relaxed = RelaxedTask(task)
        self.native = native(self.relaxed)

    def __call__(self, state: int) -> float:
        return self.evaluate(state)[0]

    def evaluate(self, state: int) -> tuple[float, list[int]]:
        """``(h, preferred operators)``: ``h`` is the cost of the relaxed plan, each of
        its operators counted once; the preferred operators are those of its
        operators whose relaxed pre-conditions hold in ``state``."""
        if self.native is not None:
            h, preferred = self.native.ff(state_bytes(state, self.relaxed.n_facts))
            return (INF, []) if h < 0 else (h, preferred)
        relaxed = self.relaxed
        _, supporter = relaxed.explore(state, False)
        plan: list[int] = []
        in_plan = set()
        stack = [g for g in relaxed.goal if not state >> g & 1]
        seen = set(stack)
        while stack:
            f = stack.pop()
            o = supporter[f]
            if o is None:
                return INF, []
            if o in in_plan:
                continue
            in_plan.add(o)
            plan.append(o)
            for p in relaxed.pre[o]:
                if p not in seen and not state >> p & 1:
                    seen.add(p)
                    stack.append(p)
        owners = list(dict.fromkeys(relaxed.owner[r] for r in plan))
        preferred = list(dict.fromkeys(
            relaxed.owner[r] for r in plan
            if all(state >> p & 1 for p in relaxed.pre[r])))
        return sum(relaxed.op_cost[o] for o in owners), preferred


def unreachable_goals(task: Task) -> list[int]:
    """Goal facts that no relaxed plan from the initial state reaches."""
    cost, _ = RelaxedTask(task).explore(task.init, True)
    return [g for g in task.goal if cost[g] == INF]
