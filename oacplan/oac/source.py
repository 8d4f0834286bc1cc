"""YAML read with the position of every node, so that errors point at the file and line.

``yaml.safe_load`` forgets where a value was written and keeps the last of two equal
keys.  Here a file is *composed* (PyYAML's node graph, nothing constructed or evaluated)
and wrapped in :class:`YNode`, which knows its file, line, column and field path and
checks types as it is read.  Every problem becomes one :class:`InputError`.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Iterable
from pathlib import Path

import yaml

from oacplan.errors import InputError
from oacplan.planning.schema import Mark

MAX_DEPTH = 64      # nesting of lists and mappings; far beyond any file of the formats


class _Composer(yaml.SafeLoader):
    """PyYAML's safe composer, refusing aliases (an alias makes one node appear in two
    places, and a few of them an exponentially large document) and nesting deeper than
    :data:`MAX_DEPTH` (the composer recurses: Python's stack would end it without a
    position).  PyYAML's Python parser, not libyaml's: the two read some flow lists
    differently (``[(at ?x)]``), and a file must mean the same on every machine."""

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.composer.ComposerError(
                None, None, "aliases (*name) are not supported: write the value out",
                event.start_mark)
        if self._depth >= MAX_DEPTH:
            raise yaml.composer.ComposerError(
                None, None, f"nested more than {MAX_DEPTH} levels deep",
                self.peek_event().start_mark)
        self._depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def _position(text: str, offset: int) -> tuple[int, int]:
    """1-based line and column of a character offset."""
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1


def read_yaml(path: Path, named_by: YNode | None = None, what: str = "file") -> YNode:
    """Compose the YAML file ``path`` into a :class:`YNode` tree.

    Parameters
    ----------
    path : Path
        The file.
    named_by : YNode, optional
        The node that named this file: a missing file is reported there.
    what : str
        What the file is, for the error message (``"scene file"``).
    """
    try:
        data = path.read_bytes()
    except OSError as error:
        reason = "not found" if isinstance(error, FileNotFoundError) else \
            (error.strerror or type(error).__name__).lower()
        if named_by is not None:
            raise named_by.error(f"{what} {path}: {reason}") from None
        raise InputError(f"{what}: {reason}", file=str(path)) from None
    file = str(path)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        column = error.start - (data.rfind(b"\n", 0, error.start) + 1) + 1
        raise InputError("expected UTF-8 text", file=file, line=line, column=column) from None
    node = _compose(text, file)
    if node is None:
        raise InputError("the file is empty: expected a mapping", file=file, line=1, column=1)
    return YNode(node, file, "")


_COMPOSED: OrderedDict[tuple[str, str], yaml.Node | None] = OrderedDict()
_KEEP = 256         # files whose composed nodes are kept (a library holds a few dozen)


def _compose(text: str, file: str) -> yaml.Node | None:
    """The node tree of a file's text, composed once per process for the same text (a
    task loads its library's files; loading again, as a batch of tasks does, is free).
    Nothing reads a composed node but :class:`YNode`, which never changes it."""
    key = (file, text)
    if key in _COMPOSED:
        _COMPOSED.move_to_end(key)
        return _COMPOSED[key]
    loader = None
    try:
        loader = _Composer(text)        # the reader checks the characters here
        node = loader.get_single_node()
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        message = " ".join(str(m) for m in (error.context, error.problem) if m)
        if "flow" in message and "got '?'" in message:
            # PyYAML ends a plain scalar at '?' inside [...] and {...}.
            message += (" (inside [...] or {...} a text with '?' must be quoted; or write "
                        "the list as block items: - (at ?obj ?place))")
        raise InputError(f"malformed YAML: {message}", file=file,
                         line=mark.line + 1 if mark else None,
                         column=mark.column + 1 if mark else None) from None
    except yaml.reader.ReaderError as error:
        line, column = _position(text, error.position)
        raise InputError(f"malformed YAML: character {error.character!r} is not allowed",
                         file=file, line=line, column=column) from None
    except yaml.YAMLError as error:
        raise InputError(f"malformed YAML: {error}", file=file) from None
    except RecursionError:
        raise InputError("malformed YAML: nested too deeply", file=file) from None
    finally:
        if loader is not None:
            loader.dispose()
    _COMPOSED[key] = node
    if len(_COMPOSED) > _KEEP:
        _COMPOSED.popitem(last=False)
    return node


_SCALARS = yaml.constructor.SafeConstructor()
_COLLECTION = object()      # what :meth:`YNode.scalar` gives for a mapping or list


class YNode:
    """A composed YAML node with its file and field path, read by type.

    Each reader (:meth:`mapping`, :meth:`sequence`, :meth:`string`, :meth:`number` ...)
    returns the value or raises an :class:`InputError` at this node naming the field and
    what was expected.
    """

    __slots__ = ("node", "file", "field", "_key")

    def __init__(self, node: yaml.Node, file: str, field: str, key: YNode | None = None):
        self.node = node
        self.file = file
        self.field = field
        self._key = key

    @property
    def key(self) -> YNode:
        """The key node of a mapping value (each value :meth:`mapping` gives has one)."""
        if self._key is None:
            raise AttributeError(f"{self.field or 'the document'} is not a mapping value")
        return self._key

    # -- position -----------------------------------------------------------------
    @property
    def mark(self) -> Mark:
        m = self.node.start_mark
        return Mark(self.file, m.line + 1, m.column + 1)

    def error(self, message: str, offset: int | None = None) -> InputError:
        """An error at this node, or ``offset`` characters into a scalar's text."""
        m = self.node.start_mark
        shift = 0 if offset is None else offset + (1 if self.quoted else 0)
        return InputError(message, file=self.file, line=m.line + 1,
                          column=m.column + 1 + shift, field=self.field or None)

    @property
    def quoted(self) -> bool:
        return isinstance(self.node, yaml.ScalarNode) and self.node.style in ("'", '"')

    def child(self, node: yaml.Node, field: str, key: YNode | None = None) -> YNode:
        return YNode(node, self.file, field, key)

    # -- readers --------------------------------------------------------------------
    def describe(self) -> str:
        """What the node holds, for 'expected X, got Y' messages."""
        if isinstance(self.node, yaml.MappingNode):
            return "a mapping"
        if isinstance(self.node, yaml.SequenceNode):
            return "a list"
        value = self.scalar()
        if value is None:
            return "nothing"
        text = repr(value)
        return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"

    def scalar(self):
        """The Python value of a scalar node (str, int, float, bool, None)."""
        if not isinstance(self.node, yaml.ScalarNode):
            return _COLLECTION
        try:
            value = _SCALARS.construct_object(self.node)
            del _SCALARS.constructed_objects[self.node]    # the constructor's memo would
            return value                                   # keep every node alive
        except (yaml.constructor.ConstructorError, ValueError) as error:
            problem = getattr(error, "problem", None) or str(error)
            raise self.error(f"cannot read this value: {problem}") from None

    def is_null(self) -> bool:
        return isinstance(self.node, yaml.ScalarNode) and self.scalar() is None

    def mapping(self, allowed: Iterable[str] | None = None,
                required: Iterable[str] = ()) -> dict[str, YNode]:
        """The entries of a mapping, in written order, keyed by name.

        Duplicate keys are an error (at the second), and so is a key outside ``allowed``
        (when given) or a missing ``required`` one.
        """
        if not isinstance(self.node, yaml.MappingNode):
            raise self.error(f"expected a mapping, got {self.describe()}")
        self._plain_tag("map")
        allowed = None if allowed is None else tuple(allowed)
        entries: dict[str, YNode] = {}
        for key_node, value_node in self.node.value:
            key = YNode(key_node, self.file, self.field)
            name = key.scalar()
            if not isinstance(name, str) or not name:
                raise key.error(f"expected a name as key, got {key.describe()}")
            path = f"{self.field}.{name}" if self.field else name
            if name in entries:
                raise YNode(key_node, self.file, path).error(
                    f"duplicate key '{name}' (first at line {entries[name].key.mark.line})")
            if allowed is not None and name not in allowed:
                raise YNode(key_node, self.file, path).error(
                    f"unknown key '{name}' (allowed: {', '.join(allowed)})")
            key.field = path
            entries[name] = self.child(value_node, path, key)
        for name in required:
            if name not in entries:
                raise self.error(f"missing key '{name}'")
        return entries

    def _plain_tag(self, kind: str) -> None:
        if self.node.tag != f"tag:yaml.org,2002:{kind}":
            raise self.error(f"unsupported tag {self.node.tag}: expected a plain "
                             f"{'mapping' if kind == 'map' else 'list'}")

    def sequence(self) -> list[YNode]:
        if not isinstance(self.node, yaml.SequenceNode):
            raise self.error(f"expected a list, got {self.describe()}")
        self._plain_tag("seq")
        return [self.child(n, f"{self.field}[{i}]") for i, n in enumerate(self.node.value)]

    def string(self, what: str = "a string") -> str:
        value = self.scalar()
        if not isinstance(value, str) or not value.strip():
            raise self.error(f"expected {what}, got {self.describe()}")
        return value

    def name(self, what: str = "a name") -> str:
        """An identifier: letters, digits, ``_`` and ``-``, starting with a letter."""
        value = self.scalar()
        if not (isinstance(value, str) and value[:1].isalpha()
                and value.replace("_", "a").replace("-", "a").isalnum() and value.isascii()):
            raise self.error(f"expected {what} (letters, digits, '_' or '-', starting with "
                             f"a letter), got {self.describe()}")
        return value

    def number(self, minimum: float | None = None, positive: bool = False) -> float:
        value = self.scalar()
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value != value \
                or value in (float("inf"), float("-inf")):
            raise self.error(f"expected a number, got {self.describe()}")
        try:
            value = float(value)
        except OverflowError:
            raise self.error(f"expected a number of sensible size, got {self.describe()}") \
                from None
        if positive and value <= 0:
            raise self.error(f"expected a number > 0, got {value}")
        if minimum is not None and value < minimum:
            raise self.error(f"expected a number >= {minimum}, got {value}")
        return value

    def integer(self, minimum: int | None = None) -> int:
        value = self.scalar()
        if isinstance(value, float) and value.is_integer():
            value = int(value)      # 12.0 is 12, as JSON (and the editors' schemas) read it
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(f"expected a whole number, got {self.describe()}")
        if minimum is not None and value < minimum:
            raise self.error(f"expected a whole number >= {minimum}, got {value}")
        return value

    def boolean(self) -> bool:
        value = self.scalar()
        if not isinstance(value, bool):
            raise self.error(f"expected true or false, got {self.describe()}")
        return value

    def numbers(self, counts: Iterable[int], what: str = "numbers") -> tuple[float, ...]:
        """A list of numbers whose length is one of ``counts``."""
        counts = tuple(counts)
        items = self.sequence() if isinstance(self.node, yaml.SequenceNode) else None
        if items is None or len(items) not in counts:
            expected = " or ".join(str(c) for c in counts)
            raise self.error(f"expected a list of {expected} {what}, got "
                             f"{self.describe() if items is None else f'{len(items)} items'}")
        return tuple(item.number() for item in items)

    def plain(self):
        """The node as plain Python data (for sections another layer interprets)."""
        if isinstance(self.node, yaml.MappingNode):
            return {k: v.plain() for k, v in self.mapping().items()}
        if isinstance(self.node, yaml.SequenceNode):
            return [item.plain() for item in self.sequence()]
        return self.scalar()


def resolve(node: YNode, what: str) -> Path:
    """A path written in ``node``, relative to the file that names it."""
    text = node.string(f"a path to the {what}")
    return (Path(node.file).parent / text).resolve()
