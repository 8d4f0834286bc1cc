"""Symmetry reduction over interchangeable objects, for optimal search.

**Symmetries.**  Let ``sigma`` be a permutation of the problem's objects (constants
fixed) that maps every object to one of the *same* type.  Action schemas mention no
objects but constants, so ``sigma`` maps every ground operator ``o`` to a ground
operator ``sigma(o)`` of the same schema and cost, and ``o`` is applicable in ``s`` iff
``sigma(o)`` is applicable in ``sigma(s)``, with ``sigma(succ(o, s)) = succ(sigma(o),
sigma(s))``.  If moreover ``sigma(init) = init`` and ``sigma`` maps the goal (positive and
negative) to itself, ``sigma`` is an automorphism of the transition system that fixes
the initial state and the set of goal states.  Two objects ``a``, ``b`` are
*interchangeable* when the transposition ``(a b)`` is such a symmetry: same type, and
the initial and goal facts are the same up to renaming ``a`` <-> ``b``.  This relation is
an equivalence: if ``(a b)`` and ``(b c)`` are symmetries, so is
``(a c) = (a b)(b c)(a b)``.  Its classes generate the group ``G``, the product of the
symmetric groups on each class.  (In the water-serving task the cups form one class and
the empty serving spots another.)

**Search on orbit representatives.**  A map ``c`` with ``c(s) = pi(s)`` for some ``pi``
in ``G`` (so ``c(s)`` lies in the orbit of ``s``) defines the graph ``Q`` on the states
``c(s)``: an edge ``r -> c(succ(o, r))`` of cost ``cost(o)`` for each operator ``o``
applicable in ``r``.  A* runs on ``Q`` from ``c(init)``.

*Claim:* the cost of a cheapest path from ``c(init)`` to a goal state in ``Q`` equals
that from ``init`` in the real task, so A* on ``Q`` with an admissible heuristic
returns an optimal plan (after lifting, below).

*Proof.*  (``<=``) Let ``s_0 = init, s_1, ..., s_n`` be an optimal real path using
``o_1..o_n``.  Write ``r_0 = c(s_0) = pi_0(s_0)``.  Suppose ``r_k = pi_k(s_k)``.  Then
``pi_k(o_{k+1})`` is applicable in ``r_k`` and leads to ``pi_k(s_{k+1})``, whose
representative ``r_{k+1} = c(pi_k(s_{k+1})) = pi_{k+1}(s_{k+1})`` for some ``pi_{k+1}`` in
``G``.  So ``Q`` has a path ``r_0..r_n`` with the same costs, and ``r_n`` is a goal state
because ``s_n`` is and ``G`` maps goal states to goal states.  (``>=``) Conversely a path
``r_0..r_n`` in ``Q`` lifts to a real path of the same cost: with ``s_0 = init =
pi^{-1}(r_0)``, each ``Q`` edge ``r_k -> r_{k+1} = tau(succ(o, r_k))`` corresponds to the
real step ``pi^{-1}(o)`` from ``s_k = pi^{-1}(r_k)`` to ``pi^{-1} tau^{-1}(r_{k+1})``; this
is how :meth:`Symmetry.lift` rebuilds the plan.  Goal states map to goal states.  Since
``h*(c(s)) = h*(s)``, an admissible heuristic evaluated on representatives is admissible
on ``Q``, and A* with re-opening is optimal on ``Q``.  QED.

Nothing requires ``c`` to be a perfect canonical form (one representative per orbit):
an imperfect ``c`` only leaves several representatives of an orbit, i.e. less
reduction, never a wrong answer.  Here ``c`` colours the symmetric objects by colour
refinement (1-dimensional Weisfeiler-Leman) on the facts that hold, starting from their
class, then renames each class in the order of the final colours, ties broken by name.
The lifted plan is validated like every other plan.
"""

from __future__ import annotations

from collections import defaultdict

from oacplan.planning.schema import Atom, Domain, Problem
from oacplan.planning.task import Task, members


def interchangeable_objects(domain: Domain, problem: Problem) -> list[list[str]]:
    """Classes (sorted, of size >= 2) of objects whose transposition is a symmetry."""
    sets = {"init": {Atom(a.predicate, a.args) for a in problem.init},
            "goal": {Atom(a.predicate, a.args) for a in problem.goal},
            "neg": {Atom(a.predicate, a.args) for a in problem.negative_goal}}
    mentions: dict[str, list[tuple[str, Atom]]] = defaultdict(list)
    for kind, atoms in sets.items():
        for atom in atoms:
            for arg in set(atom.args):
                mentions[arg].append((kind, atom))

    def swapped(atom: Atom, a: str, b: str) -> Atom:
        return Atom(atom.predicate, tuple(b if x == a else a if x == b else x
                                          for x in atom.args))

    def transposable(a: str, b: str) -> bool:
        return all(swapped(atom, a, b) in sets[kind]
                   for kind, atom in (*mentions[a], *mentions[b]))

    def signature(obj: str) -> tuple:
        return tuple(sorted((kind, atom.predicate,
                             tuple(i for i, x in enumerate(atom.args) if x == obj))
                            for kind, atom in mentions[obj]))

    groups: dict[tuple, list[str]] = defaultdict(list)
    for obj in sorted(problem.objects):
        groups[problem.objects[obj], signature(obj)].append(obj)
    classes: list[list[str]] = []
    for objs in groups.values():
        found: list[list[str]] = []
        for obj in objs:
            for cls in found:
                if transposable(cls[0], obj):
                    cls.append(obj)
                    break
            else:
                found.append([obj])
        classes.extend(c for c in found if len(c) > 1)
    return sorted(classes)


