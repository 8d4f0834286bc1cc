"""Bad input to the sequencer: a ValueError naming the argument."""

from __future__ import annotations

import pytest

from chains import cartesian_primitive, primitive
from oacplan.dmp import DMP, Sequencer


@pytest.mark.parametrize("kwargs, match", [
    (dict(switch_time=0.0), "switch_time: expected a finite positive"),
    (dict(switch_time=float("nan")), "switch_time"),
    (dict(switch_phase=1.0), r"switch_phase: expected a phase in \(0, 1\)"),
    (dict(switch_phase=0.0), "switch_phase"),
    (dict(switch_time=0.5, switch_phase=0.1), "at most one of them"),
    (dict(tau=-1.0), "tau: expected a finite positive"),
    (dict(goal=[1.0, 2.0, 3.0]), "goal: expected a vector of length 2"),
    (dict(goal_position=[1.0, 2.0, 3.0]), "goal_position: not a goal of a DMP"),
])
def test_bad_segment(kwargs, match):
    with pytest.raises(ValueError, match=match):
        Sequencer().append(primitive(), **kwargs)


def test_mixed_kinds_and_sizes_are_refused():
    seq = Sequencer()
    seq.append(primitive(), goal=[1.0, 0.0])
    with pytest.raises(ValueError, match="dmp: expected a DMP with 2 linear DOFs"):
        seq.append(cartesian_primitive())
    with pytest.raises(ValueError, match="dmp: expected a DMP with 2 linear DOFs"):
        seq.append(DMP([[0.0], [0.0]], [0.0], [1.0], 1.0))
    with pytest.raises(ValueError, match="dmp: expected a DMP or CartesianDMP"):
        seq.append("reach")


def test_empty_chain_and_bad_start():
    with pytest.raises(ValueError, match="segments: the chain is empty"):
        Sequencer().rollout(0.002, start=[0.0, 0.0])
    seq = Sequencer()
    seq.append(primitive(), goal=[1.0, 0.0])
    with pytest.raises(ValueError, match="start: expected a vector of length 2"):
        seq.rollout(0.002, start=[0.0])
    with pytest.raises(ValueError, match="start_acceleration: expected a finite vector"):
        seq.rollout(0.002, start=[0.0, 0.0], start_acceleration=[1.0])
    with pytest.raises(ValueError, match="dt: expected a finite positive"):
        seq.rollout(0.0, start=[0.0, 0.0])


@pytest.mark.parametrize("goal, match", [
    (dict(goal_position=[0.1, 0.2]), "goal_position: expected a vector of length 3"),
    (dict(goal_quaternion=[0.0, 0.0, 0.0, 0.0]), "goal_quaternion: expected a non-zero"),
    (dict(goal_quaternion=[1.0, float("nan"), 0.0, 0.0]), "goal_quaternion: expected finite"),
    (dict(goal=[1.0, 0.0]), "goal: not a goal of a CartesianDMP"),
])
def test_a_later_segments_bad_goal_is_refused_and_its_goal_kept(goal, match):
    """set_goal checks a goal as the DMP's initial_state would, before the switch."""
    seq = Sequencer()
    seq.append(cartesian_primitive())
    seq.append(cartesian_primitive(), goal_position=[0.3, 0.0, 0.2])
    with pytest.raises(ValueError, match=match):
        seq.set_goal(1, **goal)
    assert seq.segments[1].goal.keys() == {"goal_position"}
    assert seq.segments[1].goal["goal_position"].tolist() == [0.3, 0.0, 0.2]
