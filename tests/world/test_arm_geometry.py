"""The arm's own FCL geometry against PyBullet's collision engine: its lowest point over
the table (what the geometric check keeps the arm above)."""

import numpy as np
import pybullet
import pytest

from oacplan.world import World
from oacplan.world.arm import HOME
from oacplan.world.arm_geometry import LINKS, ArmGeometry

pytestmark = pytest.mark.sim

# the start posture, and the arm leant forward and turned: its lowest point (a finger
# or the hand) 18-42 cm over the table
POSTURES = [HOME, HOME + [0.0, 0.6, 0.0, 0.3, 0.0, 0.2, 0.0],
            HOME + [0.4, 0.9, 0.0, 0.6, 0.0, 0.5, 0.0],
            HOME + [-0.3, 0.8, 0.5, 0.9, 1.0, 0.3, 0.0]]


@pytest.mark.parametrize("q", POSTURES, ids=range(len(POSTURES)))
def test_the_lowest_point_over_the_table_agrees_with_pybullet(q):
    with World([]) as world:
        geometry = ArmGeometry(world.arm)
        world.arm.reset(np.asarray(q))
        geometry.update()
        height, part = geometry.lowest()
        # the table's top face is the plane z = 0: a link's distance to it is its height
        distance, link = min(
            (pybullet.getClosestPoints(world.arm.body, world.table, 1.0, linkIndexA=k,
                                       physicsClientId=world.client)[0][8], k)
            for k in LINKS)
        # PyBullet keeps a 1 mm collision margin round convex meshes
        assert height == pytest.approx(distance, abs=1.5e-3)
        assert part == geometry.names[link]
