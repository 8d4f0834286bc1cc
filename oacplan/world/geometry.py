"""A python-fcl mirror of the objects' geometry: distances, nearest points, collisions.

The obstacle coupling term (Pastor eq. 10) needs the distance from the hand to each
obstacle and the direction to it; FCL answers that exactly for the primitive shapes the
objects are built from.  Containers are mirrored by their outer cylinder -- the convex
hull of the walls, which is what the hand must stay clear of.  Poses come from a
:class:`~oacplan.world.perception.Perception`, so a noisy perception gives a noisy
mirror, as on a robot.

FCL's shapes are centred on their own frame (cylinder axis along z), so a shape of
height ``h`` sits at ``h / 2`` along the object's z above the object frame (its bottom).
"""

from __future__ import annotations

from dataclasses import dataclass

import fcl
import numpy as np

from oacplan.world.assets import Body
from oacplan.world.frames import to_matrix
from oacplan.world.perception import Perception, Pose

_REQUEST = fcl.DistanceRequest(enable_nearest_points=True, enable_signed_distance=True)


@dataclass(frozen=True)
class Distance:
    """Signed distance (m, negative when overlapping) and the nearest points (world frame)."""

    distance: float
    on_first: np.ndarray
    on_second: np.ndarray


def shape_of(body: Body):
    """The FCL shape of a built body."""
    if body.shape in ("container", "cylinder"):
        return fcl.Cylinder(body.size[0] / 2.0, body.size[1])
    if body.shape == "sphere":
        return fcl.Sphere(body.size[0] / 2.0)
    return fcl.Box(*body.size)


def bounding_radius(body: Body) -> float:
    """Radius (m) of the smallest sphere about the centre of :func:`shape_of` that holds
    the shape: a distance between such spheres bounds the shapes' from below."""
    if body.shape == "sphere":
        return body.size[0] / 2.0
    if body.shape in ("container", "cylinder"):
        return float(np.hypot(body.size[0] / 2.0, body.size[1] / 2.0))
    return float(np.linalg.norm(body.size)) / 2.0


class GeometryMirror:
    """FCL collision objects for every object of a world, at perceived poses.

    Parameters
    ----------
    perception : Perception
        Where the poses come from; :meth:`update` reads them again.
    """

    def __init__(self, perception: Perception):
        self.perception = perception
        self.bodies = perception.world.bodies
        self.objects = {name: fcl.CollisionObject(shape_of(b)) for name, b in self.bodies.items()}
        self.bounds = {name: bounding_radius(b) for name, b in self.bodies.items()}
        self._set: dict[str, tuple[float, ...]] = {}
        self.update()

    def update(self) -> None:
        """Move every mirrored object to its perceived pose."""
        for name, pose in self.perception.poses().items():
            self.set_pose(name, pose)

    def set_pose(self, name: str, pose: Pose) -> None:
        """Put object ``name`` at ``pose`` (its bottom-centre frame)."""
        # An object at rest (PyBullet puts resting bodies to sleep) keeps its transform.
        key = (*pose.position.tolist(), *pose.orientation.tolist())
        if self._set.get(name) == key:
            return
        self._set[name] = key
        rotation = to_matrix(pose.orientation)
        centre = pose.position + rotation[:, 2] * (self.bodies[name].height / 2.0)
        self.objects[name].setTransform(fcl.Transform(rotation, centre))

    @staticmethod
    def _distance(a, b) -> Distance:
        result = fcl.DistanceResult()
        d = fcl.distance(a, b, _REQUEST, result)
        return Distance(float(d), np.array(result.nearest_points[0]),
                        np.array(result.nearest_points[1]))

    def to_point(self, name: str, point, radius: float = 0.0) -> Distance:
        """Distance from object ``name`` to a sphere of ``radius`` (0: a point) at ``point``.

        ``on_first`` is the nearest point on the object.
        """
        probe = fcl.CollisionObject(fcl.Sphere(max(radius, 1e-6)),
                                    fcl.Transform(np.asarray(point, dtype=float)))
        return self._distance(self.objects[name], probe)

    def between(self, a: str, b: str) -> Distance:
        """Distance between objects ``a`` and ``b``."""
        return self._distance(self.objects[a], self.objects[b])

    def collide(self, a: str, b: str) -> bool:
        """Whether objects ``a`` and ``b`` overlap."""
        result = fcl.CollisionResult()
        return bool(fcl.collide(self.objects[a], self.objects[b], fcl.CollisionRequest(), result))

    def nearest(self, point, exclude=(), radius: float = 0.0) -> tuple[str, Distance] | None:
        """The object nearest to ``point`` (skipping names in ``exclude``), or None."""
        best = None
        for name in self.objects:
            if name in exclude:
                continue
            d = self.to_point(name, point, radius)
            if best is None or d.distance < best[1].distance:
                best = (name, d)
        return best
