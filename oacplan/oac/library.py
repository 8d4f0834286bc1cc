"""The motion library: vocabulary, geometry rules and primitives, read from ``library/``.

``library/library.yaml``::

    name: tabletop
    types:   {location: object, thing: object, graspable: thing, cup: graspable, ...}
    roles:   {support: [location, coaster], pourer: [bottle], receptacle: [cup]}
    predicates:
      hand_empty: {}
      at: {obj: thing, place: support}
      ...
    geometry:                      # the rules that derive static facts from the scene
      arm_reach: [0.30, 0.80]      # (reachable ?p): horizontal distance from the base (m)
      pour_reach: 0.32             # (pour_reach ?a ?b): centres at most this far apart (m)
    primitives: primitives         # a folder (each *.yaml, sorted) or a list of files
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from oacplan.oac.keys.library import DERIVED, GEOMETRY, LIBRARY, LOCATION_TYPE
from oacplan.oac.primitive import Primitive, Variant, read_primitive
from oacplan.oac.source import YNode, read_yaml, resolve
from oacplan.oac.vocabulary import Vocabulary, read_vocabulary
from oacplan.planning.schema import ActionSchema, Domain

LIBRARY_FILE = "library.yaml"
KEYS = LIBRARY.names


@dataclass(frozen=True)
class Geometry:
    """Thresholds of the geometric rules (m); ``None`` when the library gives none."""

    arm_reach: tuple[float, float] | None = None
    pour_reach: float | None = None


@dataclass
class Library:
    """A loaded motion library.

    Attributes
    ----------
    primitives : dict
        Primitive name -> :class:`Primitive` (sorted by name).
    variants : dict
        Schema name (what the plan names, e.g. ``grasp_cup``) -> :class:`Variant`, which
        knows its primitive, variant name and movement.
    """

    name: str
    file: Path
    vocabulary: Vocabulary
    geometry: Geometry
    primitives: dict[str, Primitive] = field(default_factory=dict)
    variants: dict[str, Variant] = field(default_factory=dict)
    bookkeeping: frozenset[str] = frozenset()
    description: str = ""

    @property
    def schemas(self) -> list[ActionSchema]:
        return [variant.schema for variant in self.variants.values()]

    def domain(self) -> Domain:
        """A fresh :class:`Domain` (callers may extend it without touching the library)."""
        return Domain(self.name, dict(self.vocabulary.types), dict(self.vocabulary.predicates),
                      {}, list(self.schemas))


def load_library(path: str | Path, named_by: YNode | None = None) -> Library:
    """Load a motion library: a folder holding ``library.yaml``, or that file itself.

    Raises
    ------
    InputError
        At the first problem, with file, line, column, field and what was expected.
    """
    path = Path(path)
    if path.is_dir():
        path = path / LIBRARY_FILE
    path = path.resolve()
    root = read_yaml(path, named_by, "library file")
    entries = root.mapping(KEYS, required=LIBRARY.required)
    name = entries["name"].name("a library name")
    vocabulary = read_vocabulary(entries.get("types"), entries.get("roles"),
                                 entries["predicates"])
    if LOCATION_TYPE not in vocabulary.types:
        raise (entries["types"] if "types" in entries else root).error(
            f"type '{LOCATION_TYPE}' must be declared: the scene's named spots are locations")
    for predicate, arity in DERIVED.items():
        declared = vocabulary.predicates.get(predicate)
        if declared is not None and declared.arity != arity:
            node = entries["predicates"].mapping()[predicate]
            raise node.key.error(f"predicate '{predicate}' is derived from the scene and must "
                                 f"take {arity} parameter(s), got {declared.arity}")
    geometry = _geometry(entries.get("geometry"), vocabulary, root)
    bookkeeping = _bookkeeping(entries.get("bookkeeping"), vocabulary)
    description = entries["description"].string() if "description" in entries else ""
    library = Library(name, path, vocabulary, geometry, bookkeeping=bookkeeping,
                      description=description)

    files_node = entries["primitives"]
    if files_node.is_null() or isinstance(files_node.scalar(), str):
        folder = resolve(files_node, "primitives folder")
        if not folder.is_dir():
            raise files_node.error(f"primitives folder {folder}: not found")
        files = [(f, files_node) for f in sorted(folder.glob("*.yaml"))]
        if not files:
            raise files_node.error(f"primitives folder {folder} holds no *.yaml file")
    else:
        files = [(resolve(item, "primitive file"), item) for item in files_node.sequence()]
        if not files:
            raise files_node.error("expected a folder or a list of at least one file")
    primitives: dict[str, Primitive] = {}
    for file, node in files:
        primitive = read_primitive(file, vocabulary, node)
        if primitive.name in primitives:
            raise primitive.mark.error(f"duplicate primitive name '{primitive.name}' (also "
                                       f"in {primitives[primitive.name].file})", "name")
        primitives[primitive.name] = primitive
    for primitive_name in sorted(primitives):
        library.primitives[primitive_name] = primitives[primitive_name]
    variants = [v for p in library.primitives.values() for v in p.variants]
    for variant in sorted(variants, key=lambda v: v.schema_name):
        other = library.variants.get(variant.schema_name)
        if other is not None:
            raise variant.schema.mark.error(
                f"schema name '{variant.schema_name}' is taken twice (primitives "
                f"'{other.primitive}' and '{variant.primitive}'): rename a variant", "variants")
        library.variants[variant.schema_name] = variant
    _check_observable(library)
    return library


def _bookkeeping(node: YNode | None, vocabulary: Vocabulary) -> frozenset[str]:
    """The predicates the plan keeps track of and the world is not asked about."""
    if node is None or node.is_null():
        return frozenset()
    names = set()
    for item in node.sequence():
        name = item.name("a predicate name")
        if name not in vocabulary.predicates:
            raise item.error(f"'{name}' is not a declared predicate")
        names.add(name)
    return frozenset(names)


def _check_observable(library: Library) -> None:
    """Every predicate a primitive changes is observed in the world after the step
    (:data:`oacplan.world.facts.OBSERVERS`) or declared bookkeeping: a fact the monitor
    could neither check nor knowingly skip would go unchecked."""
    from oacplan.world.facts import OBSERVERS

    changed = {a.predicate for schema in library.schemas for a in (*schema.add, *schema.delete)}
    for name in sorted(changed - set(OBSERVERS) - library.bookkeeping):
        raise library.vocabulary.predicates[name].mark.error(
            f"primitives change '{name}', but the world cannot observe it (observed: "
            f"{', '.join(OBSERVERS)}): list it under bookkeeping: if the plan alone "
            "keeps track of it", "predicates")


def _geometry(node: YNode | None, vocabulary: Vocabulary, root: YNode) -> Geometry:
    entries = {} if node is None else node.mapping(GEOMETRY.names)
    arm_reach = pour_reach = None
    if "arm_reach" in entries:
        low, high = entries["arm_reach"].numbers((2,), "distances (m)")
        if not 0 <= low < high:
            raise entries["arm_reach"].error(f"expected [min, max] with 0 <= min < max, "
                                             f"got [{low}, {high}]")
        arm_reach = (low, high)
    if "pour_reach" in entries:
        pour_reach = entries["pour_reach"].number(positive=True)
    for predicate, value, key in (("reachable", arm_reach, "arm_reach"),
                                  ("pour_reach", pour_reach, "pour_reach")):
        if predicate in vocabulary.predicates and value is None:
            raise (node or root).error(f"missing key '{key}' in geometry: predicate "
                                       f"'{predicate}' is derived from it")
    return Geometry(arm_reach, pour_reach)
