"""PDDL conditions and effects (s-expressions) -> formulas, literals and effects.

Conditions (pre-conditions, goals, effect conditions) are the ADL formulas of
:mod:`oacplan.planning.formula`: atoms, ``(= a b)``, ``not``, ``and``, ``or``, ``imply``,
``forall``, ``exists``.  Effects are literals, ``(and ...)``, ``(forall (?x - t) EFFECT)``,
``(when CONDITION EFFECT)`` and ``(increase (total-cost) N)`` or ``(increase
(total-cost) (f ?x ...))``.  Every error names the line and column where it is written.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from oacplan.planning.formula import (
    And,
    Equals,
    Formula,
    Imply,
    Not,
    Or,
    Quantified,
    is_literal_conjunction,
)
from oacplan.planning.pddl.lexer import SList, Symbol
from oacplan.planning.schema import Atom, ConditionalEffect, Parameter

KEYWORDS = ("and", "or", "not", "=", "forall", "exists", "when", "imply", "increase")


def expect_list(node, what: str, parent: SList) -> SList:
    if not isinstance(node, SList):
        mark = node.mark if isinstance(node, Symbol) else parent.mark
        raise mark.error(f"expected a parenthesised {what}, found '{node}'", what)
    return node


def expect_symbol(node, what: str, parent: SList) -> Symbol:
    if not isinstance(node, Symbol):
        mark = node.mark if isinstance(node, SList) else parent.mark
        raise mark.error(f"expected {what}, found a list", what)
    return node


def atom(node, what: str, parent: SList) -> Atom:
    node = expect_list(node, f"atom in {what}", parent)
    if not node:
        raise node.mark.error("expected an atom (predicate args...), found ()", what)
    head = expect_symbol(node[0], f"a predicate name in {what}", node)
    if head in KEYWORDS:
        raise node.mark.error(f"'{head}' is not allowed here, expected an atom", what)
    args = tuple(str(expect_symbol(a, f"an argument of ({head} ...)", node))
                 for a in node[1:])
    return Atom(str(head), args, node.mark)


class ConditionReader:
    """Reads conditions; ``parameters`` parses a typed variable list (the domain's)."""

    def __init__(self, parameters) -> None:
        self.parameters = parameters

    def formula(self, node, what: str, parent: SList) -> Formula:
        node = expect_list(node, what, parent)
        if not node:
            return And(())
        head = node[0]
        if head in ("and", "or"):
            parts = tuple(self.formula(p, what, node) for p in node[1:])
            return And(parts) if head == "and" else Or(parts)
        if head == "not":
            if len(node) != 2:
                raise node.mark.error("expected (not CONDITION)", what)
            inner = self.formula(node[1], what, node)
            return Not(inner)
        if head == "imply":
            if len(node) != 3:
                raise node.mark.error("expected (imply CONDITION CONDITION)", what)
            return Imply(self.formula(node[1], what, node), self.formula(node[2], what, node))
        if head in ("forall", "exists"):
            if len(node) != 3:
                raise node.mark.error(f"expected ({head} (?x - type ...) CONDITION)", what)
            params = self.parameters(node[1], f"{head} in {what}", node)
            return Quantified(head == "forall", params, self.formula(node[2], what, node))
        if head == "=":
            if len(node) != 3:
                raise node.mark.error("expected (= a b) with two terms", what)
            return Equals(str(expect_symbol(node[1], "a term", node)),
                          str(expect_symbol(node[2], "a term", node)))
        if head in ("when", "increase"):
            raise node.mark.error(f"'{head}' is not allowed in {what}", what)
        return atom(node, what, parent)


def literal_fields(formula: Formula) -> tuple[list[Atom], list[Atom], list, list] | None:
    """(positive, negative, equalities, inequalities) of a conjunction of literals, or
    None when ``formula`` is more than that."""
    if not is_literal_conjunction(formula):
        return None
    pos: list[Atom] = []
    neg: list[Atom] = []
    eq: list[tuple[str, str]] = []
    neq: list[tuple[str, str]] = []

    def walk(f: Formula) -> None:
        if isinstance(f, And):
            for p in f.parts:
                walk(p)
        elif isinstance(f, Not):
            inner = f.part
            if isinstance(inner, Equals):
                neq.append((inner.left, inner.right))
            else:
                assert isinstance(inner, Atom)
                neg.append(inner)
        elif isinstance(f, Equals):
            eq.append((f.left, f.right))
        else:
            assert isinstance(f, Atom)
            pos.append(f)
    walk(formula)
    return pos, neg, eq, neq


@dataclass
class Effects:
    """An action's effect as read: unconditional literals, conditional effects and the
    cost increase (a constant and at most one function term)."""

    add: list[Atom] = field(default_factory=list)
    delete: list[Atom] = field(default_factory=list)
    conditional: list[ConditionalEffect] = field(default_factory=list)
    cost: int = 0
    cost_term: Atom | None = None
    has_cost: bool = False


def read_effects(node, what: str, parent: SList, conditions: ConditionReader) -> Effects:
    out = Effects()
    _effect(node, what, parent, conditions, (), None, out)
    return out


def _effect(node, what: str, parent: SList, conditions: ConditionReader,
            params: tuple[Parameter, ...], condition: Formula | None, out: Effects) -> None:
    node = expect_list(node, what, parent)
    if not node:
        return
    head = node[0]
    if head == "and":
        for part in node[1:]:
            _effect(part, what, node, conditions, params, condition, out)
        return
    if head == "forall":
        if len(node) != 3:
            raise node.mark.error("expected (forall (?x - type ...) EFFECT)", what)
        more = conditions.parameters(node[1], f"forall in {what}", node)
        _effect(node[2], what, node, conditions, params + more, condition, out)
        return
    if head == "when":
        if len(node) != 3:
            raise node.mark.error("expected (when CONDITION EFFECT)", what)
        cond = conditions.formula(node[1], f"condition in {what}", node)
        both = cond if condition is None else And((condition, cond))
        _effect(node[2], what, node, conditions, params, both, out)
        return
    if head == "increase":
        _increase(node, what, out, params, condition)
        return
    positive = head != "not"
    if not positive:
        if len(node) != 2:
            raise node.mark.error("expected (not ATOM)", what)
        literal = atom(node[1], what, node)
    else:
        literal = atom(node, what, parent)
    if params or condition is not None:
        out.conditional.append(ConditionalEffect(params, condition,
                                                 (literal,) if positive else (),
                                                 () if positive else (literal,)))
    else:
        (out.add if positive else out.delete).append(literal)


def _increase(node: SList, what: str, out: Effects, params, condition) -> None:
    if len(node) != 3 or not isinstance(node[1], SList) or list(node[1]) != ["total-cost"]:
        raise node.mark.error("expected (increase (total-cost) AMOUNT): only the total "
                              "cost can be increased", what)
    if params or condition is not None:
        raise node.mark.error("a cost increase cannot be conditional", what)
    if out.has_cost:
        raise node.mark.error("the cost is increased twice", what)
    out.has_cost = True
    amount = node[2]
    if isinstance(amount, Symbol):
        try:
            value = int(amount)
        except ValueError:
            raise amount.mark.error(f"expected a non-negative whole number or a function "
                                    f"term as the cost, found '{amount}'", what) from None
        if value < 0:
            raise amount.mark.error(f"expected a non-negative cost, found {value}", what)
        out.cost = value
    else:
        out.cost_term = atom(amount, what, node)
