"""Cartesian DMP: quaternions on the sphere, sign flips, small angles, gripper DOFs."""

from __future__ import annotations

import numpy as np
import pytest

from dmp_demos import rotating_pose, rotation_angle
from oacplan.dmp import CartesianDMP
from oacplan.dmp import _quaternion as quat

T = np.linspace(0.0, 1.2, 1201)


def test_reproduces_position_orientation_and_gripper():
    position, q = rotating_pose(T, angle=2.5)
    gripper = np.stack([0.08 - 0.05 * (T / 1.2) ** 2, 0.02 * np.sin(np.pi * T / 1.2) ** 2], 1)
    dmp = CartesianDMP.learn(T, position, q, gripper)
    traj = dmp.rollout(dt=0.001)
    assert traj.quaternion.shape == (1201, 4) and traj.gripper.shape == (1201, 2)
    assert np.abs(traj.position - position).max() < 1e-4
    assert rotation_angle(traj.quaternion, q).max() < 1e-4
    assert np.abs(traj.gripper - gripper).max() < 1e-4
    # angular velocity agrees with the demonstration's, from q' = 1/2 w q
    dq = np.gradient(q, T, axis=0)
    omega = 2 * quat.multiply(dq, quat.conjugate(q))[:, 1:]
    assert np.abs(traj.angular_velocity[5:-5] - omega[5:-5]).max() < 1e-2


def test_quaternions_stay_unit_and_reach_new_goal():
    position, q = rotating_pose(T, angle=2.8)
    dmp = CartesianDMP.learn(T, position, q)
    goal = quat.multiply(quat.exp_rotation(np.array([0.0, 1.5, -1.0])), q[-1])
    for integrator in ("euler", "rk4", "abm"):
        traj = dmp.rollout(dt=0.004, goal_quaternion=goal, duration=6.0, integrator=integrator)
        np.testing.assert_allclose(np.linalg.norm(traj.quaternion, axis=1), 1.0, atol=1e-12)
        assert rotation_angle(traj.quaternion[-1], goal) < 1e-6
        assert np.abs(traj.angular_velocity[-1]).max() < 1e-5


def test_sign_flips_in_the_demonstration_change_nothing():
    position, q = rotating_pose(T)
    flipped = q.copy()
    flipped[np.random.default_rng(5).random(T.shape[0]) < 0.4] *= -1.0
    flipped[0] = q[0]
    a = CartesianDMP.learn(T, position, q).rollout(dt=0.002)
    b = CartesianDMP.learn(T, position, flipped).rollout(dt=0.002)
    np.testing.assert_allclose(b.quaternion, a.quaternion, atol=1e-12)
    np.testing.assert_allclose(b.angular_velocity, a.angular_velocity, atol=1e-10)
    # flipping the first sample flips the output's sign, not the rotation
    flipped[0] *= -1.0
    c = CartesianDMP.learn(T, position, flipped).rollout(dt=0.002)
    assert rotation_angle(c.quaternion, a.quaternion).max() < 1e-6
    # a goal or start given as -q is the same rotation
    d = CartesianDMP.learn(T, position, q)
    e = d.rollout(dt=0.002, goal_quaternion=-q[-1], start_quaternion=-q[0])
    assert rotation_angle(e.quaternion, a.quaternion).max() < 1e-9


@pytest.mark.parametrize("angle", [0.0, 1e-12, 1e-7, 1e-3])
def test_small_rotations(angle):
    """Rest-to-rest turns down to none at all: the log map's series keep it finite and the
    relative accuracy does not degrade."""
    position, q = rotating_pose(T)
    s = T / 1.2
    turn = angle * (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5)
    q = quat.multiply(quat.exp_rotation(np.outer(turn, [0.6, 0.0, 0.8])), q[:1])
    traj = CartesianDMP.learn(T, position, q).rollout(dt=0.002)
    assert np.all(np.isfinite(traj.quaternion))
    assert rotation_angle(traj.quaternion, q[::2]).max() <= 1e-4 * angle + 1e-15


def test_log_and_exp_maps():
    rng = np.random.default_rng(0)
    r = rng.normal(size=(500, 3))
    r *= (rng.uniform(0, np.pi - 1e-6, 500) / np.linalg.norm(r, axis=1))[:, None]
    r[:20] *= 1e-9
    q = quat.exp_rotation(r)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-15)
    np.testing.assert_allclose(quat.log_rotation(q), r, atol=1e-13, rtol=1e-12)
    np.testing.assert_allclose(quat.log_rotation(-q), r, atol=1e-13, rtol=1e-12)
    # small angle: exp(r/2) = (cos |r|/2, sin(|r|/2) r/|r|) to first order (1, r/2)
    np.testing.assert_allclose(q[:20, 1:], r[:20] / 2, rtol=1e-12)
    # omega = J_l(r) r' (finite differences of the exp map)
    rd, eps = rng.normal(size=(500, 3)), 1e-6
    dq = (quat.exp_rotation(r + eps * rd) - quat.exp_rotation(r - eps * rd)) / (2 * eps)
    omega = 2 * quat.multiply(dq, quat.conjugate(q))
    np.testing.assert_allclose(omega[:, 1:], quat.left_jacobian(r, rd), atol=1e-8)
    np.testing.assert_allclose(quat.left_jacobian_inverse(r, quat.left_jacobian(r, rd)), rd,
                               atol=1e-10)


def test_orientation_goal_change_mid_movement():
    position, q = rotating_pose(T)
    dmp = CartesianDMP.learn(T, position, q)
    goal = quat.multiply(quat.exp_rotation(np.array([0.5, 0.0, 0.3])), q[-1])
    state, acc = dmp.initial_state(), []
    for n in range(3000):
        state = dmp.step(state, 0.001, goal_quaternion=goal if n == 400 else None)
        acc.append(state.angular_acceleration)
    jumps = np.abs(np.diff(acc, axis=0)).max(axis=1)
    raw = dmp.linear.stiffness * 0.59 / dmp.tau ** 2        # K |2 log| / tau^2
    assert jumps[398:403].max() < 0.03 * raw
    assert rotation_angle(state.quaternion, goal) < 1e-4
