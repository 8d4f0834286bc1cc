"""The LM-cut heuristic (Helmert & Domshlak 2009): admissible, dominates hmax.

Add an artificial fact ``I`` (true in every state, the pre-condition of operators that
have none) and ``G`` (added by a zero-cost goal operator whose pre-conditions are the
goal facts).  Repeat, with operator costs ``c`` starting at their real costs:

1. Compute hmax under ``c``.  If ``hmax(G) = inf`` return ``inf``; if it is 0, return
   the sum of the cut costs found so far.
2. Each operator's pre-condition choice ``pcf(o)`` is a pre-condition of maximal hmax.
   The justification graph has an edge ``pcf(o) -> e`` for every add effect ``e``.
3. The goal zone ``V*`` holds the facts that reach ``G`` over zero-cost edges; ``V0``
   the facts reachable from the state without entering ``V*``.  The cut ``L`` are the
   operators with ``pcf(o)`` in ``V0`` and an add effect in ``V*``: every relaxed plan
   uses one of them, so ``L`` is a disjunctive action landmark.
4. Add ``m = min_{o in L} c(o)`` to the estimate and subtract ``m`` from ``c`` on ``L``.

The landmarks found are cost-disjoint under the cost partitioning, so the sum of the
``m`` is a lower bound on the optimal relaxed (hence real) plan cost.  Ties in ``pcf``
go to the pre-condition settled last by the Dijkstra search (deterministic).  After a
cut, hmax is not recomputed from scratch: the costs only fell, so the decreases are
propagated from the cut operators (as in Fast Downward's and pyperplan's
implementations).
"""

from __future__ import annotations

import heapq
import math

from oacplan.planning.heuristics.relaxation import RelaxedTask, native, state_bytes
from oacplan.planning.task import Task, members

INF = math.inf


class LmCutHeuristic:
    """LM-cut over the relaxed operators of :class:`.RelaxedTask`.  With conditional
    effects the relaxed operators of one operator share its cost: a cut lowers the
    operator's cost once, so the landmarks stay cost-disjoint over the real operators
    (each cut is a disjunctive landmark of operators) and the sum stays admissible;
    hmax is then recomputed after each cut."""

    def __init__(self, task: Task) -> None:
        relaxed = RelaxedTask(task)
        self.native = native(relaxed)
        n = len(task.facts)
        self.init_fact, self.goal_fact = n, n + 1
        self.n_facts = n + 2
        self.pre = [p or (self.init_fact,) for p in relaxed.pre]
        self.add = list(relaxed.add)
        self.cost = list(relaxed.cost)
        self.owner = relaxed.owner + [len(task.operators)]
        self.owner_cost = relaxed.op_cost + [0]
        self.conditional = relaxed.conditional
        self.goal_op = len(self.pre)
        self.pre.append(task.goal or (self.init_fact,))
        self.add.append((self.goal_fact,))
        self.cost.append(0)
        self.users: list[list[int]] = [[] for _ in range(self.n_facts)]
        self.achievers: list[list[int]] = [[] for _ in range(self.n_facts)]
        for o, (pre, add) in enumerate(zip(self.pre, self.add, strict=True)):
            for f in pre:
                self.users[f].append(o)
            for f in add:
                self.achievers[f].append(o)
        self.n_pre = [len(p) for p in self.pre]

    def _hmax(self, sources: list[int], cost: list[int]):
        """hmax values of facts and operators, each operator's pcf, and the operators
        by pcf.  Costs are integers, so a bucket queue settles the facts in order."""
        n_ops = len(self.pre)
        fact_val = [INF] * self.n_facts
        op_val = [INF] * n_ops
        pcf = [-1] * n_ops
        by_pcf: list[list[int]] = [[] for _ in range(self.n_facts)]
        unsat = self.n_pre[:]
        for f in sources:
            fact_val[f] = 0
        buckets: list[list[int]] = [list(sources)]
        add, users = self.add, self.users
        level = 0
        while level < len(buckets):
            for f in buckets[level]:
                if fact_val[f] != level:
                    continue
                for o in users[f]:
                    unsat[o] -= 1
                    if not unsat[o]:
                        pcf[o] = f
                        by_pcf[f].append(o)
                        w = level + cost[o]
                        op_val[o] = w
                        for g in add[o]:
                            if w < fact_val[g]:
                                fact_val[g] = w
                                while len(buckets) <= w:
                                    buckets.append([])
                                buckets[w].append(g)
            level += 1
        return fact_val, op_val, pcf, by_pcf

    def __call__(self, state: int) -> float:
        if self.native is not None:
            h = self.native.lmcut(state_bytes(state, self.n_facts - 2))
            return INF if h < 0 else h
        sources = members(state) + [self.init_fact]
        cost = self.cost[:]
        fact_val, op_val, pcf, by_pcf = self._hmax(sources, cost)
        goal = self.goal_fact
        if fact_val[goal] == INF:
            return INF
        add, pre, users, achievers = self.add, self.pre, self.users, self.achievers
        total = 0
        owner_cost = self.owner_cost[:]
        while fact_val[goal]:
            # Goal zone: backwards from G over zero-cost justification edges.
            zone = {goal}
            stack = [goal]
            while stack:
                for o in achievers[stack.pop()]:
                    p = pcf[o]
                    if p >= 0 and cost[o] == 0 and p not in zone:
                        zone.add(p)
                        stack.append(p)
            # Forwards from the state without entering the zone; collect the cut.
            reached = set(sources)
            stack = list(sources)
            cut = set()
            while stack:
                f = stack.pop()
                for o in by_pcf[f]:
                    if pcf[o] != f:
                        continue  # a stale entry: o's pcf changed since
                    for e in add[o]:
                        if e in zone:
                            cut.add(o)
                        elif e not in reached:
                            reached.add(e)
                            stack.append(e)
            m = min(cost[o] for o in cut)
            total += m
            if self.conditional:
                for k in {self.owner[o] for o in cut}:
                    owner_cost[k] -= m
                cost = [owner_cost[k] for k in self.owner]
                fact_val, op_val, pcf, by_pcf = self._hmax(sources, cost)
                continue
            # Incremental hmax: costs only fell, so values only fall; propagate the
            # decreases from the cut in cost order, re-choosing the pcf of an operator
            # whose maximal pre-condition fell.
            heap: list[tuple[float, int]] = []
            for o in cut:
                cost[o] -= m
                v = op_val[o] = op_val[o] - m
                for g in add[o]:
                    if v < fact_val[g]:
                        fact_val[g] = v
                        heapq.heappush(heap, (v, g))
            while heap:
                v, g = heapq.heappop(heap)
                if v != fact_val[g]:
                    continue
                for o in users[g]:
                    if pcf[o] != g:
                        continue
                    best = max(pre[o], key=fact_val.__getitem__)
                    if best != g:
                        pcf[o] = best
                        by_pcf[best].append(o)
                    w = fact_val[best] + cost[o]
                    if w < op_val[o]:
                        op_val[o] = w
                        for h in add[o]:
                            if w < fact_val[h]:
                                fact_val[h] = w
                                heapq.heappush(heap, (w, h))
        return total
