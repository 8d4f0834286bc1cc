"""Objects checked against their kinds and the scene before a world is built.

One set of rules, used by the task loader (so ``plan`` and ``run`` accept the same
tables, with the file, line and column of a problem) and by :class:`~oacplan.world.World`
(for objects made in code): an object stands on the table, clear of the robot's base and
of the other objects; a graspable one fits the open gripper; its water fits inside it.
How far the arm reaches is not a rule of the world: it is the library's (``arm_reach``),
and an object out of reach is one the planner cannot take.  No simulator is started here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from oacplan.errors import InputError
from oacplan.oac.kinds import SIZES, Kind, read_kind
from oacplan.oac.scene import Scene
from oacplan.world.filling import fill_positions
from oacplan.world.gripper import MAX_OPENING
from oacplan.world.objects import ObjectSpec

GRIP_CLEARANCE = 0.005   # m the open fingers need beyond the object's width
GAP = 0.005              # m between two objects standing side by side


@dataclass(frozen=True)
class Placed:
    """A spec checked against its kind and the scene, ready to build."""

    spec: ObjectSpec
    kind: Kind
    xy: tuple[float, float]
    z: float                  # height of the surface it stands on
    size: tuple[float, ...]
    colour: tuple[float, ...]
    mass: float
    particles: int
    support: str | None = None    # the object it stands on

    @property
    def radius(self) -> float:
        """Radius (m) of its footprint's bounding circle."""
        if self.kind.shape == "box":
            return 0.5 * math.hypot(self.size[0], self.size[1])
        return 0.5 * self.size[0]


def grip_width(shape: str, size) -> float:
    """Width (m) the fingers close across in a side grasp."""
    return min(size[:2]) if shape == "box" else size[0]


def top_of(placed: Placed) -> float:
    """Height of a placed object's top face above the table."""
    return placed.z + placed.size[0 if placed.kind.shape == "sphere" else -1]


def check_objects(objects: list[ObjectSpec], scene: Scene) -> list[Placed]:
    """Every object checked against its kind, the scene and the objects before it
    (:class:`InputError` at the first bad one, ``field`` naming it: ``objects.NAME.KEY``)."""
    names = [o.name for o in objects]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise InputError(f"object names must be unique: {', '.join(duplicates)}",
                         field="objects")
    ready: dict[str, Placed] = {}
    for spec in objects:
        placed = place(spec, scene, ready)
        other = overlapped(placed, ready.values())
        if other is not None:
            distance = math.dist(placed.xy, other.xy)
            raise InputError(f"({placed.xy[0]:.3f}, {placed.xy[1]:.3f}) is {distance:.3f} m "
                             f"from {other.spec.name}: the two would stand inside each "
                             f"other (expected at least "
                             f"{placed.radius + other.radius + GAP:.3f} m)",
                             field=f"objects.{spec.name}.position")
        ready[spec.name] = placed
    return list(ready.values())


def overlapped(placed: Placed, others) -> Placed | None:
    """The first of ``others`` standing on the table that ``placed`` would stand inside
    (what stands on another object is inside its support's footprint: not counted)."""
    if placed.support is not None:
        return None
    for other in others:
        if other.support is None and \
                math.dist(placed.xy, other.xy) < placed.radius + other.radius + GAP:
            return other
    return None


def object_specs(objects, scene: Scene, randomize: bool = False,
                 seed: int = 0) -> list[ObjectSpec]:
    """The world's object specs from a task's objects (supports before what stands on
    them).

    With ``randomize`` each object standing at a scene location is moved to a random
    point within half the location's radius, drawn again (at most :data:`DRAWS` times)
    where it would stand inside an object drawn before it, and every object is turned by
    a random yaw (containers are round; the yaw shows in nothing but the perceived
    orientation).
    """
    rng = np.random.default_rng(seed)
    specs: list[ObjectSpec] = []
    ready: dict[str, Placed] = {}
    pending = list(objects.values())
    while pending:
        for obj in list(pending):
            if obj.at in objects and obj.at not in ready:
                continue
            pending.remove(obj)
            spec = _spec(obj, obj.at if obj.at in objects else tuple(obj.position), obj.yaw)
            if randomize:
                spec = _drawn(obj, spec, scene, ready, rng)
            ready[obj.name] = place(spec, scene, ready)
            specs.append(spec)
    return specs


DRAWS = 20      # tries to draw a randomized position clear of the objects before it


def _drawn(obj, spec: ObjectSpec, scene: Scene, ready: dict[str, Placed],
           rng: np.random.Generator) -> ObjectSpec:
    yaw = float(rng.uniform(-np.pi, np.pi))
    if obj.at not in scene.locations:
        return _spec(obj, spec.position, yaw)
    radius = 0.5 * scene.locations[obj.at].radius
    for _ in range(DRAWS):
        r, a = radius * np.sqrt(rng.uniform()), rng.uniform(0.0, 2 * np.pi)
        moved = _spec(obj, (obj.position[0] + r * np.cos(a), obj.position[1] + r * np.sin(a)),
                      yaw)
        if overlapped(place(moved, scene, ready), ready.values()) is None:
            return moved
    return _spec(obj, spec.position, yaw)


