"""The Cartesian DMP: position, unit-quaternion orientation and optional gripper DOFs."""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike

from . import _orientation
from . import _quaternion as quat
from ._basis import basis_matrix, extended_forcing, forcing, with_ones
from ._canonical import DEFAULT_ALPHA_X, phase, phase_rate
from ._coupling import CouplingTerm
from ._dmp import (
    DEFAULT_PHASE_STOP_GAIN,
    DMP,
    half_step_phase,
    sample_times,
    stepped,
    tick_coupling,
    tick_phases,
)
from ._formulation import (
    DEFAULT_FORMULATION,
    DEFAULT_STIFFNESS,
    check_goal_scaling,
    drive,
    forcing_targets,
)
from ._integrators import DEFAULT_INTEGRATOR, INTEGRATORS
from ._io import load, save
from ._learning import derivatives, solve_weights
from ._state import DMPState
from ._trajectory import CartesianTrajectory
from ._validation import (
    as_quaternion,
    as_quaternions,
    as_samples,
    as_times,
    as_vector,
    choice,
    positive,
)

#: The orientation's goal in its own chart.
_ORIGIN = np.zeros(3)


class _PositionOnly(CouplingTerm):
    """A coupling term on the 3 position DOFs of the linear part (gripper DOFs get 0)."""

    def __init__(self, term: CouplingTerm, n_gripper: int):
        self.term, self.padding = term, np.zeros(n_gripper)

    def __call__(self, y: np.ndarray, v: np.ndarray) -> np.ndarray:
        return np.concatenate((self.term(y[:3], v[:3]), self.padding))


@dataclass(frozen=True)
class CartesianState:
    """State of a Cartesian DMP between control ticks (see :class:`DMPState`).

    ``linear`` holds position (first 3) and gripper DOFs; the orientation is
    ``quaternion`` with base-frame ``angular_velocity``.  To hand a movement over, start
    the next DMP with this state's position, quaternion and velocities.
    """

    linear: DMPState
    quaternion: np.ndarray
    angular_velocity: np.ndarray
    angular_acceleration: np.ndarray
    start_quaternion: np.ndarray
    goal_quaternion: np.ndarray
    goal_quaternion_target: np.ndarray
    history: tuple = field(default=(), repr=False)
    history_key: tuple = field(default=(), repr=False)

    @property
    def t(self) -> float:
        return self.linear.t

    @property
    def position(self) -> np.ndarray:
        return self.linear.y[:3]

    @property
    def velocity(self) -> np.ndarray:
        return self.linear.yd[:3]

    @property
    def gripper(self) -> np.ndarray:
        return self.linear.y[3:]


