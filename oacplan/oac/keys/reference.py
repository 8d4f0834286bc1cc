"""``docs/reference.md``: every key of the registry, as Markdown.

One table per section (a mapping of a file format): each key with what it means, its
type and allowed values, its unit, its default and an example; then the rules that tie
a section's keys together, and the syntax the values share (facts, goal bindings), the
facts derived from the scene and what only the loaders check.
"""

from __future__ import annotations

from oacplan.oac.keys import FORMATS
from oacplan.oac.keys.registry import Format, Key, Section
from oacplan.oac.keys.values import anchor

HEADER = """\
# Reference: every key of oacplan's files

<!-- Generated from the key registry (oacplan/oac/keys/) by
     `python -m oacplan.oac.keys.generate`: edit the registry, not this file. -->

Every key the loaders accept, generated from the registry the loaders read their keys
from (`oacplan/oac/keys/`), so it cannot drift: the tests fail when a loader accepts a key
this file does not list, when a default here is not the loader's, or when this file is
not the registry's. The same registry gives the JSON Schemas of `oacplan/schemas/`
(`oacplan schema task` prints one) that editors with a YAML language server use to
complete and check a file as it is typed: the shipped files begin with
`# yaml-language-server: $schema=PATH`. How to write a task, an object kind and a
primitive, step by step: [the guide](guide.md).

Files are YAML. Paths resolve from the file that names them; lengths are in m, angles in
rad, times in s, masses in kg; poses are in the robot's base frame (x forward, y left, z
up, the table top at z = 0). A mistake is one line on stderr,
`FILE:LINE:COLUMN: field: what was expected`, exit code 2.
"""

FACTS = """\
## Facts

A fact is one YAML string in PDDL's prefix notation: `hand_empty` (no arguments),
`(at ?obj ?place)`, in pre-conditions and goals also `(not (at ?obj ?place))`, in
pre-conditions `(= ?a ?b)`, `(!= ?a ?b)` and `(not (= ?a ?b))`. In a primitive the terms
are its parameters (`?obj`), in a task the names of objects and locations. A YAML flow
list (`[...]`) ends a plain text at `?`: quote such facts (`["(at ?x ?y)"]`) or write the
list as block items (`- (at ?obj ?place)`). The predicates are the library's: the
shipped one has hand_empty, holding, at, clear, lifted_from, pouring, filled, reachable
and pour_reach; a cup on a coaster is `(at cup coaster)`.

## Goal bindings

A movement's goal is bound from the perceived objects every tick
([primitive.movement.goal](#primitivemovementgoal)):
"""

BINDINGS = [
    ("`pose(?x).position`", "the centre of ?x's bottom (a location: its centre)"),
    ("`pose(?x).grasp_point`", "where the fingers close on ?x: on its axis, half its "
                               "height up"),
    ("`pose(?x).grasp_point_from_above`", "where the fingers close on ?x coming down from "
                                          "above: on its axis, 36 mm below its top"),
    ("`pose(?x).top`", "?x's top surface (a location: its centre); with an object in the "
                       "hand, where the hand must be for that object's bottom to rest there"),
    ("`pose(?x).pour_point`", "beside ?x's axis at the pouring height, where a pourer "
                              "tilted there pours into ?x"),
    ("`pose(?x).orientation`", "?x's orientation"),
    ("`relative`", "the start plus the demonstrated displacement, turned with the hand"),
    ("`approach`", "the orientation from the approach direction at the end of the "
                   "movement (Pastor IV-B)"),
    ("`demo`", "the demonstrated final orientation"),
    ("`start`", "the orientation or opening kept as it is at the start"),
    ("`width(?x)`", "the fingers closed on ?x"),
    ("`open`, `closed`", "the fingers wide open, closed"),
]

DERIVED = """\
A location has only `position` and `top`.

## Derived facts

Unless a task says `derive: false`, its initial facts follow from the scene by fixed
rules, each applied when the library declares its predicate. Places are the scene's
locations, the places of their own (below) and the objects that fit the predicate's
parameter (a coaster plays `support`).
"""

DERIVED_FACTS = [
    ("`hand_empty`", "always at the start"),
    ("`(at OBJ PLACE)`", "OBJ stands at PLACE (`at:`, or its position within PLACE's "
                         "radius)"),
    ("`(clear PLACE)`", "nothing stands at PLACE"),
    ("`(filled OBJ)`", "OBJ `contains` something"),
    ("`(reachable PLACE)`", "PLACE's horizontal distance from the robot's base lies "
                            "within `geometry.arm_reach`"),
    ("`(pour_reach FROM TO)`", "the centres of FROM and TO are at most "
                               "`geometry.pour_reach` apart (FROM = TO included)"),
    ("`(ROLE OBJ)`", "OBJ's type plays ROLE (also with `derive: false`)"),
]

