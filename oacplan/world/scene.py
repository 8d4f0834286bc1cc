"""A PyBullet world from a scene layout and object specs.

The layout (``sim/scenes/*.yaml``) gives the table and the named locations; the specs
(from a task file) give the objects.  Everything is checked before the simulator starts:
a missing asset, an object off the table or outside the arm's workspace, an object meant
to be grasped that is wider than the gripper opens, water that does not fit its
container -- each is an :class:`~oacplan.errors.InputError`.

The world is deterministic: DIRECT mode by default (``gui=True`` to watch), a fixed
time step, the same build order and solver settings every time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from oacplan.world.bullet import pybullet
import yaml

from oacplan.errors import InputError
from oacplan.world.arm import MAX_OPENING, Panda
from oacplan.world.assets import Body, build_body, build_particles, build_table
from oacplan.world.control import TaskSpaceController
from oacplan.world.objects import OBJECTS_DIR, SIM_DIR, SIZES, Kind, ObjectSpec, load_kind
from oacplan.world.particles import fill_positions

DEFAULT_SCENE = SIM_DIR / "scenes" / "table.yaml"
# Horizontal distance from the robot's base axis (m) at which it can grasp on the table:
# nearer it collides with itself, farther the hand cannot get down to the table.
WORKSPACE = (0.25, 0.75)
GRIP_CLEARANCE = 0.005   # m the open fingers need beyond the object's width


@dataclass(frozen=True)
class Location:
    """A named spot on the table: centre (x, y, z) and how far "at" it extends."""

    name: str
    position: np.ndarray
    radius: float


@dataclass(frozen=True)
class Layout:
    """A scene layout: the table box, the named locations and where the object kinds are."""

    table_size: tuple[float, float, float]
    table_center: tuple[float, float]
    locations: dict[str, Location]
    file: str = ""
    objects_dir: Path = OBJECTS_DIR


def load_layout(path=DEFAULT_SCENE) -> Layout:
    """Read a scene YAML (see ``sim/scenes/table.yaml``).

    The object kinds (``KIND.yaml``) are looked up in the scene's ``objects`` folder,
    relative to the scene file like every path in a file (default ``../objects``), so
    an installed oacplan finds the assets of the checkout or project that holds the task.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"scene file {path} does not exist", field="scene")
    with open(path, encoding="utf-8") as handle:
        data = yaml.safe_load(handle)
    where = dict(file=str(path))
    if not isinstance(data, dict) or not isinstance(data.get("table"), dict):
        raise InputError("expected a mapping with 'table' and 'locations'", **where)
    table = data["table"]
    size = _vector(table.get("size"), 3, "table.size", where)
    center = _vector(table.get("center"), 2, "table.center", where)
    spots = data.get("locations", {})
    if not isinstance(spots, dict):
        raise InputError("expected a mapping name -> {position, radius}", field="locations",
                         **where)
    locations = {}
    for name, spot in spots.items():
        field = f"locations.{name}"
        if not isinstance(spot, dict):
            raise InputError("expected {position: [x, y, z], radius: r}", field=field, **where)
        position = np.array(_vector(spot.get("position"), 3, field + ".position", where))
        radius = _vector([spot.get("radius")], 1, field + ".radius", where)[0]
        locations[str(name)] = Location(str(name), position, radius)
    objects = data.get("objects", "../objects")
    if not isinstance(objects, str):
        raise InputError(f"expected a folder path, got {objects!r}", field="objects", **where)
    return Layout(tuple(size), tuple(center), locations, str(path),
                  (path.parent / objects).resolve())


def _vector(value, count: int, field: str, where: dict) -> list[float]:
    if (not isinstance(value, (list, tuple)) or len(value) != count
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                       and math.isfinite(v) for v in value)):
        raise InputError(f"expected a list of {count} numbers, got {value!r}", field=field,
                         **where)
    return [float(v) for v in value]


@dataclass(frozen=True)
class Placed:
    """A spec checked against its kind and the layout, ready to build."""

    spec: ObjectSpec
    kind: Kind
    xy: tuple[float, float]
    z: float                  # height of the surface it stands on
    size: tuple[float, ...]
    colour: tuple[float, ...]
    mass: float
    particles: int


