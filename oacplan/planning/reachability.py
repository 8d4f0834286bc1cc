"""Relaxed reachability over the lifted task: which facts and which action bindings
can occur at all when deletes are ignored.

This is the first step of grounding, done the way Fast Downward's translator does it
(Helmert 2009, section 6: a Datalog program evaluated to its fixpoint).  Each action
schema is a rule ``add(x) <- pre_1(x), ..., pre_k(x)`` over its positive pre-condition
atoms (negative ones are ignored, which can only make more facts reachable), and each
conditional effect a rule with the effect's positive condition atoms added to the body.
Evaluation is semi-naive: every fact, when it is taken from the queue, is joined as
each body atom it matches with the facts taken before it (and itself), so a binding is
built only from facts that can hold and each join starts from one fixed atom; nothing
enumerates all tuples of objects.  A parameter that no positive atom mentions ranges
over all objects of its type.  Types and the (in)equalities are checked as soon as a
parameter is bound.  The fixpoint over-approximates every reachable state: a fact not
reached can never hold and a binding not found can never be applied.
"""

from __future__ import annotations

from collections import defaultdict, deque
from dataclasses import dataclass, field

from oacplan.planning.fact import Fact
from oacplan.planning.formula import conjunction_literals
from oacplan.planning.schema import ActionSchema, Domain, Problem, is_variable

# An argument of a compiled atom: a parameter index (int) or an object name (str).
Term = int | str


@dataclass
class _Rule:
    """A body of positive atoms over parameters, the facts its bindings add, and
    whether its bindings are the action's (recorded) or a conditional effect's."""

    schema: int
    record: bool
    body: list[tuple[str, tuple[Term, ...]]]
    adds: list[tuple[str, tuple[Term, ...]]]
    unequal: list[tuple[Term, Term]]
    equal: list[tuple[Term, Term]]
    domains: list[set[str]]            # the objects each parameter may take
    ordered: list[list[str]]           # the same, sorted, for enumeration
    orders: list[list[int]] = field(default_factory=list)  # join order per trigger atom


def objects_by_type(domain: Domain, problem: Problem) -> dict[str, list[str]]:
    """Every declared type (and union type) -> the sorted objects and constants of it
    or a subtype."""
    every = {**domain.constants, **problem.objects}
    return {t: sorted(o for o, ot in every.items() if domain.is_subtype(ot, t))
            for t in (*domain.types, *domain.either)}


def _compile_terms(args: tuple[str, ...], position: dict[str, int]) -> tuple[Term, ...]:
    return tuple(position[a] if is_variable(a) else a for a in args)


def _rule(k: int, schema: ActionSchema, atoms, adds, equal, unequal, record: bool,
          objects_of: dict[str, list[str]]) -> _Rule:
    """The rule of schema ``k`` with body ``atoms`` and head ``adds``."""
    position = {p.name: i for i, p in enumerate(schema.parameters)}
    ordered = [objects_of[p.type] for p in schema.parameters]

    def term(x: str) -> Term:
        return position[x] if is_variable(x) else x
    return _Rule(k, record, [(a.predicate, _compile_terms(a.args, position)) for a in atoms],
                 [(a.predicate, _compile_terms(a.args, position)) for a in adds],
                 [(term(a), term(b)) for a, b in (*schema.inequalities, *unequal)],
                 [(term(a), term(b)) for a, b in (*schema.equalities, *equal)],
                 [set(objs) for objs in ordered], ordered)


def _rules(domain: Domain, objects_of: dict[str, list[str]]) -> list[_Rule]:
    rules = []
    for k, schema in enumerate(domain.actions):
        rules.append(_rule(k, schema, schema.precondition, schema.add, (), (), True,
                           objects_of))
        for effect in schema.effects:
            if not effect.add:
                continue
            atoms, _, equal, unequal = conjunction_literals(effect.condition)
            rules.append(_rule(k, schema, (*schema.precondition, *atoms), effect.add, equal,
                               unequal, False, objects_of))
    for r in rules:
        r.orders = [_join_order(r, k) for k in range(len(r.body))]
    return rules


def _join_order(rule: _Rule, first: int) -> list[int]:
    """The other body atoms in join order after atom ``first``: each next the one with
    the most parameters already bound (the most selective), ties in written order."""
    bound = {t for t in rule.body[first][1] if isinstance(t, int)}
    left = [i for i in range(len(rule.body)) if i != first]
    order = []
    while left:
        best = max(left, key=lambda i: (sum(1 for t in rule.body[i][1]
                                            if not isinstance(t, int) or t in bound), -i))
        left.remove(best)
        order.append(best)
        bound.update(t for t in rule.body[best][1] if isinstance(t, int))
    return order


