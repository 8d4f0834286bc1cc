"""The FCL mirror against analytic distances and against PyBullet's own collision engine."""

import numpy as np
import pybullet
import pytest

from oacplan.world import ObjectSpec, World
from oacplan.world.geometry import GeometryMirror
from oacplan.world.perception import Perception

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def world():
    specs = [ObjectSpec("cup", "cup", "spot_a"), ObjectSpec("ball", "ball", "spot_b"),
             ObjectSpec("box", "box", "spot_f", yaw=0.5)]
    with World(specs) as w:
        yield w


def test_point_distances_are_analytic(world):
    mirror = GeometryMirror(Perception(world))
    cup = world.bodies["cup"]
    r, h = cup.size[0] / 2, cup.size[1]
    side = mirror.to_point("cup", [0.5 + 0.1, 0.0, 0.04])
    assert side.distance == pytest.approx(0.1 - r, abs=1e-5)
    np.testing.assert_allclose(side.on_first, [0.5 + r, 0.0, 0.04], atol=1e-5)
    top = mirror.to_point("cup", [0.5, 0.0, h + 0.05])
    assert top.distance == pytest.approx(0.05, abs=1e-5)
    ball = mirror.to_point("ball", [0.5, 0.15, 0.2], radius=0.01)
    assert ball.distance == pytest.approx(0.2 - 0.035 - 0.035 - 0.01, abs=1e-5)
    name, nearest = mirror.nearest([0.5, 0.05, 0.05])
    assert name == "cup" and nearest.distance == pytest.approx(0.05 - r, abs=1e-5)


@pytest.mark.parametrize("a, b, tolerance", [("cup", "ball", 1.5e-3), ("box", "ball", 1e-4),
                                             ("cup", "box", 1.5e-3)])
def test_distances_agree_with_pybullet(world, a, b, tolerance):
    # the cup's real walls are a 12-gon: its outer cylinder differs by R(1 - cos 15 deg)
    mirror = GeometryMirror(Perception(world))
    ia, ib = world.bodies[a].id, world.bodies[b].id
    closest = pybullet.getClosestPoints(ia, ib, 1.0, physicsClientId=world.client)
    truth = min(c[8] for c in closest)
    assert mirror.between(a, b).distance == pytest.approx(truth, abs=tolerance)


def test_collisions_follow_the_perceived_poses(world):
    seen = Perception(world)
    mirror = GeometryMirror(seen)
    assert not mirror.collide("cup", "ball")
    ball = world.bodies["ball"]
    pybullet.resetBasePositionAndOrientation(ball.id, [0.5, 0.05, 0.05], [0, 0, 0, 1],
                                             physicsClientId=world.client)
    assert not mirror.collide("cup", "ball")          # the mirror has not looked yet
    mirror.update()
    assert mirror.collide("cup", "ball") and mirror.between("cup", "ball").distance < 0
    pybullet.resetBasePositionAndOrientation(ball.id, [0.5, 0.15, 0.035], [0, 0, 0, 1],
                                             physicsClientId=world.client)
