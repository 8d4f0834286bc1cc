"""A carried object's pose in the hand, as held against as taught, and the hand pose that
puts it where the taught one would be.

A movement is the hand's, taught with the object sitting in it as the teacher's grasp
left it: upright, held at its grasp point.  A grasp turned aside (by the obstacle
coupling, or closed on an object that was moved as the hand came in) leaves it turned
and shifted in the fingers; a pour from it gushes or stalls and lands beside the cup, a
place sets it down on its edge and it falls.  So the hand is moved such that the
*object* follows the taught movement.

With the object's axis ``a`` and bottom centre ``b`` in the hand frame as held and
``a₀``, ``b₀`` as taught, a hand pose ``(p, R)`` becomes ``(p', R')``: ``R`` turned by
``w θ`` about the world axis ``R (a × a₀)/|a × a₀|`` (``θ`` the angle from ``a`` to
``a₀``) and ``p' = p + w (R b₀ - R' b)``.  At ``w = 1``, ``R' a = R a₀`` and
``p' + R' b = p + R b₀``: the object's axis and bottom are the taught ones.
"""

from __future__ import annotations

import math

import numpy as np

from oacplan.world.frames import from_axis_angle, multiply, to_matrix, z_axis
from oacplan.world.grasp import from_above, grasp_point
from oacplan.world.perception import Perception


class HeldPose:
    """``name``'s pose in the hand now, against the taught one.

    Parameters
    ----------
    world : oacplan.world.World
    name : str
        The held object.
    upright : array (4,)
        A taught hand orientation ``(w, x, y, z)`` at which the object stood upright in
        it (a pour's first sample, a place's last).
    """

    def __init__(self, world, name: str, upright):
        tcp, hand = world.arm.tcp_pose()
        to_hand = to_matrix(hand).T
        pose = Perception(world).true_pose(name)        # the bottom centre, as felt
        self.taught_axis = to_matrix(upright).T @ np.array([0.0, 0.0, 1.0])
        # taught held from above if the hand pointed down when the object was upright
        lift = grasp_point(world.bodies[name], np.zeros(3),
                           from_above=from_above(z_axis(upright)))
        self.taught_bottom = -lift[2] * self.taught_axis
        held = to_hand @ z_axis(pose.orientation)
        self.held_bottom = to_hand @ (pose.position - tcp)
        normal = np.cross(held, self.taught_axis)
        size = float(np.linalg.norm(normal))
        self.turn_axis = normal / size if size > 1e-9 else np.array([1.0, 0.0, 0.0])
        self.turn = math.atan2(size, float(held @ self.taught_axis))   # rad, held to taught

    def hand(self, position, quaternion, weight: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
        """The hand pose ``(p', R')`` for the taught ``(p, R)``, a fraction ``weight`` of
        the way (module docstring)."""
        q = np.asarray(quaternion, dtype=float)
        rotation = to_matrix(q)
        turned = multiply(from_axis_angle(rotation @ self.turn_axis, weight * self.turn), q)
        shift = weight * (rotation @ self.taught_bottom - to_matrix(turned) @ self.held_bottom)
        return np.asarray(position, dtype=float) + shift, turned