def grip_width(shape: str, size) -> float:
    """Width (m) the fingers close across in a side grasp."""
    return min(size[:2]) if shape == "box" else size[0]


def top_of(placed: Placed) -> float:
    """Height of a placed object's top face above the table."""
    return placed.z + placed.size[0 if placed.kind.shape == "sphere" else -1]


def place(spec: ObjectSpec, layout: Layout, objects_dir: Path | None = None,
          below: dict[str, Placed] | None = None) -> Placed:
    """Check one spec against its asset and the layout; :class:`InputError` if it is bad.

    ``below`` holds the objects placed so far: a spec whose position names one of them
    stands on top of it (a cup on a coaster).
    """
    below = below or {}
    objects_dir = objects_dir or layout.objects_dir
    field = f"objects.{spec.name}"
    if not isinstance(spec.name, str) or not spec.name:
        raise InputError(f"expected a non-empty object name, got {spec.name!r}", field="objects")
    try:
        kind = load_kind(spec.kind, objects_dir)
    except InputError as error:
        error.field = f"{field}.kind" if error.field == "kind" else error.field
        raise InputError(error.message, file=error.file, field=error.field) from None
    z = 0.0
    if isinstance(spec.position, str) and spec.position in below:
        support = below[spec.position]
        xy, z = support.xy, top_of(support)
    elif isinstance(spec.position, str):
        if spec.position not in layout.locations:
            raise InputError(f"unknown location {spec.position!r} (expected one of "
                             f"{', '.join(layout.locations)}, or an object listed before "
                             f"it)", field=f"{field}.position",
                             file=layout.file)
        xy = tuple(layout.locations[spec.position].position[:2])
    else:
        xy = tuple(_vector(spec.position, 2, f"{field}.position", {}))
    size = kind.size if spec.size is None else tuple(
        _vector(spec.size, len(SIZES[kind.shape]), f"{field}.size", {}))
    if min(size) <= 0.0:
        raise InputError(f"expected positive sizes, got {list(size)}", field=f"{field}.size")
    colour = kind.colour if spec.colour is None else tuple(
        _vector(spec.colour, 4, f"{field}.colour", {}))
    mass = kind.mass if spec.mass is None else _vector([spec.mass], 1, f"{field}.mass", {})[0]
    if mass < 0.0:
        raise InputError(f"expected a mass >= 0 (kg), got {mass}", field=f"{field}.mass")
    particles = kind.particles if spec.particles is None else spec.particles
    if (not isinstance(particles, int) or isinstance(particles, bool) or particles < 0
            or (particles and kind.shape != "container")):
        raise InputError(f"expected a whole number >= 0 of particles in a container, got "
                         f"{particles!r}", field=f"{field}.particles")
    half_x, half_y = layout.table_size[0] / 2.0, layout.table_size[1] / 2.0
    cx, cy = layout.table_center
    if abs(xy[0] - cx) > half_x or abs(xy[1] - cy) > half_y:
        raise InputError(f"position ({xy[0]:.3f}, {xy[1]:.3f}) is off the table", field=f"{field}.position")
    reach = math.hypot(xy[0], xy[1])
    if not WORKSPACE[0] <= reach <= WORKSPACE[1]:
        raise InputError(f"position ({xy[0]:.3f}, {xy[1]:.3f}) is {reach:.3f} m from the "
                         f"robot's base, outside the arm's workspace (expected "
                         f"{WORKSPACE[0]}-{WORKSPACE[1]} m)", field=f"{field}.position")
    if kind.graspable and grip_width(kind.shape, size) > MAX_OPENING - GRIP_CLEARANCE:
        raise InputError(f"{grip_width(kind.shape, size):.3f} m wide: does not fit the gripper "
                         f"(at most {MAX_OPENING - GRIP_CLEARANCE:.3f} m)", field=f"{field}.size")
    if particles:
        water = load_kind("water", objects_dir)
        fill_positions(spec.name, size, kind.wall, kind.bottom, particles, water.size[0], xy,
                       0.0)
    return Placed(spec, kind, xy, z, tuple(size), colour, mass, particles)


