r"""Coupling terms: additive accelerations in the transformation system (Pastor eq. 9).

A coupling term is a function :math:`p(y, v)` of the position and Pastor's scaled
velocity :math:`v = \tau \dot{y}`, added to :math:`\tau \dot{v}`:

.. math::

    \tau \dot{v} = K (g - y) - D v + s(x) + p(y, v),

so it changes the acceleration by :math:`p / \tau^2`.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from typing import cast

import numpy as np
from numpy.typing import ArrayLike

from ._validation import as_vector, positive


class CouplingTerm(ABC):
    """Interface of a coupling term :math:`p(y, v)` (Pastor eq. 9)."""

    @abstractmethod
    def __call__(self, y: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The term (D,) at position ``y`` (D,) and scaled velocity ``v`` = tau * yd (D,)."""


class ObstacleAvoidance(CouplingTerm):
    r"""Steering around a point obstacle (Pastor eq. 10), with a distance falloff.

    .. math::

        p(y, v) = \gamma\, R v\, \varphi \exp(-\beta \varphi)\,
                  \exp\!\left(-\lVert o - y \rVert^2 / \rho^2\right),

    where :math:`\varphi` is the angle between the direction to the obstacle
    :math:`o - y` and the velocity, and :math:`R` rotates by :math:`\pi/2` about
    :math:`r = (o - y) \times v`, so :math:`R v = \hat{r} \times v` is the velocity
    turned away from the obstacle.  (Pastor writes the axis as :math:`(y - o) \times v`;
    with that sign :math:`R v` points *towards* the obstacle, e.g. for :math:`y` just
    above a line through :math:`o` moving along it, so the sign here is the one that
    avoids.)

    Edge cases, all finite:

    - Heading straight at (or away from) the obstacle: :math:`(o - y) \times v = 0`, so
      the axis is any direction perpendicular to :math:`v` (the one least aligned with
      the coordinate axis closest to :math:`v`).  There :math:`\varphi = 0` and so
      :math:`p = 0`: straight approach is an equilibrium of eq. 10 (an unstable one,
      any offset steers away), and :math:`p \to 0` continuously as :math:`\varphi \to 0`.
    - Speed 0 or position at the obstacle: no direction is defined; :math:`p = 0`.

    Parameters
    ----------
    obstacle : array (3,)
        Obstacle position :math:`o`.
    gamma : float
        Gain :math:`\gamma`; 1000 as on Pastor's robot (section II-C).
    beta : float
        Angular falloff :math:`\beta` (Pastor's :math:`c`), 1/rad.  Default
        :math:`20/\pi \approx 6.4`: steering peaks for an obstacle
        :math:`1/\beta \approx 9^\circ` off the heading and fades for obstacles beside
        or behind the motion.  (Pastor's :math:`c = 20` narrows that cone to 3 degrees.)
    falloff : float
        Distance :math:`\rho` (m) of the Gaussian distance falloff that eq. 10 lacks:
        without it an obstacle steers equally at any distance.  Default 0.1 m: at 0.3 m
        the term is down to :math:`e^{-9} \approx 10^{-4}` of its near value.
    """

    def __init__(self, obstacle: ArrayLike, gamma: float = 1000.0,
                 beta: float = 20.0 / math.pi, falloff: float = 0.1):
        self.obstacle = as_vector(obstacle, 3, "obstacle")
        self._obstacle = tuple(self.obstacle.tolist())
        self.gamma = positive(gamma, "gamma")
        self.beta = positive(beta, "beta")
        self.falloff = positive(falloff, "falloff")

    def __call__(self, y: np.ndarray, v: np.ndarray) -> np.ndarray:
        # In float arithmetic: it is evaluated at every integrator node of every control
        # tick, where NumPy's cross products cost ten times the arithmetic.  The formulas
        # are NumPy's operation for operation (dot products summed in order from 0, as
        # BLAS does for three elements; a test checks the numbers against NumPy's).
        if y.shape != (3,):
            raise ValueError(f"y: ObstacleAvoidance needs 3-D positions, got shape {y.shape}")
        o0, o1, o2 = self._obstacle
        y0, y1, y2 = y.tolist()
        v0, v1, v2 = v.tolist()
        d0, d1, d2 = o0 - y0, o1 - y1, o2 - y2
        distance = math.sqrt(_dot(d0, d1, d2, d0, d1, d2))
        speed = math.sqrt(_dot(v0, v1, v2, v0, v1, v2))
        if distance < 1e-12 or speed < 1e-12:
            return np.zeros(3)
        cos_angle = _dot(d0, d1, d2, v0, v1, v2) / (distance * speed)
        angle = math.acos(min(1.0, max(-1.0, cos_angle)))
        a0, a1, a2 = _cross(d0, d1, d2, v0, v1, v2)
        norm = math.sqrt(_dot(a0, a1, a2, a0, a1, a2))
        if norm <= 1e-12 * distance * speed:
            # heading straight at the obstacle: any axis normal to v, the one off the
            # coordinate axis v is least along
            least = min(range(3), key=lambda i: abs((v0, v1, v2)[i]))
            a0, a1, a2 = _cross(v0, v1, v2, *((1.0, 0.0, 0.0), (0.0, 1.0, 0.0),
                                              (0.0, 0.0, 1.0))[least])
            norm = math.sqrt(_dot(a0, a1, a2, a0, a1, a2))
        t0, t1, t2 = _cross(a0 / norm, a1 / norm, a2 / norm, v0, v1, v2)
        gain = (self.gamma * angle * math.exp(-self.beta * angle)
                * math.exp(-(distance / self.falloff) ** 2))
        return np.array((gain * t0, gain * t1, gain * t2))


def _dot(a0: float, a1: float, a2: float, b0: float, b1: float, b2: float) -> float:
    return 0.0 + (((0.0 + a0 * b0) + a1 * b1) + a2 * b2)


def _cross(a0: float, a1: float, a2: float, b0: float, b1: float, b2: float
           ) -> tuple[float, float, float]:
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


def coupling_acceleration(coupling: Sequence[CouplingTerm] | ArrayLike | None, n_dims: int,
                          tau: float) -> Callable[[np.ndarray, np.ndarray], np.ndarray] | None:
    """The acceleration ``(y, yd) -> p / tau^2`` of ``coupling``, or None without coupling.

    ``coupling`` is a sequence of :class:`CouplingTerm` (evaluated at the state) or one
    array (D,) measured outside and held constant.
    """
    if coupling is None:
        return None
    if isinstance(coupling, CouplingTerm):
        coupling = [coupling]
    if isinstance(coupling, Sequence) and all(isinstance(c, CouplingTerm) for c in coupling):
        if not coupling:
            return None
        terms = list(coupling)
        return lambda y, yd: sum(term(y, tau * yd) for term in terms) / tau ** 2
    # not terms, so an acceleration measured outside
    constant = as_vector(cast("ArrayLike", coupling), n_dims, "coupling") / tau ** 2
    return lambda y, yd: constant
