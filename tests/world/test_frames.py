"""Quaternion helpers against PyBullet's own conversions (an independent implementation)."""

import numpy as np
import pybullet
import pytest

from oacplan.world import frames


def random_quaternions(n, seed=0):
    q = np.random.default_rng(seed).normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


@pytest.mark.parametrize("q", random_quaternions(20))
def test_matrix_matches_pybullet(q):
    expected = np.array(pybullet.getMatrixFromQuaternion(frames.to_pybullet(q))).reshape(3, 3)
    np.testing.assert_allclose(frames.to_matrix(q), expected, atol=1e-12)
    back = frames.from_matrix(expected)
    assert frames.angle_between(back, q) < 1e-6


def test_boundary_conversion_is_scalar_last():
    q = frames.from_axis_angle([0, 0, 1], 0.5)          # (w, x, y, z)
    xyzw = pybullet.getQuaternionFromEuler([0, 0, 0.5])
    np.testing.assert_allclose(frames.to_pybullet(q), xyzw, atol=1e-12)
    np.testing.assert_allclose(frames.from_pybullet(xyzw), q, atol=1e-12)


def test_multiply_matches_pybullet():
    a, b = random_quaternions(2, seed=1)
    _, expected = pybullet.multiplyTransforms([0, 0, 0], frames.to_pybullet(a),
                                              [0, 0, 0], frames.to_pybullet(b))
    assert frames.angle_between(frames.multiply(a, b), frames.from_pybullet(expected)) < 1e-7


def test_error_vector_is_rotation_vector_the_short_way():
    actual = random_quaternions(1, seed=2)[0]
    axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    turn = frames.from_axis_angle(axis, 0.01)
    desired = frames.multiply(turn, actual)
    exact = 2.0 * np.sin(0.005) * axis       # 2 sin(theta / 2) axis: theta axis to O(theta^3)
    np.testing.assert_allclose(frames.error_vector(desired, actual), exact, atol=1e-12)
    # -q is the same rotation: the error must not flip to the long way round
    np.testing.assert_allclose(frames.error_vector(-desired, actual), exact, atol=1e-12)


def test_slerp_halfway_is_half_the_angle():
    a = frames.from_axis_angle([1, 0, 0], 0.0)
    b = frames.from_axis_angle([1, 0, 0], 2.0)
    mid = frames.slerp(a, b, 0.5)
    assert frames.angle_between(mid, frames.from_axis_angle([1, 0, 0], 1.0)) < 1e-12
