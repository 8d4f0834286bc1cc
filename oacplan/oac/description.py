"""A task as the planner sees it, before anything runs (``oacplan describe TASK``).

The objects (type, kind, where they stand), every place an object can stand at -- the
scene's locations, the places of their own (``NAME_stands``) and the objects that serve
as places (coasters) -- with its distance from the robot's base, whether the arm reaches
it and what stands there, which places are in pour reach of which, the initial facts
and the goal.  Everything here is read off the loaded task: the facts are the planner's
initial state (:mod:`oacplan.oac.derive`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from oacplan.oac.derive import places_for
from oacplan.oac.diagnosis import out_of_reach
from oacplan.oac.scene import STANDS
from oacplan.oac.task import Task
from oacplan.planning.fact import fact_text

WIDTH = 100     # characters of a wrapped line of facts


@dataclass(frozen=True)
class Place:
    """A place an object can stand at, as the planner sees it."""

    name: str
    origin: str                  # "location", "own place" or "object"
    xy: tuple[float, float]
    radius: float | None         # None for an object serving as a place
    reachable: bool
    holds: str | None            # the object standing there

    @property
    def distance(self) -> float:
        """Horizontal distance (m) from the robot's base axis."""
        return math.hypot(*self.xy)


def places(task: Task) -> list[Place]:
    """Every place of ``task`` (locations, own places, objects serving as places), by name."""
    init = task.problem.init
    reachable = {a.args[0] for a in init if a.predicate == "reachable"}
    holds = {obj.at: name for name, obj in task.objects.items() if obj.at is not None}
    own = {name + STANDS for name, obj in task.objects.items() if obj.at == name + STANDS}
    found = [Place(loc.name, "own place" if loc.name in own else "location",
                   (loc.position[0], loc.position[1]), loc.radius, loc.name in reachable,
                   holds.get(loc.name)) for loc in task.scene.locations.values()]
    vocabulary = task.library.vocabulary
    if "at" in vocabulary.signatures:
        supports = places_for("at", 1, vocabulary, task.scene, task.objects)
        found += [Place(name, "object", xy, None, name in reachable, holds.get(name))
                  for name, xy in supports.items() if name in task.objects]
    return sorted(found, key=lambda p: p.name)


def pour_reach(task: Task) -> dict[str, list[str]]:
    """Place -> the places in pour reach of it (``(pour_reach FROM TO)`` facts)."""
    reach: dict[str, list[str]] = {}
    for atom in sorted(task.problem.init, key=lambda a: a.args):
        if atom.predicate == "pour_reach":
            reach.setdefault(atom.args[0], []).append(atom.args[1])
    return reach


def _table(rows: Sequence[Sequence[str]]) -> list[str]:
    widths = [max(len(row[k]) for row in rows) for k in range(len(rows[0]))]
    return ["  " + "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True))
            .rstrip() for row in rows]


def describe(task: Task) -> str:
    """The text ``oacplan describe`` prints."""
    library, scene = task.library, task.scene
    table = scene.table
    geometry = library.geometry
    lines = [f"task {task.name}" + (f": {task.description}" if task.description else ""),
             f"  file      {task.file}",
             f"  scene     {scene.file}: table {table.size[0]:.2f} x {table.size[1]:.2f} m "
             f"centred at ({table.center[0]:.2f}, {table.center[1]:.2f}), robot base "
             f"radius {scene.base_radius:.2f} m",
             f"  library   {library.file}: {library.name}, {len(library.primitives)} "
             f"primitives ({', '.join(library.variants)})"]
    reach = [f"arm reach {geometry.arm_reach[0]:.2f}-{geometry.arm_reach[1]:.2f} m"
             if geometry.arm_reach else "",
             f"pour reach {geometry.pour_reach:.2f} m" if geometry.pour_reach else ""]
    if any(reach):
        lines.append("  geometry  " + ", ".join(r for r in reach if r))

    rows = [("name", "type", "kind", "stands at", "x (m)", "y (m)", "yaw (rad)", "written")]
    for name, obj in task.objects.items():
        written = " ".join(f"{key}={_value(value)}" for key, value in obj.properties.items())
        rows.append((name, obj.type, obj.kind, obj.at or "-", f"{obj.position[0]:.3f}",
                     f"{obj.position[1]:.3f}", f"{obj.yaw:.2f}", written or "-"))
    lines += ["", f"objects ({len(task.objects)})", *_table(rows)]

    found = places(task)
    rows = [("place", "what", "x (m)", "y (m)", "radius (m)", "from base (m)", "reachable",
             "holds")]
    rows += [(p.name, p.origin, f"{p.xy[0]:.3f}", f"{p.xy[1]:.3f}",
              "-" if p.radius is None else f"{p.radius:.3f}", f"{p.distance:.3f}",
              "yes" if p.reachable else "no", p.holds or "-") for p in found]
    lines += ["", f"places ({len(found)})", *_table(rows)]

    reaches = pour_reach(task)
    if reaches:
        lines += ["", "in pour reach (a pourer lifted from FROM pours into TO)"]
        lines += _table([("from", "to"), *((a, " ".join(b)) for a, b in reaches.items())])

    by_predicate: dict[str, list[str]] = {}
    for atom in sorted(task.problem.init, key=lambda a: (a.predicate, a.args)):
        by_predicate.setdefault(atom.predicate, []).append(fact_text((atom.predicate,
                                                                      *atom.args)))
    lines += ["", f"initial facts ({len(task.problem.init)})"]
    for predicate, facts in by_predicate.items():
        lines += _wrapped(facts, f"  {predicate}: ")
    goal = [fact_text((a.predicate, *a.args)) for a in task.problem.goal]
    goal += [f"(not {fact_text((a.predicate, *a.args))})" for a in task.problem.negative_goal]
    lines += ["", "goal", *_wrapped(goal, "  ")]
    notes = out_of_reach(task)
    if notes:
        lines += ["", "notes", *(f"  {note}" for note in notes)]
    return "\n".join(lines)


def _wrapped(facts: list[str], first: str) -> list[str]:
    """``facts`` after ``first``, in lines of at most :data:`WIDTH` characters, each fact
    whole."""
    rows: list[list[str]] = [[]]
    length = len(first)
    for fact in facts:
        if rows[-1] and length + 1 + len(fact) > WIDTH:
            rows.append([])
            length = 4
        rows[-1].append(fact)
        length += len(fact) + 1
    return [(first if i == 0 else "    ") + " ".join(row) for i, row in enumerate(rows)]


def _value(value: object) -> str:
    if isinstance(value, tuple):
        return "[" + ",".join(f"{v:g}" for v in value) + "]"
    return f"{value:g}" if isinstance(value, float) else str(value)
