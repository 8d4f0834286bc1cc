r"""The joint transformation system as a first-order system, and its fast open loop.

With :math:`s = (y, \dot{y})` the transformation system (see :mod:`._formulation`) reads

.. math::

    \dot{s} = \begin{pmatrix} \dot{y} \\ b(t) + k\, y + d\, \dot{y} + p(y, \dot{y})
    \end{pmatrix}, \qquad k = -K / \tau^2, \quad d = -D / \tau,

where :math:`b(t) = (K g + s(x(t))) / \tau^2` is the *drive*: the goal pull plus the
phase-driven input, known in advance in open loop.  Without coupling the system is
linear time-invariant with a known input, so each integrator step is an affine map and
the whole rollout is a linear recurrence (:mod:`._recurrence`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ._integrators import ABM_HISTORY, START, Derivative, abm_step, advance, rk4_step
from ._recurrence import linear_recurrence

Coupling = Callable[[np.ndarray, np.ndarray], np.ndarray]
#: The drive at the nodes of a tick: arrays, one constant per node, or one array whose
#: first axis is the node.
Drive = Sequence[np.ndarray] | Sequence[float] | np.ndarray


def spring_derivative(k: float, d: float, drive: Drive,
                      coupling: Coupling | None = None) -> Derivative:
    """Derivative ``F(node, s)`` for states ``s`` (..., 2, D).

    ``drive[node]`` is :math:`b` at that node of the tick, broadcastable to (..., D);
    ``coupling(y, yd)`` returns an extra acceleration.
    """
    def derivative(node: int, s: np.ndarray) -> np.ndarray:
        y = s[..., 0, :]
        yd = s[..., 1, :]
        ydd = drive[node] + k * y + d * yd
        if coupling is not None:
            ydd = ydd + coupling(y, yd)
        return np.stack((yd, ydd), axis=-2)
    return derivative


def _affine_map(integrator: str, k: float, d: float, h: float,
                drive: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Transition matrix M and inputs U_n of one step, read off the step functions.

    The homogeneous part is the step applied to the identity with zero drive; the input
    part is the step applied to a zero state with the real drive, for all n at once.
    For ``"abm"`` the state is (s_n, F_{n-1}, F_{n-2}, F_{n-3}).
    """
    homogeneous = spring_derivative(k, d, (0.0, 0.0, 0.0))
    forced = spring_derivative(k, d, drive)
    zeros = np.zeros(drive[START].shape[:-1] + (2, drive[START].shape[-1]))
    if integrator != "abm":
        step = advance_once(integrator)
        return step(homogeneous, np.eye(2), h), step(forced, zeros, h)
    size = 2 * (ABM_HISTORY + 1)
    unit = np.eye(size)
    s, history = unit[:2], (unit[2:4], unit[4:6], unit[6:8])
    f_now = homogeneous(START, s)
    m = np.concatenate((abm_step(homogeneous, s, h, f_now, history), f_now) + history[:2])
    f_now = forced(START, zeros)
    blank = (zeros,) * ABM_HISTORY
    u = np.concatenate((abm_step(forced, zeros, h, f_now, blank), f_now) + blank[:2], axis=-2)
    return m, u


def advance_once(integrator: str) -> Callable[[Derivative, np.ndarray, float], np.ndarray]:
    """A one-step function without history (Euler or RK4)."""
    return lambda f, s, h: advance(integrator, f, s, h, ())[0]


def linear_rollout(integrator: str, s0: np.ndarray, h: float, k: float, d: float,
                   drive: Sequence[np.ndarray]) -> np.ndarray:
    """States (N + 1, 2, D) of N open-loop steps from ``s0`` (2, D).

    ``drive[node]`` (N, D) holds :math:`b` at that node of every tick.  The numbers are
    those of calling :func:`._integrators.advance` step by step.
    """
    n_steps = drive[START].shape[0]
    if integrator != "abm":
        m, u = _affine_map(integrator, k, d, h, drive)
        return linear_recurrence(m, u, s0, slice(0, 2))
    # ABM bootstraps with RK4 (as advance() does), then runs the 8-state recurrence.
    head: list[np.ndarray] = [s0]
    history: list[np.ndarray] = []
    for n in range(min(ABM_HISTORY, n_steps)):
        f = spring_derivative(k, d, [node[n] for node in drive])
        history.insert(0, f(START, head[-1]))
        head.append(rk4_step(f, head[-1], h))
    if n_steps <= ABM_HISTORY:
        return np.stack(head)
    m, u = _affine_map("abm", k, d, h, [node[ABM_HISTORY:] for node in drive])
    x0 = np.concatenate([head[-1]] + history)
    tail = linear_recurrence(m, u, x0, slice(0, 2))
    return np.concatenate((np.stack(head[:-1]), tail))

