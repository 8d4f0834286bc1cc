"""Physical trials of learned movements: follow a rollout with the controller, judge it.

The two ways a primitive generalizes a grasp (or a place) to a new object position
(or target spot) (issue 5):

- Pastor (section II): one demonstration; the DMP's goal moves with the object
  (``goal = demonstrated goal + object displacement``), start = the robot's state.
- Ude (section 3): the demonstrations at a grid of object positions with their query
  points; locally weighted regression at the perceived position gives the DMP.

:func:`grasp_trial` and :func:`place_trial` run one generalized movement in a fresh
world and judge it physically (held and lifted; standing upright at the spot, still
held); :func:`grid_trials` runs them over a grid of poses for both kinds
(``benchmarks/generalization_trials.py`` prints the success rates).

The hand orientation is Pastor IV-B's in both: propagate the position DMP, average its
velocity over the end of the reach -- the samples before the fingers start to close,
since the grasp primitive lifts the object afterwards -- and point the hand along it.

The fingers are commanded as movements command them (:func:`oacplan.world.gripper.grip_command`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from oacplan.dmp import CartesianDMP, ExampleLibrary
from oacplan.world.facts import ON_TABLE, holding, upright
from oacplan.world.frames import multiply, to_matrix
from oacplan.world.grasp import approach_direction, grasp_point, orientation_from_approach
from oacplan.world.gripper import MAX_OPENING, grip_command, reach_end
from oacplan.world.objects import ObjectSpec
from oacplan.world.perception import Perception
from oacplan.world.scene import World
from oacplan.world.scripted import grasp
from oacplan.world.teacher import APPROACH, SINGLE, Demo, read_csv, read_grid

PLACE_RADIUS = 0.02   # m: a placed object's bottom centre this near the target (as taught)


def follow(world, position, velocity, quaternion, angular_velocity, gripper, *,
           hold: float = 1.0, open_width: float = MAX_OPENING) -> None:
    """Track sampled desired TCP states (one per physics step), then hold the last.

    ``open_width`` is the open hand's opening: targets narrower are squeezed
    (:func:`grip_command`), also when the movement starts closed (a place).
    """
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


def _ude_samples(library: ExampleLibrary, orientation_demo: Demo, query, dt: float,
                 start_position=None, start_quaternion=None):
    """LWR position + gripper at ``query``; the orientation DMP of ``orientation_demo``
    run with the generalized tau (the examples share their orientation path)."""
    dmp = library.generalize(query)
    start = None if start_position is None else np.concatenate([start_position, dmp.start[3:]])
    r = dmp.rollout(dt=dt, start=start)
    cartesian = CartesianDMP.learn(orientation_demo.t, orientation_demo.position,
                                   orientation_demo.orientation)
    o = cartesian.rollout(dt=dt, tau=dmp.tau, duration=r.t[-1], start_quaternion=start_quaternion)
    n = min(len(o.t), len(r.t))
    return r.y[:n, :3], r.yd[:n, :3], o.quaternion[:n], o.angular_velocity[:n], r.y[:n, 3]


def ude_grasp(library: ExampleLibrary, orientation_demo: Demo, query, dt: float):
    """Desired samples of the LWR grasp at ``query``; orientation from ``orientation_demo``."""
    position, velocity, q, omega, gripper = _ude_samples(library, orientation_demo, query, dt)
    q, omega = _with_approach(q, omega, velocity, gripper)
    return position, velocity, q, omega, gripper


def pastor_place(demo: Demo, shift, start, dt: float):
    """Desired samples of the single-demonstration place from the hand's ``start``
    (position, quaternion) to the demonstrated goal shifted by ``shift``; the
    demonstrated final orientation (``orientation: demo``)."""
    dmp = CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None])
    goal = demo.position[-1] + np.array([shift[0], shift[1], 0.0])
    r = dmp.rollout(dt=dt, start_position=start[0], start_quaternion=start[1],
                    goal_position=goal)
    return r.position, r.velocity, r.quaternion, r.angular_velocity, r.gripper[:, 0]


def ude_place(library: ExampleLibrary, orientation_demo: Demo, query, start, dt: float):
    """Desired samples of the LWR place at target ``query`` from the hand's ``start``."""
    return _ude_samples(library, orientation_demo, query, dt, *start)


