"""The arm as a recording draws it: each link's collision mesh placed at its link pose
covers what PyBullet collides that link as (its bounding box), in any posture."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.world.arm import HOME, Panda
from oacplan.world.arm_geometry import link_meshes
from oacplan.world.bullet import pybullet
from oacplan.world.frames import to_matrix

pytestmark = pytest.mark.sim


@pytest.fixture
def arm():
    client = pybullet.connect(pybullet.DIRECT)
    yield Panda(client)
    pybullet.disconnect(client)


@pytest.mark.parametrize("posture", [HOME, np.array([0.8, 0.4, -0.6, -1.2, 0.9, 2.4, -0.3])])
def test_placed_meshes_lie_on_what_pybullet_collides(arm, posture):
    # A point probe at a placed vertex is on the surface of the link PyBullet collides
    # (the convex hull of the same mesh): its distance to that link, by PyBullet's own
    # query, is nil within PyBullet's margin, and never outside it.  (link6's mesh is
    # not convex: some of its vertices lie inside the hull.)
    arm.reset(posture, opening=0.05)
    meshes = link_meshes(arm)
    assert [m.link for m in meshes] == [-1, 0, 1, 2, 3, 4, 5, 6, 8, 9, 10]
    positions, quaternions = arm.link_poses([m.link for m in meshes])
    client = arm.client
    probe = pybullet.createMultiBody(0.0, pybullet.createCollisionShape(
        pybullet.GEOM_SPHERE, radius=1e-4, physicsClientId=client), physicsClientId=client)
    for mesh, p, q in zip(meshes, positions, quaternions, strict=True):
        distances = []
        for vertex in mesh.vertices @ to_matrix(q).T + p:
            pybullet.resetBasePositionAndOrientation(probe, vertex.tolist(), [0, 0, 0, 1],
                                                     physicsClientId=client)
            near = pybullet.getClosestPoints(probe, arm.body, 0.05, linkIndexB=mesh.link,
                                             physicsClientId=client)
            distances.append(min((c[8] for c in near), default=np.inf))
        assert max(distances) < 0.0005, mesh.name
        assert abs(np.median(distances)) < 0.002, mesh.name


def test_the_fingers_stand_the_opening_apart(arm):
    # the finger meshes' inner faces, seen from the hand, are the opening apart
    arm.reset(HOME, opening=0.06)
    meshes = {m.name: m for m in link_meshes(arm)}
    positions, quaternions = arm.link_poses([8, 9, 10])
    hand = to_matrix(quaternions[0])
    inner = []
    for name, p, q in zip(("leftfinger", "rightfinger"), positions[1:], quaternions[1:],
                          strict=True):
        local = (meshes[name].vertices @ to_matrix(q).T + p - positions[0]) @ hand
        inner.append(np.abs(local[:, 1]).min())          # y: the fingers' closing axis
    assert sum(inner) == pytest.approx(0.06, abs=0.004)
