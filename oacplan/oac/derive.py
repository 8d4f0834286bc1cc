"""Initial facts that follow from the scene, by fixed rules with the library's thresholds.

Each rule applies when the library declares its predicate; "places" are the scene's
locations and the objects that fit the declared type or role of the predicate's
parameter (e.g. ``support``: locations and coasters).

* ``hand_empty``: the robot starts with nothing in its hand.
* ``(at OBJ PLACE)``: OBJ stands at PLACE (see :mod:`oacplan.oac.objects`).
* ``(clear PLACE)``: nothing stands at PLACE.
* ``(filled OBJ)``: OBJ has a ``contains`` property.
* ``(reachable PLACE)``: the arm reaches PLACE: its horizontal distance from the robot's
  base (the origin) lies within ``geometry.arm_reach = [min, max]``.
* ``(pour_reach FROM TO)``: a pourer lifted from FROM can pour into a receptacle at TO:
  their centres are at most ``geometry.pour_reach`` apart.  The pouring movement is
  generalized from demonstrations that start where the bottle was grasped (Ude section
  3): beyond that range the movement would be extrapolated, so the planner must bring
  bottle and cup closer first.  FROM = TO is included (a cup put where the bottle stood).
* ``(ROLE OBJ)`` for each role OBJ's type plays (:mod:`oacplan.oac.vocabulary`).

Places that are objects (a coaster) do not move in the shipped library: facts about
them are static like those about locations.
"""

from __future__ import annotations

import math

from oacplan.oac.library import LOCATION_TYPE, Geometry
from oacplan.oac.objects import TaskObject
from oacplan.oac.scene import Scene
from oacplan.oac.vocabulary import Vocabulary
from oacplan.planning.schema import Atom


def places_for(predicate: str, index: int, vocabulary: Vocabulary, scene: Scene,
               objects: dict[str, TaskObject]) -> dict[str, tuple[float, float]]:
    """Names and (x, y) of the places that fit parameter ``index`` of ``predicate``."""
    wanted = vocabulary.signatures[predicate][index]
    found = {name: loc.position[:2] for name, loc in scene.locations.items()
             if vocabulary.fits(LOCATION_TYPE, wanted)}
    found.update({name: obj.position for name, obj in objects.items()
                  if vocabulary.fits(obj.type, wanted)})
    return dict(sorted(found.items()))


def derive_facts(vocabulary: Vocabulary, geometry: Geometry, scene: Scene,
                 objects: dict[str, TaskObject]) -> dict[Atom, str]:
    """The derived initial facts, each with the name of the object it was derived from
    (or ``""`` when it follows from the scene alone), in a deterministic order."""
    declared = vocabulary.predicates
    facts: dict[Atom, str] = {}
    if "hand_empty" in declared:
        facts[Atom("hand_empty")] = ""
    if "at" in declared:
        for obj in objects.values():
            if obj.at is not None:
                facts[Atom("at", (obj.name, obj.at))] = obj.name
    if "clear" in declared:
        occupied = {obj.at for obj in objects.values()}
        for place in places_for("clear", 0, vocabulary, scene, objects):
            if place not in occupied:
                facts[Atom("clear", (place,))] = ""
    if "filled" in declared:
        for obj in objects.values():
            if "contains" in obj.properties:
                facts[Atom("filled", (obj.name,))] = obj.name
    if "reachable" in declared:
        if geometry.arm_reach is None:          # the library's loader requires it then
            raise ValueError("(reachable ?p) is derived from geometry.arm_reach: none given")
        low, high = geometry.arm_reach
        for place, (x, y) in places_for("reachable", 0, vocabulary, scene, objects).items():
            if low <= math.hypot(x, y) <= high:
                facts[Atom("reachable", (place,))] = ""
    if "pour_reach" in declared:
        reach = geometry.pour_reach
        if reach is None:                       # the library's loader requires it then
            raise ValueError("(pour_reach ?a ?b) is derived from geometry.pour_reach: none "
                             "given")
        sources = places_for("pour_reach", 0, vocabulary, scene, objects)
        targets = places_for("pour_reach", 1, vocabulary, scene, objects)
        for a, pa in sources.items():
            for b, pb in targets.items():
                if math.dist(pa, pb) <= reach:
                    facts[Atom("pour_reach", (a, b))] = ""
    facts.update(role_facts(vocabulary, scene, objects))
    return facts


def role_facts(vocabulary: Vocabulary, scene: Scene,
               objects: dict[str, TaskObject]) -> dict[Atom, str]:
    """Only the role facts: they are part of the typing, so even a task that writes all
    its initial facts itself (``derive: false``) gets them."""
    facts: dict[Atom, str] = {}
    for role in sorted(vocabulary.roles):
        for name in scene.locations:
            if vocabulary.plays(LOCATION_TYPE, role):
                facts[Atom(role, (name,))] = ""
        for obj in objects.values():
            if vocabulary.plays(obj.type, role):
                facts[Atom(role, (obj.name,))] = obj.name
    return facts