class Symmetry:
    """Orbit representatives of ground states under the product group of ``classes``.

    Raises ``ValueError`` if the task's facts are not closed under the group (they are
    whenever ``classes`` come from :func:`interchangeable_objects` for the same task).
    """

    def __init__(self, task: Task, classes: list[list[str]]) -> None:
        self.task = task
        self.names = [obj for cls in classes for obj in cls]  # symmetric objects
        sym_id = {obj: i for i, obj in enumerate(self.names)}
        self.classes = [[sym_id[o] for o in cls] for cls in classes]
        self.class_of = [0] * len(self.names)
        for k, cls in enumerate(self.classes):
            for i in cls:
                self.class_of[i] = k
        other: dict[str, int] = {}
        predicates: dict[str, int] = {}

        def code(obj: str) -> int:  # symmetric objects >= 0, the others < 0
            if obj in sym_id:
                return sym_id[obj]
            return other.setdefault(obj, -1 - len(other))

        # fact -> (predicate code, argument codes, positions holding symmetric objects)
        self.info = []
        self.lookup: dict[tuple, int] = {}
        for i, atom in enumerate(task.facts):
            args = tuple(code(a) for a in atom.args)
            pred = predicates.setdefault(atom.predicate, len(predicates))
            self.info.append((pred, args, tuple(p for p, a in enumerate(args) if a >= 0)))
            self.lookup[pred, args] = i
        for pred, args, positions in self.info:
            for p in positions:
                cls = self.classes[self.class_of[args[p]]]
                k = cls.index(args[p])
                for j in (cls[k - 1], cls[(k + 1) % len(cls)]):
                    swap = {args[p]: j, j: args[p]}
                    image = tuple(swap.get(a, a) for a in args)
                    if (pred, image) not in self.lookup:
                        raise ValueError("the ground facts are not closed under the "
                                         "object symmetries")
        self._op_index = {(op.schema, op.args): i for i, op in enumerate(task.operators)}
        self._sym_id = sym_id

    def _permutation(self, state: int) -> tuple[list[int], list[int]]:
        """(true facts, perm): ``perm[x]`` is the new name of symmetric object x."""
        true = members(state)
        info = self.info
        colour = self.class_of[:]
        n_colours = len(self.classes)
        while True:
            keys: list[list] = [[] for _ in self.names]
            for f in true:
                pred, args, positions = info[f]
                if positions:
                    enc = tuple(colour[a] if a >= 0 else a for a in args)
                    for p in positions:
                        keys[args[p]].append((pred, p, enc))
            full = [(colour[x], sorted(keys[x])) for x in range(len(self.names))]
            ranked = sorted(range(len(full)), key=full.__getitem__)
            new_colour = [0] * len(full)
            rank = 0
            for k, x in enumerate(ranked):
                if k and full[x] != full[ranked[k - 1]]:
                    rank += 1
                new_colour[x] = rank
            colour = new_colour
            if rank + 1 == n_colours:
                break
            n_colours = rank + 1
        perm = [0] * len(self.names)
        for cls in self.classes:
            for target, x in zip(cls, sorted(cls, key=lambda x: (colour[x], x)), strict=True):
                perm[x] = target
        return true, perm

    def _apply(self, true: list[int], perm: list[int]) -> int:
        info, lookup = self.info, self.lookup
        out = 0
        for f in true:
            pred, args, positions = info[f]
            if positions:
                f = lookup[pred, tuple(perm[a] if a >= 0 else a for a in args)]
            out |= 1 << f
        return out

    def canonical(self, state: int) -> int:
        """The representative of ``state``'s orbit."""
        return self._apply(*self._permutation(state))

    def lift(self, plan: list[int]) -> list[int]:
        """The real plan (from ``task.init``) behind a plan found on representatives."""
        ops = self.task.operators
        true, tau = self._permutation(self.task.init)
        # pi maps representative names to real names: pi = tau^-1 initially.
        pi = [0] * len(tau)
        for x, y in enumerate(tau):
            pi[y] = x
        state = self._apply(true, tau)
        real = []
        for o in plan:
            op = ops[o]
            args = tuple(self.names[pi[self._sym_id[a]]] if a in self._sym_id else a
                         for a in op.args)
            real.append(self._op_index[op.schema, args])
            true, tau = self._permutation(op.apply(state))
            state = self._apply(true, tau)
            inverse = [0] * len(tau)
            for x, y in enumerate(tau):
                inverse[y] = x
            pi = [pi[inverse[x]] for x in range(len(tau))]
        return real
