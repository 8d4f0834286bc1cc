"""Bad input is a ValueError that names the argument and what was expected."""

from __future__ import annotations

import numpy as np
import pytest

from dmp_demos import curved_path, rotating_pose
from oacplan.dmp import DMP, CartesianDMP, ObstacleAvoidance

T = np.linspace(0.0, 1.0, 101)
Y = curved_path(T)


@pytest.mark.parametrize("t, y, match", [
    (T[::-1], Y, r"^t: expected strictly increasing times"),
    (np.r_[T[:50], T[49:100]], Y, r"^t: expected strictly increasing"),
    (T[:2], Y[:2], r"^t: expected at least 3 samples"),
    (T.reshape(1, -1), Y, r"^t: expected a 1-D array"),
    (np.r_[T[:-1], np.nan], Y, r"^t: expected finite"),
    (T, Y[:-1], r"^y: expected an array of shape \(101, D\)"),
    (T, Y[None], r"^y: expected an array of shape"),
    (T, np.where(T[:, None] > 0.5, np.nan, Y), r"^y: expected finite"),
    (T, np.zeros((101, 0)), r"^y: expected at least one"),
])
def test_learn_rejects_bad_demonstrations(t, y, match):
    with pytest.raises(ValueError, match=match):
        DMP.learn(t, y)


def test_learn_rejects_bad_options():
    with pytest.raises(ValueError, match=r"^formulation: expected one of 'pastor'"):
        DMP.learn(T, Y, formulation="nope")
    with pytest.raises(ValueError, match=r"^n_basis: expected an integer >= 2"):
        DMP.learn(T, Y, n_basis=1)
    with pytest.raises(ValueError, match=r"^yd: expected an array of shape \(101, 3\)"):
        DMP.learn(T, Y, yd=np.zeros((101, 2)))
    with pytest.raises(ValueError, match=r"^stiffness: expected a finite positive"):
        DMP.learn(T, Y, stiffness=-1.0)
    with pytest.raises(ValueError, match=r"^y: the 'schaal' formulation needs goal != start"):
        DMP.learn(T, Y, formulation="schaal")                 # Y's 2nd DOF ends where it starts


def test_rollout_and_step_reject_bad_arguments():
    dmp = DMP.learn(T, Y)
    for kwargs, match in [(dict(dt=0.0), r"^dt:"), (dict(dt=np.nan), r"^dt:"),
                          (dict(goal=[1.0, 2.0]), r"^goal: expected a vector of length 3"),
                          (dict(start=[0, np.nan, 0]), r"^start: expected finite"),
                          (dict(tau=-1.0), r"^tau:"), (dict(duration=0.0), r"^duration:"),
                          (dict(integrator="rk45"), r"^integrator: expected one of"),
                          (dict(start_velocity=np.zeros(4)), r"^start_velocity:")]:
        with pytest.raises(ValueError, match=match):
            dmp.rollout(**kwargs)
    state = dmp.initial_state()
    with pytest.raises(ValueError, match=r"^coupling: expected a vector of length 3"):
        dmp.step(state, 0.01, coupling=np.zeros(2))
    with pytest.raises(ValueError, match=r"^actual:"):
        dmp.step(state, 0.01, actual=np.zeros(5))


def test_cartesian_rejects_bad_quaternions():
    position, q = rotating_pose(T)
    zero = q.copy()
    zero[40] = 0.0
    with pytest.raises(ValueError, match=r"^quaternion: expected non-zero quaternions.*sample 40"):
        CartesianDMP.learn(T, position, zero)
    with pytest.raises(ValueError, match=r"^quaternion: expected an array of shape \(101, 4\)"):
        CartesianDMP.learn(T, position, q[:, :3])
    with pytest.raises(ValueError, match=r"^position: expected an array of shape \(101, 3\)"):
        CartesianDMP.learn(T, position[:, :2], q)
    with pytest.raises(ValueError, match=r"^gripper: expected an array of shape \(101, D\)"):
        CartesianDMP.learn(T, position, q, gripper=np.zeros((100, 1)))
    dmp = CartesianDMP.learn(T, position, q)
    with pytest.raises(ValueError, match=r"^goal_quaternion: expected a non-zero quaternion"):
        dmp.rollout(goal_quaternion=[0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"^start_quaternion: expected a vector of length 4"):
        dmp.rollout(start_quaternion=[1, 0, 0])


def test_obstacle_rejects_bad_parameters():
    with pytest.raises(ValueError, match=r"^obstacle: expected a vector of length 3"):
        ObstacleAvoidance([0.0, 1.0])
    with pytest.raises(ValueError, match=r"^gamma:"):
        ObstacleAvoidance([0.0, 1.0, 0.0], gamma=0.0)
