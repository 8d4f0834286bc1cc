"""Sampled trajectories returned by rollouts."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Trajectory:
    """A joint-space trajectory: times (T,), positions, velocities, accelerations (T, D)."""

    t: np.ndarray
    y: np.ndarray
    yd: np.ndarray
    ydd: np.ndarray


@dataclass(frozen=True)
class CartesianTrajectory:
    """An end-effector trajectory.

    Attributes
    ----------
    t : (T,)
    position, velocity, acceleration : (T, 3)
    quaternion : (T, 4), unit, (w, x, y, z), sign-continuous
    angular_velocity, angular_acceleration : (T, 3), in the base frame
        (:math:`\\dot{q} = \\tfrac{1}{2} \\omega q`)
    gripper, gripper_velocity, gripper_acceleration : (T, G), G = 0 without gripper DOFs
    """

    t: np.ndarray
    position: np.ndarray
    quaternion: np.ndarray
    gripper: np.ndarray
    velocity: np.ndarray
    angular_velocity: np.ndarray
    gripper_velocity: np.ndarray
    acceleration: np.ndarray
    angular_acceleration: np.ndarray
    gripper_acceleration: np.ndarray
