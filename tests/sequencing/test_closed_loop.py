"""The tick-wise interface: the same numbers as the rollout, goals that change during
the movement, coupling terms across a switch, a start from a moving state."""

from __future__ import annotations

import numpy as np
import pytest

from chains import CORNERS, DT, TAU, jump, primitive, smooth_floor
from oacplan.dmp import DMP, CouplingTerm, Sequencer


def chain(dmp: DMP, switch: float = 0.6) -> Sequencer:
    seq = Sequencer()
    for corner in CORNERS:
        seq.append(dmp, goal=corner, switch_time=switch)
    return seq


def run(seq: Sequencer, n: int, **kwargs):
    state = seq.initial_state(start=[0.0, 0.0])
    states = [state]
    for _ in range(n):
        state = seq.step(state, DT, **kwargs)
        states.append(state)
    return states


@pytest.mark.parametrize("integrator", ["rk4", "abm", "euler"])
def test_step_loop_gives_the_rollout(integrator):
    seq = chain(primitive())
    out = seq.rollout(DT, start=[0.0, 0.0], integrator=integrator)
    states = run(seq, len(out.trajectory.t) - 1, integrator=integrator)
    y = np.array([s.state.y for s in states])
    ydd = np.array([s.state.ydd for s in states])
    np.testing.assert_allclose(y, out.trajectory.y, rtol=0, atol=1e-12)
    np.testing.assert_allclose(ydd, out.trajectory.ydd, rtol=0, atol=1e-9)
    index = np.array([s.index for s in states])
    np.testing.assert_array_equal(np.flatnonzero(np.diff(index)) + 1, out.switches)
    assert seq.finished(states[-1]) and not seq.finished(states[-2])


def test_goal_moved_during_a_segment_is_reached_without_a_jump():
    """The executor moves the active goal (Pastor Fig. 13): the core's goal filter keeps
    the acceleration continuous and the chain still hands over smoothly."""
    seq = chain(primitive(), switch=0.7)
    state = seq.initial_state(start=[0.0, 0.0])
    ydd, moved = [state.state.ydd], np.array([1.2, 0.2])
    for i in range(int((2.1 + 2 * TAU) / DT)):
        kwargs = {"goal": moved} if i == 150 else {}
        state = seq.step(state, DT, **kwargs)
        ydd.append(state.state.ydd)
    ydd = np.array(ydd)
    # An unfiltered goal step would jump by K (1 - x) |dg| / tau^2 (Pastor eq. 6); the
    # filter spreads it over tau / alpha_g, so one tick changes the acceleration by ~dt
    # times the jerk only.
    dmp = seq.segments[0].dmp
    x = np.exp(-dmp.alpha_x * 151 * DT / TAU)
    unfiltered = dmp.stiffness * (1 - x) * np.abs(moved - CORNERS[0]).max() / TAU ** 2
    assert np.abs(ydd[151] - ydd[150]).max() < 0.05 * unfiltered
    assert jump(ydd, 350) <= smooth_floor(ydd, 350)        # the first switch
    assert np.linalg.norm(state.state.y - CORNERS[-1]) < 1e-3
    # A later goal can be rebound before its segment starts.
    seq = chain(primitive(), switch=0.7)
    seq.set_goal(3, goal=[0.2, -0.1])
    out = seq.rollout(DT, start=[0.0, 0.0], duration=2.1 + 2 * TAU)
    np.testing.assert_allclose(out.trajectory.y[-1], [0.2, -0.1], atol=1e-3)


class Push(CouplingTerm):
    """A smooth coupling term p(y, v) (Pastor eq. 9): a pull towards a point."""

    def __call__(self, y, v):
        return 40.0 * (np.array([0.5, 0.5]) - y)


def test_total_acceleration_is_continuous_with_a_coupling_term_and_a_new_tau():
    """p / tau^2 changes with tau at a switch; the successor matches the total."""
    dmp = primitive()
    seq = Sequencer()
    seq.append(dmp, goal=[1.0, 0.0], switch_time=0.6)
    seq.append(dmp, goal=[1.0, 1.0], tau=0.6, switch_time=0.4)
    seq.append(dmp, goal=[0.0, 1.0], tau=1.5)
    out = seq.rollout(DT, start=[0.0, 0.0], coupling=[Push()])
    ydd = out.trajectory.ydd
    for s in out.switches:
        assert jump(ydd, s) <= smooth_floor(ydd, s)
    states = run(seq, len(out.trajectory.t) - 1, coupling=[Push()])
    np.testing.assert_allclose([s.state.y for s in states], out.trajectory.y, atol=1e-12)


def test_start_from_a_moving_state_takes_over_its_acceleration():
    dmp = primitive()
    seq = chain(dmp)
    velocity, acceleration = np.array([0.5, -0.3]), np.array([2.0, 1.0])
    out = seq.rollout(DT, start=[0.0, 0.0], start_velocity=velocity,
                      start_acceleration=acceleration)
    np.testing.assert_allclose(out.trajectory.yd[0], velocity)
    np.testing.assert_allclose(out.trajectory.ydd[0], acceleration, atol=1e-9)
    plain = seq.rollout(DT, start=[0.0, 0.0], start_velocity=velocity)
    assert np.abs(plain.trajectory.ydd[0] - acceleration).max() > 5.0
    np.testing.assert_allclose(out.trajectory.y[-1], plain.trajectory.y[-1], atol=2e-3)


def test_phase_switch_waits_for_a_lagging_robot_and_a_time_switch_does_not():
    """Phase stopping (Ude eq. 6 with tracking error) slows the phase while the robot
    lags, so a switch by phase comes later; a switch by time does not wait."""
    dmp = primitive()
    switched = {}
    for kind in ("switch_phase", "switch_time"):
        seq = Sequencer()
        seq.append(dmp, goal=CORNERS[0], **{kind: 0.1 if kind == "switch_phase" else 0.5})
        seq.append(dmp, goal=CORNERS[1])
        state = seq.initial_state(start=[0.0, 0.0])
        while state.index == 0:
            lagging = state.state.y - np.array([0.03, 0.0])          # 3 cm behind
            state = seq.step(state, DT, actual=lagging)
        switched[kind] = state.t
    open_loop = TAU * np.log(10.0) / dmp.alpha_x                     # phase 0.1 at 0.5 s
    assert switched["switch_time"] == pytest.approx(0.5)
    assert switched["switch_phase"] > 1.5 * open_loop
