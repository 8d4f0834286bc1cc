"""The fact syntax of OAC files: ``(at ?obj ?place)``, ``hand_empty``, ``(not ...)``,
``(!= ?a ?b)``.

A fact is written as one YAML string in PDDL's prefix notation::

    condition := NAME                        a fact without arguments: hand_empty
               | (NAME TERM ...)             (at ?obj ?place)
               | (not (NAME TERM ...))       negative pre-condition or goal
               | (= TERM TERM) | (!= TERM TERM) | (not (= TERM TERM))

A TERM is a variable ``?name`` (in primitives) or an object name (in tasks).  Errors
point at the column of the offending token inside the string.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from oacplan.oac.source import YNode
from oacplan.planning.schema import Atom, Mark

_TOKEN = re.compile(r"\(|\)|[^\s()]+")
_NAME = re.compile(r"\??[A-Za-z][A-Za-z0-9_-]*\Z")


@dataclass(frozen=True)
class Condition:
    """One parsed fact, with where each part was written.

    ``predicate`` is ``"="`` for an (in)equality; ``positive`` is False for ``(not ...)``
    and ``(!= ...)``.
    """

    predicate: str
    args: tuple[str, ...]
    positive: bool
    node: YNode
    offsets: tuple[int, ...]       # column offset of the predicate, then of each argument

    @property
    def is_equality(self) -> bool:
        return self.predicate == "="

    def error_at(self, index: int, message: str):
        """An error at the predicate (``index`` 0) or argument ``index`` (1-based)."""
        return self.node.error(message, self.offsets[index])

    @property
    def mark(self) -> Mark:
        base = self.node.mark
        shift = self.offsets[0] + (1 if self.node.quoted else 0)
        return Mark(base.file, base.line, (base.column or 1) + shift)

    @property
    def atom(self) -> Atom:
        return Atom(self.predicate, self.args, self.mark)

    def __str__(self) -> str:
        core = "(" + " ".join((self.predicate, *self.args)) + ")"
        return core if self.positive else f"(not {core})"


def parse_condition(node: YNode, negation: bool, equality: bool, what: str) -> Condition:
    """Parse the fact in ``node``.

    Parameters
    ----------
    negation, equality : bool
        Whether ``(not ...)`` and ``(= ...)``/``(!= ...)`` are allowed here.
    what : str
        What the field holds, for messages (``"a pre-condition"``).
    """
    text = node.string(f"{what} like (at ?obj ?place)")
    tokens = [(m.group(), m.start()) for m in _TOKEN.finditer(text)]
    example = "(at ?obj ?place)" if not negation else "(at ?obj ?place) or (not (holding ?obj))"
    if len(tokens) == 1 and tokens[0][0] not in "()":
        word, offset = tokens[0]
        _check_name(node, word, offset, variable=False)
        return Condition(word, (), True, node, (offset,))

    position = 0

    def take() -> tuple[str, int]:
        nonlocal position
        if position >= len(tokens):
            raise node.error(f"unexpected end of {what}: a ')' is missing", len(text))
        token = tokens[position]
        position += 1
        return token

    def expect(token: str) -> int:
        word, offset = take()
        if word != token:
            raise node.error(f"expected '{token}' in {what} like {example}, got '{word}'", offset)
        return offset

    def atom_or_equality() -> Condition:
        expect("(")
        head, head_offset = take()
        if head in "()":
            raise node.error(f"expected a predicate name after '(' in {what}", head_offset)
        if head == "not":
            if not negation:
                raise node.error(f"(not ...) is not allowed in {what}", head_offset)
            inner = atom_or_equality()
            if not inner.positive:
                raise node.error("expected (not FACT) around a positive fact", head_offset)
            expect(")")
            return Condition(inner.predicate, inner.args, False, node, inner.offsets)
        positive = True
        if head in ("=", "!="):
            if not equality:
                raise node.error(f"(= ...) and (!= ...) are not allowed in {what}", head_offset)
            positive = head == "="
            head = "="
        else:
            _check_name(node, head, head_offset, variable=False)
        args, offsets = [], [head_offset]
        while True:
            word, offset = take()
            if word == ")":
                break
            if word == "(":
                raise node.error(f"expected an argument, got a nested '(' in {what}", offset)
            _check_name(node, word, offset, variable=True)
            args.append(word)
            offsets.append(offset)
        if head == "=" and len(args) != 2:
            raise node.error(f"expected two terms in ({'=' if positive else '!='} A B), "
                             f"got {len(args)}", head_offset)
        return Condition(head, tuple(args), positive, node, tuple(offsets))

    condition = atom_or_equality()
    if position != len(tokens):
        raise node.error(f"unexpected '{tokens[position][0]}' after the end of the fact",
                         tokens[position][1])
    return condition


def _check_name(node: YNode, word: str, offset: int, variable: bool) -> None:
    if not _NAME.match(word) or (word.startswith("?") and not variable):
        kind = "a name or variable ?name" if variable else "a predicate name"
        raise node.error(f"expected {kind}, got '{word}'", offset)
