"""Task-space control on the simulated Panda: tracking, limits, null space, fingers."""

import numpy as np
import pybullet
import pytest

from oacplan.world import World
from oacplan.world.arm import ARM_JOINTS, FINGER_JOINTS, HOME
from oacplan.world.frames import angle_between, from_axis_angle, from_pybullet, multiply
from oacplan.world.grasp import orientation_from_approach
from oacplan.world.scripted import Script, Waypoint, run

pytestmark = pytest.mark.sim


def tracking(world, script):
    """Max position (mm) and orientation (deg) error of the TCP along ``script``."""
    errors = []

    def record(w, sample):
        # read the TCP straight from PyBullet (scalar-last), independent of Panda.tcp_pose
        link = pybullet.getLinkState(w.arm.body, 11, computeForwardKinematics=True,
                                     physicsClientId=w.client)
        errors.append((np.linalg.norm(np.array(link[4]) - sample.position) * 1e3,
                       np.degrees(angle_between(from_pybullet(link[5]), sample.orientation))))
    run(world, script, on_tick=record)
    return np.max(errors, axis=0)


def test_minimum_jerk_reach_tracks_within_a_millimetre():
    with World() as world:
        p0, q0 = world.arm.tcp_pose()
        script = Script(p0, q0, 0.08, [Waypoint(p0 + [0.1, 0.25, -0.12], q0, 0.08, 1.5),
                                       Waypoint(p0 + [0.1, -0.2, -0.2], q0, 0.08, 1.5)])
        position, angle = tracking(world, script)
        assert position < 1.0 and angle < 0.2


def test_pouring_rotation_tracks_within_a_degree():
    with World() as world:
        side = orientation_from_approach([0, -1, 0])
        grip = np.array([0.37, 0.0, 0.2])
        run(world, Script(*world.arm.tcp_pose(), 0.0, [Waypoint(grip, side, 0.0, 2.5),
                                                       Waypoint(grip, side, 0.0, 0.5)]))
        tilted = multiply(from_axis_angle([0, 1, 0], np.radians(110)), side)
        script = Script(grip, side, 0.0, [Waypoint(grip, tilted, 0.0, 1.5),
                                          Waypoint(grip, side, 0.0, 1.5)])
        position, angle = tracking(world, script)
        assert position < 2.0 and angle < 1.0


def test_unreachable_target_stays_in_joint_limits_and_recovers():
    with World() as world:
        arm, q_home = world.arm, world.arm.tcp_pose()
        for _ in range(480):
            world.controller.tick([1.3, 0.0, 0.3], q_home[1], 0.08)
            world.step()
            q, _ = arm.joint_state()
            assert np.all(q >= arm.lower - 0.01) and np.all(q <= arm.upper + 0.01)
        assert np.all(np.isfinite(world.controller.q_ref))
        assert arm.tcp_pose()[0][0] > 0.75          # stretched out towards the target
        # the reference did not wind up: back in reach it converges within 2 s
        for _ in range(480):
            world.controller.tick(q_home[0], q_home[1], 0.08)
            world.step()
        assert np.linalg.norm(arm.tcp_pose()[0] - q_home[0]) < 1e-3


def test_null_space_pulls_to_posture_without_moving_the_hand():
    with World() as world:
        arm = world.arm
        q = HOME.copy()
        q[0] += 0.3        # a redundant variation: swing the elbow (joint 3) to compensate
        q[2] -= 0.3
        arm.reset(q)
        world.controller.reset()
        target, orientation = arm.tcp_pose()
        start = np.linalg.norm(arm.joint_state()[0] - HOME)
        drift = 0.0
        for _ in range(480):
            world.controller.tick(target, orientation, 0.08)
            world.step()
            drift = max(drift, np.linalg.norm(arm.tcp_pose()[0] - target))
        assert drift < 2e-3
        assert np.linalg.norm(arm.joint_state()[0] - HOME) < 0.5 * start


def test_fingers_open_to_the_commanded_width_symmetrically():
    with World() as world:
        p, q = world.arm.tcp_pose()
        for width in (0.05, 0.02):
            for _ in range(240):
                world.controller.tick(p, q, width)
                world.step()
            a, b = (s[0] for s in pybullet.getJointStates(world.arm.body, FINGER_JOINTS,
                                                          physicsClientId=world.client))
            assert abs(a + b - width) < 1e-3 and abs(a - b) < 1e-3
        assert len(ARM_JOINTS) == 7
