"""Grounding: the lifted :class:`~oacplan.planning.schema.Domain` and
:class:`~oacplan.planning.schema.Problem` -> a compact STRIPS :class:`Task`.

Instantiation is driven by the pre-conditions and by relaxed reachability at once.
Starting from the initial facts ``R``, every action schema is joined against ``R``: its
positive pre-condition atoms are matched one after the other (static atoms and atoms
with bound arguments first), each match binding parameters, each binding checked
against the parameter types and the (in)equalities as soon as its variables are bound.
Only parameters that no positive pre-condition mentions are enumerated over all objects
of their type.  The add effects of every binding found join ``R``; this repeats until
``R`` no longer grows.  Negative pre-conditions are ignored while doing so, which can
only make more facts reachable, so the fixpoint over-approximates every state
reachable in the real task (the delete relaxation): a goal fact outside ``R`` can never
be reached, and an operator not found can never be applied.

What is left is compiled: facts true initially and deleted by no operator (among them
every fact of a static predicate) are dropped from pre-conditions; an operator whose
negative pre-condition is such a fact is dropped; a negative pre-condition on a fact
outside ``R`` always holds and is dropped.  The remaining negative pre-conditions and
negative goals become positive ones on complement facts ``(not p)`` that the operators
keep equal to the negation of ``p`` (as Fast Downward's translator does), so that the
delete-relaxation heuristics take them into account instead of ignoring them.
"""

from __future__ import annotations

from collections import defaultdict
from operator import itemgetter
from typing import Callable

from oacplan.planning.schema import ActionSchema, Atom, Domain, Problem, is_variable
from oacplan.planning.task import Operator, Task, bits


class _Index:
    """Facts by predicate and by (predicate, position, object), for the joins."""

    def __init__(self) -> None:
        self.by_pred: dict[str, list[tuple[str, ...]]] = defaultdict(list)
        self.by_arg: dict[tuple[str, int, str], list[tuple[str, ...]]] = defaultdict(list)

    def add(self, fact: tuple[str, tuple[str, ...]]) -> None:
        pred, args = fact
        self.by_pred[pred].append(args)
        for pos, arg in enumerate(args):
            self.by_arg[pred, pos, arg].append(args)


def objects_by_type(domain: Domain, problem: Problem) -> dict[str, list[str]]:
    """Every declared type -> the sorted objects and constants of it or a subtype."""
    every = {**domain.constants, **problem.objects}
    return {t: sorted(o for o, ot in every.items() if domain.is_subtype(ot, t))
            for t in domain.types}


def _bindings(schema: ActionSchema, index: _Index, fits: dict[str, set[str]],
              objects_of: dict[str, list[str]]):
    """Yield every parameter tuple whose positive pre-conditions are in the index."""
    params = [p.name for p in schema.parameters]
    ptype = {p.name: p.type for p in schema.parameters}
    unequal, equal = schema.inequalities, schema.equalities

    # Join order: greedily take the atom with the most arguments already bound, ties
    # broken by the fewer candidate facts, so each match filters the next.
    remaining = list(schema.precondition)
    order: list[Atom] = []
    bound: set[str] = set()
    while remaining:
        best = min(remaining, key=lambda a: (-sum(1 for x in a.args
                                                    if not is_variable(x) or x in bound),
                                              len(index.by_pred.get(a.predicate, ()))))
        remaining.remove(best)
        order.append(best)
        bound.update(x for x in best.args if is_variable(x))
    free = [p for p in params if p not in bound]

    def value(binding: dict[str, str], term: str) -> str | None:
        return binding.get(term) if is_variable(term) else term

    def consistent(binding: dict[str, str]) -> bool:
        for a, b in unequal:
            va = value(binding, a)
            if va is not None and va == value(binding, b):
                return False
        for a, b in equal:
            va, vb = value(binding, a), value(binding, b)
            if va is not None and vb is not None and va != vb:
                return False
        return True

    def match(k: int, binding: dict[str, str]):
        if k == len(order):
            yield from enumerate_free(0, binding)
            return
        atom = order[k]
        candidates = index.by_pred.get(atom.predicate, ())
        for pos, arg in enumerate(atom.args):
            known = value(binding, arg)
            if known is not None:
                bucket = index.by_arg.get((atom.predicate, pos, known), ())
                if len(bucket) < len(candidates):
                    candidates = bucket
        for fact in candidates:
            new = dict(binding)
            ok = True
            for arg, obj in zip(atom.args, fact):
                if is_variable(arg):
                    have = new.get(arg)
                    if have is None:
                        if obj not in fits[ptype[arg]]:
                            ok = False
                            break
                        new[arg] = obj
                    elif have != obj:
                        ok = False
                        break
                elif arg != obj:
                    ok = False
                    break
            if ok and consistent(new):
                yield from match(k + 1, new)

    def enumerate_free(k: int, binding: dict[str, str]):
        if k == len(free):
            yield tuple(binding[p] for p in params)
            return
        for obj in objects_of[ptype[free[k]]]:
            new = dict(binding)
            new[free[k]] = obj
            if consistent(new):
                yield from enumerate_free(k + 1, new)

    yield from match(0, {})


def _template(atoms, names: list[str]) -> list[tuple[str, Callable]]:
    """Atoms as (predicate, function from the parameter tuple to the argument tuple)."""
    position = {name: i for i, name in enumerate(names)}
    out = []
    for atom in atoms:
        spec = [position[x] if is_variable(x) else x for x in atom.args]
        if not all(isinstance(x, int) for x in spec):
            out.append((atom.predicate,
                        lambda args, spec=spec: tuple(args[x] if isinstance(x, int) else x
                                                      for x in spec)))
        elif len(spec) == 1:
            out.append((atom.predicate, lambda args, i=spec[0]: (args[i],)))
        else:  # itemgetter of several positions returns the tuple directly, in C
            out.append((atom.predicate, itemgetter(*spec) if spec else lambda args: ()))
    return out