class CartesianDMP:
    r"""Position (3) + orientation (unit quaternion, w x y z) + gripper DOFs (G).

    Position and gripper are one joint :class:`DMP` (``linear``); the orientation is
    integrated with log/exp maps in the goal's chart (see :mod:`._orientation`), never
    as four separate quaternion components.  Both share the phase, the formulation and
    K, D.

    Parameters
    ----------
    linear : DMP
        The position + gripper part (3 + G DOFs).
    orientation_weights : array (N, 3)
    start_quaternion, goal_quaternion : array (4,)
    """

    def __init__(self, linear: DMP, orientation_weights: ArrayLike,
                 start_quaternion: ArrayLike, goal_quaternion: ArrayLike):
        if linear.n_dims < 3:
            raise ValueError(f"linear: expected at least 3 DOFs (position), got {linear.n_dims}")
        weights = np.array(orientation_weights, dtype=float)
        if weights.shape != (linear.n_basis, 3) or not np.all(np.isfinite(weights)):
            raise ValueError(f"orientation_weights: expected a finite array of shape "
                             f"({linear.n_basis}, 3), got {weights.shape}")
        self.linear = linear
        self.orientation_weights = weights
        self.start_quaternion = as_quaternion(start_quaternion, "start_quaternion")
        self.goal_quaternion = as_quaternion(goal_quaternion, "goal_quaternion")

    @property
    def n_gripper(self) -> int:
        """Number of gripper DOFs G."""
        return self.linear.n_dims - 3

    @property
    def tau(self) -> float:
        return self.linear.tau

    @classmethod
    def learn(cls, t: ArrayLike, position: ArrayLike, quaternion: ArrayLike,
              gripper: ArrayLike | None = None, n_basis: int = 50,
              formulation: str = DEFAULT_FORMULATION, *,
              stiffness: float = DEFAULT_STIFFNESS, damping: float | None = None,
              alpha_x: float = DEFAULT_ALPHA_X, alpha_g: float | None = None) -> CartesianDMP:
        """Learn from one demonstration: ``t`` (T,), ``position`` (T, 3), ``quaternion``
        (T, 4) in (w, x, y, z), ``gripper`` (T, G) optional.

        Quaternion signs may flip between samples (q and -q): they are made continuous
        first.  Angular velocities come from the rotation vectors
        :math:`r_j = 2\\log(q_j \\bar{g})` as :math:`\\omega = J_l(r)\\, \\dot{r}`, with the
        spline derivatives as positions (non-uniform times allowed).
        """
        t = as_times(t, "t")
        position = as_samples(position, t.shape[0], "position", 3)
        q = as_quaternions(quaternion, t.shape[0], "quaternion")
        joint = position if gripper is None else np.hstack(
            (position, as_samples(gripper, t.shape[0], "gripper")))
        linear = DMP.learn(t, joint, n_basis, formulation, stiffness=stiffness,
                           damping=damping, alpha_x=alpha_x, alpha_g=alpha_g)
        goal = q[-1]
        r = CartesianDMP._chart(q, goal)
        omega = quat.left_jacobian(r, derivatives(t, r)[0])
        omega_d = derivatives(t, omega)[0]
        check_goal_scaling(linear.formulation, -r[0], "quaternion")
        x = phase(t - t[0], linear.tau, linear.alpha_x)
        phi = basis_matrix(x, linear.centres, linear.widths)
        f_target = forcing_targets(linear.formulation, -r, -r[0], omega, omega_d, x[:, None],
                                   linear.tau, linear.stiffness, linear.damping)
        weights = solve_weights(phi.T @ phi, phi.T @ f_target)
        return cls(linear, weights, q[0], goal)

    def initial_state(self, start_position: ArrayLike | None = None,
                      start_quaternion: ArrayLike | None = None,
                      start_gripper: ArrayLike | None = None,
                      goal_position: ArrayLike | None = None,
                      goal_quaternion: ArrayLike | None = None,
                      goal_gripper: ArrayLike | None = None, tau: float | None = None,
                      start_velocity: ArrayLike | None = None,
                      start_angular_velocity: ArrayLike | None = None,
                      start_gripper_velocity: ArrayLike | None = None) -> CartesianState:
        """The state at t = 0 (defaults: the demonstration's start and goal, at rest)."""
        lin = self.linear
        start = self._joint(start_position, start_gripper, lin.start, "start_position",
                            "start_gripper")
        goal = self._joint(goal_position, goal_gripper, lin.goal, "goal_position",
                           "goal_gripper")
        velocity = self._joint(start_velocity, start_gripper_velocity, np.zeros(lin.n_dims),
                               "start_velocity", "start_gripper_velocity")
        linear = lin.initial_state(start, goal, tau, velocity)
        # Signs: a given goal takes the sign nearest the learned goal, a given start the
        # one nearest the goal (the short way round); the learned start keeps the sign of
        # the demonstration, so the demonstration's own way round is reproduced.
        g = (self.goal_quaternion if goal_quaternion is None
             else _aligned(as_quaternion(goal_quaternion, "goal_quaternion"),
                           self.goal_quaternion))
        q0 = (self.start_quaternion if start_quaternion is None
              else _aligned(as_quaternion(start_quaternion, "start_quaternion"), g))
        omega = (np.zeros(3) if start_angular_velocity is None
                 else as_vector(start_angular_velocity, 3, "start_angular_velocity"))
        state = CartesianState(linear, q0, omega, np.zeros(3), q0, g, g)
        r = self._chart(q0, g)
        b = self._orientation_drive(np.ones((1, 1)), -r, linear.tau)[0]
        return replace(state, angular_acceleration=self._angular_acceleration(
            r, omega, b, linear.tau))

    def _joint(self, position: ArrayLike | None, gripper: ArrayLike | None,
               default: np.ndarray, position_name: str, gripper_name: str) -> np.ndarray:
        """Position (3,) and gripper (G,) arguments as one vector of the linear part."""
        joint = default.copy()
        if position is not None:
            joint[:3] = as_vector(position, 3, position_name)
        if gripper is not None:
            joint[3:] = as_vector(gripper, self.n_gripper, gripper_name)
        return joint

    @staticmethod
    def _chart(q: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """Rotation vector r = 2 log(q conj(goal)) of ``q`` in the goal's chart.

        The branch follows the signs of ``q`` and ``goal`` (angle up to 2 pi), so a
        demonstration or movement that passes half a turn from the goal stays continuous;
        :meth:`initial_state` picks the signs.
        """
        return quat.log_rotation(quat.multiply(q, quat.conjugate(goal)), shortest=False)

    def _orientation_drive(self, x: np.ndarray, e0: np.ndarray, tau: float,
                           f: np.ndarray | None = None) -> np.ndarray:
        """s(x) / tau^2 (T, 3) for the orientation (goal error -r is in the spring)."""
        lin = self.linear
        if f is None:
            f = forcing(x[:, 0], self.orientation_weights, lin.centres, lin.widths)
        return drive(lin.formulation, f, e0, x, lin.stiffness) / tau ** 2

    def _angular_acceleration(self, r: np.ndarray, omega: np.ndarray, b: np.ndarray,
                              tau: float) -> np.ndarray:
        return b - (self.linear.stiffness / tau ** 2) * r - (self.linear.damping / tau) * omega

    def step(self, state: CartesianState, dt: float, *, goal_position: ArrayLike | None = None,
             goal_quaternion: ArrayLike | None = None, goal_gripper: ArrayLike | None = None,
             coupling: Sequence[CouplingTerm] | ArrayLike | None = None,
             integrator: str = DEFAULT_INTEGRATOR, actual_position: ArrayLike | None = None,
             phase_stop_gain: float = DEFAULT_PHASE_STOP_GAIN) -> CartesianState:
        """One control tick (see :meth:`DMP.step`).

        ``coupling`` acts on the position (terms of 3-D position, or an array (3,));
        phase stopping uses the position error to ``actual_position``.  The orientation
        goal is filtered along the geodesic and held within a tick; while it moves, the
        orientation's Adams-Bashforth-Moulton history restarts (its chart moved).
        """
        h = positive(dt, "dt")
        choice(integrator, INTEGRATORS, "integrator")
        dmp, lin, tau = self.linear, state.linear, state.linear.tau
        target = lin.goal_target
        if goal_position is not None or goal_gripper is not None:
            target = target.copy()
            if goal_position is not None:
                target[:3] = as_vector(goal_position, 3, "goal_position")
            if goal_gripper is not None:
                target[3:] = as_vector(goal_gripper, self.n_gripper, "goal_gripper")
        error = 0.0
        if actual_position is not None:
            e = as_vector(actual_position, 3, "actual_position") - lin.y[:3]
            error = math.sqrt(float(e @ e))
        x = tick_phases(lin.phase, h, phase_rate(tau, dmp.alpha_x, error, phase_stop_gain))
        # One forcing evaluation for both parts: they share the phase and the basis.
        n = dmp.n_dims
        f = extended_forcing(x[:, 0], self._weights_with_ones(), dmp.centres, dmp.widths)
        # And one drive: in the goal's chart the orientation's goal is 0 and its start
        # r0, so (K g + s(x)) / tau^2 of both is that of the joint vectors below.
        g = tuple(state.goal_quaternion.tolist())
        r0 = _chart_tuple(tuple(state.start_quaternion.tolist()), g)
        b = dmp._drive(x, np.concatenate((lin.goal, _ORIGIN)), np.concatenate((lin.start, r0)),
                       tau, f)
        new_linear = dmp._advance(lin, h, target, tick_coupling(
            self._linear_coupling(coupling), n, tau), integrator, x, f[:, :n], b[:, :n])
        # Orientation, in the chart of the goal in use, in float arithmetic (a tick's
        # quaternions are single 4-vectors).
        b_start, b_middle, b_end = b[:, n:].tolist()
        r = _chart_tuple(tuple(state.quaternion.tolist()), g)
        key = (h, g)
        history = state.history if state.history_key == key else ()
        k, d = dmp.stiffness / tau ** 2, dmp.damping / tau
        s, history = _orientation.tick(integrator, r + tuple(state.angular_velocity.tolist()),
                                       h, -k, -d, b_start, b_middle, b_end, history)
        r_new, omega = s[:3], s[3:]
        q_target = (state.goal_quaternion_target if goal_quaternion is None
                    else _aligned(as_quaternion(goal_quaternion, "goal_quaternion"),
                                  state.goal_quaternion))
        blend = 1.0 - math.exp(-dmp.alpha_g * h / tau)
        c0, c1, c2 = _chart_tuple(tuple(q_target.tolist()), g)
        new_goal = quat.multiply_tuple(quat.exp_rotation_tuple(
            (blend * c0, blend * c1, blend * c2)), g)
        q = quat.multiply_tuple(quat.exp_rotation_tuple(r_new), g)
        p0, p1, p2, p3 = state.quaternion.tolist()
        if q[0] * p0 + q[1] * p1 + q[2] * p2 + q[3] * p3 < 0.0:   # the sign of the last tick
            q = (-q[0], -q[1], -q[2], -q[3])
        acceleration = [bi - k * ri - d * wi
                        for bi, ri, wi in zip(b_end, r_new, omega, strict=True)]
        return CartesianState(new_linear, np.array(q), np.array(omega), np.array(acceleration),
                              state.start_quaternion, np.array(new_goal), q_target, history,
                              key)

    def _weights_with_ones(self) -> np.ndarray:
        """Both parts' weights (N, D + 3) with a column of ones (see
        :meth:`DMP._weights_with_ones`), for one forcing evaluation per tick."""
        lin, rot = self.linear.weights, self.orientation_weights
        cache = self.__dict__.get("_with_ones")
        if cache is None or cache[0] is not lin or cache[1] is not rot:
            cache = self._with_ones = (lin, rot, with_ones(np.hstack((lin, rot))))
        return cache[2]

    def _linear_coupling(self, coupling):
        if coupling is None:
            return None
        if isinstance(coupling, CouplingTerm):
            coupling = [coupling]
        if isinstance(coupling, Sequence) and all(isinstance(c, CouplingTerm) for c in coupling):
            return [_PositionOnly(c, self.n_gripper) for c in coupling]
        return np.concatenate((as_vector(coupling, 3, "coupling"), np.zeros(self.n_gripper)))

    def rollout(self, dt: float = 0.002, start_position: ArrayLike | None = None,
                start_quaternion: ArrayLike | None = None,
                start_gripper: ArrayLike | None = None,
                goal_position: ArrayLike | None = None,
                goal_quaternion: ArrayLike | None = None,
                goal_gripper: ArrayLike | None = None, tau: float | None = None,
                duration: float | None = None, integrator: str = DEFAULT_INTEGRATOR,
                start_velocity: ArrayLike | None = None,
                start_angular_velocity: ArrayLike | None = None,
                start_gripper_velocity: ArrayLike | None = None,
                coupling: Sequence[CouplingTerm] | None = None) -> CartesianTrajectory:
        """Open-loop trajectory at 0, dt, ... up to ``duration`` (default tau).

        Position and gripper run as one linear recurrence (see :meth:`DMP.rollout`), the
        orientation as a scalar loop in the goal's chart; with coupling terms (on the
        position) it is :meth:`step` in a loop.  Same numbers as :meth:`step`.
        """
        h = positive(dt, "dt")
        choice(integrator, INTEGRATORS, "integrator")
        state = self.initial_state(start_position, start_quaternion, start_gripper,
                                   goal_position, goal_quaternion, goal_gripper, tau,
                                   start_velocity, start_angular_velocity,
                                   start_gripper_velocity)
        tau = state.linear.tau
        duration = tau if duration is None else positive(duration, "duration")
        t = sample_times(h, duration)
        if coupling:
            states = stepped(self, state, t.shape[0] - 1, h, coupling, integrator)
            return _trajectory(t, [s.linear.y for s in states], [s.linear.yd for s in states],
                               [s.linear.ydd for s in states], [s.quaternion for s in states],
                               [s.angular_velocity for s in states],
                               [s.angular_acceleration for s in states])
        lin = self.linear
        x = half_step_phase(t.shape[0] - 1, h, tau, lin.alpha_x)
        f = extended_forcing(x[:, 0], self._weights_with_ones(), lin.centres, lin.widths)
        joint = lin._linear_rollout(state.linear, t, h, integrator, f[:, :lin.n_dims])
        g = state.goal_quaternion
        r0 = self._chart(state.quaternion, g)
        b = self._orientation_drive(x, -self._chart(state.start_quaternion, g), tau,
                                    f[:, lin.n_dims:])
        nodes = b.tolist()
        chart = np.array(_orientation.rollout(
            integrator, tuple(r0.tolist() + state.angular_velocity.tolist()), h,
            -lin.stiffness / tau ** 2, -lin.damping / tau, nodes[0:-1:2], nodes[1::2],
            nodes[2::2]))
        r, omega = chart[:, :3], chart[:, 3:]
        q = quat.make_continuous(quat.multiply(quat.exp_rotation(r), g))
        if float(q[0] @ state.quaternion) < 0.0:
            q = -q
        return _trajectory(t, joint.y, joint.yd, joint.ydd, q, omega,
                           self._angular_acceleration(r, omega, b[0::2], tau))

    def save(self, path: str | os.PathLike) -> None:
        """Write weights and parameters to an NPZ file."""
        save(self, path)

    @classmethod
    def load(cls, path: str | os.PathLike) -> CartesianDMP:
        """Read a CartesianDMP written by :meth:`save`."""
        return load(path, cls)

    def parameters(self) -> dict:
        """Everything that defines this DMP, as arrays and plain values."""
        return {**self.linear.parameters(), "orientation_weights": self.orientation_weights,
                "start_quaternion": self.start_quaternion,
                "goal_quaternion": self.goal_quaternion}

    @classmethod
    def from_parameters(cls, parameters: dict) -> CartesianDMP:
        """The inverse of :meth:`parameters`."""
        p = dict(parameters)
        orientation = [p.pop(k) for k in ("orientation_weights", "start_quaternion",
                                          "goal_quaternion")]
        return cls(DMP.from_parameters(p), *orientation)


def _chart_tuple(q: tuple[float, ...], goal: tuple[float, ...]) -> tuple[float, ...]:
    """:meth:`CartesianDMP._chart` of one quaternion, in float arithmetic."""
    w, x, y, z = goal
    return quat.log_rotation_tuple(quat.multiply_tuple(q, (w, -x, -y, -z)), shortest=False)


def _aligned(q: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``q`` or ``-q``, whichever is nearer ``reference`` (the same rotation)."""
    return q if float(q @ reference) >= 0.0 else -q


def _trajectory(t, y, yd, ydd, q, omega, omega_d) -> CartesianTrajectory:
    y, yd, ydd = np.asarray(y), np.asarray(yd), np.asarray(ydd)
    return CartesianTrajectory(t, y[:, :3], np.asarray(q), y[:, 3:], yd[:, :3],
                               np.asarray(omega), yd[:, 3:], ydd[:, :3], np.asarray(omega_d),
                               ydd[:, 3:])
