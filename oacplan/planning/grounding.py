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
from collections.abc import Callable
from dataclasses import dataclass
from operator import itemgetter

from oacplan.planning.fact import Fact, fact_text
from oacplan.planning.schema import ActionSchema, Atom, Domain, Problem, is_variable
from oacplan.planning.task import Operator, Task, bits


@dataclass(frozen=True)
class GroundAction:
    """One action schema instantiated with objects: its ground pre-conditions and
    effects as facts (Fast Downward's translator calls it a propositional action).

    ``precondition`` keeps every positive ground pre-condition, static ones included
    (what a plan step relies on); ``delete`` only facts that can hold at all.
    """

    schema: str
    args: tuple[str, ...]
    precondition: tuple[Fact, ...]
    negative_precondition: tuple[Fact, ...]
    add: tuple[Fact, ...]
    delete: tuple[Fact, ...]
    cost: int = 1

    @property
    def name(self) -> str:
        """``(schema arg ...)``, as a plan prints the step."""
        return fact_text((self.schema, *self.args))


class _Index:
    """Facts by predicate and by (predicate, position, object), for the joins."""

    def __init__(self) -> None:
        self.by_pred: dict[str, list[Fact]] = defaultdict(list)
        self.by_arg: dict[tuple[str, int, str], list[Fact]] = defaultdict(list)

    def add(self, fact: Fact) -> None:
        pred = fact[0]
        self.by_pred[pred].append(fact)
        for pos, arg in enumerate(fact[1:]):
            self.by_arg[pred, pos, arg].append(fact)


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
            for arg, obj in zip(atom.args, fact[1:]):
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


Maker = Callable[[tuple[str, ...]], Fact]


def _maker(atom: Atom, position: dict[str, int]) -> Maker:
    """The function from an action's parameter tuple to ``atom`` ground."""
    pred = atom.predicate
    if not all(is_variable(x) for x in atom.args):  # a constant among the arguments
        spec = [(position[x], "") if is_variable(x) else (-1, x) for x in atom.args]

        def with_constants(args: tuple[str, ...]) -> Fact:
            return (pred, *(args[i] if i >= 0 else x for i, x in spec))
        return with_constants
    if len(atom.args) == 1:
        i = position[atom.args[0]]

        def unary(args: tuple[str, ...]) -> Fact:
            return (pred, args[i])
        return unary
    # itemgetter of several positions returns a tuple, in C
    get = itemgetter(*(position[x] for x in atom.args)) if atom.args else None

    def general(args: tuple[str, ...]) -> Fact:
        return (pred, *get(args)) if get is not None else (pred,)
    return general


def _template(atoms, names: list[str]) -> list[Maker]:
    """Atoms as functions from the parameter tuple to the ground fact."""
    position = {name: i for i, name in enumerate(names)}
    return [_maker(atom, position) for atom in atoms]


def _instantiate(template, args: tuple[str, ...]) -> tuple[Fact, ...]:
    return tuple([make(args) for make in template])


COMPLEMENT = "not "  # prefix of the complement facts' predicate (no name has a space)


def _complement(fact: Fact) -> Fact:
    return (COMPLEMENT + fact[0], *fact[1:])


def is_complement(atom: Atom) -> bool:
    """Whether ``atom`` is a complement fact ``(not p ...)`` made by grounding."""
    return atom.predicate.startswith(COMPLEMENT)


def relaxed_reachability(domain: Domain, problem: Problem):
    """The delete-relaxed fixpoint: (reachable facts, {schema index: parameter tuples}).

    Each schema's new facts join the index at once (so later schemas of the same pass
    see them); a pass that adds nothing proves the fixpoint, and its bindings are all.
    """
    objects_of = objects_by_type(domain, problem)
    fits = {t: set(objs) for t, objs in objects_of.items()}
    reached: set[Fact] = set()
    index = _Index()
    for fact in sorted((a.predicate, *a.args) for a in problem.init):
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
    init = {(a.predicate, *a.args) for a in problem.init}

    candidates: list[GroundAction] = []
    deleted: set[Fact] = set()
    for k, schema in enumerate(domain.actions):
        names = [p.name for p in schema.parameters]
        parts = [_template(part, names) for part in
                 (schema.precondition, schema.negative_precondition, schema.add,
                  schema.delete)]
        for args in found[k]:
            pre, neg, add, delete = [_instantiate(part, args) for part in parts]
            candidates.append(GroundAction(schema.name, args, pre, neg, add, delete,
                                           schema.cost))
            deleted.update(delete)
    constant = init - deleted

    facts_needed: set[Fact] = set()
    kept: list[GroundAction] = []
    for action in candidates:
        if any(a in constant for a in action.negative_precondition):
            continue
        action = GroundAction(action.schema, action.args, action.precondition,
                              tuple(a for a in action.negative_precondition if a in reached),
                              action.add, tuple(a for a in action.delete if a in reached),
                              action.cost)
        kept.append(action)
        facts_needed.update(a for a in action.precondition if a not in constant)
        facts_needed.update(action.negative_precondition, action.add, action.delete)

    goal = [(a.predicate, *a.args) for a in problem.goal]
    negative_goal = [(a.predicate, *a.args) for a in problem.negative_goal]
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
    negated = {a for action in kept for a in action.negative_precondition}
    negated |= set(neg_goal_fluent)
    goal_fluent += [_complement(a) for a in neg_goal_fluent]
    init_true = init | {_complement(a) for a in negated if a not in init}
    facts_needed.update(_complement(a) for a in negated)

    facts = sorted(facts_needed)
    number = {a: i for i, a in enumerate(facts)}
    operators = []
    for action in kept:
        added = set(action.add)
        needs = [a for a in action.precondition if a not in constant]
        needs += [_complement(a) for a in action.negative_precondition]
        makes = [*action.add, *(_complement(a) for a in action.delete
                                if a in negated and a not in added)]
        removes = [*action.delete, *(_complement(a) for a in action.add if a in negated)]
        operators.append(Operator(
            name=action.name, schema=action.schema, args=action.args,
            pre=tuple(sorted({number[a] for a in needs})), neg=(),
            add=tuple(sorted({number[a] for a in makes})),
            delete=tuple(sorted({number[a] for a in removes})),
            cost=action.cost, action=action))
    return Task(problem.name, [Atom(a[0], a[1:]) for a in facts],
                bits(number[a] for a in init_true if a in number),
                tuple(number[a] for a in goal_fluent), (), operators,
                unreachable=tuple(Atom(a[0], a[1:]) for a in unreachable))
