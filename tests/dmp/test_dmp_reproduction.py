"""A learned DMP reproduces its demonstration and converges to the goal."""

from __future__ import annotations

import numpy as np
import pytest

from dmp_demos import curved_path, minimum_jerk
from oacplan.dmp import DMP

T = np.linspace(0.0, 1.5, 1501)


@pytest.mark.parametrize("formulation", ["pastor", "ude", "schaal"])
def test_reproduces_analytic_minimum_jerk(formulation):
    y, yd, ydd = minimum_jerk(T, [0.1, -0.4, 0.3], [0.6, 0.2, -0.5])
    for given in (dict(yd=yd, ydd=ydd), {}):
        dmp = DMP.learn(T, y, formulation=formulation, **given)
        traj = dmp.rollout(dt=0.001)
        # 1.5 s movement of about 1 rad per DOF: 50 basis functions fit it to 1e-5.
        assert traj.y.shape == y.shape
        assert np.abs(traj.y - y).max() < 2e-5
        assert np.abs(traj.yd - yd).max() < 1e-3


def test_reproduces_curved_path_with_non_uniform_times():
    rng = np.random.default_rng(3)
    t = np.sort(np.concatenate(([0.0, 2.0], rng.uniform(0.0, 2.0, 798))))
    y = curved_path(t)
    dmp = DMP.learn(t, y)
    traj = dmp.rollout(dt=0.002)
    assert traj.t[-1] == pytest.approx(2.0)
    truth = curved_path(traj.t)
    assert np.abs(traj.y - truth).max() < 1e-3


def test_converges_to_goal_and_stops():
    y, _, _ = minimum_jerk(T, [0.0, 1.0], [1.0, -1.0])
    dmp = DMP.learn(T, y + 0.2 * np.sin(np.pi * T / 1.5)[:, None] ** 2)
    goal = np.array([0.3, 0.4])
    traj = dmp.rollout(dt=0.002, goal=goal, duration=5 * 1.5)
    assert np.abs(traj.y[-1] - goal).max() < 1e-6
    assert np.abs(traj.yd[-1]).max() < 1e-5
    assert np.abs(traj.ydd[-1]).max() < 1e-4


def test_rollout_samples_and_defaults():
    y, _, _ = minimum_jerk(T, [0.0], [1.0])
    dmp = DMP.learn(T, y[:, 0])
    traj = dmp.rollout(dt=0.01)
    np.testing.assert_allclose(traj.t, np.arange(151) * 0.01)
    assert traj.y.shape == traj.yd.shape == traj.ydd.shape == (151, 1)
    assert dmp.rollout(dt=0.01, duration=0.5).t[-1] == pytest.approx(0.5)
    np.testing.assert_array_equal(traj.y[0], dmp.start)
    np.testing.assert_array_equal(traj.yd[0], [0.0])
