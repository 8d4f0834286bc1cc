"""What a key may hold: each kind of value says how the reference describes it and which
JSON Schema (draft-07) accepts it.

The schemas say what the loaders accept, value by value.  A pattern is anchored as
``^...$(?!\\n)``: Python's ``$`` also matches before a final newline, which the loaders
do not accept, and ``(?!\\n)`` is a no-op for the editors' JavaScript engines.  Facts,
names and goal bindings are matched by patterns written from the loaders' grammars
(:mod:`oacplan.oac.facts`, :mod:`oacplan.oac.movement`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

Schema = dict[str, Any]

NAME = r"[A-Za-z][A-Za-z0-9_-]*"
VARIABLE = r"\?" + NAME


def whole(pattern: str) -> str:
    """``pattern`` matching a whole string, in Python and in JavaScript alike."""
    return rf"^(?:{pattern})$(?!\n)"


class Value:
    """A kind of value: its words in the reference and its JSON Schema."""

    def type_text(self) -> str:
        raise NotImplementedError

    def allowed_text(self) -> str:
        """What is allowed beyond the type ("" when the type says it all)."""
        return ""

    def schema(self) -> Schema:
        raise NotImplementedError


def _range_text(minimum: float | None, exclusive_minimum: float | None,
                maximum: float | None) -> str:
    low = f">= {minimum:g}" if minimum is not None else \
        f"> {exclusive_minimum:g}" if exclusive_minimum is not None else ""
    if maximum is None:
        return low
    if exclusive_minimum is not None:
        return f"({exclusive_minimum:g}, {maximum:g}]"
    if minimum is not None:
        return f"[{minimum:g}, {maximum:g}]"
    return f"<= {maximum:g}"


def _range_schema(minimum: float | None, exclusive_minimum: float | None,
                  maximum: float | None) -> Schema:
    bounds: Schema = {}
    if minimum is not None:
        bounds["minimum"] = minimum
    if exclusive_minimum is not None:
        bounds["exclusiveMinimum"] = exclusive_minimum
    if maximum is not None:
        bounds["maximum"] = maximum
    return bounds


@dataclass(frozen=True)
class Number(Value):
    """A finite number (a YAML int or float)."""

    minimum: float | None = None
    exclusive_minimum: float | None = None
    maximum: float | None = None

    def type_text(self) -> str:
        return "number"

    def allowed_text(self) -> str:
        return _range_text(self.minimum, self.exclusive_minimum, self.maximum)

    def schema(self) -> Schema:
        return {"type": "number", **_range_schema(self.minimum, self.exclusive_minimum,
                                                  self.maximum)}


@dataclass(frozen=True)
class Integer(Value):
    """A whole number (``12``; ``12.0`` too, as JSON reads it)."""

    minimum: int | None = None
    maximum: int | None = None

    def type_text(self) -> str:
        return "whole number"

    def allowed_text(self) -> str:
        return _range_text(self.minimum, None, self.maximum)

    def schema(self) -> Schema:
        return {"type": "integer", **_range_schema(self.minimum, None, self.maximum)}


@dataclass(frozen=True)
class Boolean(Value):
    def type_text(self) -> str:
        return "true or false"

    def schema(self) -> Schema:
        return {"type": "boolean"}


@dataclass(frozen=True)
class Text(Value):
    """Any text with something besides white space."""

    def type_text(self) -> str:
        return "text"

    def schema(self) -> Schema:
        return {"type": "string", "pattern": r"\S"}


@dataclass(frozen=True)
class Path(Value):
    """A path, relative to the file that names it."""

    what: str = "file"

    def type_text(self) -> str:
        return "path"

    def allowed_text(self) -> str:
        return f"a {self.what}, relative to this file"

    def schema(self) -> Schema:
        return {"type": "string", "pattern": r"\S"}


@dataclass(frozen=True)
class Name(Value):
    """An identifier; ``refers`` says what it must name (checked by the loader, not the
    schema), ``suggested`` the names an editor offers."""

    refers: str = ""
    suggested: tuple[str, ...] = ()

    def type_text(self) -> str:
        return "name"

    def allowed_text(self) -> str:
        text = self.refers or "letters, digits, _ and -, starting with a letter"
        return f"{text}: {', '.join(self.suggested)}" if self.suggested else text

    def schema(self) -> Schema:
        schema: Schema = {"type": "string", "pattern": whole(NAME)}
        if self.suggested:
            schema["examples"] = list(self.suggested)
        return schema


@dataclass(frozen=True)
class Choice(Value):
    """One word of a fixed list."""

    options: tuple[str, ...]

    def type_text(self) -> str:
        return "word"

    def allowed_text(self) -> str:
        return "one of " + ", ".join(self.options)

    def schema(self) -> Schema:
        return {"enum": list(self.options)}


@dataclass(frozen=True)
class Numbers(Value):
    """A list of numbers whose length is one of ``counts``, each within the bounds."""

    counts: tuple[int, ...]
    minimum: float | None = None
    exclusive_minimum: float | None = None
    maximum: float | None = None

    def type_text(self) -> str:
        return f"list of {' or '.join(str(c) for c in self.counts)} numbers"

    def allowed_text(self) -> str:
        bounds = _range_text(self.minimum, self.exclusive_minimum, self.maximum)
        return f"each {bounds}" if bounds else ""

    def schema(self) -> Schema:
        return {"type": "array", "minItems": min(self.counts), "maxItems": max(self.counts),
                "items": Number(self.minimum, self.exclusive_minimum, self.maximum).schema()}


@dataclass(frozen=True)
class Fact(Value):
    """A fact in PDDL's prefix notation (:mod:`oacplan.oac.facts`): ``hand_empty``,
    ``(at ?obj ?place)``; with ``negation`` also ``(not (...))``, with ``equality``
    ``(= A B)`` and ``(!= A B)``; its terms are variables (``?obj``: in primitives) or
    object names (in tasks)."""

    negation: bool = False
    equality: bool = False
    variables: bool = False

    def type_text(self) -> str:
        return "fact"

    def allowed_text(self) -> str:
        forms = ["NAME", "(NAME TERM ...)"]
        if self.negation:
            forms.append("(not (NAME TERM ...))")
        if self.equality:
            forms += ["(= TERM TERM)", "(!= TERM TERM)", "(not (= TERM TERM))"]
        terms = "variables ?x (parameters)" if self.variables else "object and place names"
        return f"{', '.join(forms)}; TERM: {terms}"

    def pattern(self) -> str:
        term = VARIABLE if self.variables else NAME
        # a head "not" is a negation (or, where none is allowed, an error)
        atom = rf"\(\s*(?!not[\s()]){NAME}(?:\s+{term})*\s*\)"
        equal = rf"\(\s*=\s+{term}\s+{term}\s*\)"
        positive = [atom, NAME]
        if self.equality:
            positive += [equal, rf"\(\s*!=\s+{term}\s+{term}\s*\)"]
        forms = list(positive)
        if self.negation:
            inner = "|".join([atom, *([equal] if self.equality else [])])
            forms.append(rf"\(\s*not\s*(?:{inner})\s*\)")
        return whole(rf"\s*(?:{'|'.join(forms)})\s*")

    def schema(self) -> Schema:
        return {"type": "string", "pattern": self.pattern()}


@dataclass(frozen=True)
class Binding(Value):
    """A point, orientation or opening bound from the world (:mod:`oacplan.oac.movement`):
    a keyword, a function of a parameter (``pose(?x).ATTRIBUTE``, ``width(?x)``) or, where
    ``numbers`` is given, numbers."""

    keywords: tuple[str, ...]
    function: str                    # "pose" or "width"
    attributes: tuple[str, ...]      # pose attributes allowed here; () for width
    numbers: Value | None = None

    def type_text(self) -> str:
        return "binding"

    def call_text(self) -> str:
        if self.function == "width":
            return "width(?x)"
        return f"pose(?x).{self.attributes[0]}" if len(self.attributes) == 1 else \
            f"pose(?x).ATTRIBUTE, ATTRIBUTE one of {', '.join(self.attributes)}"

    def allowed_text(self) -> str:
        forms = [", ".join(self.keywords)] if self.keywords else []
        forms.append(self.call_text() + " (?x a parameter)")
        if self.numbers is not None:
            forms.append(f"{self.numbers.type_text()} {self.numbers.allowed_text()}".rstrip())
        return "; ".join(forms)

    def call_pattern(self) -> str:
        call = rf"{self.function}\(\s*{VARIABLE}\s*\)"
        if self.attributes:
            call += rf"\.(?:{'|'.join(self.attributes)})"
        return whole(rf"\s*{call}\s*")

    def schema(self) -> Schema:
        forms: list[Schema] = [{"type": "string", "pattern": self.call_pattern()}]
        if self.keywords:
            forms.insert(0, {"enum": list(self.keywords)})
        if self.numbers is not None:
            forms.append(self.numbers.schema())
        return forms[0] if len(forms) == 1 else {"anyOf": forms}


@dataclass(frozen=True)
class Either(Value):
    """Any one of several kinds of value."""

    options: tuple[Value, ...]

    def type_text(self) -> str:
        return " or ".join(o.type_text() for o in self.options)

    def allowed_text(self) -> str:
        return "; ".join(t for t in (o.allowed_text() for o in self.options) if t)

    def schema(self) -> Schema:
        return {"anyOf": [o.schema() for o in self.options]}


@dataclass(frozen=True)
class Nothing(Value):
    """An empty value (``key:`` with nothing after it, or ``null``)."""

    def type_text(self) -> str:
        return "nothing"

    def schema(self) -> Schema:
        return {"type": "null"}


@dataclass(frozen=True)
class ListOf(Value):
    """A list of values of one kind."""

    item: Value
    min_items: int = 0
    unique: bool = False

    def type_text(self) -> str:
        return f"list of {self.item.type_text()}s"

    def allowed_text(self) -> str:
        parts = [self.item.allowed_text()]
        if self.min_items:
            parts.append(f"at least {self.min_items}")
        if self.unique:
            parts.append("each once")
        return "; ".join(p for p in parts if p)

    def schema(self) -> Schema:
        schema: Schema = {"type": "array", "items": self.item.schema()}
        if self.min_items:
            schema["minItems"] = self.min_items
        if self.unique:
            schema["uniqueItems"] = True
        return schema


@dataclass(frozen=True)
class Mapping(Value):
    """A mapping with the keys of a section of the registry (``section`` is its id)."""

    section: str

    def type_text(self) -> str:
        return "mapping"

    def allowed_text(self) -> str:
        return f"the keys of [{self.section}](#{anchor(self.section)})"

    def schema(self) -> Schema:
        return {"$ref": f"#/definitions/{self.section}"}


@dataclass(frozen=True)
class NamedMapping(Value):
    """A mapping from names the user chooses (``what``: what each name is) to values."""

    what: str
    value: Value
    min_items: int = 0
    excluded: tuple[str, ...] = ()      # names that may not be used
    required: tuple[str, ...] = ()      # names that must be there

    def type_text(self) -> str:
        return f"mapping {self.what} -> {self.value.type_text()}"

    def allowed_text(self) -> str:
        parts = [self.value.allowed_text()]
        if self.min_items:
            parts.append(f"at least {self.min_items}")
        if self.required:
            parts.append(f"must name {', '.join(self.required)}")
        if self.excluded:
            parts.append(f"not {', '.join(self.excluded)}")
        return "; ".join(p for p in parts if p)

    def schema(self) -> Schema:
        names: Schema = {"pattern": whole(NAME)}
        if self.excluded:
            names["not"] = {"enum": list(self.excluded)}
        schema: Schema = {"type": "object", "propertyNames": names,
                          "additionalProperties": self.value.schema()}
        if self.min_items:
            schema["minProperties"] = self.min_items
        if self.required:
            schema["required"] = list(self.required)
        return schema


def anchor(section: str) -> str:
    """The Markdown anchor of a section's heading in the reference."""
    return "".join(c for c in section.lower().replace(".", "").replace(" ", "-")
                   if c.isalnum() or c in "-_")
