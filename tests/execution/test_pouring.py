"""The closed-loop pour: where it holds, the goal that puts the hand over the cup at the
tilt, the hold itself on a real bottle of particles, the quick tilt back and the hand
moved by the pourer's pose in it."""

from __future__ import annotations

from contextlib import contextmanager

import numpy as np
import pybullet
import pytest

from execution_tasks import ROOT
from oacplan.dmp import CartesianDMP
from oacplan.execution.arrival import goal_offset_at
from oacplan.execution.parameters import PourParameters
from oacplan.execution.pouring import PourFeedback, full_tilt_time
from oacplan.world import ObjectSpec, World
from oacplan.world.frames import from_pybullet, to_matrix
from oacplan.world.teacher import POUR_DURATIONS, POUR_TILT, POUR_WAIT, read_csv

POUR = PourParameters()

DT = 0.01


@pytest.fixture(scope="module")
def pour():
    demo = read_csv(ROOT / "library" / "demos" / "pour.csv")
    return demo, CartesianDMP.learn(demo.t, demo.position, demo.orientation,
                                    demo.gripper[:, None])


def test_the_hold_is_where_the_taught_pour_starts_tilting_back(pour):
    demo, _ = pour
    # the teacher's script: carry, wait upright, tilt, hold tilted, tilt back; each
    # segment's duration varies by +-10 % only for the carry
    carry, tilt, hold = POUR_DURATIONS
    t_back = full_tilt_time(demo.t, demo.orientation)
    assert carry * 0.9 + POUR_WAIT + tilt + hold < t_back + 0.05
    assert t_back < carry * 1.1 + POUR_WAIT + tilt + hold + 0.05
    q = demo.orientation
    k = int(np.searchsorted(demo.t, t_back))
    angle = 2.0 * np.degrees(np.arccos(min(1.0, abs(float(q[k] @ q[0])))))
    # at the taught full tilt, not where the tilt back crosses level
    assert np.degrees(POUR_TILT) - 0.6 < angle <= np.degrees(POUR_TILT) + 0.5
    assert angle > 2.0 * np.degrees(np.arccos(min(1.0, abs(float(q[k + 48] @ q[0])))))
    with pytest.raises(ValueError, match="never tilts past level"):
        full_tilt_time(demo.t, np.tile(q[0], (len(q), 1)))


@pytest.mark.parametrize("start_shift, cup_shift", [((-0.05, 0.30, 0.02), (0.15, 0.0, 0.0)),
                                                    ((0.10, -0.05, 0.0), (-0.1, 0.25, 0.01))])
def test_the_corrected_goal_puts_the_hand_at_the_taught_hold_pose(pour, start_shift,
                                                                  cup_shift):
    demo, dmp = pour
    taught = dmp.rollout(dt=DT)
    k = int(round(full_tilt_time(demo.t, demo.orientation) / DT))
    goal = dmp.linear.goal[:3]
    start = taught.position[0] + start_shift
    pour_point = goal + cup_shift
    wanted = pour_point + (taught.position[k] - goal)     # the hold pose relative to P
    # plain goal: off at the tilt by B's shortfall times the shift difference
    plain = dmp.rollout(dt=DT, start_position=start, goal_position=pour_point)
    assert np.linalg.norm(plain.position[k] - wanted) > 0.005
    offset = goal_offset_at(dmp, demo.t[0] + k * DT, start, pour_point, dt=DT)
    corrected = dmp.rollout(dt=DT, start_position=start, goal_position=pour_point + offset)
    np.testing.assert_allclose(corrected.position[k], wanted, atol=1e-9)
    # where start and goal move together the path only translates: no correction
    same = goal_offset_at(dmp, k * DT, taught.position[0] + cup_shift, pour_point, dt=DT)
    np.testing.assert_allclose(same, 0.0, atol=1e-9)


@contextmanager
def _standing_bottle(demo, dmp, particles: int, settle: float):
    """A world with a bottle of ``particles`` standing at home and a cup at spot_a, and
    the pour's feedback on them (share 0.2)."""
    specs = [ObjectSpec("bottle", "bottle", (0.55, -0.30), particles=particles),
             ObjectSpec("cup", "cup", (0.50, 0.0))]
    with World(specs) as world:
        world.settle(settle)
        yield world, PourFeedback(world, "bottle", "cup", demo, dmp.linear.alpha_x, 0.2)


