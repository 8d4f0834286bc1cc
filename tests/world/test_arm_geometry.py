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


def _exhaustive(geometry, mirror, obstacles):
    """Every arm part against every obstacle by FCL: (distance, part) nearest to each."""
    import fcl

    request = fcl.DistanceRequest(enable_nearest_points=True, enable_signed_distance=True)
    nearest = {}
    for name in obstacles:
        for i, (part, _) in enumerate(geometry.parts):
            d = fcl.distance(geometry._placed(i), mirror.objects[name], request,
                             fcl.DistanceResult())
            nearest[name] = min(nearest.get(name, (np.inf, "")), (float(d), part))
    return nearest


@pytest.mark.parametrize("q", POSTURES[1:], ids=range(1, len(POSTURES)))
def test_the_pruned_clearances_are_the_exhaustive_ones(q):
    # the bounding spheres only decide what FCL is asked: the answer is the nearest part
    # to each obstacle over all parts, for those coupled and the nearest of all
    from oacplan.world import ObjectSpec
    from oacplan.world.geometry import GeometryMirror
    from oacplan.world.perception import Perception

    specs = [ObjectSpec("cup", "cup", "spot_a"), ObjectSpec("ball", "ball", "spot_b"),
             ObjectSpec("box", "box", "spot_f", yaw=0.5), ObjectSpec("bottle", "bottle", "home")]
    with World(specs) as world:
        geometry, mirror = ArmGeometry(world.arm), GeometryMirror(Perception(world))
        world.arm.reset(np.asarray(q))
        geometry.update()
        names = list(mirror.objects)
        truth = _exhaustive(geometry, mirror, names)
        for couple in (0.0, 0.05, 0.10, 0.30):
            found = geometry.clearances(mirror, names, within=1.0, couple=couple)
            nearest = min(truth.values())[0]
            expected = [n for n in names if truth[n][0] < couple or truth[n][0] == nearest]
            assert [c.obstacle for c in found] == expected
            for c in found:
                assert c.distance == truth[c.obstacle][0] and c.part == truth[c.obstacle][1]
