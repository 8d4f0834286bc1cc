"""A PyBullet world from a scene layout and object specs.

The layout (``sim/scenes/*.yaml``) gives the table and the named locations; the specs
(from a task file) give the objects.  Everything is checked before the simulator starts
(:mod:`oacplan.world.placement`): a missing asset, an object off the table or in the
robot's base, objects inside each other, an object meant to be grasped that is wider
than the gripper opens, water that does not fit its container -- each is an
:class:`~oacplan.errors.InputError`.

The world is deterministic: DIRECT mode by default (``gui=True`` to watch), a fixed
time step, the same build order and solver settings every time.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from oacplan.oac.kinds import read_kind
from oacplan.oac.scene import Scene, read_scene
from oacplan.world.arm import FINGER_JOINTS, TCP_LINK, Panda
from oacplan.world.assets import Body, build_body, build_particles, build_table
from oacplan.world.bullet import pybullet
from oacplan.world.control import TaskSpaceController
from oacplan.world.filling import fill_positions
from oacplan.world.frames import from_pybullet, to_matrix, to_pybullet, z_axis
from oacplan.world.objects import SIM_DIR, ObjectSpec
from oacplan.world.particles import RESTING, count_inside, inside, positions
from oacplan.world.perception import Pose
from oacplan.world.placement import check_objects

DEFAULT_SCENE = SIM_DIR / "scenes" / "table.yaml"


@dataclass(frozen=True)
class Location:
    """A named spot on the table: centre (x, y, z) and how far "at" it extends."""

    name: str
    position: np.ndarray
    radius: float


@dataclass
class Layout:
    """The world's view of its scene: the table, the named locations (stand-in places
    are added during a run, :mod:`oacplan.execution.places`) and the scene as read."""

    scene: Scene
    locations: dict[str, Location]

    @property
    def table_size(self) -> tuple[float, float, float]:
        return self.scene.table.size

    @property
    def table_center(self) -> tuple[float, float]:
        return self.scene.table.center

    @property
    def file(self) -> str:
        return str(self.scene.file)

    @property
    def objects_dir(self) -> Path:
        return self.scene.objects_dir


def load_layout(path=DEFAULT_SCENE) -> Layout:
    """Read a scene file (:func:`oacplan.oac.scene.read_scene`, the one reader of the
    format; see ``sim/scenes/table.yaml``), or take a scene read already (a task's, with
    the places of its objects).  The object kinds (``KIND.yaml``) are in the
    scene's ``objects`` folder, relative to the scene file like every path in a file, so
    an installed oacplan finds the assets of the checkout or project that holds the task.
    """
    scene = path if isinstance(path, Scene) else read_scene(Path(path))
    return Layout(scene, {name: Location(name, np.array(loc.position, dtype=float), loc.radius)
                          for name, loc in scene.locations.items()})


class World:
    """The simulated workbench: table, Panda, objects, water; one physics step per tick.

    Parameters
    ----------
    objects : list of ObjectSpec
    scene : path or Scene
        Scene layout YAML, or a scene read already (:attr:`oacplan.oac.Task.scene`).
    gui : bool
        Open PyBullet's window instead of running headless.
    dt : float
        Time step (s); control runs once per step.
    solver_iterations : int
        PyBullet's constraint solver iterations (the particles' cost scales with it).
    objects_dir : path, optional
        Where the object kinds are, if not where the scene says.
    visuals : bool
        Load the arm's visual meshes (a camera looks at it); the GUI always does.

    Attributes
    ----------
    client, arm, controller, layout
    bodies : dict name -> Body
    water : dict container name -> list of particle body ids
    time : float
        Simulated seconds since the start.
    """

    def __init__(self, objects: Sequence[ObjectSpec] = (), scene=DEFAULT_SCENE,
                 gui: bool = False,
                 dt: float = 1.0 / 240.0, solver_iterations: int = 20,
                 objects_dir: Path | None = None, visuals: bool = True):
        self.layout = load_layout(scene)
        if objects_dir is not None:         # kinds from elsewhere than the scene says
            self.layout.scene = replace(self.layout.scene, objects_dir=Path(objects_dir))
        placed = check_objects(list(objects), self.layout.scene)
        water = read_kind("water", self.layout.objects_dir) if any(p.particles for p in placed) \
            else None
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
        self.arm = Panda(self.client, visuals=visuals or gui)
        self.controller = TaskSpaceController(self.arm, self.dt)
        self.bodies: dict[str, Body] = {}
        self.water: dict[str, list[int]] = {}
        for p in placed:
            body = build_body(self.client, p.spec.name, p.kind, p.size, p.colour, p.mass, p.xy,
                              float(p.spec.yaw), p.z)
            self.bodies[p.spec.name] = body
            if p.particles:
                assert water is not None, "read when some object holds particles"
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

    # -- what execution asks of the world (no simulator calls outside oacplan.world) --

    def pose(self, name: str) -> Pose:
        """Object ``name``'s exact pose: the frame at its bottom centre, ``(w, x, y, z)``."""
        body = self.bodies[name]
        position, orientation = pybullet.getBasePositionAndOrientation(
            body.id, physicsClientId=self.client)
        q = from_pybullet(orientation)
        return Pose(np.asarray(position) - z_axis(q) * body.com_height, q)

    def move_object(self, name: str, base_position, orientation, velocity=(0.0, 0.0, 0.0),
                    water: bool = False) -> None:
        """Put object ``name``'s base (inertial) frame at ``base_position`` with
        ``orientation`` and linear ``velocity``, as a hand outside the simulation would
        (no angular velocity); with ``water`` the particles inside it go along, turned
        and shifted with it and at rest."""
        body = self.bodies[name]
        position = np.asarray(base_position, dtype=float)
        if water:
            old_position, old_orientation = pybullet.getBasePositionAndOrientation(
                body.id, physicsClientId=self.client)
            carried = [p for p, yes in zip(self.particles, self.inside(
                name, self.particle_positions()), strict=True) if yes]
        pybullet.resetBasePositionAndOrientation(body.id, position.tolist(),
                                                 to_pybullet(orientation),
                                                 physicsClientId=self.client)
        pybullet.resetBaseVelocity(body.id, list(velocity), [0.0, 0.0, 0.0],
                                   physicsClientId=self.client)
        if not water:
            return
        turn = to_matrix(orientation) @ to_matrix(from_pybullet(old_orientation)).T
        for particle in carried:
            p, _ = pybullet.getBasePositionAndOrientation(particle, physicsClientId=self.client)
            moved = position + turn @ (np.asarray(p) - np.asarray(old_position))
            pybullet.resetBasePositionAndOrientation(particle, moved.tolist(), [0, 0, 0, 1],
                                                     physicsClientId=self.client)
            pybullet.resetBaseVelocity(particle, [0, 0, 0], [0, 0, 0],
                                       physicsClientId=self.client)

    def push_hand(self, force) -> None:
        """Apply ``force`` (N, world frame) at the TCP for this physics step."""
        pybullet.applyExternalForce(self.arm.body, TCP_LINK, list(force),
                                    self.arm.tcp_pose()[0].tolist(), pybullet.WORLD_FRAME,
                                    physicsClientId=self.client)

    def arm_within(self, name: str, distance: float) -> bool:
        """Whether any part of the arm is within ``distance`` (m) of object ``name``."""
        return bool(pybullet.getClosestPoints(self.arm.body, self.bodies[name].id, distance,
                                              physicsClientId=self.client))

    def touching(self, a: str, b: str) -> bool:
        """Whether objects ``a`` and ``b`` are in contact."""
        return bool(pybullet.getContactPoints(bodyA=self.bodies[a].id,
                                              bodyB=self.bodies[b].id,
                                              physicsClientId=self.client))

    def fingers_touching(self, name: str) -> tuple[bool, ...]:
        """Whether each finger touches object ``name``."""
        return tuple(bool(pybullet.getContactPoints(bodyA=self.arm.body,
                                                    bodyB=self.bodies[name].id,
                                                    linkIndexA=finger,
                                                    physicsClientId=self.client))
                     for finger in FINGER_JOINTS)

    def particle_positions(self) -> np.ndarray:
        """Every water particle's centre (n, 3), in build order."""
        return positions(self.client, self.particles)

    def inside(self, container: str, points) -> np.ndarray:
        """Which of ``points`` (n, 3) lie inside ``container`` (n,) bool."""
        return inside(self.client, self.bodies[container], points)

    def count_inside(self, container: str, resting: bool = True) -> int:
        """Particles inside ``container`` (with ``resting``, only those at rest in it)."""
        return count_inside(self.client, self.bodies[container], self.particles,
                            RESTING if resting else None)

    def render(self, size: tuple[int, int], eye, target, fov: float = 45.0) -> np.ndarray:
        """An RGB image (height, width, 3) from a camera at ``eye`` looking at ``target``
        (z up), drawn by PyBullet's software renderer (no window needed)."""
        view = pybullet.computeViewMatrix(list(eye), list(target), [0, 0, 1])
        projection = pybullet.computeProjectionMatrixFOV(fov, size[0] / size[1], 0.05, 5.0)
        _, _, rgba, _, _ = pybullet.getCameraImage(
            size[0], size[1], view, projection, renderer=pybullet.ER_TINY_RENDERER,
            physicsClientId=self.client)
        return np.reshape(np.asarray(rgba, dtype=np.uint8), (size[1], size[0], 4))[:, :, :3]

    def close(self) -> None:
        """Disconnect the simulator (idempotent)."""
        if self.client is not None and pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)
        self.client = None

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
