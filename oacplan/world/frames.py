"""Unit quaternions ``(w, x, y, z)`` and the conversion at the PyBullet boundary.

The project writes quaternions scalar first; PyBullet writes them scalar last
``(x, y, z, w)``.  Every call into PyBullet goes through :func:`to_pybullet` and every
orientation read back through :func:`from_pybullet`, so nothing else needs to know.
"""

from __future__ import annotations

import math

import numpy as np


def to_pybullet(q) -> list[float]:
    """``(w, x, y, z)`` -> PyBullet's ``[x, y, z, w]``."""
    return [float(q[1]), float(q[2]), float(q[3]), float(q[0])]


def from_pybullet(q) -> np.ndarray:
    """PyBullet's ``(x, y, z, w)`` -> ``array([w, x, y, z])``."""
    return np.array([q[3], q[0], q[1], q[2]], dtype=float)


def multiply(a, b) -> np.ndarray:
    """Hamilton product ``a * b`` of two quaternions ``(w, x, y, z)``."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw])


def conjugate(q) -> np.ndarray:
    """Inverse of a unit quaternion."""
    return np.array([q[0], -q[1], -q[2], -q[3]], dtype=float)


def error_vector(desired, actual) -> np.ndarray:
    """Quaternion feedback error (Yuan 1988, as in Nakanishi et al. 2008, Pastor ref. [12]).

    .. math:: q_e = q_d \\, \\bar q, \\qquad e = 2\\,\\mathrm{sign}(w_e)\\, \\mathrm{vec}(q_e)

    ``e`` is the rotation vector from ``actual`` to ``desired`` to first order, in the
    world frame; the sign picks the shorter way round (``q`` and ``-q`` are the same
    rotation).
    """
    qe = multiply(desired, conjugate(actual))
    return (2.0 if qe[0] >= 0.0 else -2.0) * qe[1:]


def angle_between(a, b) -> float:
    """Rotation angle (rad) between two unit quaternions."""
    dot = abs(float(np.dot(a, b))) / (np.linalg.norm(a) * np.linalg.norm(b))
    return 2.0 * float(np.arccos(min(1.0, dot)))


def from_matrix(rotation) -> np.ndarray:
    """Rotation matrix (3, 3) -> unit quaternion ``(w, x, y, z)`` with ``w >= 0``.

    Shepperd's method: take the square root of the largest of the four diagonal
    combinations so no division is by a small number.
    """
    m = np.asarray(rotation, dtype=float)
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    candidates = [trace, m[0, 0], m[1, 1], m[2, 2]]
    i = int(np.argmax(candidates))
    if i == 0:
        s = 2.0 * np.sqrt(1.0 + trace)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif i == 1:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif i == 2:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    unit = np.array(q)
    unit /= np.linalg.norm(unit)
    return unit if unit[0] >= 0.0 else -unit


def _unit(q) -> list[float]:
    """``q`` normalized, as Python floats: the same IEEE operations as numpy scalars at
    half the cost (a tick converts every link and object); the norm is
    np.linalg.norm's sqrt(q . q)."""
    q = np.asarray(q, dtype=float)
    return (q / math.sqrt(q.dot(q))).tolist()


def to_matrix(q) -> np.ndarray:
    """Unit quaternion ``(w, x, y, z)`` -> rotation matrix (3, 3)."""
    w, x, y, z = _unit(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def z_axis(q) -> np.ndarray:
    """The third column of :func:`to_matrix` (where the frame's z axis points), alone."""
    w, x, y, z = _unit(q)
    return np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])


def from_axis_angle(axis, angle: float) -> np.ndarray:
    """Rotation by ``angle`` (rad) about ``axis``."""
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2.0)], np.sin(angle / 2.0) * axis])


def slerp(a, b, s: float) -> np.ndarray:
    """Spherical linear interpolation from ``a`` (s = 0) to ``b`` (s = 1), shorter way."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    dot = float(np.dot(a, b))
    if dot < 0.0:
        b, dot = -b, -dot
    if dot > 0.9995:
        q = a + s * (b - a)
        return q / np.linalg.norm(q)
    theta = np.arccos(dot)
    return (np.sin((1.0 - s) * theta) * a + np.sin(s * theta) * b) / np.sin(theta)
