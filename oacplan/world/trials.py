"""Physical trials of learned movements: follow a rollout with the controller, judge it.

The two ways a primitive generalizes a grasp to a new object position (issue 5):

- Pastor (section II): one demonstration; the DMP's goal moves with the object
  (``goal = demonstrated goal + object displacement``), start = the robot's state.
- Ude (section 3): the demonstrations at a grid of object positions with their query
  points; locally weighted regression at the perceived position gives the DMP.

The hand orientation is Pastor IV-B's in both: propagate the position DMP, average its
velocity over the end of the reach -- the samples before the fingers start to close,
since the grasp primitive lifts the object afterwards -- and point the hand along it.

A demonstrated gripper channel is the measured finger opening, which ends at the
object's width; commanded as is, the fingers would touch without force.  So a target
narrower than the open hand is commanded :data:`PRELOAD` narrower still and the finger
position controller presses with its force limit.
"""

from __future__ import annotations

import numpy as np

from oacplan.dmp import CartesianDMP
from oacplan.dmp._library import ExampleLibrary
from oacplan.world.facts import holding
from oacplan.world.frames import multiply, to_matrix
from oacplan.world.grasp import approach_direction, orientation_from_approach
from oacplan.world.perception import Perception
from oacplan.world.teacher import Demo

PRELOAD = 0.015       # m narrower than a closing target, so the fingers press
CLOSING = 0.002       # m below the initial opening at which the fingers count as closing


def grip_command(opening: float, open_width: float) -> float:
    """The finger command for a target ``opening`` (see the module docstring)."""
    return opening - PRELOAD if opening < open_width - CLOSING else opening


def reach_end(gripper: np.ndarray) -> int:
    """Index of the first sample at which the fingers start to close."""
    closing = np.nonzero(gripper < gripper[0] - CLOSING)[0]
    return int(closing[0]) if len(closing) else len(gripper)


def follow(world, position, velocity, quaternion, angular_velocity, gripper,
           hold: float = 1.0) -> None:
    """Track sampled desired TCP states (one per physics step), then hold the last."""
    open_width = float(gripper[0])
    for k in range(len(position)):
        world.controller.tick(position[k], quaternion[k], grip_command(gripper[k], open_width),
                              velocity[k], angular_velocity[k])
        world.step()
    for _ in range(int(round(hold / world.dt))):
        world.controller.tick(position[-1], quaternion[-1],
                              grip_command(gripper[-1], open_width))
        world.step()


def _with_approach(quaternion, angular_velocity, velocity, gripper):
    """Turn an orientation rollout rigidly so the reach ends pointing along its approach.

    ``quaternion`` (T, 4) and ``angular_velocity`` (T, 3) are the rollout, ``velocity``
    and ``gripper`` the position DMP's; a world-frame turn ``R`` maps ``q`` to ``R q``
    and ``omega`` to ``R omega``.
    """
    end = reach_end(gripper)
    goal = orientation_from_approach(approach_direction(velocity[:end], window=max(1, end // 10)))
    # the demonstrated orientation path, turned rigidly so its end is the new goal
    # (a no-op when the approach did not change)
    turn = multiply(goal, np.array([1.0, -1.0, -1.0, -1.0]) * quaternion[end - 1])
    q = np.array([multiply(turn, r) for r in quaternion])
    omega = angular_velocity @ to_matrix(turn).T
    return q, omega


def pastor_grasp(demo: Demo, shift, dt: float):
    """Desired samples of the single-demonstration grasp with its goal shifted by ``shift``."""
    dmp = CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None])
    goal = demo.position[-1] + np.array([shift[0], shift[1], 0.0])
    r = dmp.rollout(dt=dt, start_position=demo.position[0], goal_position=goal)
    q, omega = _with_approach(r.quaternion, r.angular_velocity, r.velocity, r.gripper[:, 0])
    return r.position, r.velocity, q, omega, r.gripper[:, 0]


def ude_library(demos: list[Demo]) -> ExampleLibrary:
    """An example library of position + gripper over the demonstrations' query points."""
    library = ExampleLibrary(n_basis=50)
    for demo in demos:
        library.add(demo.query, demo.t, np.column_stack([demo.position, demo.gripper]))
    return library


def ude_grasp(library: ExampleLibrary, orientation_demo: Demo, query, dt: float):
    """Desired samples of the LWR grasp at ``query``; orientation from ``orientation_demo``."""
    dmp = library.generalize(query)
    r = dmp.rollout(dt=dt)
    position, velocity, gripper = r.y[:, :3], r.yd[:, :3], r.y[:, 3]
    cartesian = CartesianDMP.learn(orientation_demo.t, orientation_demo.position,
                                   orientation_demo.orientation)
    o = cartesian.rollout(dt=dt, tau=dmp.tau, duration=r.t[-1])
    n = min(len(o.t), len(position))
    q, omega = _with_approach(o.quaternion, o.angular_velocity, velocity[:n], gripper[:n])
    return position[:n], velocity[:n], q[:n], omega[:n], gripper[:n]


def grasp_succeeded(world, name: str, lifted: float = 0.10) -> bool:
    """``name`` is held and lifted at least ``lifted`` m off the table."""
    return holding(world, name) and Perception(world).true_pose(name).position[2] >= lifted
