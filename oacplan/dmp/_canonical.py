r"""The canonical system: the phase that drives every DOF of a DMP (Ude eq. 6).

.. math::

    \tau \dot{x} = -\alpha_x x, \qquad x(0) = 1
    \quad\Longrightarrow\quad x(t) = \exp(-\alpha_x t / \tau).

Phase stopping (Ijspeert, Nakanishi, Schaal 2002) slows the phase while the robot lags
behind the plan, so a perturbed robot is waited for instead of being dragged along:

.. math::

    \tau \dot{x} = -\frac{\alpha_x x}{1 + \alpha_e \lVert \tilde{y} - y \rVert^2},

with :math:`\tilde{y}` the measured and :math:`y` the planned position.  Within one
control tick the tracking error is held constant, so the phase is advanced by the exact
solution of this linear equation, not by a numerical integrator: the closed-loop phase is
then bit-for-bit the open-loop phase when the error is zero.
"""

from __future__ import annotations

import math

import numpy as np

#: Phase value at ``t = tau``; :math:`\alpha_x = -\ln x(\tau)` (the value movement
#: libraries commonly use: the forcing term has decayed to 1 % when the demo ends).
PHASE_AT_TAU = 0.01
DEFAULT_ALPHA_X = -math.log(PHASE_AT_TAU)


def phase(t: np.ndarray | float, tau: float, alpha_x: float = DEFAULT_ALPHA_X) -> np.ndarray:
    """Phase :math:`x(t) = \\exp(-\\alpha_x t / \\tau)` (solution of Ude eq. 6)."""
    return np.exp(-alpha_x * np.asarray(t, dtype=float) / tau)


def phase_rate(tau: float, alpha_x: float, tracking_error: float = 0.0,
               phase_stop_gain: float = 0.0) -> float:
    r"""Decay rate :math:`r` with :math:`\dot{x} = -r x` over one tick (phase stopping).

    ``tracking_error`` is :math:`\lVert \tilde{y} - y \rVert` and ``phase_stop_gain``
    is :math:`\alpha_e`; with either zero this is :math:`\alpha_x / \tau`.
    """
    return alpha_x / (tau * (1.0 + phase_stop_gain * tracking_error ** 2))
