"""Property test: random chains keep the acceleration continuous at every switch and
reach their last goal."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from chains import DT, jump, primitive, smooth_floor
from oacplan.dmp import Sequencer

PRIMITIVES = {name: primitive(name) for name in ("pastor", "ude")}
point = st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))


@settings(max_examples=25, deadline=None)
@given(formulation=st.sampled_from(sorted(PRIMITIVES)),
       goals=st.lists(point, min_size=2, max_size=4),
       fractions=st.lists(st.floats(0.3, 1.0), min_size=3, max_size=3),
       taus=st.lists(st.floats(0.5, 2.0), min_size=4, max_size=4),
       velocity=point)
def test_random_chains_are_smooth_and_converge(formulation, goals, fractions, taus, velocity):
    seq = Sequencer()
    for k, goal in enumerate(goals):
        seq.append(PRIMITIVES[formulation], goal=goal, tau=taus[k],
                   switch_time=fractions[k % 3] * taus[k])
    out = seq.rollout(DT, start=[0.0, 0.0], start_velocity=velocity,
                      duration=sum(fractions[k % 3] * taus[k] for k in range(len(goals) - 1))
                      + 3 * taus[len(goals) - 1])
    a = out.trajectory.ydd
    for s in out.switches:
        assert jump(a, s) <= 2 * smooth_floor(a, s) + 1e-9
    assert np.linalg.norm(out.trajectory.y[-1] - goals[-1]) < 2e-3
