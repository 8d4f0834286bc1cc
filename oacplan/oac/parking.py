"""Parking places: free spots on the table where the planner may set an object aside.

A plan can need to move an object out of the way -- a cup standing where another must be
grasped from, or on the way of a bottle (:mod:`oacplan.execution.exclusions`) -- and the
scene's named spots may all be taken.  So a task gets a few places of its own, derived
from its layout: points in the arm's reach, on the table, clear of every object and
every named place by a margin, as near the middle of the named places as that allows
(where the movements were taught: the library's examples span the named places).
They are locations like any other, with the scene's rules for their facts
(:mod:`oacplan.oac.derive`), named ``park_1``, ``park_2``, ...
"""

from __future__ import annotations

import math

from oacplan.oac.scene import Location, Scene

PREFIX = "park_"
COUNT = 3               # places: enough to set aside the objects of one blocked step
# m from an object's or a place's centre: a bottle (32.5 mm) and a cup (27.5 mm) side by
# side with the open hand's 15 mm either side
CLEARANCE = 0.12
RADII = (0.40, 0.48, 0.56, 0.64, 0.72)          # m from the robot's base: the candidates
ANGLES = tuple(math.radians(a) for a in range(-45, 46, 9))


def parking_places(scene: Scene, occupied: list[tuple[float, float]],
                   reach: tuple[float, float] | None, count: int = COUNT) -> dict[str, Location]:
    """Up to ``count`` parking places for a scene whose objects stand at ``occupied``
    (x, y) points, within ``reach`` (the library's arm reach; none without it)."""
    if reach is None:
        return {}
    low, high = reach
    taken = [loc.position[:2] for loc in scene.locations.values()] + list(occupied)
    candidates = [(r * math.cos(a), r * math.sin(a)) for r in RADII for a in ANGLES
                  if low <= r <= high]
    free = [p for p in candidates if scene.table.holds(*p)
            and all(math.dist(p, q) >= CLEARANCE for q in taken)]
    radius = min(loc.radius for loc in scene.locations.values())
    named = [loc.position[:2] for loc in scene.locations.values()]
    middle = (sum(p[0] for p in named) / len(named), sum(p[1] for p in named) / len(named))
    chosen: dict[str, Location] = {}
    while free and len(chosen) < count:
        # the free candidate nearest the middle (ties: the first, in grid order)
        best = min(free, key=lambda p: math.dist(p, middle))
        name = f"{PREFIX}{len(chosen) + 1}"
        chosen[name] = Location(name, (round(best[0], 4), round(best[1], 4), 0.0), radius)
        taken.append(best)
        free = [p for p in free if math.dist(p, best) >= CLEARANCE]
    return chosen