class _Facts:
    """The facts taken from the queue so far, indexed for the joins."""

    def __init__(self) -> None:
        self.by_pred: dict[str, list[Fact]] = defaultdict(list)
        self.by_arg: dict[tuple[str, int, str], list[Fact]] = defaultdict(list)

    def add(self, fact: Fact) -> None:
        self.by_pred[fact[0]].append(fact)
        for pos, arg in enumerate(fact[1:]):
            self.by_arg[fact[0], pos, arg].append(fact)


def _match(terms: tuple[Term, ...], fact: Fact, binding: list, rule: _Rule) -> list | None:
    """``binding`` extended so that the atom ``terms`` is ``fact``, or None."""
    new = binding
    for term, obj in zip(terms, fact[1:], strict=True):
        if isinstance(term, int):
            have = new[term]
            if have is None:
                if obj not in rule.domains[term]:
                    return None
                if new is binding:
                    new = binding[:]
                new[term] = obj
            elif have != obj:
                return None
        elif term != obj:
            return None
    return new


def _consistent(rule: _Rule, binding: list) -> bool:
    for a, b in rule.unequal:
        va = binding[a] if isinstance(a, int) else a
        vb = binding[b] if isinstance(b, int) else b
        if va is not None and va == vb:
            return False
    for a, b in rule.equal:
        va = binding[a] if isinstance(a, int) else a
        vb = binding[b] if isinstance(b, int) else b
        if va is not None and vb is not None and va != vb:
            return False
    return True


def _join(rule: _Rule, order: list[int], k: int, binding: list, facts: _Facts):
    """Every completion of ``binding`` over the body atoms ``order[k:]`` and then the
    parameters left free."""
    if k == len(order):
        yield from _enumerate_free(rule, binding, 0)
        return
    pred, terms = rule.body[order[k]]
    candidates = facts.by_pred.get(pred, ())
    for pos, term in enumerate(terms):
        known = binding[term] if isinstance(term, int) else term
        if known is not None:
            bucket = facts.by_arg.get((pred, pos, known), ())
            if len(bucket) < len(candidates):
                candidates = bucket
    for fact in candidates:
        new = _match(terms, fact, binding, rule)
        if new is not None and (new is binding or _consistent(rule, new)):
            yield from _join(rule, order, k + 1, new, facts)


def _enumerate_free(rule: _Rule, binding: list, start: int):
    for i in range(start, len(binding)):
        if binding[i] is None:
            for obj in rule.ordered[i]:
                new = binding[:]
                new[i] = obj
                if _consistent(rule, new):
                    yield from _enumerate_free(rule, new, i + 1)
            return
    yield tuple(binding)


def relaxed_reachability(domain: Domain, problem: Problem) -> tuple[
        set[Fact], dict[int, list[tuple[str, ...]]]]:
    """The delete-relaxed fixpoint: (reachable facts, {schema index: its parameter
    tuples, sorted}).  ``domain`` has no ADL left (:mod:`.normalize`)."""
    objects_of = objects_by_type(domain, problem)
    rules = _rules(domain, objects_of)
    triggers: dict[str, list[tuple[_Rule, int]]] = defaultdict(list)
    for r in rules:
        for k, (pred, _) in enumerate(r.body):
            triggers[pred].append((r, k))
    found: dict[int, set[tuple[str, ...]]] = {k: set() for k in range(len(domain.actions))}
    reached: set[Fact] = set()
    queue: deque[Fact] = deque()

    def fire(r: _Rule, args: tuple[str, ...]) -> None:
        if r.record:
            if args in found[r.schema]:
                return
            found[r.schema].add(args)
        for pred, terms in r.adds:
            fact = (pred, *(args[t] if isinstance(t, int) else t for t in terms))
            if fact not in reached:
                reached.add(fact)
                queue.append(fact)

    for atom in sorted(problem.init, key=lambda a: (a.predicate, a.args)):
        fact = (atom.predicate, *atom.args)
        if fact not in reached:
            reached.add(fact)
            queue.append(fact)
    for r in rules:
        if not r.body:
            for args in _enumerate_free(r, [None] * len(r.domains), 0):
                if _consistent(r, list(args)):
                    fire(r, args)
    facts = _Facts()
    while queue:
        fact = queue.popleft()
        facts.add(fact)
        for r, k in triggers.get(fact[0], ()):
            start = _match(r.body[k][1], fact, [None] * len(r.domains), r)
            if start is None or not _consistent(r, start):
                continue
            for args in _join(r, r.orders[k], 0, start, facts):
                fire(r, args)
    return reached, {k: sorted(b) for k, b in found.items()}
