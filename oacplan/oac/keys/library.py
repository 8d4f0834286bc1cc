"""The keys of a library file (``library/library.yaml``): the vocabulary, the geometric
rules and where the primitives are."""

from __future__ import annotations

from oacplan.oac.keys.registry import Format, Key, Rule, Section
from oacplan.oac.keys.values import (
    Either,
    ListOf,
    Mapping,
    Name,
    NamedMapping,
    Nothing,
    Number,
    Numbers,
    Path,
    Text,
)
from oacplan.planning.schema import ROOT_TYPE

LOCATION_TYPE = "location"
# Predicates whose initial facts follow from the scene (oacplan.oac.derive), with the
# arity the rule needs.  A library that does not declare one simply gets no such facts.
DERIVED = {"at": 2, "clear": 1, "hand_empty": 0, "filled": 1, "reachable": 1,
           "pour_reach": 2}
# Predicate -> the geometry key its rule reads.
GEOMETRY_OF = {"reachable": "arm_reach", "pour_reach": "pour_reach"}


def _arity(count: int) -> dict:
    if count == 0:
        return {"anyOf": [{"type": "null"}, {"type": "object", "maxProperties": 0}]}
    return {"type": "object", "minProperties": count, "maxProperties": count}


LIBRARY = Section("library", "A motion library: what objects are (types), what they can "
                  "serve as (roles), the facts the primitives talk about (predicates) and "
                  "the primitives.", (
    Key("name", Name(), "The library's name (the PDDL domain's).", "name: tabletop",
        required=True),
    Key("description", Text(), "One line on what it is.",
        "description: Grasp, place, release, pour and retreat."),
    Key("types", NamedMapping("type name", Name("its parent: object or a type of this "
                                                "mapping"), excluded=(ROOT_TYPE,)),
        "What an object IS: a tree, child: parent, rooted at `object`.",
        "types: {location: object, thing: object, cup: thing}",
        default_text="required: it declares location"),
    Key("roles", NamedMapping("role name", ListOf(Name("a type"), min_items=1,
                                                  unique=True)),
        "What an object can SERVE AS, across the tree. Each role is a static predicate "
        "(ROLE ?x); a parameter typed by a role gets the role's common ancestor type and "
        "the pre-condition (ROLE ?x). A role may not have a type's name.",
        "roles: {support: [location, coaster]}", default_text="none"),
    Key("predicates", NamedMapping("predicate name", Either((
            Nothing(), NamedMapping("parameter name (no ?)", Name("a type or role"))))),
        "The facts, each with its parameters (name: type or role; nothing or {} for "
        "none). A predicate may not have a role's name.",
        "predicates: {hand_empty: {}, at: {obj: thing, place: support}}", required=True),
    Key("bookkeeping", Either((Nothing(), ListOf(Name("a declared predicate")))),
        "Predicates the plan keeps track of and the world is not asked about; every "
        "other predicate a primitive changes must be one the world observes (holding, "
        "hand_empty, at, clear, filled).", "bookkeeping: [lifted_from, pouring]",
        default_text="none"),
    Key("geometry", Mapping("library.geometry"),
        "The thresholds of the rules that derive static facts from the scene.",
        "geometry: {arm_reach: [0.30, 0.75], pour_reach: 0.32}", default_text="none"),
    Key("primitives", Either((Path("folder of primitive files (each *.yaml, in sorted "
                                   "order)"),
                              ListOf(Path("primitive file"), min_items=1))),
        "The primitive files: a folder, or a list of files.", "primitives: primitives",
        required=True),
), (
    Rule(f"`types` declares `{LOCATION_TYPE}`: the scene's named places are locations",
         {"required": ["types"], "properties": {"types": {"required": [LOCATION_TYPE]}}}),
    Rule("a predicate derived from the scene takes the parameters its rule needs: "
         + ", ".join(f"{name} {count}" for name, count in DERIVED.items()),
         {"properties": {"predicates": {"properties": {
             name: _arity(count) for name, count in DERIVED.items()}}}}),
    *(Rule(f"declaring `{predicate}` needs `geometry.{key}`",
           {"if": {"properties": {"predicates": {"required": [predicate]}},
                   "required": ["predicates"]},
            "then": {"required": ["geometry"],
                     "properties": {"geometry": {"required": [key]}}}})
      for predicate, key in GEOMETRY_OF.items()),
))

GEOMETRY = Section("library.geometry", "Thresholds of the rules that derive static facts "
                   "from the scene (see *Derived facts*).", (
    Key("arm_reach", Numbers((2,), minimum=0.0),
        "[min, max], min < max: (reachable P) holds for a place P whose horizontal "
        "distance from the robot's base lies within it.", "arm_reach: [0.30, 0.75]",
        unit="m", default_text="none: no reachable facts"),
    Key("pour_reach", Number(exclusive_minimum=0.0),
        "(pour_reach A B) holds for places whose centres are at most this far apart.",
        "pour_reach: 0.32", unit="m", default_text="none: no pour_reach facts"),
))

FORMAT = Format("library", "library file", "library/library.yaml",
                "The vocabulary the primitives and tasks are written in.",
                (LIBRARY, GEOMETRY))
