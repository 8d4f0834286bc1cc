"""Injected faults act on the world as a person would: the water goes with its bottle."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.execution.perturb import Fault, Perturber
from oacplan.world import ObjectSpec, World
from oacplan.world.facts import upright
from oacplan.world.particles import count_inside
from oacplan.world.perception import Perception


@pytest.mark.sim
def test_a_moved_or_knocked_bottle_takes_its_water_along():
    with World([ObjectSpec("bottle", "bottle", "home", particles=20)]) as world:
        world.settle(0.3)
        before = Perception(world).true_pose("bottle").position
        perturber = Perturber(world, seed=0)
        assert perturber.apply(Fault("move", 0, 0.0, target="bottle", offset=(0.0, 0.06)))
        world.settle(0.5)
        after = Perception(world).true_pose("bottle").position
        np.testing.assert_allclose(after[:2] - before[:2], [0.0, 0.06], atol=2e-3)
        bottle = world.bodies["bottle"]
        assert count_inside(world.client, bottle, world.particles) == 20
        assert perturber.apply(Fault("knock", 0, 0.0, target="bottle"))
        assert count_inside(world.client, bottle, world.particles, max_speed=None) == 20
        world.settle(0.5)
        assert not upright(world, "bottle")


def test_a_drawn_fault_must_be_of_a_known_kind():
    with pytest.raises(ValueError, match="push, move, knock"):
        Perturber(world=None, seed=0, random="shove")


def test_a_drawn_fault_hits_any_step_of_the_plan():
    # drawn with the first plan: over 200 seeds every step of a 6-step plan is hit, each
    # about a sixth of the time (binomial sd 5.3 of 33), at 0.3-0.8 s into it
    counts = [0] * 6
    for seed in range(200):
        perturber = Perturber(world=None, seed=seed, random="push")
        perturber.draw(6)
        perturber.draw(6)                       # drawn once: the second call adds none
        (fault,) = perturber.faults
        counts[fault.step] += 1
        assert 0.3 <= fault.at <= 0.8 and abs(np.hypot(*fault.direction[:2]) - 1) < 1e-12
    assert all(15 <= c <= 52 for c in counts), counts
