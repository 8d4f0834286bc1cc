"""Perception reads the simulator (not the task file), with seeded Gaussian noise."""

import numpy as np
import pybullet
import pytest

from oacplan.world import ObjectSpec, World
from oacplan.world.frames import angle_between, from_axis_angle, to_pybullet
from oacplan.world.perception import Perception

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def world():
    with World([ObjectSpec("cup", "cup", "spot_a", yaw=0.4)]) as w:
        yield w


def test_poses_follow_the_simulator_not_the_spec(world):
    seen = Perception(world)
    assert angle_between(seen.pose("cup").orientation, from_axis_angle([0, 0, 1], 0.4)) < 1e-3
    body = world.bodies["cup"]
    turned = from_axis_angle([1, 0, 0], np.pi / 2)           # lay it on its side, moved
    pybullet.resetBasePositionAndOrientation(body.id, [0.4, 0.1, 0.3], to_pybullet(turned),
                                             physicsClientId=world.client)
    pose = seen.pose("cup")
    # the bottom centre is com_height behind the base frame along the body's z (now -y)
    np.testing.assert_allclose(pose.position, [0.4, 0.1 + body.com_height, 0.3], atol=1e-9)
    assert angle_between(pose.orientation, turned) < 1e-9
    pybullet.resetBasePositionAndOrientation(body.id, [0.5, 0.0, body.com_height],
                                             to_pybullet(from_axis_angle([0, 0, 1], 0.4)),
                                             physicsClientId=world.client)


def test_noise_is_seeded_and_has_the_given_spread(world):
    truth = Perception(world).pose("cup")
    readings = [Perception(world, 0.004, 0.02, seed=7) for _ in range(2)]
    a = [readings[0].pose("cup") for _ in range(400)]
    b = [readings[1].pose("cup") for _ in range(400)]
    assert all(np.array_equal(x.position, y.position) for x, y in zip(a, b, strict=True))
    other = Perception(world, 0.004, 0.02, seed=8).pose("cup")
    assert not np.array_equal(other.position, a[0].position)
    offsets = np.array([x.position for x in a]) - truth.position
    np.testing.assert_allclose(offsets.std(axis=0), 0.004, rtol=0.15)
    assert np.all(np.abs(offsets.mean(axis=0)) < 3 * 0.004 / np.sqrt(400))
    angles = np.array([angle_between(x.orientation, truth.orientation) for x in a])
    # the norm of a 3-D N(0, s^2) vector has mean s * sqrt(8 / pi)
    assert abs(angles.mean() - 0.02 * np.sqrt(8 / np.pi)) < 0.003


def test_noise_needs_a_seed(world):
    with pytest.raises(ValueError, match="seed"):
        Perception(world, position_noise=0.01)
    with pytest.raises(ValueError, match="noise"):
        Perception(world, position_noise=-0.01, seed=1)
