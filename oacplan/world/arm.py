"""The Franka Panda from ``pybullet_data``: joints, limits, the finger pair, the hand frame.

Joints 0-6 are the arm, 9 and 10 the two prismatic fingers (0 to 0.04 m each, so the
opening is 0 to 0.08 m), link 11 (``panda_grasptarget``) is the point midway between the
fingertips: the tool centre point (TCP) every pose in this package refers to.  Its z
axis points out of the hand (the approach direction), its y axis is the fingers' closing
axis.

PyBullet ignores the URDF's ``<mimic>`` tag, so without help the two fingers are free to
drift sideways together while gripping; a gear constraint (ratio -1) couples them so the
opening stays centred on the TCP.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pybullet_data

from oacplan.world.bullet import pybullet
from oacplan.world.frames import from_pybullet
from oacplan.world.gripper import MAX_OPENING

ARM_JOINTS = (0, 1, 2, 3, 4, 5, 6)
FINGER_JOINTS = (9, 10)
TCP_LINK = 11
FINGER_FORCE = 20.0          # N per finger (URDF effort limit)
# A comfortable posture with the hand pointing down over the table in front of the robot;
# also the null-space posture the controller pulls towards.
_DRIVEN = ARM_JOINTS + FINGER_JOINTS
HOME = np.array([0.0, -0.35, 0.0, -2.3, 0.0, 1.95, 0.785])


@dataclass(frozen=True)
class ArmState:
    """Measured state: joint positions and velocities (7,), TCP pose, finger opening (m)."""

    q: np.ndarray
    qd: np.ndarray
    position: np.ndarray
    orientation: np.ndarray   # (w, x, y, z)
    linear_velocity: np.ndarray
    angular_velocity: np.ndarray
    opening: float


class Panda:
    """A Panda loaded into a PyBullet client, base at the world origin.

    Parameters
    ----------
    client : int
        PyBullet physics client id.
    q0 : array (7,), optional
        Initial joint positions; :data:`HOME` by default.
    opening : float
        Initial finger opening (m).
    visuals : bool
        Load the visual meshes (for a camera or the GUI); without them loading is 9x
        faster, and nothing else changes (the dynamics come from the collision shapes).
    """

    def __init__(self, client: int, q0=None, opening: float = MAX_OPENING,
                 visuals: bool = True):
        self.client = client
        flags = pybullet.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT
        if not visuals:
            flags |= pybullet.URDF_IGNORE_VISUAL_SHAPES
        self.body = pybullet.loadURDF(
            pybullet_data.getDataPath() + "/franka_panda/panda.urdf", [0, 0, 0], [0, 0, 0, 1],
            useFixedBase=True, flags=flags, physicsClientId=client)
        infos = [pybullet.getJointInfo(self.body, j, physicsClientId=client) for j in ARM_JOINTS]
        self.lower = np.array([i[8] for i in infos])
        self.upper = np.array([i[9] for i in infos])
        self.max_velocity = np.array([i[11] for i in infos])
        self.max_force = np.array([i[10] for i in infos])
        self._forces = [*self.max_force, FINGER_FORCE, FINGER_FORCE]
        gear = pybullet.createConstraint(
            self.body, FINGER_JOINTS[0], self.body, FINGER_JOINTS[1], pybullet.JOINT_GEAR,
            [1, 0, 0], [0, 0, 0], [0, 0, 0], physicsClientId=client)
        pybullet.changeConstraint(gear, gearRatio=-1, erp=0.1, maxForce=50, physicsClientId=client)
        for j in FINGER_JOINTS:
            pybullet.changeDynamics(self.body, j, lateralFriction=1.0, spinningFriction=0.1,
                                    physicsClientId=client)
        self.reset(HOME if q0 is None else q0, opening)

    def reset(self, q, opening: float = MAX_OPENING) -> None:
        """Teleport to joint positions ``q`` and finger ``opening`` (no dynamics)."""
        for j, value in zip(ARM_JOINTS, q, strict=True):
            pybullet.resetJointState(self.body, j, float(value), 0.0, physicsClientId=self.client)
        for j in FINGER_JOINTS:
            pybullet.resetJointState(self.body, j, opening / 2.0, 0.0, physicsClientId=self.client)

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Arm joint positions and velocities, each (7,)."""
        states = pybullet.getJointStates(self.body, ARM_JOINTS, physicsClientId=self.client)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def opening(self) -> float:
        """Finger opening (m): the sum of the two finger joints."""
        states = pybullet.getJointStates(self.body, FINGER_JOINTS, physicsClientId=self.client)
        return float(states[0][0] + states[1][0])

    def tcp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """TCP position (3,) and orientation ``(w, x, y, z)``."""
        link = pybullet.getLinkState(self.body, TCP_LINK, computeForwardKinematics=True,
                                     physicsClientId=self.client)
        return np.array(link[4]), from_pybullet(link[5])

    def link_poses(self, links: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
        """Positions (n, 3) and orientations (n, 4), ``(w, x, y, z)``, of the links'
        inertial frames (the frames PyBullet places their collision shapes in); link -1
        is the base."""
        moving = [k for k in links if k >= 0]
        states = pybullet.getLinkStates(self.body, moving, computeForwardKinematics=True,
                                        physicsClientId=self.client) if moving else []
        by_link = dict(zip(moving, states, strict=True))
        base = pybullet.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
        frames = [by_link[k] if k >= 0 else base for k in links]
        return (np.array([f[0] for f in frames], dtype=float).reshape(-1, 3),
                np.array([from_pybullet(f[1]) for f in frames]).reshape(-1, 4))

    def state(self) -> ArmState:
        """Everything the controller and the monitor read, in one call per quantity."""
        q, qd = self.joint_state()
        link = pybullet.getLinkState(self.body, TCP_LINK, computeLinkVelocity=True,
                                     computeForwardKinematics=True, physicsClientId=self.client)
        return ArmState(q, qd, np.array(link[4]), from_pybullet(link[5]),
                        np.array(link[6]), np.array(link[7]), self.opening())

    def jacobian(self, q) -> np.ndarray:
        """Geometric Jacobian (6, 7) of the TCP at ``q``: linear rows over angular rows."""
        full = list(q) + [0.0, 0.0]       # PyBullet wants every movable joint, fingers too
        zeros = [0.0] * 9
        linear, angular = pybullet.calculateJacobian(
            self.body, TCP_LINK, [0.0, 0.0, 0.0], full, zeros, zeros,
            physicsClientId=self.client)
        return np.vstack([np.asarray(linear)[:, :7], np.asarray(angular)[:, :7]])

    def command(self, q_ref, qd_ref, opening: float,
                gains: tuple[float, float] = (0.3, 1.0)) -> None:
        """Send PD targets: joint positions and velocities, and the finger opening.

        The fingers are driven to ``opening / 2`` each with at most :data:`FINGER_FORCE`; a
        target narrower than the object squeezes it with that force.
        """
        kp, kd = gains
        half = float(np.clip(opening, 0.0, MAX_OPENING)) / 2.0
        # One call for arm and fingers: the fingers get the same PD form, no velocity target.
        pybullet.setJointMotorControlArray(
            self.body, _DRIVEN, pybullet.POSITION_CONTROL,
            targetPositions=[*q_ref, half, half], targetVelocities=[*qd_ref, 0.0, 0.0],
            forces=self._forces, positionGains=[kp] * 7 + [0.3, 0.3],
            velocityGains=[kd] * 7 + [1.0, 1.0], physicsClientId=self.client)