def _instantiate(template, args: tuple[str, ...]) -> tuple[tuple[str, tuple], ...]:
    return tuple([(pred, get(args)) for pred, get in template])


COMPLEMENT = "not "  # prefix of the complement facts' predicate (no name has a space)


def _complement(fact: tuple[str, tuple[str, ...]]) -> tuple[str, tuple[str, ...]]:
    return COMPLEMENT + fact[0], fact[1]


def is_complement(atom: Atom) -> bool:
    """Whether ``atom`` is a complement fact ``(not p ...)`` made by grounding."""
    return atom.predicate.startswith(COMPLEMENT)


def relaxed_reachability(domain: Domain, problem: Problem):
    """The delete-relaxed fixpoint: (reachable facts as (predicate, args) tuples,
    {schema index: parameter tuples}).

    Each schema's new facts join the index at once (so later schemas of the same pass
    see them); a pass that adds nothing proves the fixpoint, and its bindings are all.
    """
    objects_of = objects_by_type(domain, problem)
    fits = {t: set(objs) for t, objs in objects_of.items()}
    reached: set = set()
    index = _Index()
    for fact in sorted((a.predicate, a.args) for a in problem.init):
        if fact not in reached:
            reached.add(fact)
            index.add(fact)
    adds = [_template(a.add, [p.name for p in a.parameters]) for a in domain.actions]
    while True:
        found: dict[int, list[tuple[str, ...]]] = {}
        size = len(reached)
        for k, schema in enumerate(domain.actions):
            found[k] = list(_bindings(schema, index, fits, objects_of))
            for args in found[k]:
                for fact in _instantiate(adds[k], args):
                    if fact not in reached:
                        reached.add(fact)
                        index.add(fact)
        if len(reached) == size:
            # Operators in (schema, arguments) order, whatever order the join found them.
            return reached, {k: sorted(bindings) for k, bindings in found.items()}


def ground(domain: Domain, problem: Problem) -> Task:
    """Ground and compile the task; see the module docstring.

    Goal facts unreachable even in the delete relaxation are kept as facts no operator
    adds (so the task stays exact: unsolvable) and listed in ``task.unreachable``, with
    negative goal facts that are true initially and never deleted.
    """
    reached, found = relaxed_reachability(domain, problem)
    init = {(a.predicate, a.args) for a in problem.init}

    candidates = []  # (schema, args, pre, neg, add, delete) as ground facts
    deleted: set = set()
    for k, schema in enumerate(domain.actions):
        names = [p.name for p in schema.parameters]
        parts = [_template(part, names) for part in
                 (schema.precondition, schema.negative_precondition, schema.add,
                  schema.delete)]
        for args in found[k]:
            sub = [_instantiate(part, args) for part in parts]
            candidates.append((schema, args, *sub))
            deleted.update(sub[3])
    constant = init - deleted

    facts_needed: set = set()
    kept = []
    for schema, args, pre, neg, add, delete in candidates:
        if any(a in constant for a in neg):
            continue
        neg = tuple(a for a in neg if a in reached)
        pre_fluent = tuple(a for a in pre if a not in constant)
        delete = tuple(a for a in delete if a in reached)
        kept.append((schema, args, pre, pre_fluent, neg, add, delete))
        facts_needed.update(pre_fluent, neg, add, delete)

    goal = [(a.predicate, a.args) for a in problem.goal]
    negative_goal = [(a.predicate, a.args) for a in problem.negative_goal]
    unreachable = [a for a in goal if a not in reached]
    unreachable += [a for a in negative_goal if a in constant]
    goal_fluent = [a for a in goal if a not in constant]
    neg_goal_fluent = [a for a in negative_goal if a in reached]
    facts_needed.update(goal_fluent, neg_goal_fluent)
    facts_needed.update(init - constant)

    # Negative conditions become positive ones on complement facts ("not p" holds
    # exactly when p does not), so the heuristics see them too.  Under delete-then-add
    # an operator makes "not p" true when it deletes p without adding it, false when
    # it adds p.
    negated = {a for *_, neg, _, _ in kept for a in neg} | set(neg_goal_fluent)
    compiled = []
    for schema, args, pre, pre_fluent, neg, add, delete in kept:
        added = set(add)
        compiled.append((schema, args, pre, neg,
                         pre_fluent + tuple(_complement(a) for a in neg),
                         add + tuple(_complement(a) for a in delete
                                     if a in negated and a not in added),
                         delete + tuple(_complement(a) for a in add if a in negated)))
    goal_fluent += [_complement(a) for a in neg_goal_fluent]
    init_true = init | {_complement(a) for a in negated if a not in init}
    facts_needed.update(_complement(a) for a in negated)

    facts = sorted(facts_needed)
    number = {a: i for i, a in enumerate(facts)}
    operators = []
    for schema, args, pre, neg, pre_fluent, add, delete in compiled:
        operators.append(Operator(
            name="(" + " ".join((schema.name, *args)) + ")", schema=schema.name, args=args,
            pre=tuple(sorted({number[a] for a in pre_fluent})), neg=(),
            add=tuple(sorted({number[a] for a in add})),
            delete=tuple(sorted({number[a] for a in delete})),
            cost=schema.cost, ground_pre=pre, ground_neg=neg))
    return Task(problem.name, [Atom(*a) for a in facts],
                bits(number[a] for a in init_true if a in number),
                tuple(number[a] for a in goal_fluent), (), operators,
                unreachable=tuple(Atom(*a) for a in unreachable))

