"""Integrator order against a known solution, fast open loop == step by step, and the
closed-loop tick's matrix path == the integrators' derivative calls."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from dmp_demos import curved_path, rotating_pose, rotation_angle
from oacplan.dmp import DMP, CartesianDMP, CouplingTerm, _orientation
from oacplan.dmp import _quaternion as quat
from oacplan.dmp._cartesian import _chart_tuple
from oacplan.dmp._integrators import advance
from oacplan.dmp._recurrence import linear_recurrence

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


def step_by_step(dmp, state, n: int, integrator: str, dt: float = 0.002) -> list:
    """``n`` states from ``state`` by :meth:`step` alone: the plain path."""
    states = [state]
    while len(states) < n:
        states.append(dmp.step(states[-1], dt, integrator=integrator))
    return states


@pytest.mark.parametrize("integrator", ["euler", "rk4", "abm"])
@pytest.mark.parametrize("formulation", ["pastor", "ude", "schaal"])
def test_fast_and_plain_paths_agree(formulation, integrator):
    demo = curved_path(T) + np.outer(T, [0.0, 0.1, 0.0])
    dmp = DMP.learn(T, demo, formulation=formulation)
    kwargs = dict(start=[0.5, 0.0, 0.2], goal=[0.9, -0.3, 0.1], tau=1.3,
                  start_velocity=[0.3, -0.2, 0.1])
    traj = dmp.rollout(dt=0.002, integrator=integrator, **kwargs)
    states = step_by_step(dmp, dmp.initial_state(**kwargs), len(traj.t), integrator)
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
    states = step_by_step(dmp, dmp.initial_state(**kwargs), len(traj.t), integrator)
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


@pytest.mark.parametrize("order", [1, 2, 8])
def test_all_pole_filter_is_scipys_lfilter_to_the_bit(order):
    # truth: scipy.signal.lfilter, which the rollout used before (the run logs of the
    # shipped tasks depend on its last bits); zeros of both signs included
    from scipy.signal import lfilter

    from oacplan.dmp._recurrence import all_pole_filter
    rng = np.random.default_rng(order)
    for _ in range(20):
        c = np.concatenate(([1.0], rng.normal(size=order) * 0.5))
        x = rng.normal(size=(int(rng.integers(1, 300)), 2, 3)) * 10.0 ** rng.integers(-6, 6)
        x[rng.random(x.shape) < 0.1] = 0.0
        x[rng.random(x.shape) < 0.05] = -0.0
        ours, scipys = all_pole_filter(c, x), lfilter([1.0], c, x, axis=0)
        assert ours.tobytes() == scipys.tobytes()
        assert ours.strides == scipys.strides          # the layout too: see the function


class Held(CouplingTerm):
    """A coupling term that ignores the state.  Being a term, it takes :meth:`DMP.step`'s
    path of derivative calls (the plain integrators), while the same value given as an
    array, or no coupling at all, takes the tick matrix."""

    def __init__(self, value):
        self.value = np.asarray(value, dtype=float)

    def __call__(self, y, v):
        return self.value


def tick_arguments(n: int, y: np.ndarray, dims: int) -> tuple[float, dict]:
    """Per tick: a step size that changes every 37 ticks (the ABM history restarts),
    a goal moved twice, a measured position off the plan (phase stopping) and a
    coupling value that changes."""
    dt = 0.002 if (n // 37) % 2 == 0 else 0.003
    goal = None if n < 100 else np.linspace(0.8, 1.0, dims) + (0.05 if n >= 250 else 0.0)
    actual = y + 0.02 * math.sin(n / 30.0)
    coupling = np.linspace(-2.0, 1.0, dims) * math.cos(n / 40.0)
    return dt, dict(goal=goal, actual=actual, coupling=coupling)


@pytest.mark.parametrize("integrator", ["euler", "rk4", "abm"])
@pytest.mark.parametrize("formulation", ["pastor", "ude", "schaal"])
@pytest.mark.parametrize("coupled", [False, True])
def test_tick_matrix_equals_derivative_calls(formulation, integrator, coupled):
    demo = curved_path(T) + np.outer(T, [0.0, 0.1, 0.0])
    dmp = DMP.learn(T, demo, formulation=formulation)
    fast = plain = dmp.initial_state(start=[0.5, 0.0, 0.2], tau=1.3,
                                     start_velocity=[0.3, -0.2, 0.1])
    for n in range(400):
        dt, kwargs = tick_arguments(n, fast.y, 3)
        value = kwargs.pop("coupling")
        value = value if coupled else np.zeros(3)
        fast = dmp.step(fast, dt, integrator=integrator, coupling=value if coupled else None,
                        **kwargs)
        plain = dmp.step(plain, dt, integrator=integrator, coupling=[Held(value)], **kwargs)
        for name in ("y", "yd", "ydd", "goal", "goal_target"):
            np.testing.assert_allclose(getattr(fast, name), getattr(plain, name), rtol=0,
                                       atol=1e-10, err_msg=f"{name} at tick {n}")
        assert fast.phase == pytest.approx(plain.phase, abs=1e-12)
        assert len(fast.history) == len(plain.history)
    assert fast.phase > 2.0 * math.exp(-dmp.alpha_x * fast.t / fast.tau)   # phase stopping


@pytest.mark.parametrize("integrator", ["euler", "rk4", "abm"])
def test_cartesian_tick_equals_derivative_calls(integrator):
    """Position and gripper through the tick matrix == through derivative calls, with
    goal changes of all three parts, phase stopping and a measured coupling."""
    position, q = rotating_pose(T)
    dmp = CartesianDMP.learn(T, position, q, 0.08 - 0.06 * T[:, None] ** 2)
    goal_q = quat.multiply(quat.exp_rotation(np.array([0.2, -0.4, 0.3])), q[-1])
    fast = plain = dmp.initial_state(start_angular_velocity=[0.3, 0.1, -0.2])
    for n in range(400):
        dt, kwargs = tick_arguments(n, fast.position, 3)
        goal = kwargs["goal"]
        kwargs = dict(goal_position=goal, actual_position=kwargs["actual"],
                      goal_gripper=None if goal is None else [0.02],
                      goal_quaternion=None if goal is None else goal_q)
        value = np.array([1.0, -2.0, 0.5]) * math.cos(n / 40.0)
        fast = dmp.step(fast, dt, integrator=integrator, coupling=value, **kwargs)
        plain = dmp.step(plain, dt, integrator=integrator, coupling=[Held(value)], **kwargs)
        for name in ("y", "yd", "ydd", "goal"):
            np.testing.assert_allclose(getattr(fast.linear, name), getattr(plain.linear, name),
                                       rtol=0, atol=1e-10, err_msg=f"{name} at tick {n}")
        np.testing.assert_allclose(fast.quaternion, plain.quaternion, rtol=0, atol=1e-10)
    assert rotation_angle(fast.goal_quaternion, goal_q) < 0.3 * rotation_angle(q[-1], goal_q)


def test_orientation_goal_filter_follows_the_geodesic_at_its_rate():
    """The goal in use turns towards a new goal about one fixed axis, the remaining
    angle decaying as exp(-alpha_g t / tau) (the goal filter on the sphere)."""
    position, q = rotating_pose(T)
    dmp = CartesianDMP.learn(T, position, q)
    target = quat.multiply(quat.exp_rotation(np.array([0.6, -0.2, 0.4])), q[-1])
    state = dmp.initial_state()
    axis0 = quat.log_rotation(quat.multiply(target, quat.conjugate(q[-1])))
    for _ in range(300):
        state = dmp.step(state, 0.002, goal_quaternion=target)
    remaining = quat.log_rotation(quat.multiply(target, quat.conjugate(state.goal_quaternion)))
    expected = np.linalg.norm(axis0) * math.exp(-dmp.linear.alpha_g * 0.6 / dmp.tau)
    assert np.linalg.norm(remaining) == pytest.approx(expected, rel=1e-9)
    np.testing.assert_allclose(remaining / np.linalg.norm(remaining),
                               axis0 / np.linalg.norm(axis0), atol=1e-9)


def test_float_quaternion_maps_equal_the_vectorized_ones():
    rng = np.random.default_rng(3)
    rotations = np.vstack((rng.normal(size=(200, 3)), 1e-6 * rng.normal(size=(50, 3)),
                           np.zeros((1, 3)), 3.1 * np.eye(3)))
    quaternions = quat.exp_rotation(rotations) * rng.choice([-1.0, 1.0], size=(len(rotations), 1))
    others = quat.exp_rotation(rng.normal(size=(len(rotations), 3)))
    for r, a, b in zip(rotations, quaternions, others, strict=True):
        rt, at, bt = tuple(r.tolist()), tuple(a.tolist()), tuple(b.tolist())
        np.testing.assert_allclose(quat.exp_rotation_tuple(rt), quat.exp_rotation(r),
                                   rtol=0, atol=1e-15)
        np.testing.assert_allclose(quat.multiply_tuple(at, bt),
                                   quat.multiply(a, b), rtol=0, atol=1e-15)
        for shortest in (True, False):
            with np.errstate(divide="ignore", invalid="ignore"):    # NaN at a full turn
                vectorized = quat.log_rotation(a, shortest)
            np.testing.assert_allclose(quat.log_rotation_tuple(at, shortest),
                                       vectorized, rtol=0, atol=1e-14)
        np.testing.assert_allclose(_chart_tuple(at, bt),
                                   CartesianDMP._chart(a, b), rtol=0, atol=1e-14)


def test_weights_assigned_to_a_copy_are_the_ones_used():
    """A generalized DMP is a copy with new weights (see ExampleLibrary): the forcing
    term a tick uses must follow them."""
    position, q = rotating_pose(T)
    dmp = CartesianDMP.learn(T, position, q)
    other = CartesianDMP.learn(T, position[::-1], q[::-1])
    clone = copy.copy(dmp)
    clone.linear = copy.copy(dmp.linear)
    dmp.step(dmp.initial_state(), 0.002)                # fills the original's cache
    clone.step(clone.initial_state(), 0.002)
    clone.linear.weights, clone.orientation_weights = (other.linear.weights,
                                                       other.orientation_weights)
    for used, weights, rotation in ((clone, other.linear.weights, other.orientation_weights),
                                    (dmp, dmp.linear.weights, dmp.orientation_weights)):
        fresh = CartesianDMP(DMP(weights, dmp.linear.start, dmp.linear.goal, dmp.tau),
                             rotation, dmp.start_quaternion, dmp.goal_quaternion)
        a, b = used.initial_state(), fresh.initial_state()
        for _ in range(50):
            a, b = used.step(a, 0.002), fresh.step(b, 0.002)
        np.testing.assert_array_equal(a.linear.y, b.linear.y)
        np.testing.assert_array_equal(a.quaternion, b.quaternion)
        np.testing.assert_array_equal(used.rollout(0.002).position,
                                      fresh.rollout(0.002).position)
