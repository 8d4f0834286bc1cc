"""OAC facts read off the physics: the exact initial state, and what breaks each fact."""

import pybullet
import pytest

from oacplan.world import ObjectSpec, World
from oacplan.world.facts import at, observe, on
from oacplan.world.frames import from_axis_angle, to_pybullet

pytestmark = pytest.mark.sim


def test_initial_state_is_exactly_the_placed_facts():
    specs = [ObjectSpec("bottle", "bottle", "home", particles=10),
             ObjectSpec("cup1", "cup", "spot_a"), ObjectSpec("cup2", "cup", "spot_b"),
             ObjectSpec("coaster", "coaster", "spot_d")]
    with World(specs) as world:
        assert observe(world) == {("hand_empty",), ("at", "bottle", "home"),
                                  ("at", "cup1", "spot_a"), ("at", "cup2", "spot_b"),
                                  ("at", "coaster", "spot_d"), ("filled", "bottle")}


def test_a_fallen_or_moved_cup_is_no_longer_at_its_spot():
    with World([ObjectSpec("cup", "cup", "spot_a"), ObjectSpec("coaster", "coaster", "spot_b")]) as world:
        body = world.bodies["cup"].id
        assert at(world, "cup", "spot_a") and not at(world, "cup", "spot_b")
        pybullet.resetBasePositionAndOrientation(             # knocked over, same place
            body, [0.5, 0.0, 0.03], to_pybullet(from_axis_angle([1, 0, 0], 1.4)),
            physicsClientId=world.client)
        world.step(120)
        assert not at(world, "cup", "spot_a")
        pybullet.resetBasePositionAndOrientation(             # upright, 6 cm off the spot
            body, [0.56, 0.0, world.bodies["cup"].com_height], [0, 0, 0, 1],
            physicsClientId=world.client)
        world.step(60)
        assert not at(world, "cup", "spot_a")
        # hovering over the coaster is not "on" it: it must rest there
        pybullet.resetBasePositionAndOrientation(
            body, [0.5, 0.15, world.bodies["cup"].com_height + 0.05], [0, 0, 0, 1],
            physicsClientId=world.client)
        assert not on(world, "cup", "coaster")
        world.step(240)
        assert on(world, "cup", "coaster") and at(world, "cup", "spot_b")
