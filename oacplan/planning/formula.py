"""First-order conditions of ADL (PDDL 2.1 sections 7-8): the formulas beyond a
conjunction of literals, their truth in a state, and their compilation to disjunctive
normal form over a finite set of objects.

A formula is an :class:`~oacplan.planning.schema.Atom`, an :class:`Equals`, or one of
:class:`Not`, :class:`And`, :class:`Or`, :class:`Imply`, :class:`Quantified`.  With a
finite universe a quantifier is a finite conjunction or disjunction::

    forall ?x - t: phi(?x)  =  AND_{o of type t} phi(o)
    exists ?x - t: phi(?x)  =  OR_{o of type t} phi(o)

so every formula has a disjunctive normal form: negation pushed onto atoms (negation
normal form, De Morgan, ``a -> b = not a or b``), quantifiers expanded, then ``and``
distributed over ``or``.  Fast Downward's translator does the same for preconditions
and effect conditions (it turns universal preconditions into axioms instead; expanding
them gives the same ground operators).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from itertools import product

from oacplan.planning.fact import Fact
from oacplan.planning.schema import Atom, Parameter, is_variable


@dataclass(frozen=True)
class Equals:
    """``(= a b)``: both terms name the same object."""

    left: str
    right: str


@dataclass(frozen=True)
class Not:
    part: Formula


@dataclass(frozen=True)
class And:
    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Or:
    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Imply:
    condition: Formula
    consequence: Formula


@dataclass(frozen=True)
class Quantified:
    """``(forall (params) body)`` (``universal``) or ``(exists (params) body)``."""

    universal: bool
    parameters: tuple[Parameter, ...]
    body: Formula


Formula = Atom | Equals | Not | And | Or | Imply | Quantified

#: A conjunction of literals: (positive atoms, negative atoms, equalities, inequalities).
Literals = tuple[tuple[Atom, ...], tuple[Atom, ...], tuple[tuple[str, str], ...],
                 tuple[tuple[str, str], ...]]

ObjectsOf = Callable[[str], Iterable[str]]


def substitute(formula: Formula, binding: Mapping[str, str]) -> Formula:
    """``formula`` with the variables in ``binding`` replaced (bound ones shadowed)."""
    if isinstance(formula, Atom):
        return formula.substitute(dict(binding))
    if isinstance(formula, Equals):
        return Equals(binding.get(formula.left, formula.left),
                      binding.get(formula.right, formula.right))
    if isinstance(formula, Not):
        return Not(substitute(formula.part, binding))
    if isinstance(formula, (And, Or)):
        return type(formula)(tuple(substitute(p, binding) for p in formula.parts))
    if isinstance(formula, Imply):
        return Imply(substitute(formula.condition, binding),
                     substitute(formula.consequence, binding))
    inner = {k: v for k, v in binding.items()
             if k not in {p.name for p in formula.parameters}}
    return Quantified(formula.universal, formula.parameters,
                      substitute(formula.body, inner))


def holds(formula: Formula, state: set[Fact], objects_of: ObjectsOf) -> bool:
    """Whether the ground ``formula`` is true in ``state`` (a set of facts); the
    quantifiers range over ``objects_of(type)``.  The reference semantics."""
    if isinstance(formula, Atom):
        return (formula.predicate, *formula.args) in state
    if isinstance(formula, Equals):
        return formula.left == formula.right
    if isinstance(formula, Not):
        return not holds(formula.part, state, objects_of)
    if isinstance(formula, And):
        return all(holds(p, state, objects_of) for p in formula.parts)
    if isinstance(formula, Or):
        return any(holds(p, state, objects_of) for p in formula.parts)
    if isinstance(formula, Imply):
        return (not holds(formula.condition, state, objects_of)
                or holds(formula.consequence, state, objects_of))
    test = all if formula.universal else any
    return test(holds(substitute(formula.body, dict(zip(names, objs, strict=True))), state,
                      objects_of)
                for names, objs in _assignments(formula.parameters, objects_of))


def _assignments(parameters: tuple[Parameter, ...], objects_of: ObjectsOf):
    names = tuple(p.name for p in parameters)
    for objs in product(*(tuple(objects_of(p.type)) for p in parameters)):
        yield names, objs


def expand(formula: Formula, objects_of: ObjectsOf, positive: bool = True) -> Formula:
    """Negation normal form with every quantifier expanded over the objects: only
    ``And``, ``Or`` and literals (atoms, equalities and their negations) remain."""
    if isinstance(formula, (Atom, Equals)):
        return formula if positive else Not(formula)
    if isinstance(formula, Not):
        return expand(formula.part, objects_of, not positive)
    if isinstance(formula, Imply):
        return expand(Or((Not(formula.condition), formula.consequence)), objects_of,
                      positive)
    if isinstance(formula, (And, Or)):
        parts = tuple(expand(p, objects_of, positive) for p in formula.parts)
        return (And if isinstance(formula, And) == positive else Or)(parts)
    parts = tuple(expand(substitute(formula.body, dict(zip(names, objs, strict=True))), objects_of,
                         positive)
                  for names, objs in _assignments(formula.parameters, objects_of))
    return (And if formula.universal == positive else Or)(parts)


def dnf(formula: Formula) -> list[Literals]:
    """The disjuncts of an expanded formula (:func:`expand`), each a conjunction of
    literals; contradictory disjuncts (``p and not p``, ``a != a``) are dropped and
    the result is in a deterministic order without duplicates."""
    out: list[Literals] = []
    seen = set()
    for conjunction in _disjuncts(formula):
        literals = _literals(conjunction)
        if literals is not None and literals not in seen:
            seen.add(literals)
            out.append(literals)
    return out


def _disjuncts(formula: Formula) -> list[tuple[Formula, ...]]:
    if isinstance(formula, Or):
        return [d for p in formula.parts for d in _disjuncts(p)]
    if isinstance(formula, And):
        combos: list[tuple[Formula, ...]] = [()]
        for part in formula.parts:
            combos = [c + d for c in combos for d in _disjuncts(part)]
        return combos
    return [(formula,)]


def _literals(conjunction: tuple[Formula, ...]) -> Literals | None:
    pos: dict[Atom, None] = {}
    neg: dict[Atom, None] = {}
    eq: dict[tuple[str, str], None] = {}
    neq: dict[tuple[str, str], None] = {}
    for literal in conjunction:
        negated = isinstance(literal, Not)
        inner = literal.part if isinstance(literal, Not) else literal
        if isinstance(inner, Equals):
            pair = (inner.left, inner.right)
            ground = not is_variable(pair[0]) and not is_variable(pair[1])
            if (pair[0] == pair[1]) != negated and (ground or pair[0] == pair[1]):
                continue  # true: drop it
            if ground or pair[0] == pair[1]:
                return None  # false
            (neq if negated else eq)[pair] = None
        elif isinstance(inner, Atom):
            (neg if negated else pos)[Atom(inner.predicate, inner.args, inner.mark)] = None
        else:
            raise TypeError(f"not a literal: {literal!r}")
    if any(a in neg for a in pos):
        return None
    return tuple(pos), tuple(neg), tuple(eq), tuple(neq)


def conjunction_literals(formula: Formula | None) -> Literals:
    """The literals of a conjunction of literals (:func:`is_literal_conjunction`);
    None is the empty conjunction."""
    if formula is None:
        return (), (), (), ()
    parts = formula.parts if isinstance(formula, And) else (formula,)
    literals = _literals(tuple(parts))
    if literals is None:  # a contradiction
        raise ValueError(f"contradictory conjunction: {formula!r}")
    return literals


def is_literal_conjunction(formula: Formula) -> bool:
    """Whether ``formula`` is already a conjunction of (negated) atoms and equalities."""
    if isinstance(formula, And):
        return all(is_literal_conjunction(p) for p in formula.parts)
    if isinstance(formula, Not):
        return isinstance(formula.part, (Atom, Equals))
    return isinstance(formula, (Atom, Equals))
