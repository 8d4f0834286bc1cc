"""The Panda's own collision geometry in python-fcl: its links' convex meshes, and what it holds.

The obstacle coupling (Pastor eq. 10) and the per-tick collision check need the distance
from the *arm* to each obstacle, not only from the hand: a side grasp brings the wrist
and the forearm low over the table, and they are what hits a cup standing behind the
target.  Each link of the Panda's URDF has one convex collision mesh
(``pybullet_data/franka_panda/meshes/collision``); they are mirrored as
:class:`fcl.Convex` at the poses PyBullet reports each tick, and a held object joins
them with its FCL shape from :class:`~oacplan.world.geometry.GeometryMirror`, since it
moves with the hand and must not hit anything either.

Only the links that come near the table are mirrored (:data:`LINKS`, from the forearm
on): the shoulder and upper arm stay above the objects in every posture of the tasks.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import fcl
import numpy as np

from oacplan.world.bullet import pybullet
from oacplan.world.frames import from_pybullet, to_matrix
from oacplan.world.geometry import GeometryMirror

# PyBullet link indices: 3 panda_link4 ... 6 panda_link7, 8 the hand, 9 and 10 the fingers.
LINKS = (3, 4, 5, 6, 8, 9, 10)
_REQUEST = fcl.DistanceRequest(enable_nearest_points=True, enable_signed_distance=True)


@dataclass(frozen=True)
class Clearance:
    """The nearest pair between the arm (or what it holds) and an obstacle.

    ``distance`` is signed (m, negative when they overlap); ``on_arm`` and
    ``on_obstacle`` are the nearest points (world frame); ``part`` names the arm's part
    (``link5``, ``hand``, or the held object's name).
    """

    obstacle: str
    part: str
    distance: float
    on_arm: np.ndarray
    on_obstacle: np.ndarray


def _read_obj(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V, 3) and triangles (F, 3) of a Wavefront OBJ file (polygons fanned)."""
    vertices: list[list[float]] = []
    faces: list[list[int]] = []
    for line in path.read_text(encoding="utf-8").splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            vertices.append([float(v) for v in parts[1:4]])
        elif parts[0] == "f":
            index = [int(p.split("/")[0]) - 1 for p in parts[1:]]
            faces.extend([index[0], index[k], index[k + 1]] for k in range(1, len(index) - 1))
    return np.array(vertices), np.array(faces, dtype=int)


def _convex(vertices: np.ndarray, triangles: np.ndarray):
    flat = np.column_stack([np.full(len(triangles), 3), triangles]).ravel()
    return fcl.Convex(vertices, len(triangles), flat)


@dataclass(frozen=True)
class LinkMesh:
    """One link's collision mesh: ``vertices`` (V, 3, m) in the link's inertial frame
    (:meth:`~oacplan.world.arm.Panda.link_poses`), ``triangles`` (F, 3) indices."""

    link: int
    name: str
    vertices: np.ndarray
    triangles: np.ndarray


def link_meshes(arm) -> list[LinkMesh]:
    """The collision mesh of every link of ``arm`` that has one, the base (link -1)
    first: what a viewer draws the arm with, the meshes the clearances are measured
    to (:class:`ArmGeometry`)."""
    body, client = arm.body, arm.client
    meshes = []
    for link in range(-1, pybullet.getNumJoints(body, physicsClientId=client)):
        shapes = pybullet.getCollisionShapeData(body, link, physicsClientId=client)
        if not shapes or shapes[0][2] != pybullet.GEOM_MESH:
            continue
        shape = shapes[0]
        vertices, triangles = _read_obj(Path(shape[4].decode()))
        placed = vertices * np.asarray(shape[3]) @ to_matrix(from_pybullet(shape[6])).T \
            + np.asarray(shape[5])
        name = (pybullet.getBodyInfo(body, physicsClientId=client)[0] if link < 0 else
                pybullet.getJointInfo(body, link, physicsClientId=client)[12]).decode()
        meshes.append(LinkMesh(link, name.replace("panda_", ""), placed, triangles))
    return meshes


class ArmGeometry:
    """FCL mirror of the Panda's links near the table.

    Parameters
    ----------
    arm : Panda
        The arm (of the world, or of a kinematic twin: :mod:`oacplan.world.kinematics`).
    links : tuple of int
        PyBullet link indices to mirror.
    """

    def __init__(self, arm, links: tuple[int, ...] = LINKS):
        self.arm = arm
        self.links = tuple(links)
        body, client = arm.body, arm.client
        self.names: dict[int, str] = {}
        self.objects: dict[int, fcl.CollisionObject] = {}
        self.vertices: dict[int, np.ndarray] = {}          # (V, 3), collision frame
        self.local: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self.radius: dict[int, float] = {}
        self._middle: dict[int, np.ndarray] = {}           # the tight sphere's centre, inertial
        tight = []
        for link in self.links:
            info = pybullet.getJointInfo(body, link, physicsClientId=client)
            self.names[link] = info[12].decode().replace("panda_", "")
            shapes = pybullet.getCollisionShapeData(body, link, physicsClientId=client)
            if not shapes or shapes[0][2] != pybullet.GEOM_MESH:
                raise ValueError(f"links: link {link} has no collision mesh")
            shape = shapes[0]
            vertices, triangles = _read_obj(Path(shape[4].decode()))
            vertices = vertices * np.asarray(shape[3])
            self.objects[link] = fcl.CollisionObject(_convex(vertices, triangles))
            self.vertices[link] = vertices
            # The collision frame relative to the link's inertial frame (what
            # getLinkState reports first).
            self.local[link] = (np.asarray(shape[5]), to_matrix(from_pybullet(shape[6])))
            self.radius[link] = float(np.max(np.linalg.norm(vertices, axis=1)))
            # a sphere about the mesh's box centre: far tighter than about the frame
            middle = (vertices.min(axis=0) + vertices.max(axis=0)) / 2.0
            tight.append(float(np.max(np.linalg.norm(vertices - middle, axis=1))))
            self._middle[link] = self.local[link][0] + self.local[link][1] @ middle
        self.sizes = np.array([self.radius[k] for k in self.links])
        self.tight_sizes = np.array(tight)
        self.centres = np.zeros((len(self.links), 3))      # collision frames, world
        self.middles = np.zeros((len(self.links), 3))      # the tight spheres', world
        self._rotations = np.zeros((len(self.links), 3, 3))   # inertial frames, world
        self.parts = [(self.names[k], self.objects[k]) for k in self.links]
        self.update()

    def update(self) -> None:
        """Move every mirrored link to its pose in the simulator now.

        The links' centres (their bounding spheres) are placed at once; a link's FCL
        transform only when a distance to it is asked for (:meth:`_placed`): a tick
        measures only the links whose sphere comes near an obstacle.
        """
        states = pybullet.getLinkStates(self.arm.body, self.links,
                                        computeForwardKinematics=True,
                                        physicsClientId=self.arm.client)
        for i, (link, state) in enumerate(zip(self.links, states, strict=True)):
            rotation = to_matrix(from_pybullet(state[1]))
            self.centres[i] = np.asarray(state[0]) + rotation @ self.local[link][0]
            self.middles[i] = np.asarray(state[0]) + rotation @ self._middle[link]
            self._rotations[i] = rotation
        self._stale = set(range(len(self.links)))

    def _frame(self, i: int) -> np.ndarray:
        """Part ``i``'s collision frame's rotation in the world at the last :meth:`update`."""
        return self._rotations[i] @ self.local[self.links[i]][1]

    def _placed(self, i: int):
        """Part ``i``'s FCL object, its transform set to the last :meth:`update`."""
        if i in self._stale:
            self._stale.discard(i)
            self.parts[i][1].setTransform(fcl.Transform(self._frame(i), self.centres[i]))
        return self.parts[i][1]

    def lowest(self) -> tuple[float, str]:
        """The height (m, world z) of the mirrored links' lowest point at the last
        :meth:`update`, and that link's name: a convex mesh's lowest point is its lowest
        vertex, and no lower than its tight sphere's bottom, so only the links whose
        sphere reaches below the lowest vertex found are searched (in link order on a
        tie)."""
        best, found = float("inf"), 0
        bottoms = self.middles[:, 2] - self.tight_sizes
        for i in np.argsort(bottoms, kind="stable"):
            if bottoms[i] > best:
                break
            up = self._frame(i)[2]          # world z in the collision frame
            height = self.centres[i, 2] + float(np.min(self.vertices[self.links[i]] @ up))
            if height < best or (height == best and i < found):
                best, found = height, int(i)
        return best, self.names[self.links[found]]

    def clearances(self, mirror: GeometryMirror, obstacles, held=(), within: float = 0.25,
                   couple: float = 0.10) -> list[Clearance]:
        """The nearest arm part to each obstacle nearer than ``couple`` (m), and to the
        nearest obstacle of all if it is within ``within``, in ``obstacles``' order.

        Two lower bounds of a pair's exact distance come from bounding spheres: about
        each part's frame and the obstacle's centre, radius plus height (``within``
        selects the pairs by it), and the tight spheres (``mirror.bounds``, a mesh's box
        centre), by which pairs are measured in order and left unmeasured
        when they cannot beat what is known (a part no nearer than its obstacle's
        nearest so far; an obstacle beyond ``couple`` no nearer than the nearest
        obstacle so far). ``held`` names objects in the hand: they count as parts of
        the arm.
        """
        parts, where, size = self.parts, self.centres, self.sizes
        middle, tight = self.middles, self.tight_sizes
        if held:
            parts = parts + [(h, mirror.objects[h]) for h in held]
            at = [mirror.objects[h].getTranslation() for h in held]
            where, middle = np.vstack([where] + at), np.vstack([middle] + at)
            size = np.concatenate([size, [mirror.bodies[h].radius + mirror.bodies[h].height
                                          for h in held]])
            tight = np.concatenate([tight, [mirror.bounds[h] for h in held]])
        names = list(obstacles)
        if not names:
            return []
        targets = np.array([mirror.objects[n].getTranslation() for n in names])
        reach = np.array([mirror.bodies[n].radius + mirror.bodies[n].height for n in names])
        gaps = np.sqrt(np.sum((where[None, :, :] - targets[:, None, :]) ** 2, axis=2)) \
            - size[None, :] - reach[:, None]
        bounds = np.sqrt(np.sum((middle[None, :, :] - targets[:, None, :]) ** 2, axis=2)) \
            - tight[None, :] - np.array([mirror.bounds[n] for n in names])[:, None]
        candidates = gaps <= within
        nearest = float("inf")
        found: dict[int, Clearance] = {}
        for o in np.argsort(gaps.min(axis=1), kind="stable"):
            if gaps[o].min() > within:
                break           # the rest are beyond ``within`` too
            bound = bounds[o][candidates[o]].min()
            if bound >= couple and bound >= nearest:
                continue        # neither coupled nor the nearest
            best = self._nearest_part(mirror.objects[names[o]], names[o], parts,
                                      bounds[o], candidates[o])
            found[o] = best
            nearest = min(nearest, best.distance)
        return [found[o] for o in sorted(found)
                if found[o].distance < couple or found[o].distance == nearest]

    def _nearest_part(self, target, name: str, parts, bounds: np.ndarray,
                      candidates: np.ndarray) -> Clearance:
        """The part nearest to obstacle ``target`` among the ``candidates`` (a mask, at
        least one), measured in the order of their lower ``bounds``."""
        best = None
        for i in np.argsort(bounds, kind="stable"):
            if not candidates[i]:
                continue
            if best is not None and bounds[i] >= best.distance:
                break
            part, obj = parts[i]
            if i < len(self.links):
                obj = self._placed(i)
            out = fcl.DistanceResult()
            d = float(fcl.distance(obj, target, _REQUEST, out))
            if best is None or d < best.distance:
                best = Clearance(name, part, d, np.array(out.nearest_points[0]),
                                 np.array(out.nearest_points[1]))
        assert best is not None, "no candidate part"
        return best
