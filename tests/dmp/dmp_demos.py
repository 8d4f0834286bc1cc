"""Demonstrations with known analytic form, shared by the DMP tests."""

from __future__ import annotations

import numpy as np

from oacplan.dmp import _quaternion as quat


def minimum_jerk(t: np.ndarray, start: np.ndarray, goal: np.ndarray):
    """Minimum-jerk positions, velocities, accelerations (T, D) from start to goal.

    y = y0 + (g - y0) (10 s^3 - 15 s^4 + 6 s^5), s = t / T (Flash and Hogan).
    """
    duration = t[-1] - t[0]
    s = ((t - t[0]) / duration)[:, None]
    delta = np.asarray(goal, float) - np.asarray(start, float)
    y = start + delta * (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5)
    yd = delta * (30 * s ** 2 - 60 * s ** 3 + 30 * s ** 4) / duration
    ydd = delta * (60 * s - 180 * s ** 2 + 120 * s ** 3) / duration ** 2
    return y, yd, ydd


def curved_path(t: np.ndarray) -> np.ndarray:
    """A curved 3-D path (T, 3) at rest at both ends: a minimum-jerk line plus a bump."""
    s = (t - t[0]) / (t[-1] - t[0])
    mj = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
    bump = np.sin(np.pi * mj)
    return np.stack([0.4 + 0.3 * mj, -0.2 + 0.15 * bump, 0.3 + 0.1 * bump - 0.2 * mj], 1)


def rotating_pose(t: np.ndarray, angle: float = 2.0):
    """Positions (T, 3) and quaternions (T, 4) of a curved path that turns by ``angle``."""
    s = (t - t[0]) / (t[-1] - t[0])
    mj = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
    axis = np.array([0.3, 1.0, -0.5]) / np.linalg.norm([0.3, 1.0, -0.5])
    wobble = np.stack([np.zeros_like(s), np.zeros_like(s), 0.3 * np.sin(np.pi * mj)], 1)
    rotation = angle * mj[:, None] * axis + wobble
    base = np.array([0.0, 1.0, 0.0, 0.0])          # gripper pointing down
    return curved_path(t), quat.multiply(quat.exp_rotation(rotation), base)


def rotation_angle(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Angle (rad) between the rotations of unit quaternions (..., 4).

    Twice the angle between the 4-vectors after aligning signs, computed as
    4 atan2(|a - b|, |a + b|), which stays accurate near 0 (unlike arccos of the dot).
    """
    sign = np.where(np.sum(q1 * q2, axis=-1) < 0.0, -1.0, 1.0)[..., None]
    b = q2 * sign
    return 4.0 * np.arctan2(np.linalg.norm(q1 - b, axis=-1), np.linalg.norm(q1 + b, axis=-1))
