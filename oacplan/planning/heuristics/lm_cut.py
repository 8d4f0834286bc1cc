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
``m`` is a lower bound on the optimal relaxed (hence real) plan cost.

Which pre-condition ``pcf`` picks among those of maximal hmax changes the estimate, so
the choices are Fast Downward's (its ``lmcut()`` with default options; on Fast
Downward's own translation of a task the estimates are equal, see the tests):

* the hmax exploration settles facts in cost order, among equal costs the one queued
  last first (a stack), and ``pcf(o)`` is the pre-condition settled last;
* hmax is not recomputed after a cut: the costs only fell, so the decreases are
  propagated from the operators whose cost fell; an operator whose ``pcf`` fell takes
  the first pre-condition of maximal hmax (keeping ``pcf`` while it is one of them);
* marking the goal zone, a zero-cost operator takes, among its pre-conditions of maximal
  hmax, first one on the border of the zone (every operator adding it costs more than
  0), else one already in the zone (Fast Downward's ``border_detection`` and
  ``goal_zone_detection``): the zone stays small, so the cut stays near the goal;
* ``V0`` is not extended through a cut operator's other add effects.

:mod:`oacplan.planning._native` has the same algorithm in C; this is what runs without
it, and the two return the same estimates.
"""

from __future__ import annotations

import heapq
import itertools
import math

from oacplan.planning.heuristics.relaxation import RelaxedTask, native, state_bytes
from oacplan.planning.task import Task, members

INF = math.inf


class LmCutHeuristic:
    """LM-cut over the relaxed operators of :class:`.RelaxedTask`.  With conditional
    effects the relaxed operators of one operator share its cost: a cut lowers the
    operator's cost once, and with it every relaxed operator of it, so the landmarks
    stay cost-disjoint over the real operators (each cut is a disjunctive landmark of
    operators) and the sum stays admissible."""

    def __init__(self, task: Task) -> None:
        relaxed = RelaxedTask(task)
        self.native = native(relaxed)
        n = len(task.facts)
        self.init_fact, self.goal_fact = n, n + 1
        self.n_facts = n + 2
        self.pre = [p or (self.init_fact,) for p in relaxed.pre]
        self.pre.append(task.goal or (self.init_fact,))
        self.add = [*relaxed.add, (self.goal_fact,)]
        # the goal operator is an owner of its own, of cost 0
        self.owner = [*relaxed.owner, len(task.operators)]
        self.op_cost = [*relaxed.op_cost, 0]
        self.by_owner: list[list[int]] = [[] for _ in self.op_cost]
        self.users: list[list[int]] = [[] for _ in range(self.n_facts)]
        self.achievers: list[list[int]] = [[] for _ in range(self.n_facts)]
        for r, (pre, add) in enumerate(zip(self.pre, self.add, strict=True)):
            self.by_owner[self.owner[r]].append(r)
            for f in pre:
                self.users[f].append(r)
            for f in add:
                self.achievers[f].append(r)
        # one evaluation's work: relaxed costs, hmax of facts, pcf and its hmax
        self.cost: list[int] = []
        self.fact_h: list[float] = []
        self.pcf: list[int] = []
        self.pcf_h: list[float] = []
        self._order = itertools.count()

    def __call__(self, state: int) -> float:
        if self.native is not None:
            h = self.native.lmcut(state_bytes(state, self.n_facts - 2))
            return INF if h < 0 else h
        sources = members(state) + [self.init_fact]
        self.cost = [self.op_cost[k] for k in self.owner]
        owner_cost = self.op_cost[:]
        self._explore(sources)
        if self.fact_h[self.goal_fact] == INF:
            return INF
        total = 0
        while self.fact_h[self.goal_fact]:
            cut = self._cut(sources, self._goal_zone())
            m = min(self.cost[r] for r in cut)
            total += m
            self._propagate(self._lower(cut, m, owner_cost))
        return total

    def _push_adds(self, heap: list, r: int, h: float) -> None:
        """Queue the add effects of ``r`` that ``h`` lowers (equal costs: last in,
        first out)."""
        fact_h = self.fact_h
        for g in self.add[r]:
            if h < fact_h[g]:
                fact_h[g] = h
                heapq.heappush(heap, (h, -next(self._order), g))

    def _explore(self, sources: list[int]) -> None:
        """hmax from the state, each reached operator's pcf the pre-condition settled
        last (step 2)."""
        n_ops = len(self.pre)
        fact_h: list[float] = [INF] * self.n_facts
        self.fact_h, self.pcf, self.pcf_h = fact_h, [-1] * n_ops, [INF] * n_ops
        unsat = [len(p) for p in self.pre]
        heap: list = []
        for f in sources:
            fact_h[f] = 0
            heapq.heappush(heap, (0, -next(self._order), f))
        users, cost, pcf, pcf_h = self.users, self.cost, self.pcf, self.pcf_h
        while heap:
            h, _, f = heapq.heappop(heap)
            if h > fact_h[f]:
                continue  # settled earlier at a lower cost
            for r in users[f]:
                unsat[r] -= 1
                if not unsat[r]:
                    pcf[r], pcf_h[r] = f, h
                    self._push_adds(heap, r, h + cost[r])

    def _goal_zone(self) -> set[int]:
        """``V*`` (step 3): depth first from ``G`` over zero-cost operators to their pcf,
        chosen as the module docstring says."""
        goal = self.goal_fact
        zone = {goal}
        stack = [iter(self.achievers[goal])]
        while stack:
            r = next(stack[-1], None)
            if r is None:
                stack.pop()
                continue
            if self.cost[r]:
                continue
            p = self.pcf[r] = self._zone_pcf(r, zone)
            if p < 0 or p in zone:
                continue  # unreachable, or in the zone already
            zone.add(p)
            stack.append(iter(self.achievers[p]))
        return zone

    def _zone_pcf(self, r: int, zone: set[int]) -> int:
        """The pcf of zero-cost ``r`` while marking the goal zone: among its
        pre-conditions of maximal hmax the first on the zone's border, else the first
        in the zone, else the one the exploration chose."""
        chosen = self.pcf[r]
        if chosen < 0:
            return chosen
        tied = [p for p in self.pre[r] if self.fact_h[p] == self.fact_h[chosen]]
        for p in tied:
            if all(self.cost[a] for a in self.achievers[p]):
                return p
        for p in tied:
            if p in zone:
                return p
        return chosen

    def _cut(self, sources: list[int], zone: set[int]) -> list[int]:
        """The cut ``L`` (step 3): depth first from the state over pcf edges (``V0``),
        stopping at the operators that add a goal-zone fact (no fact of the state is in
        the zone: its hmax, 0, is below hmax(G))."""
        stack, reached, cut = list(sources), set(sources), []
        users, add, pcf = self.users, self.add, self.pcf
        while stack:
            f = stack.pop()
            for r in users[f]:
                if pcf[r] != f:
                    continue
                if not zone.isdisjoint(add[r]):
                    cut.append(r)
                    continue
                for e in add[r]:
                    if e not in reached:
                        reached.add(e)
                        stack.append(e)
        return cut

    def _lower(self, cut: list[int], m: int, owner_cost: list[int]) -> list[int]:
        """Subtract ``m`` from the cost of each operator owning a cut relaxed operator,
        once (step 4).  Returns the relaxed operators whose cost fell."""
        changed: list[int] = []
        for k in dict.fromkeys(self.owner[r] for r in cut):
            owner_cost[k] -= m
            for s in self.by_owner[k]:
                self.cost[s] = owner_cost[k]
                changed.append(s)
        return changed

    def _propagate(self, changed: list[int]) -> None:
        """Update hmax and pcf after costs fell on ``changed``: values only fall, so
        the decreases are propagated in cost order from those operators' adds."""
        heap: list = []
        fact_h, pre, cost, pcf, pcf_h = self.fact_h, self.pre, self.cost, self.pcf, self.pcf_h
        for r in changed:
            if pcf[r] >= 0:
                self._push_adds(heap, r, pcf_h[r] + cost[r])
        while heap:
            h, _, f = heapq.heappop(heap)
            if h > fact_h[f]:
                continue
            for r in self.users[f]:
                if pcf[r] != f or pcf_h[r] <= h:
                    continue
                best = f
                for p in pre[r]:
                    if fact_h[p] > fact_h[best]:
                        best = p
                old, pcf[r], pcf_h[r] = pcf_h[r], best, fact_h[best]
                if pcf_h[r] != old:
                    self._push_adds(heap, r, pcf_h[r] + cost[r])
