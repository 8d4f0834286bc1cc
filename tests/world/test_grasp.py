"""Grasps by finger contact and friction: orientation from the approach, lift, hold, place."""

from types import SimpleNamespace

import numpy as np
import pybullet
import pytest

from oacplan.world import ObjectSpec, World
from oacplan.world.facts import at, hand_empty, holding, on
from oacplan.world.frames import to_matrix
from oacplan.world.grasp import (
    FROM_ABOVE_DEPTH,
    approach_direction,
    from_above,
    grasp_point,
    orientation_from_approach,
)
from oacplan.world.perception import Perception
from oacplan.world.scripted import Script, Waypoint, grasp, run


def test_approach_direction_averages_the_final_velocities():
    # a movement curving in: it ends heading along d, and slows to zero at the very end
    d = np.array([0.6, -0.8, 0.0])
    t = np.linspace(0.0, 1.0, 200)[:, None]
    bend = np.array([0.0, 0.0, 1.0]) * (1.0 - t) ** 3         # vertical part dies out first
    velocity = (d * np.sin(np.pi * t / 2.0) + bend) * (1.0 - t)
    np.testing.assert_allclose(approach_direction(velocity), d, atol=0.01)
    with pytest.raises(ValueError, match="velocities"):
        approach_direction(np.zeros((10, 3)))
    with pytest.raises(ValueError, match="velocities"):
        approach_direction(np.zeros((10, 2)))


@pytest.mark.parametrize("d", [[0, -1, 0], [1, 1, 0], [0.3, -0.8, -0.5], [0, 0, -1]])
def test_orientation_points_the_hand_along_the_approach(d):
    rotation = to_matrix(orientation_from_approach(d))
    np.testing.assert_allclose(rotation[:, 2], np.array(d) / np.linalg.norm(d), atol=1e-12)
    assert abs(rotation[2, 1]) < 1e-12 or np.allclose(np.abs(rotation[:, 2]), [0, 0, 1])
    assert rotation[2, 0] <= 1e-12                      # back of the hand not up
    assert np.isclose(np.linalg.det(rotation), 1.0)
    with pytest.raises(ValueError, match="direction"):
        orientation_from_approach([0, 0, 0])


def relative(world, name):
    tcp, _ = world.arm.tcp_pose()
    return np.asarray(Perception(world).true_pose(name).position) - tcp


@pytest.mark.sim
@pytest.mark.parametrize("kind, spot", [("cup", "spot_a"), ("bottle", "spot_e")])
def test_lift_and_hold_three_seconds_without_slipping(kind, spot):
    with World([ObjectSpec("obj", kind, spot)]) as world:
        z0 = Perception(world).pose("obj").position[2]
        grasp(world, "obj", [0, -1, 0])
        assert holding(world, "obj") and not hand_empty(world)
        before = relative(world, "obj")
        p, q = world.arm.tcp_pose()
        run(world, Script(p, q, 0.0, [Waypoint(p, q, 0.0, 3.0)]))
        slip = np.linalg.norm(relative(world, "obj") - before)
        assert slip < 3e-3
        assert Perception(world).pose("obj").position[2] - z0 > 0.14     # it was lifted
        assert holding(world, "obj") and not at(world, "obj", spot)


@pytest.mark.sim
def test_place_on_coaster_and_release():
    specs = [ObjectSpec("cup", "cup", "spot_a"), ObjectSpec("coaster", "coaster", "spot_d")]
    with World(specs) as world:
        orientation = grasp(world, "cup", [0, -1, 0])
        assert not on(world, "cup", "coaster")
        coaster = Perception(world).pose("coaster").position
        above = grasp_point(world.bodies["cup"], coaster) + [0, 0, 0.006 + 0.01]
        p, q = world.arm.tcp_pose()
        run(world, Script(p, q, 0.0, [
            Waypoint(above + [0, 0, 0.1], orientation, 0.0, 1.5),
            Waypoint(above, orientation, 0.0, 1.0),
            Waypoint(above, orientation, 0.075, 0.5),                 # release
            Waypoint(above + [0, 0.12, 0], orientation, 0.075, 1.0)]))  # back out along -d
        assert hand_empty(world) and not holding(world, "cup")
        assert on(world, "cup", "coaster") and at(world, "cup", "coaster")
        assert not at(world, "cup", "spot_d") and at(world, "coaster", "spot_d")
        assert not on(world, "coaster", "cup")
        cup = pybullet.getBasePositionAndOrientation(world.bodies["cup"].id,
                                                     physicsClientId=world.client)
        assert np.linalg.norm(np.array(cup[0][:2]) - coaster[:2]) < 0.02


def test_a_grasp_from_above_closes_below_the_top_by_the_palms_depth():
    cup = SimpleNamespace(height=0.09)          # what grasp_point reads of a body
    side = grasp_point(cup, [0.5, 0.0, 0.01])
    above = grasp_point(cup, [0.5, 0.0, 0.01], from_above=True)
    assert np.isclose(side[2], 0.01 + 0.045)
    assert np.isclose(above[2], 0.01 + 0.09 - FROM_ABOVE_DEPTH)
    assert from_above([0.0, 0.05, -1.0]) and not from_above([0.0, -1.0, -0.15])


@pytest.mark.sim
@pytest.mark.parametrize("fraction, upright", [(None, True), (0.5, False)])
def test_a_cup_grasped_from_above_hangs_upright_where_held_lower_it_tilts(fraction, upright):
    # the scripted grasp from above, the closing axis across a ball 2.75 cm from the rim:
    # held on its upper wall the cup hangs upright from the pads and is set down within
    # millimetres; held at half its height (the side grasp's point) the palm meets the
    # rim and the cup hangs tilted
    specs = [ObjectSpec("cup", "cup", (0.5, 0.0)), ObjectSpec("ball", "ball", (0.5, 0.09))]
    with World(specs) as world:
        perception = Perception(world)
        body = world.bodies["cup"]
        point = (grasp_point(body, perception.pose("cup").position, from_above=True)
                 if fraction is None else grasp_point(body, perception.pose("cup").position,
                                                      fraction))
        down = orientation_from_approach([0.0, 0.0, -1.0], closing=(1.0, 0.0, 0.0))
        p, q = world.arm.tcp_pose()
        run(world, Script(p, q, world.arm.opening(), [
            Waypoint(point + [0, 0, 0.15], down, 0.08, 2.0),
            Waypoint(point, down, 0.08, 1.0),
            Waypoint(point, down, 0.0, 0.5),
            Waypoint(point + [0, 0, 0.15], down, 0.0, 1.0)]))
        tilt = np.degrees(np.arccos(to_matrix(perception.true_pose("cup").orientation)[2, 2]))
        assert holding(world, "cup")
        assert (tilt < 2.0) if upright else (tilt > 5.0), tilt
        if not upright:
            return
        goal = np.array([0.45, -0.2, 0.0])
        set_down = point - perception.pose("cup").position + goal + [0, 0, 0.15 + 0.005]
        p, q = world.arm.tcp_pose()
        run(world, Script(p, q, 0.0, [Waypoint(set_down + [0, 0, 0.1], down, 0.0, 1.5),
                                      Waypoint(set_down, down, 0.0, 1.0),
                                      Waypoint(set_down, down, 0.08, 0.4),
                                      Waypoint(set_down + [0, 0, 0.12], down, 0.08, 0.8)]))
        world.settle(0.5)
        cup = perception.true_pose("cup")
        assert hand_empty(world) and to_matrix(cup.orientation)[2, 2] > np.cos(np.radians(2))
        assert np.linalg.norm(cup.position[:2] - goal[:2]) < 0.005