@pytest.mark.sim
def test_a_hold_waits_for_the_water_and_gives_up_when_none_comes(pour):
    demo, dmp = pour
    with _standing_bottle(demo, dmp, particles=30, settle=0.3) as (world, feedback):
        assert feedback.before == 30 and feedback.target == 6 + POUR.margin
        assert not feedback.holds(feedback.hold_phase * 1.01, world.dt)   # not there yet
        # the bottle stands upright: nothing leaves it, so the phase is held ...
        ticks = 0
        while feedback.holds(feedback.hold_phase, world.dt):
            world.step()
            ticks += 1
        # ... until max_hold, then the movement goes on with nothing poured
        assert ticks * world.dt == pytest.approx(POUR.max_hold, abs=2 * world.dt)
        assert feedback.released and feedback.poured_at_release == 0
        assert not feedback.holds(0.0, world.dt)
        summary = feedback.summary()
        assert summary["in_pourer"] == 30 and summary["in_receptacle"] == 0
        # at the release the pourer is tilted back quickly by quick_back, then that fades
        quick = int(np.ceil(POUR.quick_back / POUR.quick_rate / world.dt))
        extras = []
        for _ in range(quick + int(np.ceil(POUR.quick_back / POUR.fade_rate / world.dt)) + 2):
            feedback.holds(0.0, world.dt)
            extras.append(feedback.extra)
        # (from the extra tilt it had reached: the upright bottle stalled)
        assert feedback.extra_at_release > 0.0
        assert min(extras) <= feedback.extra_at_release - POUR.quick_back + 1e-9
        assert int(np.argmin(extras)) <= quick
        assert extras[-1] == 0.0 and np.all(np.diff(extras[int(np.argmin(extras)):]) >= 0.0)
        # gone before the taught movement ends: the next step starts from its orientation
        t_back = full_tilt_time(demo.t, demo.orientation)
        assert len(extras) * world.dt < demo.t[-1] - t_back


@pytest.mark.sim
def test_the_hand_is_moved_so_that_the_pourer_pours_as_taught(pour):
    demo, dmp = pour
    with _standing_bottle(demo, dmp, particles=0, settle=0.1) as (world, feedback):
        # the bottle's axis and bottom centre in the hand frame now, against the taught
        # ones (upright at the demonstration's start, held at the grasp point: half its
        # height up the axis); here the hand is nowhere near the bottle
        body = world.bodies["bottle"]
        position, bottle = pybullet.getBasePositionAndOrientation(body.id,
                                                                  physicsClientId=world.client)
        axis = to_matrix(from_pybullet(bottle))[:, 2]
        tcp, hand = world.arm.tcp_pose()
        held = to_matrix(hand).T @ axis
        bottom = to_matrix(hand).T @ (np.asarray(position) - body.com_height * axis - tcp)
        taught = to_matrix(demo.orientation[0]).T @ np.array([0.0, 0.0, 1.0])
        taught_bottom = -0.5 * body.height * taught
        assert np.degrees(np.arccos(held @ taught)) > 10.0
        p = np.array([0.4, -0.1, 0.2])
        # upright, where every pour starts and ends: the movement's own pose
        p0, q0 = feedback.command(p, demo.orientation[0])
        np.testing.assert_allclose(q0, demo.orientation[0], atol=1e-12)
        np.testing.assert_allclose(p0, p, atol=1e-12)
        # past level: the held bottle's axis and bottom go where the taught ones would
        k = int(np.searchsorted(demo.t, full_tilt_time(demo.t, demo.orientation)))
        full = demo.orientation[k]
        pk, qk = feedback.command(p, full)
        np.testing.assert_allclose(to_matrix(qk) @ held, to_matrix(full) @ taught, atol=1e-9)
        np.testing.assert_allclose(pk + to_matrix(qk) @ bottom,
                                   p + to_matrix(full) @ taught_bottom, atol=1e-9)
        np.testing.assert_allclose(feedback.shift, pk - p, atol=1e-12)
        # and in between, continuously
        turns = [np.degrees(np.arccos(np.clip(to_matrix(feedback.command(p, q)[1]) @ held
                                              @ (to_matrix(q) @ taught), -1.0, 1.0)))
                 for q in demo.orientation[:k + 1]]
        assert turns[0] == pytest.approx(np.degrees(np.arccos(held @ taught)))
        assert turns[-1] == pytest.approx(0.0, abs=1e-6)
        assert np.max(np.abs(np.diff(turns))) < 0.05 * turns[0]
