"""Pouring, physically: grasp the bottle, carry it beside the cup, tilt, count the water."""

import numpy as np
import pybullet
import pytest

from oacplan.world import ObjectSpec, World
from oacplan.world.facts import filled, holding, observe
from oacplan.world.particles import count_inside
from oacplan.world.perception import Perception
from oacplan.world.scripted import Script, grasp, pour_waypoints, run

pytestmark = pytest.mark.sim


def test_tilting_the_bottle_over_the_cup_fills_it():
    specs = [ObjectSpec("bottle", "bottle", "spot_e", particles=30),
             ObjectSpec("cup", "cup", "spot_a")]
    with World(specs) as world:
        orientation = grasp(world, "bottle", [0, -1, 0])
        cup = Perception(world).pose("cup").position
        carry, tilt, hold = pour_waypoints(orientation, cup)
        p, q = world.arm.tcp_pose()
        run(world, Script(p, q, 0.0, [carry]))
        # carried full and upright: nothing spilled, the cup still empty
        assert count_inside(world.client, world.bodies["bottle"], world.particles, None) == 30
        assert not filled(world, "cup", 0.1)
        run(world, Script(carry.position, carry.orientation, 0.0, [tilt, hold]))
        in_cup = count_inside(world.client, world.bodies["cup"], world.particles)
        assert in_cup >= 24, in_cup                   # the task's share: 80 %
        assert filled(world, "cup", 0.8) and not filled(world, "bottle", 0.2)
        assert holding(world, "bottle")
        assert np.linalg.norm(Perception(world).pose("cup").position - cup) < 5e-3  # not hit
        facts = observe(world, share=0.8)
        assert ("filled", "cup") in facts and ("holding", "bottle") in facts
        assert ("at", "cup", "spot_a") in facts


def test_filled_share_must_be_a_fraction():
    with World([ObjectSpec("cup", "cup", "spot_a")]) as world:
        with pytest.raises(ValueError, match="share"):
            filled(world, "cup", 0.0)
        assert not filled(world, "cup", 0.5)          # no water anywhere


def test_water_dropped_into_a_cup_stays_in_it():
    # 40 particles falling 0.2 m (a pour's height) into a cup: none may tunnel through
    # its bottom (sim/objects/cup.yaml: 12 mm; with 4 mm, 26 of 40 stayed in it)
    specs = [ObjectSpec("cup", "cup", (0.5, 0.0)),
             ObjectSpec("bottle", "bottle", (0.3, 0.3), particles=40)]
    with World(specs) as world:
        rng = np.random.default_rng(0)
        for k, particle in enumerate(world.particles):
            xy = [0.5 + rng.uniform(-0.012, 0.012), rng.uniform(-0.012, 0.012)]
            pybullet.resetBasePositionAndOrientation(particle, [*xy, 0.2 + 0.012 * k],
                                                     [0, 0, 0, 1],
                                                     physicsClientId=world.client)
        world.step(int(2.0 / world.dt))
        assert count_inside(world.client, world.bodies["cup"], world.particles, None) >= 38
        # and the cup still stands on the table, not on particles under it
        assert abs(Perception(world).true_pose("cup").position[2]) < 1e-3
