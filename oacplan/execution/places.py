"""Places for objects left standing where no named place is (before a replan).

The planner knows where an object is only by ``(at OBJ PLACE)``.  A cup pushed aside by
a failed grasp, or set down beside its coaster, can stand upright on the table at none
of the scene's locations: the replanned problem would have no way to grasp it, although
the arm could.  Such an object gets a place of its own where it stands -- a location
``OBJ_stands`` at its perceived position, with the radius of the scene's locations --
with the static facts a scene location gets from the library's rules
(:mod:`oacplan.oac.derive`): its roles, ``reachable`` from the arm's reach and
``pour_reach`` to and from every other place.  Grasping binds to the object's perceived
pose, never to the place's, so the place only has to exist.

An object lying on its side, or out of the arm's reach, gets none: no primitive rights
a cup, and the replan then fails saying which object is where (:func:`stranded`).
"""

from __future__ import annotations

import math

import numpy as np

from oacplan.oac.library import LOCATION_TYPE
from oacplan.oac.scene import STANDS
from oacplan.world.facts import ON_TABLE, upright
from oacplan.world.perception import Perception
from oacplan.world.scene import Location


def _movable(task) -> list[str]:
    """The objects the task places somewhere (``at`` in its initial facts)."""
    return sorted({a.args[0] for a in task.problem.init if a.predicate == "at"})


def _placed(state: set, name: str) -> bool:
    return any(f[0] in ("at", "holding") and f[1] == name for f in state)


def stand_in_places(world, task, state: set) -> tuple[set, dict[str, str]]:
    """New places for the movable objects standing on the table at no place.

    Returns the new places' static facts and the new objects with their type; the
    locations are added to ``world.layout``, so the world's ``at`` and ``clear`` are
    observed for them from now on.
    """
    vocabulary, geometry = task.library.vocabulary, task.library.geometry
    radius = min(loc.radius for loc in world.layout.locations.values())
    perception = Perception(world)
    facts, objects = set(), {}
    for name in _movable(task):
        if _placed(state, name) or name not in world.bodies:
            continue
        pose = perception.true_pose(name)
        if pose.position[2] > ON_TABLE or not upright(world, name):
            continue
        x, y = float(pose.position[0]), float(pose.position[1])
        place = name + STANDS
        world.layout.locations[place] = Location(place, np.array([x, y, 0.0]), radius)
        objects[place] = LOCATION_TYPE
        for role in sorted(vocabulary.roles):
            if vocabulary.plays(LOCATION_TYPE, role):
                facts.add((role, place))
        if geometry.arm_reach is not None:
            low, high = geometry.arm_reach
            if low <= math.hypot(x, y) <= high:
                facts.add(("reachable", place))
        if geometry.pour_reach is not None and "pour_reach" in vocabulary.predicates:
            facts |= _pour_reach(world, task, place, (x, y), geometry.pour_reach)
    return facts, objects


def _pour_reach(world, task, place: str, xy, reach: float) -> set:
    others = {n: loc.position[:2] for n, loc in world.layout.locations.items()}
    others.update({n: Perception(world).true_pose(n).position[:2]
                   for n, obj in task.objects.items()
                   if any(a.predicate == "pour_reach" and n in a.args
                          for a in task.problem.init)})
    facts = set()
    for other, position in others.items():
        if math.dist(xy, position) <= reach:
            facts |= {("pour_reach", place, other), ("pour_reach", other, place)}
    return facts


def stranded(world, task, state: set) -> list[str]:
    """The movable objects at no place after :func:`stand_in_places`, with where and
    how they lie (for the reason of a failed replan)."""
    perception = Perception(world)
    found = []
    for name in _movable(task):
        if _placed(state, name) or name not in world.bodies:
            continue
        p = perception.true_pose(name).position
        how = "standing" if upright(world, name) else "lying"
        found.append(f"{name} {how} at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}), at no place")
    return found
