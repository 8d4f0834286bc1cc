"""Hand-over at a switch (Pastor section III-C): no jump in acceleration, no stop,
every goal reached.

A jump is measured by :func:`chains.jump`: the sample at the switch minus the quadratic
extrapolation of the three before it.  Where the signal is smooth this is the third
difference, :math:`dt^3 |\\dddot{a}|`; a discontinuity J adds J.  So the bound for a
continuous acceleration is the same residual at nearby samples (the DMP's own
:math:`dt^3 |\\dddot{a}|`), and it must fall as :math:`dt^3` when dt is halved.
"""

from __future__ import annotations

import numpy as np
import pytest

from chains import CORNERS, DT, TAU, hand_made_chain, jump, primitive, smooth_floor
from oacplan.dmp import Sequencer
from oacplan.dmp._handover import RELAX
from oacplan.reproduce._minimum_jerk import minimum_jerk


def square_chain(dmp, switch: float, dt: float = DT, duration: float | None = None):
    seq = Sequencer()
    for corner in CORNERS:
        seq.append(dmp, goal=corner, switch_time=switch)
    return seq.rollout(dt, start=[0.0, 0.0],
                       duration=3 * switch + 1.5 * TAU if duration is None else duration)


@pytest.mark.parametrize("formulation", ["pastor", "ude", "schaal"])
@pytest.mark.parametrize("switch", [0.8, 0.6, 0.4])
def test_acceleration_has_no_jump_at_a_switch(formulation, switch):
    dmp = primitive(formulation)
    out = square_chain(dmp, switch)
    a = out.trajectory.ydd
    np.testing.assert_array_equal(out.switches, [round(k * switch / DT) for k in (1, 2, 3)])
    xv = hand_made_chain(dmp, CORNERS, switch, velocity=True)
    rest = hand_made_chain(dmp, CORNERS, switch, velocity=False)
    for k, s in enumerate(out.switches):
        ours = jump(a, s)
        assert ours <= smooth_floor(a, s)                    # dt^3 |a'''| of the DMP itself
        assert ours <= 1e-3 * jump(xv[2], xv[3][k])          # Pastor's x, v hand-over alone
        assert ours <= 1e-3 * jump(rest[2], rest[3][k])      # restart from rest
        assert jump(xv[2], xv[3][k]) > 5.0                   # m/s^2: those do jump


@pytest.mark.parametrize("formulation", ["pastor", "ude", "schaal"])
def test_successor_starts_with_the_predecessors_acceleration(formulation):
    """Exactly: the predecessor, continued one more tick, has the acceleration the
    successor starts with (to rounding), at any dt; the x, v hand-over alone misses it
    by the same amount at any dt (a true discontinuity)."""
    dmp = primitive(formulation)
    for dt in (DT, DT / 2):
        seq = Sequencer()
        for corner in CORNERS:
            seq.append(dmp, goal=corner, switch_time=0.6)
        state, switches = seq.initial_state(start=[0.0, 0.0]), 0
        while state.index < len(seq) - 1 or switches < 3:
            new = seq.step(state, dt)
            if new.index != state.index:
                continued = state.dmp.step(state.state, dt)
                np.testing.assert_allclose(new.state.ydd, continued.ydd, rtol=0, atol=1e-9)
                np.testing.assert_array_equal(new.state.y, continued.y)
                np.testing.assert_array_equal(new.state.yd, continued.yd)
                naive = dmp.initial_state(start=continued.y, goal=CORNERS[new.index],
                                          start_velocity=continued.yd)
                assert np.abs(naive.ydd - continued.ydd).max() > 5.0
                switches += 1
            state = new
        assert state.switch_times == pytest.approx((0.6, 1.2, 1.8))


@pytest.mark.parametrize("formulation", ["pastor", "ude"])
def test_a_taken_over_acceleration_fades_within_relax_whatever_the_successors_tau(formulation):
    """A fast segment handed over while braking hard, into a ten times slower one: the
    successor starts with the predecessor's acceleration and continues it for about
    RELAX seconds only -- the braking is an impulse of about mismatch x RELAX, not carried
    through the successor's whole movement (an offset fading with the phase, as
    exp(-alpha_x t / tau), would change the velocity by about ten times more)."""
    dmp = primitive(formulation)
    seq = Sequencer()
    seq.append(dmp, goal=[1.0, 0.0], tau=0.5, switch_time=0.4)
    seq.append(dmp, goal=[1.0, 1.0], tau=5.0)
    out = seq.rollout(DT, start=[0.0, 0.0])
    s = int(out.switches[0])
    y, yd, ydd = out.trajectory.y, out.trajectory.yd, out.trajectory.ydd
    alone = dmp.rollout(DT, start=y[s], goal=[1.0, 1.0], start_velocity=yd[s], tau=5.0)
    n = min(len(alone.y), len(y) - s)
    mismatch = np.abs(ydd[s] - alone.ydd[0]).max()
    assert mismatch > 5.0                                    # m/s^2: a hard brake
    assert np.abs(yd[s:s + n] - alone.yd[:n]).max() <= mismatch * RELAX
    assert np.abs(y[s:s + n] - alone.y[:n]).max() <= mismatch * RELAX ** 2


