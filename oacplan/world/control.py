"""Task-space control: resolved-rate inverse kinematics with quaternion feedback.

Pastor et al. 2009, section IV-C: task-space reference velocities become reference joint
velocities through the inverse kinematics; the reference joint positions are their
numerical integral, and the orientation is controlled by quaternion feedback.  Per tick:

.. math::

    \\dot x_r = \\begin{bmatrix} v_d + K_p (p_d - p) \\\\
                                   \\omega_d + K_o\\, e(q_d, q) \\end{bmatrix}, \\qquad
    \\dot\\theta_r = J^\\#\\, \\dot x_r + (I - J^\\# J)\\, k_n (\\theta_0 - \\theta),

    J^\\# = J^T (J J^T + \\lambda^2 I)^{-1}, \\qquad
    \\theta_r \\leftarrow \\mathrm{clip}(\\theta_r + \\dot\\theta_r\\, \\Delta t)

with ``e`` the quaternion error vector (:func:`oacplan.world.frames.error_vector`),
damped least squares ``J#`` (robust at singularities), a null-space pull towards the
posture ``theta_0`` and the joint limits enforced on the integrated reference.

Command mode: PD targets (PyBullet ``POSITION_CONTROL`` with both ``theta_r`` and
``theta_dot_r``).  PyBullet solves its motors as velocity constraints inside the
contact solver, so PD targets are stable at 240 Hz with any load and cost nothing extra;
torque control would need our own gravity and inertia compensation
(``calculateInverseDynamics``, ~10x the cost of the Jacobian) and an extra step to
disable the default motors, for no gain in tracking on a simulated arm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from oacplan.world.arm import HOME, ArmState, Panda
from oacplan.world.frames import error_vector


@dataclass
class Gains:
    """Controller gains.

    position, orientation : 1/s
        Task-space feedback on the position and quaternion error.
    damping : m
        DLS damping ``lambda``.
    nullspace : 1/s
        Pull towards the posture in the Jacobian's null space.
    limit_margin : rad
        The reference stays this far inside each joint limit.
    max_lag : rad
        Largest allowed distance between reference and measured joints, so a blocked
        arm does not wind the reference up.
    """

    position: float = 40.0
    orientation: float = 30.0
    damping: float = 0.02
    nullspace: float = 2.0
    limit_margin: float = 0.03
    max_lag: float = 0.15


class TaskSpaceController:
    """Turns a desired TCP pose, its velocity and a finger opening into joint commands.

    Parameters
    ----------
    arm : Panda
    dt : float
        Control period (s); one physics step.
    gains : Gains, optional
    posture : array (7,), optional
        Null-space posture; :data:`oacplan.world.arm.HOME` by default.
    """

    def __init__(self, arm: Panda, dt: float, gains: Gains | None = None, posture=None):
        self.arm = arm
        self.dt = float(dt)
        self.gains = gains or Gains()
        self.posture = np.array(HOME if posture is None else posture, dtype=float)
        self.lower = arm.lower + self.gains.limit_margin
        self.upper = arm.upper - self.gains.limit_margin
        self.q_ref = arm.joint_state()[0]

    def reset(self) -> None:
        """Restart the reference from the measured joints (after a teleport)."""
        self.q_ref = self.arm.joint_state()[0]

    def joint_velocity(self, state: ArmState, position, orientation,
                       velocity=None, angular_velocity=None) -> np.ndarray:
        """Reference joint velocities (7,) for one tick; no side effects."""
        g = self.gains
        v = np.zeros(3) if velocity is None else np.asarray(velocity, dtype=float)
        w = np.zeros(3) if angular_velocity is None else np.asarray(angular_velocity, dtype=float)
        xd = np.concatenate([v + g.position * (np.asarray(position, dtype=float) - state.position),
                             w + g.orientation * error_vector(orientation, state.orientation)])
        jac = self.arm.jacobian(state.q)
        # J# b = J^T (J J^T + lambda^2 I)^-1 b for both the task velocity and the null-space
        # projection (I - J# J) z = z - J# (J z): one 6x6 solve with two right-hand sides.
        z = g.nullspace * (self.posture - state.q)
        damped = jac @ jac.T
        damped[np.diag_indices(6)] += g.damping ** 2
        both = jac.T @ np.linalg.solve(damped, np.column_stack([xd, jac @ z]))
        qd = both[:, 0] + z - both[:, 1]
        # Scale the whole vector (not per joint) so the hand keeps its direction.
        ratio = np.max(np.abs(qd) / self.arm.max_velocity)
        return qd / ratio if ratio > 1.0 else qd

    def tick(self, position, orientation, opening: float,
             velocity=None, angular_velocity=None, state: ArmState | None = None) -> np.ndarray:
        """Compute and send one tick's joint commands; return the reference joints (7,).

        Parameters
        ----------
        position : array (3,)
            Desired TCP position (m, base frame).
        orientation : array (4,)
            Desired TCP orientation ``(w, x, y, z)``.
        opening : float
            Desired finger opening (m); narrower than the object means squeeze.
        velocity, angular_velocity : array (3,), optional
            Desired TCP velocities (feed-forward), zero by default.
        state : ArmState, optional
            The measured state if the caller has read it already this tick.
        """
        state = self.arm.state() if state is None else state
        qd = self.joint_velocity(state, position, orientation, velocity, angular_velocity)
        q_ref = np.clip(self.q_ref + qd * self.dt, self.lower, self.upper)
        lag = self.gains.max_lag
        self.q_ref = np.clip(q_ref, state.q - lag, state.q + lag)
        self.arm.command(self.q_ref, qd, opening)
        return self.q_ref