def grasp_succeeded(world, name: str, lifted: float = 0.10) -> bool:
    """``name`` is held and lifted at least ``lifted`` m off the table."""
    return holding(world, name) and Perception(world).true_pose(name).position[2] >= lifted


def place_succeeded(world, name: str, xy, radius: float = PLACE_RADIUS) -> bool:
    """``name`` is held, stands upright on the table, its bottom within ``radius`` of ``xy``."""
    position = Perception(world).true_pose(name).position
    return bool(holding(world, name) and upright(world, name) and position[2] <= ON_TABLE
                and np.linalg.norm(position[:2] - np.asarray(xy)) <= radius)


# -- trials over a grid of poses ---------------------------------------------------------

@dataclass(frozen=True)
class Outcome:
    """One trial: succeeded or not, and the miss (mm): for a grasp the hand's distance
    from the grasp point when the fingers start to close, for a place the placed
    object's distance from the target spot."""

    kind: str
    xy: tuple[float, float]
    success: bool
    error_mm: float


class Generalizers:
    """The shipped demonstrations of the generalized movements (cup and bottle, grasp
    and place), each read when first used: the single one (Pastor) and the grid with
    its LWR library (Ude)."""

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)
        self._read: dict[str, tuple[Demo, ExampleLibrary]] = {}

    def _of(self, primitive: str) -> tuple[Demo, ExampleLibrary]:
        if primitive not in self._read:
            self._read[primitive] = (read_csv(self.directory / f"{primitive}.csv"),
                                     ude_library(read_grid(self.directory, primitive)))
        return self._read[primitive]

    def samples(self, primitive: str, kind: str, xy, dt: float, start=None):
        (demo, library), (x0, y0) = self._of(primitive), SINGLE[primitive]
        shift = (xy[0] - x0, xy[1] - y0)
        if primitive.startswith("grasp_"):
            return (pastor_grasp(demo, shift, dt) if kind == "pastor"
                    else ude_grasp(library, demo, xy, dt))
        return (pastor_place(demo, shift, start, dt) if kind == "pastor"
                else ude_place(library, demo, xy, start, dt))


def _object(primitive: str) -> str:
    """The object kind a trial's primitive acts on (``grasp_cup``: ``cup``)."""
    return primitive.split("_", 1)[1]


def grasp_trial(generalizers: Generalizers, primitive: str, kind: str, xy) -> Outcome:
    """Grasp the object of ``primitive`` (``grasp_cup``, ``grasp_bottle``) standing at
    ``xy`` with the ``kind`` ("pastor" or "ude") movement."""
    name = _object(primitive)
    with World([ObjectSpec(name, name, tuple(xy))]) as world:
        target = grasp_point(world.bodies[name], Perception(world).true_pose(name).position)
        samples = generalizers.samples(primitive, kind, xy, world.dt)
        end = reach_end(samples[4])
        follow(world, *(s[:end] for s in samples), hold=0.0)
        miss = np.linalg.norm(world.arm.tcp_pose()[0] - target)
        follow(world, *(s[end:] for s in samples))
        return Outcome(kind, tuple(xy), bool(grasp_succeeded(world, name)), miss * 1e3)


def place_trial(generalizers: Generalizers, primitive: str, kind: str, xy) -> Outcome:
    """Lift the object of ``primitive`` (``place_cup``, ``place_bottle``) from where
    its place demonstrations start, set it down at ``xy``."""
    name = _object(primitive)
    with World([ObjectSpec(name, name, SINGLE[f"grasp_{name}"])]) as world:
        grasp(world, name, APPROACH[name])
        start = world.arm.tcp_pose()
        follow(world, *generalizers.samples(primitive, kind, xy, world.dt, start))
        position = Perception(world).true_pose(name).position
        miss = np.linalg.norm(position[:2] - np.asarray(xy))
        return Outcome(kind, tuple(xy), place_succeeded(world, name, xy), miss * 1e3)


def grid_trials(generalizers: Generalizers, primitive: str, grid,
                kinds=("pastor", "ude")) -> dict[str, list[Outcome]]:
    """Every kind's trial of ``primitive`` (a key of
    :data:`oacplan.world.teacher.SINGLE`) at every pose."""
    trial = grasp_trial if primitive.startswith("grasp_") else place_trial
    return {kind: [trial(generalizers, primitive, kind, xy) for xy in grid] for kind in kinds}
