"""Where a generated task's objects stand: the scene's named spots and free positions.

An object stands either at a named place -- a location of the scene or, for a cup, a
coaster -- or at a free position ``[x, y]`` on the table that is inside no location's
radius (so it is at no named place).  Free positions are drawn uniformly over the part
of the table the arm reaches as the library declares it (``geometry.arm_reach``,
horizontal distance from the robot's base) on the side the robot faces
(:data:`BEARING`).  No two objects standing on the table overlap: their footprints --
the circle round each kind's real size (``sim/objects/KIND.yaml``) -- keep
:data:`CLEARANCE` between them.  A cup on a coaster stands inside the coaster's
footprint and is not checked against it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from oacplan.oac.kinds import Kind
from oacplan.oac.scene import Scene

# m between the footprints of two objects on the table: the open fingers reach 2.3 cm
# beyond a cup's rim (8 cm opening plus 1 cm fingers round a 5.5 cm cup), so nearer
# neighbours leave no side free for a grasp.
CLEARANCE = 0.03
# rad either side of the robot's x axis: the scene's spots lie within 31 degrees of it and
# the cup grasps' demonstrations within 43 (oacplan.world.teacher.GRID).
BEARING = math.radians(45.0)
FREE_SHARE = 0.5        # probability that an object stands at a free position
FREE_TRIES = 200        # random positions tried before a layout is drawn again
DECIMALS = 3            # a free position is written (and checked) in mm


def footprint(kind: Kind) -> float:
    """Radius (m) of the circle an object of ``kind`` covers on the table, at any yaw."""
    if kind.shape == "box":
        return 0.5 * math.hypot(kind.size[0], kind.size[1])
    return 0.5 * kind.size[0]


@dataclass(frozen=True)
class Placement:
    """One object of a generated task.

    Attributes
    ----------
    type, kind : str
        The planning type (library) and the simulation asset (``sim/objects``).
    at : str or None
        The named place it stands at (a location or a coaster), None at a free position.
    position : (x, y)
        Where it stands on the table (for a cup on a coaster, the coaster's position).
    properties : dict
        What the task file writes beyond type, kind and place (``contains``, ``colour``).
    """

    name: str
    type: str
    kind: str
    at: str | None
    position: tuple[float, float]
    properties: dict[str, object] = field(default_factory=dict)

    @property
    def free(self) -> bool:
        return self.at is None


class Table:
    """The scene's named spots and the reachable table, for drawing placements.

    Parameters
    ----------
    scene : Scene
        The named locations (:mod:`oacplan.oac.scene`).
    reach : (min, max)
        The arm's reach (m), the library's ``geometry.arm_reach``.
    kinds : dict
        Kind name -> :class:`~oacplan.oac.kinds.Kind` of every kind placed.
    """

    def __init__(self, scene: Scene, reach: tuple[float, float], kinds: dict[str, Kind]):
        self.scene = scene
        self.reach = (float(reach[0]), float(reach[1]))
        self.radius = {name: footprint(kind) for name, kind in kinds.items()}

    def fits(self, kind: str, xy: tuple[float, float], placed: list[Placement]) -> bool:
        """Whether an object of ``kind`` at ``xy`` keeps :data:`CLEARANCE` from every
        object standing on the table."""
        r = self.radius[kind]
        return all(math.dist(xy, p.position) >= r + self.radius[p.kind] + CLEARANCE
                   for p in placed if not self.stacked(p, placed))

    @staticmethod
    def stacked(placement: Placement, placed: list[Placement]) -> bool:
        """Whether ``placement`` stands on another object (a cup on a coaster)."""
        return any(placement.at == other.name for other in placed)

    def free_spots(self, kind: str, placed: list[Placement]) -> list[str]:
        """The scene's locations nothing stands at where ``kind`` fits, in name order."""
        taken = {p.at for p in placed}
        return [name for name, loc in self.scene.locations.items()
                if name not in taken and self.fits(kind, loc.position[:2], placed)]

    def free_position(self, kind: str, placed: list[Placement],
                      rng: np.random.Generator) -> tuple[float, float] | None:
        """A random position in reach, at no location, where ``kind`` fits; None when
        :data:`FREE_TRIES` draws found none."""
        low, high = self.reach
        for _ in range(FREE_TRIES):
            # uniform over the annulus sector: the radius by the square root of a uniform
            distance = math.sqrt(rng.uniform(low ** 2, high ** 2))
            bearing = rng.uniform(-BEARING, BEARING)
            xy = (round(distance * math.cos(bearing), DECIMALS),
                  round(distance * math.sin(bearing), DECIMALS))
            if (low <= math.hypot(*xy) <= high and not self.at_location(xy)
                    and self.fits(kind, xy, placed)):
                return xy
        return None

    def at_location(self, xy: tuple[float, float]) -> bool:
        """Whether ``xy`` lies within a location's radius (an object there is at it)."""
        return any(math.dist(xy, loc.position[:2]) <= loc.radius
                   for loc in self.scene.locations.values())

    def position_of(self, place: str, placed: list[Placement]) -> tuple[float, float]:
        """Where a named place is: a location's centre or a placed coaster's position."""
        if place in self.scene.locations:
            x, y = self.scene.locations[place].position[:2]
            return (float(x), float(y))
        return next(p.position for p in placed if p.name == place)


# kind -> the planning type an object of it has (library/library.yaml); a box is a
# plain thing: an obstacle no primitive takes.
TYPES = {"coaster": "coaster", "bottle": "bottle", "cup": "cup", "ball": "ball",
         "box": "thing"}
OBSTACLES = ("ball", "box")
# Colours by object number, so that a run watched with --gui tells the objects apart.
COLOURS = {"cup": [[0.85, 0.15, 0.15, 1.0], [0.15, 0.6, 0.2, 1.0], [0.9, 0.8, 0.1, 1.0],
                   [0.6, 0.2, 0.7, 1.0]],
           "coaster": [[0.15, 0.7, 0.2, 1.0], [0.9, 0.8, 0.1, 1.0], [0.2, 0.5, 0.9, 1.0]]}


@dataclass(frozen=True)
class Counts:
    """How many objects of each kind a layout has; ``obstacles`` lists their kinds."""

    cups: int
    coasters: int
    bottle: bool
    obstacles: tuple[str, ...] = ()


def draw_layout(table: Table, counts: Counts, rng: np.random.Generator) -> list[Placement] | None:
    """Placements for ``counts``: coasters first (a cup may stand on one), then the
    bottle, the cups and the obstacles.  Each stands at a free position with probability
    :data:`FREE_SHARE`, otherwise at a named place drawn from the free ones (a free
    position when there is none).  None when some object found no room."""
    kinds = (["coaster"] * counts.coasters + ["bottle"] * counts.bottle
             + ["cup"] * counts.cups + list(counts.obstacles))
    placed: list[Placement] = []
    numbers: dict[str, int] = {}
    for kind in kinds:
        numbers[kind] = numbers.get(kind, 0) + 1
        name = kind if kind == "bottle" else f"{kind}{numbers[kind]}"
        properties: dict[str, object] = {}
        if kind == "bottle":
            properties["contains"] = "water"
        if kind in COLOURS:
            properties["colour"] = COLOURS[kind][numbers[kind] - 1]
        spots = table.free_spots(kind, placed)
        if kind == "cup":
            spots += [p.name for p in placed
                      if p.kind == "coaster" and not any(q.at == p.name for q in placed)]
        at = None
        if spots and rng.random() >= FREE_SHARE:
            at = spots[int(rng.integers(len(spots)))]
        xy = table.position_of(at, placed) if at else table.free_position(kind, placed, rng)
        if xy is None:
            return None
        placed.append(Placement(name, TYPES[kind], kind, at, xy, properties))
    return placed
