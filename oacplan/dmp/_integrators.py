r"""Fixed-step integrators for the DMP's first-order system :math:`\dot{s} = F(t, s)`.

A derivative is called as ``F(node, s)``, where ``node`` says where in the tick
:math:`[t_n, t_n + h]` it is evaluated: ``START`` (:math:`t_n`), ``MIDDLE``
(:math:`t_n + h/2`) or ``END`` (:math:`t_n + h`).  The phase-driven input is known at
these three instants, which lets one array hold it for a whole rollout.

- ``"euler"``: explicit Euler, order 1.
- ``"rk4"``: classical Runge-Kutta, order 4.
- ``"abm"``: 4th-order Adams-Bashforth predictor with Adams-Moulton corrector (PECE):

  .. math::

      p &= s_n + \tfrac{h}{24}(55 F_n - 59 F_{n-1} + 37 F_{n-2} - 9 F_{n-3}) \\
      s_{n+1} &= s_n + \tfrac{h}{24}(9 F(t_{n+1}, p) + 19 F_n - 5 F_{n-1} + F_{n-2}),

  two derivative evaluations per step instead of RK4's four; the first three steps
  (and any step after the step size changed) are RK4 to build the history.
  Ude et al. (section 4.2) show that the integrator matters for precise movements.

The functions only use ``+`` and ``*`` on ``s``, so they run unchanged on a state
(2, D), on a batch of states (T, 2, D), and on the identity (to read off the affine
map of a linear system, see :mod:`._recurrence`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

START, MIDDLE, END = 0, 1, 2
INTEGRATORS = ("rk4", "euler", "abm")
DEFAULT_INTEGRATOR = "rk4"
#: Number of past derivatives the Adams-Bashforth predictor needs besides the current one.
ABM_HISTORY = 3

Derivative = Callable[[int, np.ndarray], np.ndarray]


def euler_step(f: Derivative, s: np.ndarray, h: float) -> np.ndarray:
    """One explicit Euler step."""
    return s + h * f(START, s)


def rk4_step(f: Derivative, s: np.ndarray, h: float) -> np.ndarray:
    """One classical Runge-Kutta step."""
    k1 = f(START, s)
    k2 = f(MIDDLE, s + (0.5 * h) * k1)
    k3 = f(MIDDLE, s + (0.5 * h) * k2)
    k4 = f(END, s + h * k3)
    return s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def abm_step(f: Derivative, s: np.ndarray, h: float, f_now: np.ndarray,
             history: tuple[np.ndarray, ...]) -> np.ndarray:
    """One Adams-Bashforth-Moulton PECE step; ``history`` is (F_{n-1}, F_{n-2}, F_{n-3})."""
    f1, f2, f3 = history
    predicted = s + (h / 24.0) * (55.0 * f_now - 59.0 * f1 + 37.0 * f2 - 9.0 * f3)
    return s + (h / 24.0) * (9.0 * f(END, predicted) + 19.0 * f_now - 5.0 * f1 + f2)


def advance(integrator: str, f: Derivative, s: np.ndarray, h: float,
            history: tuple[np.ndarray, ...]) -> tuple[np.ndarray, tuple[np.ndarray, ...]]:
    """One step of ``integrator``; returns the new state and the new derivative history.

    ``history`` holds past derivatives, most recent first; only ``"abm"`` uses it, and
    bootstraps with RK4 while it is shorter than :data:`ABM_HISTORY`.
    """
    if integrator == "euler":
        return euler_step(f, s, h), ()
    if integrator == "rk4":
        return rk4_step(f, s, h), ()
    f_now = f(START, s)
    if len(history) < ABM_HISTORY:
        s_next = rk4_step(f, s, h)
    else:
        s_next = abm_step(f, s, h, f_now, history[:ABM_HISTORY])
    return s_next, ((f_now,) + history)[:ABM_HISTORY]
