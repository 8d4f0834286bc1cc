"""The joint-space DMP: D transformation systems sharing one phase."""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Sequence
from typing import cast

import numpy as np
from numpy.typing import ArrayLike

from ._basis import basis_centres, basis_widths, extended_forcing, with_ones
from ._canonical import DEFAULT_ALPHA_X, phase, phase_rate
from ._coupling import CouplingTerm, coupling_acceleration
from ._demonstration import demonstration_terms
from ._formulation import (
    DEFAULT_FORMULATION,
    DEFAULT_STIFFNESS,
    FORMULATIONS,
    critical_damping,
    drive,
)
from ._integrators import ABM_HISTORY, DEFAULT_INTEGRATOR, END, INTEGRATORS, START, advance
from ._io import load, save
from ._learning import solve_weights
from ._open_loop import Coupling, _affine_map, linear_rollout, spring_derivative
from ._state import DMPState
from ._trajectory import Trajectory
from ._validation import as_vector, choice, positive

#: Default gain :math:`\alpha_e` of phase stopping (1/m^2): 1 cm of tracking error slows
#: the phase by 10 %, 10 cm ten-fold.
DEFAULT_PHASE_STOP_GAIN = 1.0e3


def sample_times(dt: float, duration: float) -> np.ndarray:
    """Samples 0, dt, 2 dt, ... up to ``duration`` (inclusive within rounding)."""
    return np.arange(int(math.floor(duration / dt + 1e-9)) + 1) * dt


def stepped(dmp, state, n_steps: int, h: float, coupling, integrator: str) -> list:
    """``state`` and the ``n_steps`` states after it by ``dmp.step``: a rollout with
    coupling terms, which no closed form covers."""
    states = [state]
    for _ in range(n_steps):
        states.append(dmp.step(states[-1], h, coupling=coupling, integrator=integrator))
    return states


def half_step_phase(n_steps: int, h: float, tau: float, alpha_x: float) -> np.ndarray:
    """Phase (2 n + 1, 1) at 0, h/2, h, ...: even rows are samples, odd ones midpoints."""
    return phase(np.arange(2 * n_steps + 1) * (0.5 * h), tau, alpha_x)[:, None]


def tick_phases(phase_now: float, h: float, rate: float) -> np.ndarray:
    """Phase (3, 1) at the start, middle and end of a tick, decaying at ``rate``."""
    return np.array(((phase_now,), (phase_now * math.exp(-rate * (0.5 * h)),),
                     (phase_now * math.exp(-rate * h),)))


@functools.lru_cache(maxsize=64)
def tick_matrix(integrator: str, k: float, d: float, h: float, bootstrap: bool) -> np.ndarray:
    r"""One tick of the uncoupled transformation system as one matrix (read-only).

    Without coupling (or with a constant one, which is part of the drive) the system
    of :mod:`._open_loop` is linear, so a step of any of the integrators is

    .. math::

        \begin{pmatrix} s_{n+1} \\ F_n \end{pmatrix} = G
        \begin{pmatrix} s_n \\ F_{n-1} \\ F_{n-2} \\ F_{n-3} \\
        b_\mathrm{start} \\ b_\mathrm{middle} \\ b_\mathrm{end} \end{pmatrix}

    with every block (rows of) D columns; :math:`F_n` (the derivative at the tick's
    start, the Adams-Bashforth-Moulton history) and the past derivatives appear only for
    ``"abm"``, the past ones only once the history is full (not ``bootstrap``, when the
    step is RK4).  G is read off the integrators' own step functions by
    :func:`._open_loop._affine_map`, the matrices of the open-loop recurrence, so a
    closed-loop tick and a rollout compute the same map; a tick is then one product of
    a (2 or 4, 5 or 11) matrix instead of some thirty NumPy calls on (2, D) arrays.
    """
    unit_drive = tuple(np.eye(3)[:, node:node + 1] for node in range(3))   # (3, 1) each
    if integrator == "abm" and not bootstrap:
        m, u = _affine_map("abm", k, d, h, unit_drive)      # rows s_{n+1}, F_n, F_{n-1}, ...
        g = np.hstack((m, u[..., 0].T))[:4]
    else:
        m, u = _affine_map("euler" if integrator == "euler" else "rk4", k, d, h, unit_drive)
        g = np.hstack((m, u[..., 0].T))
        if integrator == "abm":
            zeros = np.zeros((3, 2, 1))
            f_now = np.hstack((spring_derivative(k, d, (0.0, 0.0, 0.0))(START, np.eye(2)),
                               spring_derivative(k, d, unit_drive)(START, zeros)[..., 0].T))
            g = np.vstack((g, f_now))
    g.flags.writeable = False
    return g


