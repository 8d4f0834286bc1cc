"""OAC facts read off the physics: the exact initial state, and what breaks each fact."""

import pybullet
import pytest

from oacplan.world import ObjectSpec, World
from oacplan.world.facts import at, clear, filled, observe, on
from oacplan.world.frames import from_axis_angle, to_pybullet

pytestmark = pytest.mark.sim


def test_initial_state_is_exactly_the_placed_facts():
    specs = [ObjectSpec("bottle", "bottle", "home", particles=10),
             ObjectSpec("cup1", "cup", "spot_a"), ObjectSpec("cup2", "cup", "spot_b"),
             ObjectSpec("coaster", "coaster", "spot_d")]
    with World(specs) as world:
        occupied = {"home", "spot_a", "spot_b", "spot_d"}
        free = set(world.layout.locations) - occupied
        assert observe(world) == {("hand_empty",), ("at", "bottle", "home"),
                                  ("at", "cup1", "spot_a"), ("at", "cup2", "spot_b"),
                                  ("at", "coaster", "spot_d"), ("filled", "bottle"),
                                  ("clear", "coaster")} | {("clear", p) for p in free}


def test_a_fallen_or_moved_cup_is_no_longer_at_its_spot():
    specs = [ObjectSpec("cup", "cup", "spot_a"), ObjectSpec("coaster", "coaster", "spot_b")]
    with World(specs) as world:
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
        assert on(world, "cup", "coaster") and at(world, "cup", "coaster")
        # standing on the coaster, it is at the coaster, not at the coaster's spot
        assert not at(world, "cup", "spot_b") and at(world, "coaster", "spot_b")
        assert not clear(world, "coaster") and clear(world, "spot_a")


def test_an_object_placed_on_another_stands_on_it():
    specs = [ObjectSpec("coaster", "coaster", "spot_d"), ObjectSpec("cup", "cup", "coaster"),
             ObjectSpec("bottle", "bottle", "home", particles=5)]
    with World(specs) as world:
        world.step(120)
        facts = observe(world)
        assert {("at", "cup", "coaster"), ("at", "coaster", "spot_d")} <= facts
        assert ("at", "cup", "spot_d") not in facts and ("clear", "coaster") not in facts


def test_water_counts_as_filling_a_container_at_rest_or_moving_with_it():
    with World([ObjectSpec("bottle", "bottle", "home", particles=10)]) as world:
        world.step(120)
        assert filled(world, "bottle", 0.5)
        for particle in world.particles:       # rolling, as in a hand that carries it
            pybullet.resetBaseVelocity(particle, [0.2, 0.0, 0.0], [0.0, 0.0, 0.0],
                                       physicsClientId=world.client)
        assert not filled(world, "bottle", 0.5)                  # nothing rests
        assert filled(world, "bottle", 0.5, resting=False)       # but all of it is inside
