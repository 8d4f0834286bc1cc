"""A detour: the movement displaced by d b(t / tau) at its middle, start and goal kept."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from oacplan.dmp import DMP
from oacplan.dmp._detour import bump, detoured


def test_the_bump_and_its_derivatives():
    u = np.linspace(0.0, 1.0, 2001)
    b, b1, b2 = bump(u)
    assert b.max() == pytest.approx(1.0) and u[np.argmax(b)] == pytest.approx(0.5)
    # derivatives against central differences
    h = u[1] - u[0]
    assert np.allclose(b1[1:-1], (b[2:] - b[:-2]) / (2 * h), atol=1e-4 * np.abs(b1).max())
    assert np.allclose(b2[1:-1], (b[2:] - 2 * b[1:-1] + b[:-2]) / h ** 2,
                       atol=1e-4 * np.abs(b2).max())
    for f in (b, b1, b2):          # zero with its first two derivatives at both ends
        assert f[0] == 0.0 and abs(f[-1]) < 1e-12
    assert np.all(np.array(bump(np.array([-0.5, 1.5]))) == 0.0)


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2 ** 32 - 1), st.sampled_from(["pastor", "ude"]))
def test_a_detoured_movement_is_the_movement_plus_the_bump(seed, formulation):
    rng = np.random.default_rng(seed)
    duration = float(rng.uniform(0.5, 3.0))
    t = np.linspace(0.0, duration, 400)
    s = t / duration
    start, goal = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
    y = start + (goal - start) * (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5)[:, None] \
        + rng.uniform(-0.2, 0.2, 3) * np.sin(np.pi * s)[:, None]
    dmp = DMP.learn(t, y, formulation=formulation)
    displacement = rng.uniform(-0.3, 0.3, 3)
    new = detoured(dmp, displacement)
    # any duration and goal: tau cancels from the extra drive, the goal term is linear
    tau, target = float(rng.uniform(0.5, 4.0)), goal + rng.uniform(-0.2, 0.2, 3)
    taught = dmp.rollout(dt=0.002, goal=target, tau=tau)
    moved = new.rollout(dt=0.002, goal=target, tau=tau)
    expected = np.outer(bump(taught.t / tau)[0], displacement)
    size = float(np.linalg.norm(displacement))
    assert np.abs(moved.y - taught.y - expected).max() < 1e-4 * max(size, 1e-3)
    assert np.allclose(moved.y[0], taught.y[0]) and np.allclose(moved.yd[0], taught.yd[0])
    assert np.abs(moved.y[-1] - taught.y[-1]).max() < 1e-5 * max(size, 1e-3) + 1e-12


def test_a_detour_needs_a_drive_it_can_shift():
    t = np.linspace(0.0, 1.0, 200)
    y = np.stack([t, t ** 2], axis=1)
    with pytest.raises(ValueError, match="formulation"):
        detoured(DMP.learn(t, y, formulation="schaal"), [0.0, 0.1])
    with pytest.raises(ValueError, match="displacement"):
        detoured(DMP.learn(t, y), [0.1])
