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
