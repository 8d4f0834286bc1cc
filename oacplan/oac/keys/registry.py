"""The registry's structure: keys, the sections (mappings) that hold them, the rules that
tie keys of one section together, and the file formats.

A loader reads a mapping with ``node.mapping(SECTION.names, required=SECTION.required)``,
so the keys it accepts are the ones the reference documents and the schema allows.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from oacplan.oac.keys.values import Schema, Value

NO_DEFAULT: Any = object()      # a key without a default: required, or absent means none


@dataclass(frozen=True)
class Key:
    """One key of a mapping.

    Attributes
    ----------
    summary : str
        What it means, for the reference and the editor's hover text.
    example : str
        The key as written in a file (``yaw: 1.57``); tested against the schema.
    default : object
        The value the loader takes when the key is absent, as it could be written
        (tested: absent and written give the same), or :data:`NO_DEFAULT`.
    default_text : str
        The default in words, where it is not one value (``the object's type``).
    """

    name: str
    value: Value
    summary: str
    example: str
    unit: str = ""
    required: bool = False
    default: Any = NO_DEFAULT
    default_text: str = ""

    def default_words(self) -> str:
        """The default as the reference shows it."""
        if self.required:
            return "required"
        if self.default_text:
            return self.default_text
        if self.default is NO_DEFAULT:
            return "none"
        return _yaml_text(self.default)

    def schema(self) -> Schema:
        schema = self.value.schema()
        annotations: Schema = {"description": self.summary + (f" ({self.unit})" if self.unit
                                                              else "")}
        if self.default is not NO_DEFAULT:
            annotations["default"] = list(self.default) if isinstance(self.default, tuple) \
                else self.default
        if "$ref" in schema:        # draft-07 ignores the siblings of $ref
            return {**annotations, "allOf": [schema]}
        return {**annotations, **schema}


@dataclass(frozen=True)
class Rule:
    """A constraint over several keys of a section: its words and its schema."""

    text: str
    schema: Schema


@dataclass(frozen=True)
class Section:
    """A mapping of a file format: the keys it takes, in the order the reference lists them.

    ``id`` names it in the reference and in the schema's definitions (``task.objects.NAME``:
    the value of each entry of a task's ``objects``).
    """

    id: str
    summary: str
    keys: tuple[Key, ...]
    rules: tuple[Rule, ...] = ()

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(key.name for key in self.keys)

    @property
    def required(self) -> tuple[str, ...]:
        return tuple(key.name for key in self.keys if key.required)

    def key(self, name: str) -> Key:
        return next(key for key in self.keys if key.name == name)

    def default(self, name: str) -> Any:
        """The default of key ``name`` (a loader's value when the key is absent)."""
        value = self.key(name).default
        if value is NO_DEFAULT:
            raise KeyError(f"{self.id}.{name} has no default")
        return value

    def schema(self) -> Schema:
        schema: Schema = {"type": "object", "description": self.summary,
                          "properties": {key.name: key.schema() for key in self.keys},
                          "additionalProperties": False}
        if self.required:
            schema["required"] = list(self.required)
        if self.rules:
            schema["allOf"] = [rule.schema for rule in self.rules]
        return schema


@dataclass(frozen=True)
class Format:
    """A file format: its root section, the sections it uses and where its files live."""

    name: str
    title: str
    files: str
    summary: str
    sections: tuple[Section, ...]     # the root first

    @property
    def root(self) -> Section:
        return self.sections[0]

    def schema(self) -> Schema:
        """The format's JSON Schema (draft-07)."""
        root = self.root.schema()
        return {"$schema": "http://json-schema.org/draft-07/schema#",
                "$id": f"https://oacplan.invalid/schemas/{self.name}.schema.json",
                "title": f"oacplan {self.title}",
                **root,
                "definitions": {s.id: s.schema() for s in self.sections[1:]}}


def _yaml_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(_yaml_text(v) for v in value) + "]"
    if value is None:
        return "nothing"
    return str(value)