def tick_coupling(coupling: Sequence[CouplingTerm] | ArrayLike | None, n_dims: int,
                  tau: float) -> np.ndarray | Coupling | None:
    """The acceleration of ``coupling`` over a tick: None without coupling, an array (D,)
    for a term measured outside (constant over the tick), or the function of the state
    of :func:`._coupling.coupling_acceleration` for coupling terms."""
    if coupling is None:
        return None
    if isinstance(coupling, CouplingTerm) or (
            isinstance(coupling, Sequence)
            and all(isinstance(c, CouplingTerm) for c in coupling)):
        return coupling_acceleration(coupling, n_dims, tau)
    # not terms, so an acceleration measured outside
    return as_vector(cast("ArrayLike", coupling), n_dims, "coupling") / tau ** 2


class DMP:
    r"""A discrete dynamic movement primitive with D DOFs (Ude eq. 5-8, Pastor eq. 1-9).

    Usually made by :meth:`learn`.  The transformation system (see
    :mod:`oacplan.dmp._formulation`) is

    .. math::

        \tau^2 \ddot{y} = K (g - y) - D \tau \dot{y} + s(x) + p, \qquad
        \tau \dot{x} = -\alpha_x x,

    and a changed goal is approached through the goal filter
    :math:`\tau \dot{g} = \alpha_g (g_\mathrm{new} - g)` (Ijspeert et al.), so the
    acceleration does not jump.

    Parameters
    ----------
    weights : array (N, D)
        Forcing weights per basis function and DOF.
    start, goal : array (D,)
        The demonstration's start and goal (defaults of :meth:`rollout`).
    tau : float
        The demonstration's duration (default temporal scaling).
    formulation : {"pastor", "ude", "schaal"}
    stiffness : float
        K (Ude's :math:`\alpha_z \beta_z`), default 156.25.
    damping : float, optional
        D (Ude's :math:`\alpha_z`); default :math:`2\sqrt{K}` (critical damping).
    alpha_x : float
        Canonical-system rate; default :math:`\ln 100`, so :math:`x(\tau) = 0.01`.
    alpha_g : float, optional
        Goal-filter rate; default :math:`D / 2`.
    """

    def __init__(self, weights: ArrayLike, start: ArrayLike, goal: ArrayLike, tau: float, *,
                 formulation: str = DEFAULT_FORMULATION, stiffness: float = DEFAULT_STIFFNESS,
                 damping: float | None = None, alpha_x: float = DEFAULT_ALPHA_X,
                 alpha_g: float | None = None):
        weights = np.array(weights, dtype=float)
        if weights.ndim != 2 or weights.shape[0] < 2 or not np.all(np.isfinite(weights)):
            raise ValueError(f"weights: expected a finite array (N >= 2, D), got shape "
                             f"{weights.shape}")
        self.weights = weights
        self.start = as_vector(start, self.n_dims, "start")
        self.goal = as_vector(goal, self.n_dims, "goal")
        self.tau = positive(tau, "tau")
        self.formulation = choice(formulation, FORMULATIONS, "formulation")
        self.stiffness = positive(stiffness, "stiffness")
        self.damping = positive(critical_damping(self.stiffness) if damping is None
                                else damping, "damping")
        self.alpha_x = positive(alpha_x, "alpha_x")
        self.alpha_g = positive(0.5 * self.damping if alpha_g is None else alpha_g, "alpha_g")
        self.centres = basis_centres(self.n_basis, self.alpha_x)
        self.widths = basis_widths(self.centres)

    @property
    def n_dims(self) -> int:
        """Number of DOFs D."""
        return self.weights.shape[1]

    @property
    def n_basis(self) -> int:
        """Number of basis functions N."""
        return self.weights.shape[0]

    @classmethod
    def learn(cls, t: ArrayLike, y: ArrayLike, n_basis: int = 50,
              formulation: str = DEFAULT_FORMULATION, yd: ArrayLike | None = None,
              ydd: ArrayLike | None = None, *, stiffness: float = DEFAULT_STIFFNESS,
              damping: float | None = None, alpha_x: float = DEFAULT_ALPHA_X,
              alpha_g: float | None = None) -> DMP:
        """Learn from one demonstration by least squares (Ude eq. 9-10, Pastor eq. 8).

        Parameters
        ----------
        t : array (T,)
            Strictly increasing times (any spacing); ``tau = t[-1] - t[0]``.
        y : array (T, D) or (T,)
            Positions; start and goal are the first and last sample.
        yd, ydd : array (T, D), optional
            Velocities and accelerations; computed from ``y`` when not given
            (cubic-spline derivatives, non-uniform spacing allowed).
        """
        choice(formulation, FORMULATIONS, "formulation")
        stiffness = positive(stiffness, "stiffness")
        damping = critical_damping(stiffness) if damping is None else positive(damping,
                                                                                "damping")
        terms = demonstration_terms(t, y, yd, ydd, n_basis=n_basis, formulation=formulation,
                                    stiffness=stiffness, damping=damping,
                                    alpha_x=positive(alpha_x, "alpha_x"))
        return cls(solve_weights(terms.gram, terms.moment), terms.start, terms.goal,
                   terms.tau, formulation=formulation, stiffness=stiffness, damping=damping,
                   alpha_x=alpha_x, alpha_g=alpha_g)

    def forcing(self, x: ArrayLike) -> np.ndarray:
        """Forcing term f(x) (T, D) at phases ``x`` (T,) (Ude eq. 5)."""
        return extended_forcing(x, self._weights_with_ones(), self.centres, self.widths)

    def _weights_with_ones(self) -> np.ndarray:
        """:func:`._basis.with_ones` of the weights, kept while ``weights`` is the same
        array (a generalized copy gets its weights by assignment, see
        :mod:`._example_library`)."""
        cache = self.__dict__.get("_with_ones")
        if cache is None or cache[0] is not self.weights:
            cache = self._with_ones = (self.weights, with_ones(self.weights))
        return cache[1]

    def _drive(self, x: np.ndarray, goal: np.ndarray, start: np.ndarray, tau: float,
               f: np.ndarray | None = None) -> np.ndarray:
        """Drive :math:`b = (K g + s(x)) / \\tau^2` (T, D) at phases ``x`` (T, 1)."""
        f = self.forcing(x[:, 0]) if f is None else f
        return (self.stiffness * goal + drive(self.formulation, f, goal - start, x,
                                              self.stiffness)) / tau ** 2

    def initial_state(self, start: ArrayLike | None = None, goal: ArrayLike | None = None,
                      tau: float | None = None,
                      start_velocity: ArrayLike | None = None) -> DMPState:
        """The state at t = 0: phase 1, at ``start`` with ``start_velocity`` (default 0)."""
        start = self.start.copy() if start is None else as_vector(start, self.n_dims, "start")
        goal = self.goal.copy() if goal is None else as_vector(goal, self.n_dims, "goal")
        tau = self.tau if tau is None else positive(tau, "tau")
        yd = (np.zeros(self.n_dims) if start_velocity is None
              else as_vector(start_velocity, self.n_dims, "start_velocity"))
        ydd = self._acceleration(np.ones((1, 1)), goal, start, tau, start, yd)
        return DMPState(0.0, 1.0, start, yd, ydd, start, goal, goal.copy(), tau)

    def _acceleration(self, x: np.ndarray, goal: np.ndarray, start: np.ndarray, tau: float,
                      y: np.ndarray, yd: np.ndarray, f: np.ndarray | None = None) -> np.ndarray:
        spring = self._drive(x, goal, start, tau, f)[0]
        return spring - (self.stiffness / tau ** 2) * y - (self.damping / tau) * yd

    def step(self, state: DMPState, dt: float, *, goal: ArrayLike | None = None,
             coupling: Sequence[CouplingTerm] | ArrayLike | None = None,
             integrator: str = DEFAULT_INTEGRATOR, actual: ArrayLike | None = None,
             phase_stop_gain: float = DEFAULT_PHASE_STOP_GAIN) -> DMPState:
        r"""Advance one control tick of length ``dt``; returns the new state.

        Parameters
        ----------
        state : DMPState
            From :meth:`initial_state` or the previous :meth:`step`.
        goal : array (D,), optional
            A new goal; the goal in use moves towards it by the goal filter
            :math:`\tau \dot{g} = \alpha_g (g_\mathrm{new} - g)`, solved exactly and
            held constant within each tick.
        coupling : sequence of CouplingTerm, or array (D,), optional
            Terms evaluated at every integrator node, or a term measured outside and held
            over the tick; both in Pastor's units of :math:`\tau \dot{v}` (eq. 9).
        integrator : {"rk4", "euler", "abm"}
        actual : array (D,), optional
            Measured position; enables phase stopping (see :mod:`._canonical`).
        """
        h = positive(dt, "dt")
        choice(integrator, INTEGRATORS, "integrator")
        target = state.goal_target if goal is None else as_vector(goal, self.n_dims, "goal")
        error = 0.0
        if actual is not None:
            e = as_vector(actual, self.n_dims, "actual") - state.y
            error = math.sqrt(float(e @ e))
        x = tick_phases(state.phase, h, phase_rate(state.tau, self.alpha_x, error,
                                                   phase_stop_gain))
        return self._advance(state, h, target, tick_coupling(coupling, self.n_dims, state.tau),
                             integrator, x, self.forcing(x[:, 0]))

    def _advance(self, state: DMPState, h: float, target: np.ndarray, extra, integrator: str,
                 x: np.ndarray, f: np.ndarray, b: np.ndarray | None = None) -> DMPState:
        """One tick from validated arguments, with the tick's phases ``x`` (3, 1) and
        forcing values ``f`` (3, D) (shared with the orientation by a Cartesian DMP, which
        may pass the drive ``b`` (3, D) at the state's goal too).

        ``extra`` is :func:`tick_coupling`'s: None or a constant acceleration take the
        linear tick of :func:`tick_matrix`, terms of the state the integrators'
        derivative calls (the same formulas).
        """
        tau = state.tau
        b = self._drive(x, state.goal, state.start, tau, f) if b is None else b
        history = state.history if state.history_dt == h else ()
        k, d = -self.stiffness / tau ** 2, -self.damping / tau
        if extra is None or isinstance(extra, np.ndarray):
            full = integrator == "abm" and len(history) >= ABM_HISTORY
            g = tick_matrix(integrator, k, d, h, not full)
            nodes = b if extra is None else b + extra
            inputs = ((state.y, state.yd),) + (history[:ABM_HISTORY] if full else ()) + (nodes,)
            out = g @ np.concatenate(inputs)
            s = out[:2]
            history = ((out[2:4],) + history)[:ABM_HISTORY] if integrator == "abm" else ()
        else:
            derivative = spring_derivative(k, d, b, extra)
            s, history = advance(integrator, derivative, np.stack((state.y, state.yd)), h,
                                 history)
        # The goal filter and the acceleration at the tick's end in float arithmetic, the
        # formulas of _drive element by element: the vectors have a few elements, where a
        # NumPy call costs more than its arithmetic (and the numbers are the same).
        stiffness, tau_squared = self.stiffness, tau ** 2
        x_end, targets = float(x[END, 0]), target.tolist()
        delta = [g - t for g, t in zip(state.goal.tolist(), targets, strict=True)]
        if any(delta):
            decay = math.exp(-self.alpha_g * h / tau)
            goals = [t + e * decay for t, e in zip(targets, delta, strict=True)]
            spring = [(stiffness * g + drive(self.formulation, f_end, g - y0, x_end,
                                             stiffness)) / tau_squared
                      for g, y0, f_end in zip(goals, state.start.tolist(), f[END].tolist(),
                                              strict=True)]
            new_goal = np.array(goals)
        else:                   # the goal rests: the drive at the end is b's last row
            new_goal, spring = target, b[END].tolist()
        c_y, c_yd = stiffness / tau_squared, self.damping / tau
        ydd = [a - c_y * p - c_yd * v
               for a, p, v in zip(spring, s[0].tolist(), s[1].tolist(), strict=True)]
        if isinstance(extra, np.ndarray):
            ydd = [a + e for a, e in zip(ydd, extra.tolist(), strict=True)]
        elif extra is not None:
            ydd = [a + e for a, e in zip(ydd, extra(s[0], s[1]).tolist(), strict=True)]
        return DMPState(state.t + h, x_end, s[0], s[1], np.array(ydd), state.start,
                        new_goal, target, tau, history, h)

    def rollout(self, dt: float = 0.002, start: ArrayLike | None = None,
                goal: ArrayLike | None = None, tau: float | None = None,
                duration: float | None = None, integrator: str = DEFAULT_INTEGRATOR,
                start_velocity: ArrayLike | None = None,
                coupling: Sequence[CouplingTerm] | None = None) -> Trajectory:
        """Open-loop trajectory sampled at 0, dt, 2 dt, ... up to ``duration`` (default tau).

        Without coupling the whole rollout is one linear recurrence run in C
        (:mod:`._recurrence`), with the same numbers as :meth:`step` called in a loop;
        with coupling terms it is that loop.  The first sample is
        :meth:`initial_state`, whose acceleration has no coupling term (the coupling
        enters from the first tick on, as in :meth:`step`).
        """
        h = positive(dt, "dt")
        choice(integrator, INTEGRATORS, "integrator")
        state = self.initial_state(start, goal, tau, start_velocity)
        duration = state.tau if duration is None else positive(duration, "duration")
        t = sample_times(h, duration)
        if coupling:
            states = stepped(self, state, t.shape[0] - 1, h, coupling, integrator)
            return Trajectory(t, *(np.array([getattr(s, name) for s in states])
                                   for name in ("y", "yd", "ydd")))
        return self._linear_rollout(state, t, h, integrator)

    def _linear_rollout(self, state: DMPState, t: np.ndarray, h: float, integrator: str,
                        f: np.ndarray | None = None) -> Trajectory:
        """Open loop by the linear recurrence; ``f`` is the forcing term on the
        half-step grid of :func:`half_step_phase` when the caller has it already."""
        tau, goal, start = state.tau, state.goal, state.start
        x = half_step_phase(t.shape[0] - 1, h, tau, self.alpha_x)
        b = self._drive(x, goal, start, tau, f)
        nodes = (b[0:-1:2], b[1::2], b[2::2])
        s = linear_rollout(integrator, np.stack((state.y, state.yd)), h,
                           -self.stiffness / tau ** 2, -self.damping / tau, nodes)
        y, yd = s[:, 0], s[:, 1]
        ydd = b[0::2] - (self.stiffness / tau ** 2) * y - (self.damping / tau) * yd
        return Trajectory(t, y, yd, ydd)

    def save(self, path: str | os.PathLike) -> None:
        """Write weights and parameters to an NPZ file (see :mod:`._io`)."""
        save(self, path)

    @classmethod
    def load(cls, path: str | os.PathLike) -> DMP:
        """Read a DMP written by :meth:`save`."""
        return load(path, cls)

    @classmethod
    def from_parameters(cls, parameters: dict) -> DMP:
        """The inverse of :meth:`parameters`."""
        p = dict(parameters)
        return cls(p.pop("weights"), p.pop("start"), p.pop("goal"), p.pop("tau"), **p)

    def parameters(self) -> dict:
        """Everything that defines this DMP, as arrays and plain values."""
        return {"weights": self.weights, "start": self.start, "goal": self.goal,
                "tau": self.tau, "formulation": self.formulation,
                "stiffness": self.stiffness, "damping": self.damping,
                "alpha_x": self.alpha_x, "alpha_g": self.alpha_g}
