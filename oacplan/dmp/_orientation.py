r"""The orientation transformation system, integrated in the goal's log-map chart.

Ude et al.'s quaternion DMP (their 2014 orientation paper, the form Pastor's
section IV-A leaves to post-normalization) replaces :math:`g - y` by
:math:`2 \log(g \bar{q})` and integrates :math:`\dot{q} = \tfrac12 \omega q` on the
sphere.  Writing the orientation as :math:`q = \exp(r / 2)\, g` with the rotation vector
:math:`r = 2 \log(q \bar{g})` makes the goal error exactly :math:`-r`, so with
:math:`\eta = \tau \omega`

.. math::

    \tau^2 \dot{\omega} = -K r - D \tau \omega + s(x), \qquad
    \dot{r} = J_l(r)^{-1} \omega,

where :math:`s(x)` is the formulation's input with :math:`e_0 = -r_0`.  This is exact,
not a linearization; the only nonlinearity left is the kinematics :math:`J_l^{-1}`.
The chart follows the quaternions' signs (:func:`._quaternion.log_rotation` with
``shortest=False``), so it holds for paths up to (not including) a full turn away from
the goal, where :math:`J_l^{-1}` is singular; a demonstration that turns the long way
round is reproduced the long way round.  Quaternions are
recovered as :math:`\exp(r/2) g`, so they are unit by construction.

The state (r, omega) is six floats and the steps are sequential, so the integrators are
written out in scalar float arithmetic here: NumPy's per-call cost on 3-vectors would
make an RK4 step about ten times slower (3 us here against some 30 us).  They are the formulas of
:mod:`._integrators` (a test checks they give the same numbers).
"""

from __future__ import annotations

import math
from typing import cast

from ._integrators import ABM_HISTORY

State = tuple[float, float, float, float, float, float]
Vector = tuple[float, float, float]

_SMALL_SQUARED = 1e-8


def derivative(r0: float, r1: float, r2: float, w0: float, w1: float, w2: float,
               b: Vector, k: float, d: float) -> State:
    r"""(r', omega') at (r, omega) with drive ``b`` = s(x) / tau^2 (floats: see above).

    :math:`J_l^{-1}(r)\, \omega = a\, \omega - \tfrac12 r \times \omega
    + c\, (r \cdot \omega)\, r` with :math:`a = (\theta/2) \cot(\theta/2)` and
    :math:`c = (1 - a) / \theta^2` (the identity
    :math:`r \times (r \times \omega) = r (r \cdot \omega) - \theta^2 \omega` turns
    :func:`._quaternion.left_jacobian_inverse` into this; series below 1e-4 rad).
    """
    t2 = r0 * r0 + r1 * r1 + r2 * r2
    if t2 < _SMALL_SQUARED:
        c = 1.0 / 12.0 + t2 / 720.0
        a = 1.0 - c * t2
    else:
        half = 0.5 * math.sqrt(t2)
        a = half / math.tan(half)
        c = (1.0 - a) / t2
    e = c * (r0 * w0 + r1 * w1 + r2 * w2)
    return (a * w0 - 0.5 * (r1 * w2 - r2 * w1) + e * r0,
            a * w1 - 0.5 * (r2 * w0 - r0 * w2) + e * r1,
            a * w2 - 0.5 * (r0 * w1 - r1 * w0) + e * r2,
            b[0] + k * r0 + d * w0,
            b[1] + k * r1 + d * w1,
            b[2] + k * r2 + d * w2)


def _rk4(s: State, h: float, k: float, d: float, bm: Vector, b1: Vector,
         k1: State) -> State:
    r0, r1, r2, w0, w1, w2 = s
    p0, p1, p2, q0, q1, q2 = k1
    g = 0.5 * h
    u0, u1, u2, v0, v1, v2 = derivative(r0 + g * p0, r1 + g * p1, r2 + g * p2,
                                        w0 + g * q0, w1 + g * q1, w2 + g * q2, bm, k, d)
    U0, U1, U2, V0, V1, V2 = derivative(r0 + g * u0, r1 + g * u1, r2 + g * u2,
                                        w0 + g * v0, w1 + g * v1, w2 + g * v2, bm, k, d)
    P0, P1, P2, Q0, Q1, Q2 = derivative(r0 + h * U0, r1 + h * U1, r2 + h * U2,
                                        w0 + h * V0, w1 + h * V1, w2 + h * V2, b1, k, d)
    c = h / 6.0
    return (r0 + c * (p0 + 2.0 * (u0 + U0) + P0), r1 + c * (p1 + 2.0 * (u1 + U1) + P1),
            r2 + c * (p2 + 2.0 * (u2 + U2) + P2), w0 + c * (q0 + 2.0 * (v0 + V0) + Q0),
            w1 + c * (q1 + 2.0 * (v1 + V1) + Q1), w2 + c * (q2 + 2.0 * (v2 + V2) + Q2))


def tick(integrator: str, s: State, h: float, k: float, d: float, b0: Vector, bm: Vector,
         b1: Vector, history: tuple[State, ...]) -> tuple[State, tuple[State, ...]]:
    """One step of ``integrator``; drives at the tick's start, middle and end.

    Same contract as :func:`._integrators.advance`.
    """
    f_now = derivative(*s, b0, k, d)
    if integrator == "euler":
        return cast(State, tuple([si + h * fi for si, fi in zip(s, f_now, strict=True)])), ()
    if integrator == "rk4":
        return _rk4(s, h, k, d, bm, b1, f_now), ()
    if len(history) < ABM_HISTORY:
        s_next = _rk4(s, h, k, d, bm, b1, f_now)
    else:
        f1, f2, f3 = history[:ABM_HISTORY]
        c = h / 24.0
        predicted = cast(State, tuple([
            s[i] + c * (55.0 * f_now[i] - 59.0 * f1[i] + 37.0 * f2[i] - 9.0 * f3[i])
            for i in range(6)]))
        f_end = derivative(*predicted, b1, k, d)
        s_next = cast(State, tuple([
            s[i] + c * (9.0 * f_end[i] + 19.0 * f_now[i] - 5.0 * f1[i] + f2[i])
            for i in range(6)]))
    return s_next, ((f_now,) + history)[:ABM_HISTORY]


def rollout(integrator: str, s0: State, h: float, k: float, d: float,
            b_start: list[Vector], b_middle: list[Vector], b_end: list[Vector]) -> list[State]:
    """States of ``len(b_start)`` steps from ``s0``; the same numbers as :func:`tick`."""
    states = [s0]
    s = s0
    if integrator == "rk4":
        # The hot loop of a Cartesian rollout: tick() without its dispatch.
        for b0, bm, b1 in zip(b_start, b_middle, b_end, strict=True):
            s = _rk4(s, h, k, d, bm, b1, derivative(*s, b0, k, d))
            states.append(s)
        return states
    history: tuple[State, ...] = ()
    for b0, bm, b1 in zip(b_start, b_middle, b_end, strict=True):
        s, history = tick(integrator, s, h, k, d, b0, bm, b1, history)
        states.append(s)
    return states
