"""Obstacle coupling (Pastor eq. 10): edge cases, direction, falloff, effect."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmp_demos import minimum_jerk, rotating_pose
from oacplan.dmp import DMP, CartesianDMP, CouplingTerm, ObstacleAvoidance

OBSTACLE = np.array([0.5, 0.0, 0.0])


def test_heading_straight_at_the_obstacle_is_defined_and_zero():
    term = ObstacleAvoidance(OBSTACLE)
    y = np.array([0.45, 0.0, 0.0])
    for v in ([1.0, 0.0, 0.0], [1e-3, 0.0, 0.0]):
        p = term(y, np.asarray(v))
        np.testing.assert_array_equal(p, np.zeros(3))
    # straight away: phi = pi, the fallback axis gives a finite term perpendicular to v
    v = np.array([-2.0, 0.0, 0.0])
    p = term(y, v)
    assert np.all(np.isfinite(p)) and p @ v == 0.0
    expected = 1000.0 * math.pi * math.exp(-20.0) * 2.0 * math.exp(-(0.05 / 0.1) ** 2)
    assert np.linalg.norm(p) == pytest.approx(expected, rel=1e-9)


def test_continuous_as_the_heading_approaches_the_obstacle():
    term = ObstacleAvoidance(OBSTACLE)
    y = np.array([0.45, 0.0, 0.0])
    previous = None
    for offset in (1e-2, 1e-4, 1e-6, 1e-9):
        p = term(y, np.array([1.0, offset, 0.0]))
        magnitude = np.linalg.norm(p)
        assert previous is None or magnitude < previous
        previous = magnitude
    assert previous < 1e-6


def test_speed_zero_and_position_at_obstacle_are_finite():
    term = ObstacleAvoidance(OBSTACLE)
    np.testing.assert_array_equal(term(np.array([0.4, 0.1, 0.0]), np.zeros(3)), np.zeros(3))
    np.testing.assert_array_equal(term(OBSTACLE.copy(), np.array([1.0, 0.0, 0.0])),
                                  np.zeros(3))


def test_steers_away_perpendicular_to_velocity_with_paper_magnitude():
    term = ObstacleAvoidance(OBSTACLE, falloff=1e6)      # no distance falloff here
    y, v = np.array([0.4, 0.01, 0.0]), np.array([1.0, 0.0, 0.0])
    p = term(y, v)
    assert p @ v == pytest.approx(0.0, abs=1e-12)          # it turns, it does not brake
    assert p[1] > 0.0                                      # away: the robot is above (+y)
    phi = math.atan2(0.01, 0.1)                            # angle to the obstacle
    expected = 1000.0 * phi * math.exp(-20.0 / math.pi * phi) * np.linalg.norm(v)
    assert np.linalg.norm(p) == pytest.approx(expected, rel=1e-3)


def test_float_arithmetic_is_numpys_eq10_to_the_bit():
    # truth: eq. 10 written with NumPy's cross and dot products, as the term was before
    # (the run logs depend on its last bits), heading straight at the obstacle included
    def with_numpy(term, y, v):
        to_obstacle = term.obstacle - y
        distance, speed = math.sqrt(to_obstacle @ to_obstacle), math.sqrt(v @ v)
        if distance < 1e-12 or speed < 1e-12:
            return np.zeros(3)
        angle = math.acos(min(1.0, max(-1.0, (to_obstacle @ v) / (distance * speed))))
        axis = np.cross(to_obstacle, v)
        if math.sqrt(axis @ axis) <= 1e-12 * distance * speed:
            axis = np.cross(v, np.eye(3)[int(np.argmin(np.abs(v)))])
        turned = np.cross(axis / math.sqrt(axis @ axis), v)
        return (term.gamma * angle * math.exp(-term.beta * angle)
                * math.exp(-(distance / term.falloff) ** 2)) * turned

    rng = np.random.default_rng(3)
    for i in range(3000):
        term = ObstacleAvoidance(rng.normal(size=3) * 0.3, gamma=500.0, beta=1.0,
                                 falloff=rng.uniform(0.01, 0.3))
        y, v = rng.normal(size=3) * 0.3, rng.normal(size=3) * 10.0 ** rng.integers(-3, 2)
        if i % 5 == 0:
            v = (term.obstacle - y) * rng.uniform(-2.0, 2.0)
        assert term(y, v).tobytes() == with_numpy(term, y, v).tobytes()


def test_distance_falloff():
    term = ObstacleAvoidance(OBSTACLE)
    v = np.array([1.0, 0.0, 0.0])
    near = np.linalg.norm(term(np.array([0.45, 0.005, 0.0]), v))
    far = np.linalg.norm(term(np.array([-0.5, 0.1, 0.0]), v))
    assert near > 1.0
    assert far < 1e-30 * near


def straight_demo():
    t = np.linspace(0.0, 1.0, 1001)
    y, _, _ = minimum_jerk(t, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
    return t, y


def test_rollout_avoids_an_obstacle_on_the_path_and_still_arrives():
    t, y = straight_demo()
    dmp = DMP.learn(t, y)
    obstacle = np.array([0.5, 0.01, 0.0])
    plain = dmp.rollout(dt=0.002)
    avoided = dmp.rollout(dt=0.002, coupling=[ObstacleAvoidance(obstacle)], duration=2.0)

    def distance(traj):
        return np.linalg.norm(traj.y - obstacle, axis=1).min()

    assert distance(plain) < 0.011
    assert distance(avoided) > 0.03
    assert np.abs(avoided.y[-1] - dmp.goal).max() < 1e-3


def test_cartesian_coupling_acts_on_position_only():
    t = np.linspace(0.0, 1.0, 1001)
    position, q = rotating_pose(t)
    dmp = CartesianDMP.learn(t, position, q, gripper=np.full((1001, 1), 0.04))
    obstacle = position[500] + np.array([0.0, 0.0, 0.01])
    plain = dmp.rollout(dt=0.002)
    avoided = dmp.rollout(dt=0.002, coupling=[ObstacleAvoidance(obstacle)])
    assert (np.linalg.norm(avoided.position - obstacle, axis=1).min()
            > np.linalg.norm(plain.position - obstacle, axis=1).min() + 0.005)
    np.testing.assert_allclose(avoided.quaternion, plain.quaternion, atol=1e-9)
    np.testing.assert_allclose(avoided.gripper, plain.gripper, atol=1e-12)


def test_measured_coupling_array_adds_p_over_tau_squared():
    t, y = straight_demo()
    dmp = DMP.learn(t, y)
    state = dmp.initial_state(tau=2.0)
    p = np.array([3.0, -1.0, 2.0])
    base = dmp.step(state, 0.001, integrator="euler")
    pushed = dmp.step(state, 0.001, integrator="euler", coupling=p)
    np.testing.assert_allclose(pushed.yd - base.yd, 0.001 * p / 4.0, atol=1e-15)
    # the new acceleration has the term plus the damping of the extra velocity
    extra_velocity = pushed.yd - base.yd
    np.testing.assert_allclose(pushed.ydd - base.ydd,
                               p / 4.0 - dmp.damping / 2.0 * extra_velocity, atol=1e-12)


def test_custom_coupling_term_interface():
    class Spring(CouplingTerm):
        def __call__(self, y, v):
            return -10.0 * y

    t, y = straight_demo()
    dmp = DMP.learn(t, y)
    pulled = dmp.rollout(dt=0.002, coupling=[Spring()])
    assert pulled.y[-1, 0] < dmp.rollout(dt=0.002).y[-1, 0] - 0.01
