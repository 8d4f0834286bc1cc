r"""Ballistic flight of a released ball (Ude eq. 20).

In the vertical plane of the throw, with release point :math:`(x_0, y_0)`, speed
:math:`v_0` and angle :math:`\alpha`,

.. math::

    x = x_0 + v_0 t \cos\alpha, \qquad y = y_0 + v_0 t \sin\alpha - \frac{g t^2}{2}.
"""

from __future__ import annotations

import numpy as np

GRAVITY = 9.81


def release_speed(distance: float, drop: float, angle: float) -> float:
    r"""Speed :math:`v_0` that carries the ball ``distance`` forward while it falls
    ``drop`` metres (landing height below release), thrown at ``angle`` (eq. 20 solved
    for :math:`v_0`): :math:`v_0^2 = g d^2 / (2 \cos^2\alpha\,(d \tan\alpha + \text{drop}))`."""
    c = np.cos(angle)
    return float(np.sqrt(GRAVITY * distance ** 2 / (2.0 * c * c * (distance * np.tan(angle)
                                                                    + drop))))


def landing_point(position: np.ndarray, velocity: np.ndarray, height: float) -> np.ndarray:
    """Horizontal point (2,) where a ball released at ``position`` (3,) with ``velocity``
    (3,) (z up) comes down through ``height`` (eq. 20 in 3-D)."""
    vz, drop = velocity[2], position[2] - height
    t = (vz + np.sqrt(vz * vz + 2.0 * GRAVITY * drop)) / GRAVITY
    return position[:2] + velocity[:2] * t
