"""PDDL text -> nested lists of marked tokens (s-expressions).

PDDL is case-insensitive: every symbol is lower-cased.  ``;`` starts a comment that
runs to the end of the line.  Every token and every list carries the
:class:`~oacplan.planning.schema.Mark` of where it starts, so the reader can say
``file:line:column`` for any error.
"""

from __future__ import annotations

from oacplan.planning.schema import Mark


class Symbol(str):
    """A lower-cased symbol with the mark of its first character."""

    mark: Mark

    def __new__(cls, text: str, mark: Mark) -> Symbol:
        symbol = super().__new__(cls, text.lower())
        symbol.mark = mark
        return symbol


class SList(list):
    """A parenthesised list; ``mark`` is where its ``(`` stands."""

    def __init__(self, mark: Mark) -> None:
        super().__init__()
        self.mark = mark


# Parentheses nested deeper than this are refused where they open: the readers of
# formulas recurse, and no domain of the competitions nests a tenth as deep.
MAX_DEPTH = 100


def parse(text: str, file: str | None = None) -> SList:
    """The single top-level s-expression of ``text``.

    Raises
    ------
    InputError
        Unbalanced parentheses, text outside the expression, nesting deeper than
        :data:`MAX_DEPTH`, or an empty file.
    """
    stack: list[SList] = []
    top: SList | None = None
    line, column, i, n = 1, 1, 0, len(text)
    while i < n:
        char = text[i]
        if char == "\n":
            line, column, i = line + 1, 1, i + 1
            continue
        if char.isspace():
            column, i = column + 1, i + 1
            continue
        mark = Mark(file, line, column)
        if char == ";":
            while i < n and text[i] != "\n":
                i += 1
            continue
        if top is not None and not stack:
            raise mark.error("unexpected text after the closing ')' of the definition",
                             "syntax")
        if char == "(":
            if len(stack) >= MAX_DEPTH:
                raise mark.error(f"nested more than {MAX_DEPTH} levels deep", "syntax")
            new = SList(mark)
            if stack:
                stack[-1].append(new)
            stack.append(new)
            column, i = column + 1, i + 1
            continue
        if char == ")":
            if not stack:
                raise mark.error("')' without a matching '('", "syntax")
            top = stack.pop()
            column, i = column + 1, i + 1
            continue
        start = i
        while i < n and not text[i].isspace() and text[i] not in "();":
            i += 1
        if not stack:
            raise mark.error(f"expected '(' but found '{text[start:i]}'", "syntax")
        stack[-1].append(Symbol(text[start:i], mark))
        column += i - start
    if stack:
        raise stack[-1].mark.error("this '(' is never closed", "syntax")
    if top is None:
        raise Mark(file, line, column).error("expected a PDDL definition, the file is "
                                             "empty", "syntax")
    return top
