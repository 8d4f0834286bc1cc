"""Integrator order against a known solution, and fast open loop == step by step."""

from __future__ import annotations

import numpy as np
import pytest
from dmp_demos import curved_path, rotating_pose

from oacplan.dmp import DMP, CartesianDMP
from oacplan.dmp import _orientation, _quaternion as quat
from oacplan.dmp._integrators import advance
from oacplan.dmp._linear import linear_recurrence

T = np.linspace(0.0, 1.0, 1001)


def spring_solution(t, y0, v0, g, tau, stiffness, damping, alpha_x):
    """Exact solution of tau^2 y'' = K (g - y) - D tau y' - K (g - y0) exp(-alpha_x t / tau),
    the "pastor" system with zero weights, when critically damped (lam^2 = K / tau^2)."""
    lam, a = damping / (2 * tau), alpha_x / tau
    amplitude = -lam ** 2 * (g - y0) / (lam - a) ** 2        # particular e^{-a t} term
    c1 = y0 - g - amplitude
    c2 = v0 + a * amplitude + lam * c1
    return g + amplitude * np.exp(-a * t) + (c1 + c2 * t) * np.exp(-lam * t)


@pytest.mark.parametrize("integrator, order", [("euler", 1), ("rk4", 4), ("abm", 4)])
def test_integrator_order_on_known_solution(integrator, order):
    dmp = DMP(np.zeros((10, 1)), [0.0], [1.0], 1.0)
    errors = []
    for dt in (0.02, 0.01):
        traj = dmp.rollout(dt=dt, start_velocity=[0.5], duration=2.0, integrator=integrator)
        truth = spring_solution(traj.t, 0.0, 0.5, 1.0, 1.0, dmp.stiffness, dmp.damping,
                                dmp.alpha_x)
        errors.append(np.abs(traj.y[:, 0] - truth).max())
    assert errors[0] / errors[1] == pytest.approx(2 ** order, rel=0.25)


def test_abm_and_rk4_beat_euler():
    dmp = DMP(np.zeros((10, 1)), [0.0], [1.0], 1.0)
    error = {}
    for integrator in ("euler", "rk4", "abm"):
        traj = dmp.rollout(dt=0.01, duration=2.0, integrator=integrator)
        truth = spring_solution(traj.t, 0.0, 0.0, 1.0, 1.0, dmp.stiffness, dmp.damping,
                                dmp.alpha_x)
        error[integrator] = np.abs(traj.y[:, 0] - truth).max()
    assert error["rk4"] < 1e-3 * error["euler"]
    assert error["abm"] < 1e-2 * error["euler"]


@pytest.mark.parametrize("integrator", ["euler", "rk4", "abm"])
@pytest.mark.parametrize("formulation", ["pastor", "ude", "schaal"])
def test_fast_and_plain_paths_agree(formulation, integrator):
    demo = curved_path(T) + np.outer(T, [0.0, 0.1, 0.0])
    dmp = DMP.learn(T, demo, formulation=formulation)
    kwargs = dict(start=[0.5, 0.0, 0.2], goal=[0.9, -0.3, 0.1], tau=1.3,
                  start_velocity=[0.3, -0.2, 0.1])
    traj = dmp.rollout(dt=0.002, integrator=integrator, **kwargs)
    state = dmp.initial_state(**kwargs)
    states = [state]
    for _ in range(traj.t.shape[0] - 1):
        state = dmp.step(state, 0.002, integrator=integrator)
        states.append(state)
    for name in ("y", "yd", "ydd"):
        plain = np.array([getattr(s, name) for s in states])
        np.testing.assert_allclose(getattr(traj, name), plain, rtol=0, atol=1e-9)


@pytest.mark.parametrize("integrator", ["euler", "rk4", "abm"])
def test_cartesian_fast_and_plain_paths_agree(integrator):
    position, q = rotating_pose(T)
    gripper = 0.08 - 0.06 * T[:, None] ** 2
    dmp = CartesianDMP.learn(T, position, q, gripper)
    goal_q = quat.multiply(quat.exp_rotation(np.array([0.2, -0.4, 0.3])), q[-1])
    kwargs = dict(goal_position=position[-1] + 0.1, goal_quaternion=goal_q,
                  start_angular_velocity=[0.3, 0.1, -0.2], start_velocity=[0.1, 0.0, 0.0])
    traj = dmp.rollout(dt=0.002, integrator=integrator, **kwargs)
    state = dmp.initial_state(**kwargs)
    states = [state]
    for _ in range(traj.t.shape[0] - 1):
        state = dmp.step(state, 0.002, integrator=integrator)
        states.append(state)
    np.testing.assert_allclose(traj.quaternion, [s.quaternion for s in states], atol=1e-9)
    np.testing.assert_allclose(traj.angular_velocity, [s.angular_velocity for s in states],
                               atol=1e-9)
    np.testing.assert_allclose(traj.angular_acceleration,
                               [s.angular_acceleration for s in states], atol=1e-8)
    np.testing.assert_allclose(traj.position, [s.position for s in states], atol=1e-9)
    np.testing.assert_allclose(traj.gripper, [s.gripper for s in states], atol=1e-9)
    np.testing.assert_allclose(traj.gripper_acceleration,
                               [s.linear.ydd[3:] for s in states], atol=1e-8)


@pytest.mark.parametrize("integrator", ["euler", "rk4", "abm"])
def test_scalar_orientation_integrators_match_generic_ones(integrator):
    """The scalar-math steps of _orientation are the formulas of _integrators."""
    k, d, h = -156.25, -25.0, 0.01
    drives = np.random.default_rng(1).normal(size=(20, 3, 3))

    def generic(node_drives):
        def f(node, s):
            r, w = s[0], s[1]
            return np.stack((quat.left_jacobian_inverse(r, w), node_drives[node] + k * r + d * w))
        return f

    s_np = np.array([[0.3, -0.5, 0.8], [0.4, 0.2, -0.1]])
    s_sc = tuple(s_np.ravel().tolist())
    hist_np, hist_sc = (), ()
    for b in drives:
        s_np, hist_np = advance(integrator, generic(b), s_np, h, hist_np)
        s_sc, hist_sc = _orientation.tick(integrator, s_sc, h, k, d, *b.tolist(), hist_sc)
        np.testing.assert_allclose(s_sc, s_np.ravel(), rtol=0, atol=1e-13)
    states = _orientation.rollout(integrator, tuple(np.zeros(6)), h, k, d, *[
        drives[:, i].tolist() for i in range(3)])
    s, hist = tuple(np.zeros(6)), ()
    for b in drives:
        s, hist = _orientation.tick(integrator, s, h, k, d, *b.tolist(), hist)
    np.testing.assert_allclose(states[-1], s, atol=1e-15)


def test_linear_recurrence_matches_loop():
    rng = np.random.default_rng(0)
    m = rng.normal(size=(8, 8))
    m *= 0.95 / np.abs(np.linalg.eigvals(m)).max()
    u = rng.normal(size=(500, 8, 3))
    x = [rng.normal(size=(8, 3))]
    for n in range(500):
        x.append(m @ x[-1] + u[n])
    fast = linear_recurrence(m, u, x[0], slice(0, 2))
    np.testing.assert_allclose(fast, np.array(x)[:, :2], atol=1e-9)
