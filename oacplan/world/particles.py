"""Water as particles, counted where they rest.

The spheres are stacked inside their container when the world is built
(:func:`oacplan.world.filling.fill_positions`); tilting the container pours them out
over its rim.  A particle is inside a container when its centre lies within the inner
cylinder, between the bottom and the rim, in the container's own frame (so it works for
a tilted bottle too).
"""

from __future__ import annotations

import numpy as np

from oacplan.world.assets import Body
from oacplan.world.bullet import pybullet
from oacplan.world.frames import from_pybullet, to_matrix


def positions(client: int, particles: list[int]) -> np.ndarray:
    """The particles' centres (n, 3)."""
    return np.array([pybullet.getBasePositionAndOrientation(p, physicsClientId=client)[0]
                     for p in particles]).reshape(-1, 3)


def inside(client: int, container: Body, points) -> np.ndarray:
    """Which of ``points`` (n, 3) lie inside ``container``'s inner cylinder (n,) bool;
    the container's pose is read once."""
    position, orientation = pybullet.getBasePositionAndOrientation(container.id,
                                                                   physicsClientId=client)
    rotation = to_matrix(from_pybullet(orientation))
    # Object frame origin: the bottom centre, com_height below the base frame.
    origin = np.asarray(position) - rotation[:, 2] * container.com_height
    local = (np.asarray(points, dtype=float).reshape(-1, 3) - origin) @ rotation
    inner = container.size[0] / 2.0 - container.wall
    return ((np.hypot(local[:, 0], local[:, 1]) <= inner)
            & (local[:, 2] >= 0.0) & (local[:, 2] <= container.height))


RESTING = 0.05      # m/s: a particle slower than this rests


def count_inside(client: int, container: Body, particles: list[int],
                 max_speed: float | None = RESTING) -> int:
    """How many of ``particles`` are inside ``container`` (resting: slower than ``max_speed``)."""
    within = inside(client, container, positions(client, particles))
    if max_speed is None:
        return int(within.sum())
    return sum(1 for particle, yes in zip(particles, within, strict=True) if yes and np.linalg.norm(
        pybullet.getBaseVelocity(particle, physicsClientId=client)[0]) <= max_speed)
