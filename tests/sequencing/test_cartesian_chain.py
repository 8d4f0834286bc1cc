"""A chain of Cartesian DMPs: position, unit-quaternion orientation and gripper are
handed over together; angular velocity is continuous (measured from the quaternions
themselves) and so is the angular acceleration."""

from __future__ import annotations

import numpy as np
import pytest

from chains import DT, TAU, cartesian_primitive, jump, rotation_between, smooth_floor
from oacplan.dmp import Sequencer
from oacplan.dmp import _quaternion as quat

DOWN = np.array([0.0, 1.0, 0.0, 0.0])


def about_z(angle: float) -> np.ndarray:
    return quat.multiply(quat.exp_rotation(np.array([0.0, 0.0, angle])), DOWN)


GOALS = [  # position, quaternion, gripper
    (np.array([0.7, 0.0, 0.3]), about_z(np.pi / 2), np.array([0.02])),
    (np.array([0.7, 0.3, 0.4]), quat.multiply(quat.exp_rotation(np.array([0.6, 0.0, 0.0])),
                                              about_z(np.pi / 2)), np.array([0.06])),
    (np.array([0.4, 0.3, 0.3]), about_z(-0.3), np.array([0.01])),
]


def chain(switch: float = 0.6) -> Sequencer:
    seq, dmp = Sequencer(), cartesian_primitive()
    for position, quaternion, gripper in GOALS:
        seq.append(dmp, goal_position=position, goal_quaternion=quaternion,
                   goal_gripper=gripper, switch_time=switch)
    return seq


START = dict(start_position=[0.4, 0.0, 0.3], start_quaternion=about_z(0.0),
             start_gripper=[0.08])


def test_cartesian_chain_is_smooth_and_reaches_every_goal():
    seq = chain()
    out = seq.rollout(DT, duration=1.2 + 3 * TAU, **START)
    traj = out.trajectory
    assert out.switches.tolist() == [300, 600]
    np.testing.assert_allclose(np.linalg.norm(traj.quaternion, axis=1), 1.0, atol=1e-12)
    assert np.all(np.sum(traj.quaternion[1:] * traj.quaternion[:-1], axis=1) > 0)
    # Angular velocity from the quaternions alone: continuous across the switches.
    omega = rotation_between(traj.quaternion[:-1], traj.quaternion[1:]) / DT
    step = DT * np.abs(traj.angular_acceleration).max()
    for s in out.switches:
        assert np.abs(omega[s] - omega[s - 1]).max() <= 1.5 * step
        assert np.linalg.norm(traj.angular_velocity[s]) > 0.2       # rad/s, not stopped
        assert np.linalg.norm(traj.velocity[s]) > 0.1               # m/s
        for signal in (traj.acceleration, traj.angular_acceleration):
            assert jump(signal, s) <= smooth_floor(signal, s)
    position, quaternion, gripper = GOALS[-1]
    assert np.linalg.norm(traj.position[-1] - position) < 1e-3
    assert np.linalg.norm(rotation_between(traj.quaternion[-1], quaternion)) < 1e-3
    assert abs(traj.gripper[-1, 0] - gripper[0]) < 1e-3


def test_naive_cartesian_hand_over_jumps_in_angular_acceleration():
    """Position, quaternion and angular velocity alone: the angular acceleration jumps
    by the damping of the handed-over angular velocity (as for positions)."""
    dmp = cartesian_primitive()
    pred = dmp.rollout(DT, duration=0.6, goal_position=GOALS[0][0],
                       goal_quaternion=GOALS[0][1], goal_gripper=GOALS[0][2], **START)
    naive = dmp.initial_state(start_position=pred.position[-1],
                              start_quaternion=pred.quaternion[-1],
                              start_gripper=pred.gripper[-1], goal_position=GOALS[1][0],
                              goal_quaternion=GOALS[1][1], goal_gripper=GOALS[1][2],
                              start_velocity=pred.velocity[-1],
                              start_angular_velocity=pred.angular_velocity[-1],
                              start_gripper_velocity=pred.gripper_velocity[-1])
    ours = chain().rollout(DT, **START).trajectory
    mismatch = np.abs(naive.angular_acceleration - pred.angular_acceleration[-1]).max()
    assert mismatch > 5.0                                                  # rad/s^2
    np.testing.assert_allclose(ours.angular_acceleration[300], pred.angular_acceleration[-1],
                               atol=1e-9)


def test_cartesian_step_loop_gives_the_rollout_and_hands_over_the_gripper():
    seq = chain()
    out = seq.rollout(DT, **START).trajectory
    state = seq.initial_state(**START)
    states = [state]
    for _ in range(len(out.t) - 1):
        state = seq.step(state, DT)
        states.append(state)
    np.testing.assert_allclose([s.state.quaternion for s in states], out.quaternion,
                               atol=1e-12)
    np.testing.assert_allclose([s.state.position for s in states], out.position, atol=1e-12)
    gripper_acceleration = np.array([s.state.linear.ydd[3:] for s in states])
    for s in (300, 600):
        assert jump(gripper_acceleration, s) <= smooth_floor(gripper_acceleration, s)
        assert states[s].index == states[s - 1].index + 1


def test_goal_keywords_must_match_the_kind_of_dmp():
    seq = chain()
    with pytest.raises(ValueError, match="goal: not a goal of a CartesianDMP"):
        seq.append(cartesian_primitive(), goal=[0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="goal_quaternion"):
        seq.append(cartesian_primitive(), goal_quaternion=[0.0, 0.0, 0.0, 0.0])