NOTES = """\
An object a primitive can take from where it stands (some primitive deletes `(at ?x ?p)`
for its type), written at a `position` that no location's radius covers, stands at a place
of its own, `NAME_stands`: a location there as large as the scene's smallest, derived like
any other (in reach, in pour reach, clear once the object is taken). `oacplan describe
TASK` prints every place, which are reachable and in pour reach of which, and the derived
facts, before anything runs.

## Demonstrations

A demonstration (`demo:`, `demos: [{file: ...}]`) is a CSV with the header
`t,x,y,z,qw,qx,qy,qz,gripper`: time (s, strictly increasing), the hand's tool point (m,
base frame), its orientation as a unit quaternion (w, x, y, z; q and -q alike) and the
finger opening (m, 0 to 0.08), one row per sample (the shipped ones at 480 Hz).
`oacplan learn DEMO.csv --name NAME` fits the DMP, writes `LIBRARY/dmps/NAME.npz` and sets
the movement's `demo:` and `dmp:`.

## What the schemas cannot check

A schema checks each file on its own; the loaders check the rest when the file is read:
names that refer to declarations (a type, role, predicate, kind, place, object or
parameter must be declared, an object name may not be a location's), files that must
exist, the geometry (an object on the table, clear of the robot's base and of the other
objects, one object at a place, a graspable one at most 0.075 m wide, its water fitting
inside; a location on the table; a container's walls leaving room inside), a unit
quaternion's norm, `arm_reach`'s min below its max, a goal asking for a fact and its
negation, a goal fact listed twice with other spacing, parameters a primitive never uses,
a variant narrowing a parameter to a type outside the primitive's, and that every
predicate a primitive changes is observed in the world or bookkeeping. `behaviour:` and
the movement's files are checked when a run starts.

The loaders read YAML 1.1 (PyYAML), editors mostly YAML 1.2: write `true`/`false`, not
`yes`/`no`/`on`/`off` (booleans in YAML 1.1, so a predicate named `on` must be quoted as
a key); write exponents with a point (`1.0e-3`: `1e-3` is text in YAML 1.1); aliases
(`*name`) and duplicate keys are refused.
"""


def _table(header: tuple[str, str], rows: list[tuple[str, str]]) -> str:
    lines = [f"| {header[0]} | {header[1]} |", "|---|---|"]
    return "\n".join(lines + [f"| {a} | {b} |" for a, b in rows]) + "\n"


def reference_text() -> str:
    """The whole reference, as ``docs/reference.md`` holds it."""
    parts = [HEADER, _contents()]
    parts += [_format(f) for f in FORMATS.values()]
    parts += [FACTS, _table(("binding", "what it is"), BINDINGS), DERIVED,
              _table(("fact", "holds when"), DERIVED_FACTS), NOTES]
    return "\n".join(parts)


def _contents() -> str:
    lines = ["## Contents", ""]
    for f in FORMATS.values():
        lines.append(f"- [{f.title.capitalize()}](#{anchor(_format_heading(f))}): "
                     + ", ".join(f"[{s.id}](#{anchor(s.id)})" for s in f.sections))
    lines += [f"- [{title}](#{anchor(title)})" for title in
              ("Facts", "Goal bindings", "Derived facts", "Demonstrations",
               "What the schemas cannot check")]
    return "\n".join(lines) + "\n"


def _format_heading(f: Format) -> str:
    return f"{f.title.capitalize()} `{f.files}`"


def _format(f: Format) -> str:
    lines = [f"## {_format_heading(f)}", "", f"{f.summary} Schema: "
             f"`oacplan schema {f.name}` (`oacplan/schemas/{f.name}.schema.json`).", ""]
    for section in f.sections:
        lines.append(_section(section))
    return "\n".join(lines)


def _section(section: Section) -> str:
    lines = [f"### {section.id}", "", section.summary, "",
             "| key | meaning | type: allowed | unit | default | example |",
             "|---|---|---|---|---|---|"]
    lines += [_row(key) for key in section.keys]
    if section.rules:
        lines += ["", "Also: " + "; ".join(rule.text for rule in section.rules) + "."]
    return "\n".join(lines) + "\n"


def _row(key: Key) -> str:
    allowed = key.value.allowed_text()
    kind = key.value.type_text() + (f": {allowed}" if allowed else "")
    cells = [f"`{key.name}`", key.summary, kind, key.unit or "-", key.default_words(),
             f"`{key.example}`"]
    return "| " + " | ".join(cell.replace("|", "\\|") for cell in cells) + " |"