def test_position_and_velocity_alone_jump_by_the_damping_of_the_velocity():
    """Why the acceleration must be taken over too: at phase 1 the successor of Pastor
    eq. 6 has tau^2 y'' = K f(1) - D tau y'_pred (goal and start terms cancel)."""
    dmp = primitive("pastor")
    pred = dmp.rollout(DT, goal=CORNERS[0], duration=0.6)
    y, yd, ydd = pred.y[-1], pred.yd[-1], pred.ydd[-1]
    successor = dmp.rollout(DT, start=y, goal=CORNERS[1], start_velocity=yd, duration=DT)
    expected = (dmp.stiffness * dmp.forcing([1.0])[0] - dmp.damping * TAU * yd) / TAU ** 2
    np.testing.assert_allclose(successor.ydd[0], expected, atol=1e-9)
    assert np.abs(successor.ydd[0] - ydd).max() > 10.0      # m/s^2 at about 1.7 m/s


def test_position_and_velocity_are_handed_over_and_never_zero_at_a_switch():
    for switch in (0.8, 0.6, 0.4):
        traj = square_chain(primitive(), switch)
        out = traj.trajectory
        speed = np.linalg.norm(out.yd, axis=1)
        step = DT * np.abs(out.ydd).max()
        for s in traj.switches:
            assert np.abs(out.y[s] - out.y[s - 1]).max() <= DT * speed.max() * 1.01
            assert np.abs(out.yd[s] - out.yd[s - 1]).max() <= step * 1.01
            assert speed[s] > 0.1 * speed.max()


def test_goals_are_reached_and_corners_passed_within_the_switching_distance():
    """Schaal's formulation reproduces the minimum jerk exactly in every direction, so
    at a switch after u tau the predecessor is L (1 - s(u)) from its goal (s the
    minimum-jerk profile): the chain passes each corner at least that close."""
    for switch in (0.9, 0.7, 0.5):
        out = square_chain(primitive("schaal"), switch, duration=3 * switch + 3 * TAU)
        y = out.trajectory.y
        remaining = 1.0 - minimum_jerk(np.zeros(1), np.ones(1), TAU, np.array([switch]))[0][0, 0]
        for corner in CORNERS[:3]:
            closest = np.linalg.norm(y - corner, axis=1).min()
            assert closest <= remaining + 2e-3
        assert np.linalg.norm(y[-1] - CORNERS[-1]) < 1e-3


@pytest.mark.parametrize("formulation", ["pastor", "ude"])
def test_final_goal_is_reached(formulation):
    out = square_chain(primitive(formulation), 0.6, duration=1.8 + 3 * TAU)
    assert np.linalg.norm(out.trajectory.y[-1] - CORNERS[-1]) < 1e-3
    assert np.linalg.norm(out.trajectory.yd[-1]) < 1e-2


def test_switch_by_phase_is_the_switch_by_the_equivalent_time():
    dmp = primitive()
    by_phase, by_time = Sequencer(), Sequencer()
    phase = 0.05
    time = TAU * np.log(1.0 / phase) / dmp.alpha_x
    for corner in CORNERS:
        by_phase.append(dmp, goal=corner, switch_phase=phase)
        by_time.append(dmp, goal=corner, switch_time=time)
    a = by_phase.rollout(DT, start=[0.0, 0.0])
    b = by_time.rollout(DT, start=[0.0, 0.0])
    np.testing.assert_array_equal(a.switches, b.switches)
    np.testing.assert_array_equal(a.trajectory.y, b.trajectory.y)


def test_segments_keep_their_own_tau():
    dmp = primitive()
    seq = Sequencer()
    seq.append(dmp, goal=[1.0, 0.0], tau=0.5, switch_time=0.4)
    seq.append(dmp, goal=[1.0, 1.0], tau=2.0)
    out = seq.rollout(DT, start=[0.0, 0.0])
    assert out.switches.tolist() == [200]
    assert out.trajectory.t[-1] == pytest.approx(0.4 + 2.0)
    assert jump(out.trajectory.ydd, 200) <= smooth_floor(out.trajectory.ydd, 200)


def test_rollout_is_deterministic():
    first = square_chain(primitive(), 0.6).trajectory
    second = square_chain(primitive(), 0.6).trajectory
    for name in ("t", "y", "yd", "ydd"):
        np.testing.assert_array_equal(getattr(first, name), getattr(second, name))