def _spec(obj, position, yaw: float) -> ObjectSpec:
    props = obj.properties
    colour = props.get("colour")
    return ObjectSpec(obj.name, obj.kind, position, yaw, size=props.get("size"),
                      colour=None if colour is None else
                      (tuple(colour) if len(colour) == 4 else (*colour, 1.0)),
                      mass=props.get("mass"),
                      particles=props.get("particles") if props.get("contains") else 0)


def place(spec: ObjectSpec, scene: Scene, below: dict[str, Placed] | None = None) -> Placed:
    """Check one spec against its kind and the scene; :class:`InputError` if it is bad.

    ``below`` holds the objects placed so far: a spec whose position names one of them
    stands on top of it (a cup on a coaster).
    """
    below = below or {}
    field = f"objects.{spec.name}"
    if not isinstance(spec.name, str) or not spec.name:
        raise InputError(f"expected a non-empty object name, got {spec.name!r}", field="objects")
    try:
        kind = read_kind(spec.kind, scene.objects_dir)
    except InputError as error:
        error.field = f"{field}.kind" if error.field == "kind" else error.field
        raise
    z, support = 0.0, None
    xy: tuple[float, ...]
    if isinstance(spec.position, str) and spec.position in below:
        under = below[spec.position]
        xy, z, support = under.xy, top_of(under), spec.position
    elif isinstance(spec.position, str):
        if spec.position not in scene.locations:
            raise InputError(f"unknown location {spec.position!r} (expected one of "
                             f"{', '.join(scene.locations)}, or an object listed before "
                             f"it)", field=f"{field}.position")
        xy = tuple(scene.locations[spec.position].position[:2])
    else:
        xy = tuple(_numbers(spec.position, 2, f"{field}.position"))
    size = kind.size if spec.size is None else tuple(
        _numbers(spec.size, len(SIZES[kind.shape]), f"{field}.size"))
    if min(size) <= 0.0:
        raise InputError(f"expected positive sizes, got {list(size)}", field=f"{field}.size")
    colour = kind.colour if spec.colour is None else tuple(
        _numbers(spec.colour, 4, f"{field}.colour"))
    mass = kind.mass if spec.mass is None else _numbers([spec.mass], 1, f"{field}.mass")[0]
    if mass < 0.0:
        raise InputError(f"expected a mass >= 0 (kg), got {mass}", field=f"{field}.mass")
    particles = kind.particles if spec.particles is None else spec.particles
    if (not isinstance(particles, int) or isinstance(particles, bool) or particles < 0
            or (particles and kind.shape != "container")):
        raise InputError(f"expected a whole number >= 0 of particles in a container, got "
                         f"{particles!r}", field=f"{field}.particles")
    placed = Placed(spec, kind, (float(xy[0]), float(xy[1])), z, tuple(size), colour, mass,
                    particles, support)
    _check_stands(placed, scene)
    if kind.graspable and grip_width(kind.shape, size) > MAX_OPENING - GRIP_CLEARANCE:
        raise InputError(f"{grip_width(kind.shape, size):.3f} m wide: does not fit the gripper "
                         f"(at most {MAX_OPENING - GRIP_CLEARANCE:.3f} m)", field=f"{field}.size")
    if particles:
        water = read_kind("water", scene.objects_dir)
        fill_positions(spec.name, size, kind.wall, kind.bottom, particles, water.size[0], xy,
                       0.0)
    return placed


def _check_stands(placed: Placed, scene: Scene) -> None:
    """On the table, outside the robot's base."""
    x, y = placed.xy
    field = f"objects.{placed.spec.name}.position"
    if not scene.table.holds(x, y):
        raise InputError(f"({x:.3f}, {y:.3f}) is off the table (its top spans "
                         f"x {scene.table.center[0] - scene.table.size[0] / 2:.2f} to "
                         f"{scene.table.center[0] + scene.table.size[0] / 2:.2f}, "
                         f"y {scene.table.center[1] - scene.table.size[1] / 2:.2f} to "
                         f"{scene.table.center[1] + scene.table.size[1] / 2:.2f} m)",
                         field=field)
    nearest = scene.base_radius + placed.radius
    if math.hypot(x, y) < nearest:
        raise InputError(f"({x:.3f}, {y:.3f}) is {math.hypot(x, y):.3f} m from the robot's "
                         f"base axis: it would stand in the robot (expected at least "
                         f"{nearest:.3f} m)", field=field)


def _numbers(value, count: int, field: str) -> list[float]:
    if (not isinstance(value, (list, tuple, np.ndarray)) or len(value) != count
            or not all(isinstance(v, (int, float, np.floating)) and not isinstance(v, bool)
                       and math.isfinite(v) for v in value)):
        raise InputError(f"expected a list of {count} numbers, got {value!r}", field=field)
    return [float(v) for v in value]
