r"""Unit quaternions (w, x, y, z) and the rotation-vector log/exp maps, vectorized.

``log_rotation(q)`` is :math:`2 \log q`, the rotation vector (angle times axis) of
``q``, with the angle in :math:`[0, \pi]`: ``q`` and ``-q`` give the same vector
(or, on request, the branch that keeps a path continuous).
``exp_rotation(r)`` is its inverse, :math:`\exp(r / 2)`, with :math:`w \ge 0`.  Both use
series near the zero angle, where the textbook formulas divide 0 by 0.
"""

from __future__ import annotations

import math

import numpy as np

#: Below this angle (rad) the maps use their Taylor series (error far below 1e-16).
SMALL_ANGLE = 1e-4


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a b`` (..., 4)."""
    aw, ax, ay, az = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bw, bx, by, bz = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack((aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw), axis=-1)


def conjugate(q: np.ndarray) -> np.ndarray:
    """Conjugate (the inverse of a unit quaternion) (..., 4)."""
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def log_rotation(q: np.ndarray, shortest: bool = True) -> np.ndarray:
    r"""Rotation vector :math:`2 \log q` (..., 3) of unit quaternions (..., 4).

    With ``shortest`` the angle is in :math:`[0, \pi]` and ``q``, ``-q`` give the same
    vector.  Without it the sign of ``q`` is kept and the angle is in
    :math:`[0, 2\pi)`: along a sign-continuous path of quaternions the vectors are then
    continuous even where the rotation passes half a turn (``-q`` gives
    :math:`r - 2\pi \hat{r}`).
    """
    if shortest:
        q = np.where(q[..., :1] < 0.0, -q, q)
    w, v = q[..., 0], q[..., 1:]
    s = np.linalg.norm(v, axis=-1)
    angle = 2.0 * np.arctan2(s, w)
    small = angle < SMALL_ANGLE
    # angle / sin(angle / 2) -> 2 (1 + angle^2 / 24) as angle -> 0
    scale = np.where(small, 2.0 * (1.0 + angle ** 2 / 24.0), angle / np.where(small, 1.0, s))
    return v * scale[..., None]


def exp_rotation(r: np.ndarray) -> np.ndarray:
    r"""Unit quaternion :math:`\exp(r / 2)` (..., 4) of rotation vectors (..., 3)."""
    angle = np.linalg.norm(r, axis=-1)
    small = angle < SMALL_ANGLE
    # sin(angle / 2) / angle -> 1/2 - angle^2 / 48
    scale = np.where(small, 0.5 - angle ** 2 / 48.0,
                     np.sin(0.5 * angle) / np.where(small, 1.0, angle))
    return np.concatenate((np.cos(0.5 * angle)[..., None], r * scale[..., None]), axis=-1)


def make_continuous(q: np.ndarray) -> np.ndarray:
    """Flip signs so consecutive quaternions (T, 4) have a non-negative dot product."""
    dots = np.einsum("ij,ij->i", q[1:], q[:-1])
    flips = np.concatenate(([1.0], np.cumprod(np.where(dots < 0.0, -1.0, 1.0))))
    return q * flips[:, None]


def _skew_terms(r: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    angle = np.linalg.norm(r, axis=-1)
    rv = np.cross(r, v)
    return angle, rv, np.cross(r, rv)


def left_jacobian(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    r"""Left Jacobian of the rotation exp map applied to ``v``: :math:`J_l(r) v` (..., 3).

    With :math:`R = \operatorname{Exp}(r) R_g`, the angular velocity (base frame) is
    :math:`\omega = J_l(r) \dot{r}`,
    :math:`J_l = I + \frac{1 - \cos\theta}{\theta^2} [r]_\times
    + \frac{\theta - \sin\theta}{\theta^3} [r]_\times^2`.
    """
    angle, rv, rrv = _skew_terms(r, v)
    small = angle < SMALL_ANGLE
    safe = np.where(small, 1.0, angle)
    a = np.where(small, 0.5 - angle ** 2 / 24.0, (1.0 - np.cos(angle)) / safe ** 2)
    b = np.where(small, 1.0 / 6.0 - angle ** 2 / 120.0, (angle - np.sin(angle)) / safe ** 3)
    return v + a[..., None] * rv + b[..., None] * rrv


def left_jacobian_inverse(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    r""":math:`J_l(r)^{-1} v = v - \tfrac12 r \times v + c(\theta)\, r \times (r \times v)`,
    :math:`c = 1/\theta^2 - (1 + \cos\theta) / (2 \theta \sin\theta)` (..., 3).

    Defined for :math:`\theta < \pi`, the domain of the log map.
    """
    angle, rv, rrv = _skew_terms(r, v)
    return v - 0.5 * rv + inverse_jacobian_coefficient(angle)[..., None] * rrv


def inverse_jacobian_coefficient(angle: np.ndarray) -> np.ndarray:
    """:math:`c(\\theta)` of :func:`left_jacobian_inverse` (series 1/12 + θ²/720 near 0)."""
    small = angle < SMALL_ANGLE
    safe = np.where(small, 1.0, angle)
    return np.where(small, 1.0 / 12.0 + angle ** 2 / 720.0,
                    1.0 / safe ** 2 - (1.0 + np.cos(safe)) / (2.0 * safe * np.sin(safe)))


# Single quaternions and rotation vectors as float tuples: the same formulas in plain
# float arithmetic for a control tick, where NumPy's per-call cost on 4-vectors is some
# ten times the arithmetic (a test checks they agree with the vectorized ones).

def multiply_tuple(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, ...]:
    """:func:`multiply` of two quaternions (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def log_rotation_tuple(q: tuple[float, ...], shortest: bool = True) -> tuple[float, ...]:
    """:func:`log_rotation` of one quaternion."""
    w, x, y, z = q
    if shortest and w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    angle = 2.0 * math.atan2(s, w)
    if angle < SMALL_ANGLE:
        scale = 2.0 * (1.0 + angle ** 2 / 24.0)
    else:       # s = 0 here is a full turn (-1, 0, 0, 0), no direction: NaN, as vectorized
        scale = angle / s if s > 0.0 else math.inf
    return (x * scale, y * scale, z * scale)


def exp_rotation_tuple(r: tuple[float, ...]) -> tuple[float, ...]:
    """:func:`exp_rotation` of one rotation vector."""
    x, y, z = r
    angle = math.sqrt(x * x + y * y + z * z)
    scale = (0.5 - angle ** 2 / 48.0 if angle < SMALL_ANGLE
             else math.sin(0.5 * angle) / angle)
    return (math.cos(0.5 * angle), x * scale, y * scale, z * scale)
