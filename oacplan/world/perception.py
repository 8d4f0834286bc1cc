"""Perception: object poses read back from the simulator, optionally with seeded noise.

After the start nothing reads the task file's poses again: the executor asks this module
where things are, as a robot would ask its cameras.  An object's pose is its frame --
the centre of its bottom face, ``com_height`` below the body's base (inertial) frame
along the body's own z axis -- and its orientation ``(w, x, y, z)``.

Noise (for robustness tests): each reading adds ``N(0, sigma_p^2)`` to every position
component and turns the orientation by a rotation vector drawn from ``N(0, sigma_a^2)``
per component, from a generator seeded once, so the same seed gives the same readings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from oacplan.world.frames import from_axis_angle, multiply


@dataclass(frozen=True)
class Pose:
    """Where an object is: its frame's position (3,) and orientation ``(w, x, y, z)``."""

    position: np.ndarray
    orientation: np.ndarray


class Perception:
    """Reads object poses from a :class:`~oacplan.world.scene.World`.

    Parameters
    ----------
    world : World
    position_noise : float
        Standard deviation (m) of the position noise; 0 for exact readings.
    angle_noise : float
        Standard deviation (rad) of the orientation noise per axis.
    seed : int, optional
        Seed of the noise generator (required when there is noise).
    """

    def __init__(self, world, position_noise: float = 0.0, angle_noise: float = 0.0,
                 seed: int | None = None):
        if position_noise < 0.0 or angle_noise < 0.0:
            raise ValueError("position_noise, angle_noise: expected >= 0")
        if (position_noise or angle_noise) and seed is None:
            raise ValueError("seed: noise needs an explicit seed")
        self.world = world
        self.position_noise = float(position_noise)
        self.angle_noise = float(angle_noise)
        self.rng = np.random.default_rng(seed)

    def true_pose(self, name: str) -> Pose:
        """The exact pose of object ``name`` in the simulator."""
        return self.world.pose(name)

    def pose(self, name: str) -> Pose:
        """The perceived pose of object ``name`` (exact when there is no noise)."""
        pose = self.true_pose(name)
        if not (self.position_noise or self.angle_noise):
            return pose
        position = pose.position + self.rng.normal(0.0, self.position_noise, 3)
        turn = self.rng.normal(0.0, self.angle_noise, 3)
        angle = float(np.linalg.norm(turn))
        q = pose.orientation if angle == 0.0 else multiply(from_axis_angle(turn, angle),
                                                           pose.orientation)
        return Pose(position, q)

    def poses(self) -> dict[str, Pose]:
        """Perceived poses of every object, in build order."""
        return {name: self.pose(name) for name in self.world.bodies}


class Supposing:
    """A perception with some objects supposed elsewhere than they are (where a chain
    is predicted to leave them): what the robot will see then, for a look-ahead."""

    def __init__(self, perception: Perception, supposed: dict[str, Pose]):
        self.perception, self.supposed = perception, supposed
        self.world = perception.world

    def pose(self, name: str) -> Pose:
        """The supposed pose of ``name``, or its perceived one."""
        return self.supposed.get(name) or self.perception.pose(name)
