r"""Minimum-jerk point-to-point motion (Flash and Hogan 1985), with exact derivatives.

.. math::

    \mathbf{p}(t) = \mathbf{p}_0 + (\mathbf{p}_1 - \mathbf{p}_0)\, s(t/T), \qquad
    s(u) = 10 u^3 - 15 u^4 + 6 u^5,

which starts and ends at rest (zero velocity and acceleration).  Ude et al. use it as the
ideal reaching movement (section 4.1).
"""

from __future__ import annotations

import numpy as np


def minimum_jerk(start: np.ndarray, goal: np.ndarray, duration: float, t: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Position, velocity and acceleration (T, D) at times ``t`` (T,); held at the goal
    after ``duration``."""
    start = np.asarray(start, dtype=float)
    delta = np.asarray(goal, dtype=float) - start
    u = np.clip(np.asarray(t, dtype=float) / duration, 0.0, 1.0)[:, np.newaxis]
    s = u ** 3 * (10.0 - 15.0 * u + 6.0 * u ** 2)
    sd = 30.0 * u ** 2 * (1.0 - u) ** 2 / duration
    sdd = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / duration ** 2
    return start + s * delta, sd * delta, sdd * delta
