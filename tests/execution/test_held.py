"""The hand pose that puts a held object where the taught one would be."""

from __future__ import annotations

import numpy as np
import pybullet
import pytest

from oacplan.execution.held import HeldPose
from oacplan.world import ObjectSpec, World
from oacplan.world.frames import from_axis_angle, from_pybullet, to_matrix, to_pybullet
from oacplan.world.grasp import FROM_ABOVE_DEPTH, orientation_from_approach

pytestmark = pytest.mark.sim


@pytest.mark.parametrize("taught", ["from above", "from the side"])
def test_the_object_as_held_goes_where_the_taught_one_would(taught):
    with World([ObjectSpec("cup", "cup", (0.50, 0.0))]) as world:
        body = world.bodies["cup"]
        # the cup turned 14 degrees and off the hand's axis (no physics step: as set)
        tilted = from_axis_angle([0.3, 1.0, 0.0], np.radians(14.0))
        pybullet.resetBasePositionAndOrientation(body.id, [0.47, 0.02, 0.10],
                                                 to_pybullet(tilted),
                                                 physicsClientId=world.client)
        tcp, hand = world.arm.tcp_pose()
        # taught: upright with the hand as it is now (pointing down: held from above,
        # FROM_ABOVE_DEPTH below the rim) or as the side grasp holds it (at half height)
        upright = hand if taught == "from above" else orientation_from_approach(
            [0.0, -1.0, -0.15])
        depth = body.height - FROM_ABOVE_DEPTH if taught == "from above" else \
            0.5 * body.height
        held = HeldPose(world, "cup", upright)
        position, orientation = pybullet.getBasePositionAndOrientation(
            body.id, physicsClientId=world.client)
        axis = to_matrix(from_pybullet(orientation))[:, 2]
        bottom = np.asarray(position) - body.com_height * axis
        # the turn from the axis as held to the taught one (both in the hand frame)
        up = to_matrix(upright).T @ [0.0, 0.0, 1.0]
        assert np.degrees(held.turn) == pytest.approx(
            np.degrees(np.arccos(up @ (to_matrix(hand).T @ axis))), abs=1e-6)
        # for any hand pose (p, R): at full weight the held axis and bottom land on the
        # taught ones, R a0 and p + R b0 with b0 the taught grasp's depth down a0
        for p, q in (([0.4, -0.1, 0.3], hand),
                     ([0.6, 0.2, 0.25], from_axis_angle([1.0, -1.0, 0.2], 1.1))):
            moved, turned = held.hand(p, q)
            r, r1 = to_matrix(q), to_matrix(turned)
            np.testing.assert_allclose(r1 @ (to_matrix(hand).T @ axis), r @ up, atol=1e-9)
            np.testing.assert_allclose(
                moved + r1 @ (to_matrix(hand).T @ (bottom - tcp)),
                np.asarray(p) - r @ up * depth, atol=1e-9)
            # at no weight: the pose itself
            same, unchanged = held.hand(p, q, 0.0)
            np.testing.assert_allclose(same, p, atol=1e-12)
            np.testing.assert_allclose(unchanged, q, atol=1e-12)
