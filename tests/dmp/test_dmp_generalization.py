"""New start, goal and tau generalize as the papers say (Pastor section II, Fig. 2)."""

from __future__ import annotations

import numpy as np
import pytest

from dmp_demos import curved_path, minimum_jerk
from oacplan.dmp import DMP

T = np.linspace(0.0, 1.0, 1001)


def bump_demo():
    """2-D demo in the spirit of Pastor Fig. 2: Y1 goes 0 -> 1, Y2 rises to 0.5 and ends
    at 0.1 (so g - y0 of Y2 is small and changes sign for the new goal below)."""
    y, _, _ = minimum_jerk(T, [0.0, 0.0], [1.0, 0.1])
    s = 10 * T ** 3 - 15 * T ** 4 + 6 * T ** 5
    y[:, 1] += 0.5 * np.sin(np.pi * s)
    return y


@pytest.mark.parametrize("integrator", ["euler", "rk4", "abm"])
@pytest.mark.parametrize("formulation", ["pastor", "ude", "schaal"])
def test_temporal_scaling_is_exact(formulation, integrator):
    # In phase time t / tau the equations do not depend on tau, so tau' = 2 tau sampled
    # at 2 dt must give the same positions (and half the velocities).
    demo = curved_path(T) + np.outer(T, [0.0, 0.1, 0.0])     # g != y0 for "schaal"
    dmp = DMP.learn(T, demo, formulation=formulation)
    fast = dmp.rollout(dt=0.002, integrator=integrator)
    slow = dmp.rollout(dt=0.004, tau=2.0, integrator=integrator)
    np.testing.assert_allclose(slow.t, 2 * fast.t)
    np.testing.assert_allclose(slow.y, fast.y, atol=1e-12)
    np.testing.assert_allclose(slow.yd, fast.yd / 2, atol=1e-12)
    np.testing.assert_allclose(slow.ydd, fast.ydd / 4, atol=1e-9)


def test_pastor_is_translation_invariant():
    dmp = DMP.learn(T, curved_path(T))
    shift = np.array([0.3, -0.7, 1.1])
    moved = dmp.rollout(start=dmp.start + shift, goal=dmp.goal + shift)
    np.testing.assert_allclose(moved.y, dmp.rollout().y + shift, atol=1e-12)


def test_schaal_scales_with_goal_minus_start():
    # Pastor eq. 1: (y - y0) / (g - y0) obeys a fixed equation, so scaling g - y0 per DOF
    # scales the movement by the same factor.
    y = bump_demo()
    y[:, 1] += np.linspace(0.0, 0.3, T.shape[0])        # goal 0.4 for Y2
    dmp = DMP.learn(T, y, formulation="schaal")
    start, goal = np.array([1.0, 2.0]), np.array([3.0, 1.2])
    factor = (goal - start) / (dmp.goal - dmp.start)
    scaled = dmp.rollout(start=start, goal=goal)
    np.testing.assert_allclose(scaled.y, start + factor * (dmp.rollout().y - dmp.start),
                               atol=1e-12)


def test_no_mirroring_when_goal_minus_start_changes_sign():
    """Pastor Fig. 2: the old formulation mirrors the bump, the new one does not."""
    y = bump_demo()
    new_goal = np.array([1.0, -0.1])                    # g - y0 of Y2: +0.1 -> -0.1
    pastor = DMP.learn(T, y, formulation="pastor").rollout(goal=new_goal)
    schaal = DMP.learn(T, y, formulation="schaal").rollout(goal=new_goal)
    assert pastor.y[:, 1].max() > 0.3                    # the bump still goes up
    assert pastor.y[:, 1].min() > -0.15
    assert schaal.y[:, 1].min() < -0.4                   # mirrored: it goes down
    assert schaal.y[:, 1].max() < 0.05
    assert abs(pastor.y[-1, 1] + 0.1) < 0.01 and abs(schaal.y[-1, 1] + 0.1) < 0.01


def test_start_equal_to_goal():
    """Pastor II-B: with start == goal the old formulation cannot move, the new one can."""
    y = bump_demo()
    start = goal = np.array([0.2, 0.2])
    pastor = DMP.learn(T, y, formulation="pastor").rollout(start=start, goal=goal,
                                                           duration=2.0)
    y2 = y.copy()
    y2[:, 1] += np.linspace(0.0, 0.2, T.shape[0])
    schaal = DMP.learn(T, y2, formulation="schaal").rollout(start=start, goal=goal)
    np.testing.assert_allclose(schaal.y, np.broadcast_to(start, schaal.y.shape), atol=1e-14)
    assert np.abs(pastor.y[:, 1] - 0.2).max() > 0.3      # the bump survives
    assert np.abs(pastor.y[-1] - goal).max() < 0.01


def test_goal_change_mid_movement_has_no_acceleration_jump():
    """A jump is a change per tick that does not shrink with the tick: with goal filtering
    the change at the switch halves when dt halves (continuous acceleration); without
    it, it stays at K |dg| / tau^2."""
    dmp = DMP.learn(T, curved_path(T))
    delta = np.array([0.2, -0.1, 0.15])

    def switch_jump(dt, alpha_g):
        d = DMP(dmp.weights, dmp.start, dmp.goal, dmp.tau, alpha_g=alpha_g)
        state, ydd = d.initial_state(), []
        change = int(round(0.3 / dt))
        for n in range(int(round(2.5 / dt))):
            state = d.step(state, dt, goal=dmp.goal + delta if n == change else None)
            ydd.append(state.ydd)
        jumps = np.abs(np.diff(ydd, axis=0)).max(axis=1)
        return state, jumps[change - 1:change + 2].max()

    state, coarse = switch_jump(0.001, None)
    _, fine = switch_jump(0.0005, None)
    np.testing.assert_allclose(state.y, dmp.goal + delta, atol=1e-4)
    assert 1.8 < coarse / fine < 2.2
    # bound: K |dg| (1 - exp(-alpha_g dt / tau)) / tau^2 plus the movement's own change
    bound = dmp.stiffness * np.abs(delta).max() * (1 - np.exp(-dmp.alpha_g * 0.001))
    assert coarse < 1.2 * bound
    _, raw_coarse = switch_jump(0.001, 1e9)
    _, raw_fine = switch_jump(0.0005, 1e9)
    raw = dmp.stiffness * np.abs(delta).max() / dmp.tau ** 2
    assert raw_coarse > 0.5 * raw and raw_fine > 0.5 * raw


def test_start_velocity_hand_over():
    """Sequencing (Pastor III-C): the next DMP starts with the previous one's velocity."""
    first = DMP.learn(T, curved_path(T))
    second = DMP.learn(T, curved_path(T)[:, ::-1])
    state = first.initial_state()
    for _ in range(700):
        state = first.step(state, 0.001)
    assert np.linalg.norm(state.yd) > 0.05
    traj = second.rollout(dt=0.001, start=state.y, start_velocity=state.yd)
    np.testing.assert_array_equal(traj.y[0], state.y)
    np.testing.assert_array_equal(traj.yd[0], state.yd)
    # continuous: the first step changes the velocity by about ydd * dt only
    assert np.abs(traj.yd[1] - state.yd).max() < 1e-3 * (1 + np.abs(traj.ydd[0]).max())
    assert np.abs(traj.y[-1] - second.goal).max() < 0.01
    handed = second.initial_state(start=state.y, start_velocity=state.yd)
    stepped = second.step(handed, 0.001)
    np.testing.assert_allclose(stepped.y, traj.y[1], atol=1e-12)
