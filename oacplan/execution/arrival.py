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


def _response(dmp, time: float, dt: float):
    """The reproduction's position ``Y_h`` at ``time`` (s of the DMP's own duration),
    its start ``X_0`` and goal ``G``, and its response ``B(t_h)`` to a unit goal shift."""
    taught = dmp.rollout(dt=dt)
    k = min(int(round(time / dt)), len(taught.t) - 1)
    goal = dmp.linear.goal[:3]
    unit = dmp.rollout(dt=dt, goal_position=goal + [1.0, 0.0, 0.0])
    return (taught.position[k], taught.position[0], goal,
            float(unit.position[k, 0] - taught.position[k, 0]))


def goal_offset_at(dmp, time: float, start, point, dt: float = 0.01) -> np.ndarray:
    """``g - P`` (module docstring) for a movement of ``dmp`` from ``start`` whose pose at
    ``time`` (s of the DMP's own duration) is to be the reproduction's relative to
    ``point``; kept as the step's offset while perception moves ``point``."""
    start, point = np.asarray(start, dtype=float), np.asarray(point, dtype=float)
    _, taught_start, taught_goal, response = _response(dmp, time, dt)
    shift = start - taught_start
    goal = taught_goal + shift + (point - taught_goal - shift) / response
    return goal - point


def goal_through(dmp, time: float, start, point, dt: float = 0.01) -> np.ndarray:
    """``g - P`` for a movement of ``dmp`` from ``start`` that is *at* ``point`` at
    ``time``: ``y(t_h) = P`` in the module docstring's relation, so
    ``g = G + Δx_0 + (P - Y_h - Δx_0) / B(t_h)`` (a grasp at its grasp point, whatever
    the taught movement did after it: an example library's blend need not lift as the
    nearest example did)."""
    start, point = np.asarray(start, dtype=float), np.asarray(point, dtype=float)
    at, taught_start, taught_goal, response = _response(dmp, time, dt)
    shift = start - taught_start
    goal = taught_goal + shift + (point - at - shift) / response
    return goal - point
