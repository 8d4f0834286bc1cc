"""Saving and loading, and phase stopping (Ijspeert 2002)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from dmp_demos import curved_path, rotating_pose

from oacplan.dmp import DMP, CartesianDMP

T = np.linspace(0.0, 1.0, 501)


@pytest.mark.parametrize("formulation", ["pastor", "ude"])
def test_dmp_save_load_roundtrip(tmp_path, formulation):
    dmp = DMP.learn(T, curved_path(T), n_basis=30, formulation=formulation, alpha_g=7.0)
    path = tmp_path / "dmp.npz"
    dmp.save(path)
    loaded = DMP.load(path)
    assert loaded.parameters().keys() == dmp.parameters().keys()
    for key, value in dmp.parameters().items():
        np.testing.assert_array_equal(loaded.parameters()[key], value)
    np.testing.assert_array_equal(loaded.rollout(goal=[1, 0, 0]).y, dmp.rollout(goal=[1, 0, 0]).y)


def test_cartesian_save_load_roundtrip(tmp_path):
    position, q = rotating_pose(T)
    dmp = CartesianDMP.learn(T, position, q, gripper=np.full((501, 1), 0.03))
    path = tmp_path / "cartesian.npz"
    dmp.save(path)
    loaded = CartesianDMP.load(path)
    a, b = dmp.rollout(), loaded.rollout()
    np.testing.assert_array_equal(a.quaternion, b.quaternion)
    np.testing.assert_array_equal(a.gripper, b.gripper)
    with pytest.raises(ValueError, match=r"^path: expected a saved DMP, got 'CartesianDMP'"):
        DMP.load(path)


def test_phase_stopping_follows_its_formula():
    dmp = DMP.learn(T, curved_path(T))
    state, offset, gain, dt = dmp.initial_state(), np.array([0.02, 0.0, 0.0]), 1e3, 0.002
    for _ in range(100):
        state = dmp.step(state, dt, actual=state.y + offset, phase_stop_gain=gain)
    # tau x' = -alpha_x x / (1 + gain |e|^2) with a constant error
    expected = math.exp(-dmp.alpha_x * 100 * dt / (dmp.tau * (1 + gain * 0.02 ** 2)))
    assert state.phase == pytest.approx(expected, rel=1e-12)
    free = dmp.initial_state()
    for _ in range(100):
        free = dmp.step(free, dt)
    assert free.phase == pytest.approx(math.exp(-dmp.alpha_x * 0.2 / dmp.tau), rel=1e-12)
    assert state.phase > free.phase


def test_phase_stopping_waits_for_a_held_robot():
    dmp = DMP.learn(T, curved_path(T))
    state = dmp.initial_state()
    held = dmp.start.copy()
    for _ in range(250):                               # the robot does not move
        state = dmp.step(state, 0.002, actual=held)
    free = dmp.rollout(dt=0.002, duration=0.5)
    # the plan ran ahead less than it would have without stopping
    assert np.linalg.norm(state.y - dmp.start) < 0.7 * np.linalg.norm(free.y[-1] - dmp.start)
    assert state.phase > 3 * free_phase(dmp, 0.5)


def free_phase(dmp, t):
    """Open-loop phase x(t) = exp(-alpha_x t / tau) (Ude eq. 6)."""
    return math.exp(-dmp.alpha_x * t / dmp.tau)
