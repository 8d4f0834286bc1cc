"""Property tests on random demonstrations (hypothesis)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from dmp_demos import rotation_angle
from oacplan.dmp import DMP, CartesianDMP
from oacplan.dmp import _quaternion as quat

SETTINGS = settings(max_examples=20, deadline=None)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


@st.composite
def demonstrations(draw):
    """Rest-to-rest demos: minimum jerk plus up to three sine detours in its phase,
    random duration, sample count, DOFs, start and goal (a seed draws the numbers)."""
    rng = np.random.default_rng(draw(st.integers(0, 2 ** 32 - 1)))
    duration = float(rng.uniform(0.5, 3.0))
    n_samples = int(rng.integers(200, 600))
    n_dims = int(rng.integers(1, 4))
    t = np.linspace(0.0, duration, n_samples)
    s = t / duration
    mj = (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5)[:, None]
    start, goal = rng.uniform(-1, 1, n_dims), rng.uniform(-1, 1, n_dims)
    y = start + (goal - start) * mj
    for k in range(1, int(rng.integers(1, 4)) + 1):
        y += rng.uniform(-0.3, 0.3, n_dims) * np.sin(k * np.pi * mj)
    return t, y, rng


@SETTINGS
@given(demonstrations())
def test_random_demos_are_reproduced_and_converge(demo):
    t, y, rng = demo
    dmp = DMP.learn(t, y)
    traj = dmp.rollout(dt=t[1] - t[0], duration=t[-1])
    n = min(traj.y.shape[0], y.shape[0])
    assert np.abs(traj.y[:n] - y[:n]).max() < 2e-3
    goal = rng.uniform(-1, 1, y.shape[1])
    far = dmp.rollout(dt=0.01, goal=goal, tau=dmp.tau, duration=10 * dmp.tau)
    assert np.abs(far.y[-1] - goal).max() < 1e-5
    assert np.all(np.isfinite(far.ydd))


@SETTINGS
@given(demonstrations())
def test_random_fast_and_plain_paths_agree(demo):
    t, y, rng = demo
    dmp = DMP.learn(t, y, n_basis=int(rng.integers(5, 60)))
    integrator = ["euler", "rk4", "abm"][int(rng.integers(3))]
    kwargs = dict(start=rng.uniform(-1, 1, y.shape[1]), goal=rng.uniform(-1, 1, y.shape[1]),
                  tau=float(rng.uniform(0.3, 2.0)),
                  start_velocity=rng.uniform(-0.5, 0.5, y.shape[1]))
    traj = dmp.rollout(dt=0.01, integrator=integrator, **kwargs)
    state = dmp.initial_state(**kwargs)
    for _ in range(1, traj.t.shape[0]):
        state = dmp.step(state, 0.01, integrator=integrator)
    np.testing.assert_allclose(traj.y[-1], state.y, atol=1e-9)
    np.testing.assert_allclose(traj.yd[-1], state.yd, atol=1e-9)


@SETTINGS
@given(st.integers(0, 2 ** 32 - 1))
def test_random_rotations_stay_unit_and_are_reproduced(seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, float(rng.uniform(0.5, 2.0)), 400)
    s = t / t[-1]
    mj = (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5)[:, None]
    # at most 2.8 rad from the goal: the goal-relative rotation vector exists below pi
    turn = _unit(rng.normal(size=3)) * rng.uniform(0.0, 2.5)
    detour = _unit(rng.normal(size=3)) * 0.3 * np.sin(np.pi * mj)
    start = quat.exp_rotation(rng.normal(size=3))
    q = quat.multiply(quat.exp_rotation(turn * mj + detour), start)
    q *= np.where(rng.random(400) < 0.3, -1.0, 1.0)[:, None]        # random sign flips
    position = rng.uniform(-1, 1, 3) * mj
    dmp = CartesianDMP.learn(t, position, q)
    traj = dmp.rollout(dt=t[1] - t[0], duration=t[-1])
    np.testing.assert_allclose(np.linalg.norm(traj.quaternion, axis=1), 1.0, atol=1e-12)
    n = min(traj.quaternion.shape[0], 400)
    assert rotation_angle(traj.quaternion[:n], q[:n]).max() < 1e-2
