"""A kinematic twin of the arm: where the Panda would be, without moving the real one.

The geometric check of a bound movement (:mod:`oacplan.execution.feasibility`) rolls the
movement out before it runs and asks where the arm's links would pass.  The twin is a
second Panda in a PyBullet client of its own, with no objects and no dynamics: the
task-space controller's inverse kinematics (:class:`~oacplan.world.control.TaskSpaceController`,
the same gains and null-space posture) integrates the joints as a perfectly tracking arm
would, and the links' collision meshes (:class:`~oacplan.world.arm_geometry.ArmGeometry`)
follow.  The real arm lags its reference by a few millimetres (the tracking error each
``step_end`` logs); the check's margin covers that.
"""

from __future__ import annotations

import numpy as np

from oacplan.world.arm import ArmState, Panda
from oacplan.world.arm_geometry import ArmGeometry
from oacplan.world.bullet import pybullet
from oacplan.world.control import Gains, TaskSpaceController
from oacplan.world.gripper import MAX_OPENING

_REST = np.zeros(7)


class KinematicTwin:
    """A Panda that moves by inverse kinematics alone.

    Parameters
    ----------
    dt : float
        The control period its joints are integrated over (s).
    gains : Gains, optional
        The controller's gains (the world's, so the twin solves the same IK).
    """

    def __init__(self, dt: float, gains: Gains | None = None):
        self.client = pybullet.connect(pybullet.DIRECT)
        self.arm = Panda(self.client, visuals=False)       # never seen
        self.controller = TaskSpaceController(self.arm, dt, gains)
        self.geometry = ArmGeometry(self.arm)
        self.q = self.arm.joint_state()[0]
        self.opening = 0.0

    def start(self, q, opening: float) -> None:
        """Put the twin at joints ``q`` with the fingers ``opening`` (m) apart."""
        self.q = np.array(q, dtype=float)
        self.opening = float(opening)
        self.arm.reset(self.q, self.opening)

    def follow(self, position, quaternion, velocity, angular_velocity,
               opening: float | None = None) -> None:
        """One control period towards the desired TCP pose and velocity (the
        controller's IK with ideal tracking of its joint reference)."""
        # the twin is at rest where it was put: its joints are ``q``, read back only
        # for the hand's pose (the IK reads nothing else)
        tcp, hand = self.arm.tcp_pose()
        state = ArmState(self.q, _REST, tcp, hand, _REST[:3], _REST[:3], self.opening)
        qd = self.controller.joint_velocity(state, position, quaternion, velocity,
                                            angular_velocity)
        self.q = np.clip(self.q + qd * self.controller.dt, self.controller.lower,
                         self.controller.upper)
        if opening is not None:
            self.opening = float(np.clip(opening, 0.0, MAX_OPENING))
        self.arm.reset(self.q, self.opening)

    def tcp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        return self.arm.tcp_pose()

    def close(self) -> None:
        """Disconnect the twin's client (idempotent)."""
        if self.client is not None and pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)
        self.client = None

    def __enter__(self) -> KinematicTwin:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
