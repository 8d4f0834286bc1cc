"""Where a movement has the hand at a given time: the goal that puts it at a point then.

A movement must be at a point before its end: a pour holds the pourer over the cup at
the *tilt*, three quarters of the way through; a grasp has the fingers at the grasp
point when they start to close, before the lift.  Pastor's transformation system
(eq. 6: ``τ v̇ = K (g - x) - D v - K (g - x_0) s + K f(s)``) is linear in start and goal,
and shifting both by the same vector translates the whole path, so at time ``t_h`` of a
movement from ``x_0`` to ``g``

.. math:: y(t_h) = Y_h + \\Delta x_0 + B(t_h)\\,(\\Delta g - \\Delta x_0),

with ``Y_h`` the reproduction at ``t_h``, ``Δ`` the shifts from the DMP's own start
``X_0`` and goal ``G`` and ``B(t_h)`` the response at ``t_h`` to a unit goal shift (below
1: the ``K (g - x_0) s`` term has not faded yet).  Asking ``y(t_h) = P + (Y_h - G)`` --
the reproduction's pose at ``t_h`` relative to the point ``P`` -- gives the goal

.. math:: g = G + \\Delta x_0 + (P - G - \\Delta x_0) / B(t_h).
"""

from __future__ import annotations

import numpy as np


def goal_offset_at(dmp, time: float, start, point, dt: float = 0.01) -> np.ndarray:
    """``g - P`` (module docstring) for a movement of ``dmp`` from ``start`` whose pose at
    ``time`` (s of the DMP's own duration) is to be the reproduction's relative to
    ``point``; kept as the step's offset while perception moves ``point``."""
    start, point = np.asarray(start, dtype=float), np.asarray(point, dtype=float)
    taught = dmp.rollout(dt=dt)
    k = min(int(round(time / dt)), len(taught.t) - 1)
    taught_goal = dmp.linear.goal[:3]
    unit = dmp.rollout(dt=dt, goal_position=taught_goal + [1.0, 0.0, 0.0])
    response = float(unit.position[k, 0] - taught.position[k, 0])
    shift = start - taught.position[0]
    goal = taught_goal + shift + (point - taught_goal - shift) / response
    return goal - point
