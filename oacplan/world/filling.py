"""Water filled into a container: the spheres' starting places.

The spheres fill the container's inner cylinder (radius ``R - t`` above a bottom ``t``
thick) in layers of a square grid of pitch ``1.05 d``.  No simulator is needed: a task's
water is checked to fit before a world is built.
"""

from __future__ import annotations

import numpy as np

from oacplan.errors import InputError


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