def check_objects(objects: list[ObjectSpec], scene=DEFAULT_SCENE,
                  objects_dir: Path | None = None) -> tuple[Layout, list[Placed]]:
    """The layout and every object checked against its kind and the layout, as the world
    would build them, without starting the simulator (:class:`InputError` if one is bad)."""
    layout = load_layout(scene)
    names = [o.name for o in objects]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise InputError(f"object names must be unique: {', '.join(duplicates)}",
                         field="objects")
    ready: dict[str, Placed] = {}
    for spec in objects:
        ready[spec.name] = place(spec, layout, objects_dir or layout.objects_dir, ready)
    return layout, list(ready.values())


class World:
    """The simulated workbench: table, Panda, objects, water; one physics step per tick.

    Parameters
    ----------
    objects : list of ObjectSpec
    scene : path
        Scene layout YAML.
    gui : bool
        Open PyBullet's window instead of running headless.
    dt : float
        Time step (s); control runs once per step.
    solver_iterations : int
        PyBullet's constraint solver iterations (the particles' cost scales with it).

    Attributes
    ----------
    client, arm, controller, layout
    bodies : dict name -> Body
    water : dict container name -> list of particle body ids
    time : float
        Simulated seconds since the start.
    """

    def __init__(self, objects: list[ObjectSpec] = (), scene=DEFAULT_SCENE, gui: bool = False,
                 dt: float = 1.0 / 240.0, solver_iterations: int = 20,
                 objects_dir: Path | None = None):
        self.layout, placed = check_objects(objects, scene, objects_dir)
        objects_dir = objects_dir or self.layout.objects_dir
        water = load_kind("water", objects_dir) if any(p.particles for p in placed) else None
        # Everything is checked: only now start the simulator.
        self.client = pybullet.connect(pybullet.GUI if gui else pybullet.DIRECT)
        self.dt = float(dt)
        self.time = 0.0
        pybullet.setGravity(0, 0, -9.81, physicsClientId=self.client)
        pybullet.setPhysicsEngineParameter(fixedTimeStep=self.dt,
                                           numSolverIterations=solver_iterations,
                                           deterministicOverlappingPairs=1,
                                           physicsClientId=self.client)
        self.table = build_table(self.client, self.layout.table_size, self.layout.table_center)
        self.arm = Panda(self.client)
        self.controller = TaskSpaceController(self.arm, self.dt)
        self.bodies: dict[str, Body] = {}
        self.water: dict[str, list[int]] = {}
        for p in placed:
            body = build_body(self.client, p.spec.name, p.kind, p.size, p.colour, p.mass, p.xy,
                              float(p.spec.yaw), p.z)
            self.bodies[p.spec.name] = body
            if p.particles:
                points = fill_positions(p.spec.name, p.size, p.kind.wall, p.kind.bottom,
                                        p.particles, water.size[0], p.xy,
                                        float(p.spec.yaw)) + [0, 0, p.z]
                self.water[p.spec.name] = build_particles(self.client, water, points)
        self.settle()

    def settle(self, seconds: float = 0.25) -> None:
        """Let objects and water come to rest while the arm holds its posture."""
        home_q = self.arm.joint_state()[0]
        for _ in range(int(round(seconds / self.dt))):
            self.arm.command(home_q, np.zeros(7), self.arm.opening())
            self.step()
        self.controller.reset()

    def step(self, n: int = 1) -> None:
        """Advance the physics ``n`` fixed steps."""
        for _ in range(n):
            pybullet.stepSimulation(physicsClientId=self.client)
        self.time += n * self.dt

    @property
    def particles(self) -> list[int]:
        """All water particle ids, in build order."""
        return [i for ids in self.water.values() for i in ids]

    def close(self) -> None:
        """Disconnect the simulator (idempotent)."""
        if self.client is not None and pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)
        self.client = None

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
