"""Water as particles: small spheres stacked inside a container, counted where they rest.

The spheres fill the container's inner cylinder (radius ``R - t`` above a bottom ``t``
thick) in layers of a square grid of pitch ``1.05 d``; tilting the container pours them
out over its rim.  A particle is inside a container when its centre lies within the
inner cylinder, between the bottom and the rim, in the container's own frame (so it
works for a tilted bottle too).
"""

from __future__ import annotations

import numpy as np
from oacplan.world.bullet import pybullet

from oacplan.errors import InputError
from oacplan.world.assets import Body
from oacplan.world.frames import from_pybullet, to_matrix


def fill_positions(name: str, size, wall: float, bottom: float, count: int, diameter: float,
                   xy, yaw: float) -> np.ndarray:
    """World positions (count, 3) of ``count`` spheres stacked in a container.

    Parameters
    ----------
    name : str
        The container's name (for the error message).
    size : (outer diameter, height)
    wall, bottom : float
        Wall and bottom thickness.

    Raises
    ------
    InputError
        If they do not fit below the rim.
    """
    if count == 0:
        return np.zeros((0, 3))
    inner = size[0] / 2.0 - wall
    pitch = 1.05 * diameter
    reach = inner - 0.55 * diameter
    n = int(np.floor(reach / pitch))
    grid = [(i * pitch, j * pitch) for i in range(-n, n + 1) for j in range(-n, n + 1)
            if np.hypot(i * pitch, j * pitch) <= reach]
    layers = int(np.ceil(count / len(grid)))
    top = bottom + diameter / 2.0 + (layers - 1) * pitch
    if not grid or top + diameter / 2.0 > size[1]:
        raise InputError(f"{count} particles of {diameter} m do not fit in {name!r} "
                         f"({len(grid)} per layer, room for "
                         f"{len(grid) * int((size[1] - bottom) // pitch)})",
                         field=f"objects.{name}.particles")
    c, s = np.cos(yaw), np.sin(yaw)
    points = []
    for k in range(count):
        gx, gy = grid[k % len(grid)]
        z = bottom + diameter / 2.0 + 0.002 + (k // len(grid)) * pitch
        points.append([xy[0] + c * gx - s * gy, xy[1] + s * gx + c * gy, z])
    return np.array(points)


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
    return sum(1 for particle, yes in zip(particles, within) if yes and np.linalg.norm(
        pybullet.getBaseVelocity(particle, physicsClientId=client)[0]) <= max_speed)
