r"""Transformation systems, selectable by name, in one common form.

All three are a critically damped spring towards the goal plus a phase-driven input
:math:`s(x)`; with :math:`v = \tau \dot{y}` (Pastor's notation) and :math:`p` a coupling
term (Pastor eq. 9),

.. math::

    \tau \dot{v} = \tau^2 \ddot{y} = K (g - y) - D v + s(x) + p,

================  ==========================================  =========================
name              :math:`s(x)`                                source
================  ==========================================  =========================
``"ude"``         :math:`f(x)`                                Ude eq. 7-8
``"schaal"``      :math:`(g - y_0) f(x)`                      Pastor eq. 1-2
``"pastor"``      :math:`-K (g - y_0) x + K f(x)`             Pastor eq. 6-7 (default)
================  ==========================================  =========================

Ude writes :math:`K = \alpha_z \beta_z`, :math:`D = \alpha_z`; the defaults are
critically damped (:math:`\alpha_z = 4 \beta_z`, i.e. :math:`D = 2\sqrt{K}`), so the
spring alone reaches the goal without overshoot.  ``"pastor"`` is the default because it
does not mirror the movement when :math:`g - y_0` changes sign and still moves when
start equals goal (Pastor Fig. 2).

The functions take :math:`e = g - y` and :math:`e_0 = g - y_0` rather than positions so
that the orientation part of a Cartesian DMP, where :math:`e = 2 \log(g \bar{q})`, uses
the same code.
"""

from __future__ import annotations

from typing import overload

import numpy as np

FORMULATIONS = ("pastor", "ude", "schaal")
DEFAULT_FORMULATION = "pastor"
#: Ude's :math:`\alpha_z = 25`, :math:`\beta_z = \alpha_z / 4`: :math:`K = \alpha_z \beta_z`.
DEFAULT_STIFFNESS = 25.0 * 25.0 / 4.0


def critical_damping(stiffness: float) -> float:
    """:math:`D = 2 \\sqrt{K}` (double eigenvalue of the spring, Ude eq. 3)."""
    return 2.0 * float(np.sqrt(stiffness))


def check_goal_scaling(formulation: str, e0: np.ndarray, name: str) -> None:
    """``"schaal"`` divides by :math:`g - y_0` when learning (Pastor eq. 5): refuse zero."""
    if formulation == "schaal" and np.any(np.abs(e0) < 1e-9):
        raise ValueError(f"{name}: the 'schaal' formulation needs goal != start in every "
                         "degree of freedom (Pastor eq. 5 divides by g - y0); use 'pastor'")


@overload
def drive(formulation: str, f: np.ndarray, e0: np.ndarray | float, x: np.ndarray | float,
          stiffness: float) -> np.ndarray: ...


@overload
def drive(formulation: str, f: float, e0: float, x: float, stiffness: float) -> float: ...


def drive(formulation: str, f: np.ndarray | float, e0: np.ndarray | float,
          x: np.ndarray | float, stiffness: float) -> np.ndarray | float:
    r"""The phase-driven input :math:`s(x)` (T, D) for forcing values ``f`` (T, D).

    ``x`` is (T, 1) or broadcastable, ``e0`` is :math:`g - y_0` (D,); or all three are
    floats, for one element (the same operations).
    """
    if formulation == "pastor":
        return stiffness * (f - e0 * x)          # Pastor eq. 6
    if formulation == "schaal":
        return e0 * f                             # Pastor eq. 1
    return f                                      # Ude eq. 7


def forcing_targets(formulation: str, e: np.ndarray, e0: np.ndarray, yd: np.ndarray,
                    ydd: np.ndarray, x: np.ndarray, tau: float, stiffness: float,
                    damping: float) -> np.ndarray:
    r"""Target forcing values :math:`f_\mathrm{target}(t_j)` (T, D) from one demonstration.

    Solves the transformation system for :math:`f` at the demonstrated
    :math:`e = g - y`, velocity and acceleration (``x`` is the phase, (T, 1)):

    - ``"ude"``: :math:`F = \tau^2 \ddot{y} + D \tau \dot{y} - K e` (Ude eq. 9),
    - ``"schaal"``: :math:`F / (g - y_0)` (Pastor eq. 5),
    - ``"pastor"``: :math:`(\tau^2 \ddot{y} + D \tau \dot{y}) / K - e + e_0 x` (Pastor eq. 8).
    """
    spring = tau ** 2 * ydd + damping * tau * yd
    if formulation == "pastor":
        return spring / stiffness - e + e0 * x
    target = spring - stiffness * e
    if formulation == "schaal":
        return target / e0
    return target
