"""Grasp geometry: the approach direction, the hand orientation it implies, the grasp point.

Pastor et al. 2009, section IV-B: the goal orientation of a grasp is not demonstrated but
follows from the movement itself -- propagate the DMP to its Cartesian trajectory and
average the velocity vectors at the end of the movement; that average is the approach
direction, and the hand points along it.

The hand frame (the Panda's TCP): z along the approach, y the fingers' closing axis.
For a side grasp of an upright object the fingers must close horizontally, so

.. math:: z = \\hat d, \\qquad
          y = \\pm \\frac{e_z \\times \\hat d}{\\lVert e_z \\times \\hat d\\rVert},
          \\qquad x = y \\times z

with the sign chosen so the hand's back (x) points down, the posture the Panda's wrist
reaches on the table.  For an approach from above (``d`` near vertical) the closing
axis is taken from ``closing`` (world y by default) made perpendicular to ``d``.
"""

from __future__ import annotations

import numpy as np

from oacplan.world.assets import Body
from oacplan.world.frames import from_matrix, z_axis

# rad: an approach within this of the vertical is one from above (or below): its hand's
# closing axis is not set by the approach
VERTICAL = np.radians(10.0)


def approach_direction(velocities, window: int | None = None) -> np.ndarray:
    """Unit approach direction: the mean of the last ``window`` velocity vectors.

    Parameters
    ----------
    velocities : array (T, 3)
        Velocities along the propagated movement (Pastor IV-B), or positions' differences.
    window : int, optional
        How many final samples to average; the last 10 % of the movement by default.
        The very last samples of a DMP are near zero, which is why the mean, not the
        last vector, is taken: it is their direction that counts.

    Raises
    ------
    ValueError
        If ``velocities`` is not (T, 3) or the averaged velocity is zero.
    """
    v = np.asarray(velocities, dtype=float)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise ValueError(f"velocities: expected an array (T, 3), got shape {v.shape}")
    window = max(1, len(v) // 10) if window is None else int(window)
    if window < 1:
        raise ValueError(f"window: expected >= 1, got {window}")
    mean = v[-window:].mean(axis=0)
    norm = np.linalg.norm(mean)
    if norm < 1e-9:
        raise ValueError("velocities: the movement does not move at its end; no direction")
    return mean / norm


def orientation_from_approach(direction, closing=(0.0, 1.0, 0.0)) -> np.ndarray:
    """Hand orientation ``(w, x, y, z)`` whose z axis points along ``direction``.

    Parameters
    ----------
    direction : array (3,)
        Approach direction (need not be unit length).
    closing : array (3,)
        Closing axis hint, used only when ``direction`` is within :data:`VERTICAL` of vertical.

    Raises
    ------
    ValueError
        If ``direction`` is zero, or ``closing`` is parallel to a vertical ``direction``.
    """
    z = np.asarray(direction, dtype=float)
    if z.shape != (3,) or np.linalg.norm(z) < 1e-12:
        raise ValueError(f"direction: expected a non-zero vector (3,), got {direction!r}")
    z = z / np.linalg.norm(z)
    y = np.cross([0.0, 0.0, 1.0], z)
    if np.linalg.norm(y) < np.sin(VERTICAL):
        y = np.asarray(closing, dtype=float) - np.dot(closing, z) * z
        if np.linalg.norm(y) < 1e-9:
            raise ValueError("closing: parallel to a vertical approach direction")
    y = y / np.linalg.norm(y)
    x = np.cross(y, z)
    if x[2] > 0.0:              # the hand's back down: flip the closing axis
        y, x = -y, -x
    return from_matrix(np.column_stack([x, y, z]))


# m below an object's top where the TCP closes in a grasp from above: the Panda's palm
# is 46.6 mm above the TCP (the fingers sit on the hand at 58.4 mm, the TCP at 105 mm),
# so the palm stays 11 mm clear of the rim and the pads hold the upper wall, well above
# a cup's centre of mass, where it hangs upright (held at half its height, the palm met
# the rim and the cup hung 8-38 degrees tilted)
FROM_ABOVE_DEPTH = 0.036


def grasp_point(body: Body, position, height: float = 0.5,
                from_above: bool = False) -> np.ndarray:
    """Where the TCP closes on ``body`` standing at ``position`` (its bottom centre).

    ``height`` is the fraction of the object's height for a side grasp; containers are
    held below the rim, balls and boxes at their centre by default.  A grasp
    ``from_above`` closes :data:`FROM_ABOVE_DEPTH` below the object's top.
    """
    p = np.asarray(position, dtype=float).copy()
    p[2] += body.height - FROM_ABOVE_DEPTH if from_above else height * body.height
    return p


def from_above(approach) -> bool:
    """Whether an approach direction comes down from above (within :data:`VERTICAL`
    of the vertical, as :func:`orientation_from_approach` tells them)."""
    d = np.asarray(approach, dtype=float)
    return bool(d[2] < -np.cos(VERTICAL) * np.linalg.norm(d))


def taught_from_above(demo) -> bool:
    """Whether a taught movement that carries an object held it from above: its hand
    points down at the end (a place's set-down pose)."""
    return from_above(z_axis(demo.orientation[-1]))
