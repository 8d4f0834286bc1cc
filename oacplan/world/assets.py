"""Build PyBullet bodies from kinds: compound containers, discs, balls, boxes, the table.

A container (cup, bottle) is an open cylinder approximated by ``n`` flat wall segments
round a disc bottom, all convex pieces of one compound body: PyBullet would collide a
moving concave mesh as its convex hull, and the water could not get in or out.  Each
segment of a ring of outer radius ``R`` and wall ``t`` is a box ``t`` thick, centred at
radius ``R - t/2`` and ``2 R tan(pi / n)`` wide so neighbours overlap at the outer edge
and leave no gap for a particle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from oacplan.oac.kinds import Kind
from oacplan.world.bullet import pybullet
from oacplan.world.frames import from_axis_angle, to_pybullet

LIFT = 0.0005      # m between a container's wall segments and its bottom face


@dataclass(frozen=True)
class Body:
    """A built object: its PyBullet id and the geometry the rest of the package reads.

    ``com_height`` is the height of the body's base (inertial) frame above the object
    frame (the bottom centre): PyBullet reports the base frame, the package the object.
    ``size`` is the kind's size with the spec's override applied, ``colour`` its RGBA
    (0 to 1) as drawn.
    """

    name: str
    kind: str
    shape: str
    size: tuple[float, ...]
    id: int
    com_height: float
    wall: float = 0.0
    segments: int = 0
    colour: tuple[float, ...] = (0.6, 0.6, 0.6, 1.0)

    @property
    def height(self) -> float:
        """Top of the object above its bottom (m)."""
        return self.size[-1] if self.shape != "sphere" else self.size[0]

    @property
    def radius(self) -> float:
        """Outer radius (m) of round shapes; half the larger side of a box."""
        return self.size[0] / 2.0 if self.shape != "box" else max(self.size[:2]) / 2.0


def _container_pieces(diameter: float, height: float, wall: float, bottom: float,
                      segments: int):
    """(shape kwargs, position, orientation xyzw) for the bottom and each wall segment."""
    radius = diameter / 2.0
    width = 2.0 * radius * math.tan(math.pi / segments)
    pieces: list[tuple[dict, list[float], list[float]]] = [
        (dict(shapeType=pybullet.GEOM_CYLINDER, radius=radius, length=bottom),
         [0.0, 0.0, bottom / 2.0], [0, 0, 0, 1])]
    # The walls end LIFT above the bottom face: standing flat, only the disc touches the
    # table (half the contacts, half the physics' cost); tilted by more than a degree the
    # walls' edges touch too and keep a cylinder-on-cylinder contact from rocking over.
    for k in range(segments):
        angle = 2.0 * math.pi * k / segments
        r = radius - wall / 2.0
        pieces.append((dict(shapeType=pybullet.GEOM_BOX,
                            halfExtents=[wall / 2.0, width / 2.0, (height - LIFT) / 2.0]),
                       [r * math.cos(angle), r * math.sin(angle), (height + LIFT) / 2.0],
                       to_pybullet(from_axis_angle([0, 0, 1], angle))))
    return pieces


def build_body(client: int, name: str, kind: Kind, size, colour, mass: float,
               xy, yaw: float, z: float = 0.0) -> Body:
    """Create the body standing at ``xy`` on a surface at height ``z`` with ``yaw``."""
    shape = kind.shape
    if shape == "container":
        diameter, height = size
        com = 0.35 * height          # low centre of mass: a cup stands stably
        pieces = _container_pieces(diameter, height, kind.wall, kind.bottom, kind.segments)
        shifted = [[p[0], p[1], p[2] - com] for _, p, _ in pieces]
        orientations = [o for _, _, o in pieces]
        shapes = dict(shapeTypes=[a["shapeType"] for a, _, _ in pieces],
                      radii=[a.get("radius", 0.0) for a, _, _ in pieces],
                      lengths=[a.get("length", 0.0) for a, _, _ in pieces],
                      halfExtents=[a.get("halfExtents", [0, 0, 0]) for a, _, _ in pieces],
                      physicsClientId=client)
        collision = pybullet.createCollisionShapeArray(
            collisionFramePositions=shifted, collisionFrameOrientations=orientations, **shapes)
        visual = pybullet.createVisualShapeArray(
            visualFramePositions=shifted, visualFrameOrientations=orientations,
            rgbaColors=[list(colour)] * len(pieces), **shapes)
    else:
        if shape == "cylinder":
            args = dict(shapeType=pybullet.GEOM_CYLINDER, radius=size[0] / 2.0)
            com = size[1] / 2.0
            collision = pybullet.createCollisionShape(height=size[1], **args,
                                                      physicsClientId=client)
            visual = pybullet.createVisualShape(length=size[1], **args, rgbaColor=list(colour),
                                                physicsClientId=client)
        elif shape == "sphere":
            com = size[0] / 2.0
            collision = pybullet.createCollisionShape(pybullet.GEOM_SPHERE, radius=com,
                                                      physicsClientId=client)
            visual = pybullet.createVisualShape(pybullet.GEOM_SPHERE, radius=com,
                                                rgbaColor=list(colour), physicsClientId=client)
        else:
            half = [s / 2.0 for s in size]
            com = half[2]
            collision = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half,
                                                      physicsClientId=client)
            visual = pybullet.createVisualShape(pybullet.GEOM_BOX, halfExtents=half,
                                                rgbaColor=list(colour), physicsClientId=client)
    body = pybullet.createMultiBody(
        baseMass=mass, baseCollisionShapeIndex=collision, baseVisualShapeIndex=visual,
        basePosition=[float(xy[0]), float(xy[1]), z + com],
        baseOrientation=to_pybullet(from_axis_angle([0, 0, 1], yaw)), physicsClientId=client)
    pybullet.changeDynamics(body, -1, lateralFriction=kind.friction, spinningFriction=0.001,
                            rollingFriction=0.0001 if shape == "sphere" else 0.0,
                            physicsClientId=client)
    return Body(name, kind.name, shape, tuple(size), body, com, kind.wall,
                kind.segments if shape == "container" else 0, tuple(colour))


def build_table(client: int, size, center) -> int:
    """A fixed box whose top face is the plane z = 0."""
    half = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0]
    collision = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half,
                                              physicsClientId=client)
    visual = pybullet.createVisualShape(pybullet.GEOM_BOX, halfExtents=half,
                                        rgbaColor=[0.6, 0.45, 0.3, 1.0], physicsClientId=client)
    table = pybullet.createMultiBody(0.0, collision, visual, [center[0], center[1], -half[2]],
                                     physicsClientId=client)
    pybullet.changeDynamics(table, -1, lateralFriction=0.8, physicsClientId=client)
    return table


def build_particles(client: int, kind: Kind, positions: np.ndarray) -> list[int]:
    """Water spheres at ``positions`` (n, 3), sharing one collision and visual shape."""
    radius = kind.size[0] / 2.0
    collision = pybullet.createCollisionShape(pybullet.GEOM_SPHERE, radius=radius,
                                              physicsClientId=client)
    visual = pybullet.createVisualShape(pybullet.GEOM_SPHERE, radius=radius,
                                        rgbaColor=list(kind.colour), physicsClientId=client)
    ids = []
    for p in positions:
        body = pybullet.createMultiBody(kind.mass, collision, visual, [float(v) for v in p],
                                        physicsClientId=client)
        pybullet.changeDynamics(body, -1, lateralFriction=kind.friction, rollingFriction=0.0,
                                spinningFriction=0.0, physicsClientId=client)
        ids.append(body)
    return ids
