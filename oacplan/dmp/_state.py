"""The state of a DMP between two control ticks."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class DMPState:
    """Everything :meth:`DMP.step` needs to continue a movement.

    A sequencer hands a movement over by starting the next DMP with
    ``next_dmp.initial_state(start=state.y, start_velocity=state.yd, ...)``
    (Pastor section III-C: position and velocity of the predecessor).  The acceleration
    is not a state of the second-order transformation system: it follows from position,
    velocity, phase and goal, so ``ydd`` here is an output, and the successor's first
    acceleration is what its own equation gives at the handed-over state.

    Attributes
    ----------
    t : float
        Time since the movement started.
    phase : float
        Canonical-system phase x (1 at the start, Ude eq. 6).
    y, yd, ydd : (D,)
        Position, velocity and acceleration.
    start : (D,)
        :math:`y_0` of the transformation system (Pastor eq. 6).
    goal : (D,)
        The goal in use (filtered towards ``goal_target``).
    goal_target : (D,)
        The last goal asked for.
    tau : float
        Temporal scaling.
    history : tuple of arrays (2, D)
        Past derivatives for the Adams-Bashforth-Moulton integrator, most recent
        first, made with step ``history_dt``.
    """

    t: float
    phase: float
    y: np.ndarray
    yd: np.ndarray
    ydd: np.ndarray
    start: np.ndarray
    goal: np.ndarray
    goal_target: np.ndarray
    tau: float
    history: tuple = field(default=(), repr=False)
    history_dt: float = 0.0
