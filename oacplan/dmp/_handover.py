r"""The hand-over of a DMP sequence: what a successor takes over from its predecessor
(Pastor section III-C), used by :mod:`._sequencer`.

Position and velocity are not enough for a continuous acceleration.  At its first
instant (phase :math:`x = 1`, :math:`y = y_0`) the successor's transformation system
gives

.. math::

    \tau^2 \ddot{y}(0) = K (g - y_0) - D \tau \dot{y}_\mathrm{pred} + s(1),

which for Pastor eq. 6 is :math:`-D \tau \dot{y}_\mathrm{pred} + K f(1)`: the goal and
start terms cancel there (that is why eq. 6 has the start term), but the damping of the
handed-over velocity is not cancelled, and the predecessor's own acceleration is not
taken over.  With :math:`D = 2\sqrt{K} = 25` this is an acceleration jump of tens of
m/s^2 for a hand-over at 1 m/s.  The successor therefore also takes over the
acceleration: the weights of its *leading* basis functions -- those centred in its first
:data:`RELAX` seconds -- are offset by one constant per DOF, scaled so that the forcing
value at phase 1 changes by :math:`\delta`,

.. math::

    w_i \to w_i + \frac{\sum_k \Psi_k(1)}{\sum_{j < n} \Psi_j(1)}\,\delta
    \quad (i < n), \qquad
    f(1) \to f(1) + \delta,

chosen so that :math:`\ddot{y}_\mathrm{succ}(0) = \ddot{y}_\mathrm{pred}(t_s)`.  The
added term fades with those basis functions, within about :data:`RELAX` seconds of the
switch, whatever the successor's tau: the predecessor's acceleration (a lift braking
at its end) is continued, not carried through the successor's whole movement.  (A
constant offset of every weight, :math:`f \to f + \delta x`, decays only with the
phase: handed from a braking lift, -3 m/s^2 into a 5.3 s pour, it carried the hand
18 cm down.)  Because it is a weight offset, the successor is an ordinary DMP: its
open-loop rollout is the core's vectorized one, and goal changes, coupling terms and
phase stopping act on it as on any DMP.  The input :math:`s` is linear in :math:`f`, so
:math:`\delta = \tau^2 (\ddot{y}_\mathrm{pred} - \ddot{y}_0) / (\partial s / \partial f)`
with :math:`\partial s / \partial f = K` (``"pastor"``), :math:`1` (``"ude"``),
:math:`g - y_0` (``"schaal"``; where that is zero the forcing term cannot act and the
DOF keeps the mismatch).  The orientation of a :class:`CartesianDMP` is handed over
the same way with its angular velocity and acceleration (in the successor's goal chart).
With coupling terms the *total* acceleration is matched: the term's value at the
switching state with the successor's tau is subtracted.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ._basis import basis_matrix
from ._cartesian import CartesianDMP, CartesianState
from ._coupling import coupling_acceleration
from ._dmp import DMP
from ._formulation import drive
from ._state import DMPState


def linear_part(dmp: DMP | CartesianDMP) -> DMP:
    """The position (and gripper) DMP of either kind."""
    return dmp.linear if isinstance(dmp, CartesianDMP) else dmp


def linear_state(state: DMPState | CartesianState) -> DMPState:
    """The position (and gripper) state of either kind."""
    return state.linear if isinstance(state, CartesianState) else state


def start_of(state: DMPState | CartesianState) -> dict:
    """Start keywords of ``initial_state`` that continue from ``state``."""
    if isinstance(state, CartesianState):
        lin = state.linear
        return {"start_position": lin.y[:3], "start_quaternion": state.quaternion,
                "start_gripper": lin.y[3:], "start_velocity": lin.yd[:3],
                "start_angular_velocity": state.angular_velocity,
                "start_gripper_velocity": lin.yd[3:]}
    return {"start": state.y, "start_velocity": state.yd}


#: s after the switch within which the taken-over acceleration fades (the leading basis
#: functions' span; at least the first basis function).
RELAX = 0.2


@dataclass(frozen=True)
class Target:
    """What a successor takes over: start keywords and the accelerations to match."""

    start: dict
    acceleration: np.ndarray
    angular_acceleration: np.ndarray | None

    @staticmethod
    def of_state(state, acceleration=None, angular_acceleration=None) -> Target:
        lin = linear_state(state)
        linear = lin.ydd if acceleration is None else vector(acceleration, lin.ydd,
                                                              "start_acceleration")
        if isinstance(state, CartesianState):
            angular = (state.angular_acceleration if angular_acceleration is None else
                       vector(angular_acceleration, state.angular_acceleration,
                               "start_angular_acceleration"))
            return Target(start_of(state), linear, angular)
        if angular_acceleration is not None:
            raise ValueError("start_angular_acceleration: only for a CartesianDMP chain")
        return Target(start_of(state), linear, None)


def vector(value, like: np.ndarray, name: str) -> np.ndarray:
    value = np.array(value, dtype=float).reshape(-1)
    if value.shape != like.shape or not np.all(np.isfinite(value)):
        raise ValueError(f"{name}: expected a finite vector of length {like.shape[0]}, "
                         f"got shape {value.shape}")
    return value


def offset(formulation: str, stiffness: float, e0: np.ndarray, tau: float,
            mismatch: np.ndarray) -> np.ndarray:
    """Weight offset delta (D,) that changes the acceleration at phase 1 by ``mismatch``.

    :math:`\\ddot{y}` depends on the forcing value through :math:`s(x) / \\tau^2`, linear
    in :math:`f`; its slope is taken from the formulation itself (:func:`drive`).
    """
    one = np.ones((1, 1))
    slope = (drive(formulation, np.ones((1, e0.shape[0])), e0, one, stiffness)
             - drive(formulation, np.zeros((1, e0.shape[0])), e0, one, stiffness))[0]
    slope = slope / tau ** 2
    usable = np.abs(slope) > 1e-12
    return np.where(usable, mismatch / np.where(usable, slope, 1.0), 0.0)


def leading(base: DMP, tau: float) -> np.ndarray:
    """Weight profile (N,) over the basis functions centred in the first :data:`RELAX`
    seconds, scaled so that it adds exactly 1 to the forcing value at phase 1."""
    times = -np.log(base.centres) / base.alpha_x * tau      # when each centre is passed
    profile = (times <= RELAX).astype(float)
    profile[0] = 1.0
    at_start = basis_matrix(np.ones(1), base.centres, base.widths)[0]
    return profile / float(at_start @ profile)


def take_over(dmp: DMP | CartesianDMP, tau: float | None, goal: dict, target: Target,
              coupling) -> tuple[DMP | CartesianDMP, DMPState | CartesianState, np.ndarray]:
    """``dmp`` (a segment with temporal scaling ``tau`` and ``goal`` keywords) with the
    weight offset that matches ``target``, its first state, and the coupling acceleration
    included in that state's ``ydd``.

    ``initial_state`` knows no coupling, so its ``ydd`` is the DMP's alone, while
    ``step`` reports it with the coupling: the first state gets the coupling added, so
    that it reports the acceleration the integrator starts with.
    """
    first = dmp.initial_state(tau=tau, **goal, **target.start)
    lin = linear_state(first)
    extra = coupling_at(coupling, dmp, lin)
    base = linear_part(dmp)
    delta = offset(base.formulation, base.stiffness, lin.goal - lin.start, lin.tau,
                    target.acceleration - extra - lin.ydd)
    profile = leading(base, lin.tau)[:, None]
    parameters = dmp.parameters()
    parameters["weights"] = parameters["weights"] + profile * delta
    if isinstance(dmp, CartesianDMP):
        assert isinstance(first, CartesianState) and target.angular_acceleration is not None
        e0 = -CartesianDMP._chart(first.start_quaternion, first.goal_quaternion)
        rotation = offset(base.formulation, base.stiffness, e0, lin.tau,
                           target.angular_acceleration - first.angular_acceleration)
        parameters["orientation_weights"] = (parameters["orientation_weights"]
                                             + profile * rotation)
    successor = type(dmp).from_parameters(parameters)
    state = successor.initial_state(tau=tau, **goal, **target.start)
    total = replace(linear_state(state), ydd=linear_state(state).ydd + extra)
    state = replace(state, linear=total) if isinstance(state, CartesianState) else total
    return successor, state, extra


def coupling_at(coupling, dmp, lin: DMPState) -> np.ndarray:
    """Acceleration of ``coupling`` at the successor's first state (its tau)."""
    if coupling is None or (isinstance(coupling, Sequence) and not coupling):
        return np.zeros_like(lin.ydd)
    term = coupling_acceleration(coupling, 3 if isinstance(dmp, CartesianDMP) else dmp.n_dims,
                                 lin.tau)
    assert term is not None, "coupling is not empty"
    if isinstance(dmp, CartesianDMP):
        return np.concatenate((term(lin.y[:3], lin.yd[:3]), np.zeros(dmp.n_gripper)))
    return term(lin.y, lin.yd)
