"""The demonstrations' teacher: a seeded, human-like operator recorded in the simulator.

Pastor et al. record a human on the Sarcos master arm at 480 Hz.  Here a scripted teacher
moves the simulated Panda through minimum-jerk segments between via poses
(:mod:`oacplan.world.scripted`), with the natural variation of a person -- every via
point jittered by ``N(0, (5 mm)^2)`` per axis, every segment's duration scaled by
``U(0.9, 1.1)`` -- and the TCP pose and finger opening are recorded from the simulator
at 480 Hz.  Each demonstration is checked physically at its end (the grasped object is
held, the placed one stands at its place, the cup is filled...), so a demonstration that
did not do its job is never written.

Run ``python -m oacplan.world.teacher library/demos --seed 0`` to (re)write every
demonstration of the shipped library; the same seed writes the same files.

CSV columns: ``t, x, y, z, qw, qx, qy, qz, gripper`` (s, m, unit quaternion, m).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from oacplan.errors import InputError
from oacplan.oac.demonstration import COLUMNS, read_demonstration
from oacplan.world.bullet import pybullet
from oacplan.world.facts import filled, hand_empty, holding
from oacplan.world.grasp import (
    approach_direction,
    from_above,
    grasp_point,
    orientation_from_approach,
)
from oacplan.world.handling import PLACE_GAP, POUR_HEIGHT, POUR_SHORT
from oacplan.world.objects import ObjectSpec
from oacplan.world.particles import count_inside
from oacplan.world.perception import Perception
from oacplan.world.scene import World
from oacplan.world.scripted import Script, Waypoint, grasp, grasp_waypoints, pour_waypoints, run

RATE = 480                      # Hz, as the Sarcos recordings
HEADER = ",".join(COLUMNS)     # the format of oacplan.oac.demonstration
JITTER = 0.005                  # m, via point variation
TEMPO = (0.9, 1.1)              # segment duration scale
# Where the teacher works: the bottle's home, the cup spots of the demonstrations, and
# the approach directions that keep the forearm clear of the other objects.  The cup is
# approached 8.5 degrees downwards: approached level at half its height, the wrist
# (links 5 and 6) rests on the table while sliding in -- measured: 0 mm of clearance, the
# arm pinned and thrown about when the lift frees it (up to 143 mm off the script at
# (0.58, 0.0)); tilted, 17.8 mm of clearance and 0.1-0.3 mm tracking.
CUP_APPROACH = np.array([0.0, -1.0, -0.15]) / np.hypot(1.0, 0.15)
BOTTLE_APPROACH = np.array([1.0, -1.0, 0.0]) / np.sqrt(2.0)
# The bottle is also taken from the right, the diagonal's mirror image: a cup standing
# on the diagonal's way in, to the bottle's near left, is then behind the hand.  Taught,
# not turned: a turned movement started from the start posture comes in askew and runs
# the open fingers into the bottle (oacplan.execution.approaches).
BOTTLE_FROM_RIGHT = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
# A cup is also taken straight down from above (oacplan.world.grasp.FROM_ABOVE_DEPTH:
# the pads on its upper wall, the palm over the rim), the fingers closing along world y:
# the hand and wrist stay above what stands beside it (balls, boxes, other cups).
FROM_ABOVE = np.array([0.0, 0.0, -1.0])
BOTTLE_HOME = (0.55, -0.30)
# The pour is a partial one (three cups from one bottle): the bottle is tilted just past
# level, 94 degrees, so its water rolls out along the wall as a stream, not in one
# gush, and the hand tilts it back after the hold; its grasp point then stops
# POUR_SHORT before the cup's axis, POUR_HEIGHT above the table, where the stream from
# the lip lands.  The hold is what pours: measured with 30 particles, 2 in the cup after
# 0.3 s, 8 after 0.6 s, 21 after 1.0 s.  The demonstration holds briefly; the executor
# holds the bottle tilted at the end of that hold for as long as its share takes
# (oacplan.execution.pouring) -- a longer taught hold would pour before the executor
# can stop it (measured: 22 of 40 with 0.6 s).
POUR_TILT = np.radians(94.0)
POUR_DURATIONS = (1.5, 1.5, 0.3)    # s: carry over the cup, tilt, hold tilted
POUR_BACK = 1.0                     # s: tilt back upright
# s upright over the cup before tilting: a pour generalized to another start reaches the
# cup by then (its carry bends away from the taught one's; measured 4.7 cm off without)
POUR_WAIT = 1.0


@dataclass(frozen=True)
class Demo:
    """One recorded demonstration: samples at :data:`RATE`, and its query point."""

    name: str
    t: np.ndarray
    position: np.ndarray       # (T, 3)
    orientation: np.ndarray    # (T, 4) w, x, y, z, sign-continuous
    gripper: np.ndarray        # (T,)
    query: tuple[float, ...] = ()


def write_csv(path, demo: Demo) -> None:
    """Write ``demo`` as CSV with :data:`HEADER`."""
    data = np.column_stack([demo.t, demo.position, demo.orientation, demo.gripper])
    np.savetxt(path, data, delimiter=",", header=HEADER, comments="", fmt="%.6f")


def read_csv(path) -> Demo:
    """Read a demonstration CSV back as a :class:`Demo` named after the file.

    The one reader of the format is :func:`oacplan.oac.demonstration.read_demonstration`
    (the library layer reads users' files; it never imports the simulator, so the reader
    cannot live here).  This adapter keeps the world's ``ValueError`` naming the file.
    """
    try:
        demo = read_demonstration(path)
    except InputError as error:
        where = f" (line {error.line})" if error.line is not None else ""
        raise ValueError(f"{error.file}: {error.message}{where}") from None
    return Demo(Path(path).stem, demo.t, demo.position, demo.orientation, demo.gripper)


class Teacher:
    """Scripted demonstrations with seeded variation, recorded in a fresh world each.

    Parameters
    ----------
    seed : int
        Seed of the variation; the same seed records the same demonstrations.
    jitter : float
        Standard deviation (m) of the via points' variation.
    tempo : (float, float)
        Range of the segment durations' scale.
    """

    def __init__(self, seed: int = 0, jitter: float = JITTER, tempo=TEMPO):
        self.rng = np.random.default_rng(seed)
        self.jitter = float(jitter)
        self.tempo = tuple(tempo)

    def _vary(self, waypoints: list[Waypoint], keep_last: bool = True) -> list[Waypoint]:
        """Jitter via points and durations; the final pose (the goal) stays exact."""
        varied = []
        for i, w in enumerate(waypoints):
            exact = keep_last and i == len(waypoints) - 1
            offset = np.zeros(3) if exact else self.rng.normal(0.0, self.jitter, 3)
            varied.append(Waypoint(w.position + offset, w.orientation, w.opening,
                                   w.duration * self.rng.uniform(*self.tempo)))
        return varied

    @staticmethod
    def _record(world, waypoints: list[Waypoint], name: str, query=()) -> Demo:
        p, q = world.arm.tcp_pose()
        script = Script(p, q, world.arm.opening(), waypoints)
        samples, touched = [], set()

        def sample(w, _):
            s = w.arm.state()
            samples.append((w.time, *s.position, *s.orientation, s.opening))
            touched.update(c[3] for c in pybullet.getContactPoints(
                bodyA=w.arm.body, bodyB=w.table, physicsClientId=w.client))
        sample(world, None)
        run(world, script, on_tick=sample)
        # a teacher who bumps the table redoes the demonstration
        _check(not touched, f"{name}: arm links {sorted(touched)} touched the table")
        data = np.array(samples)
        data[:, 0] -= data[0, 0]
        quats = data[:, 4:8]
        quats /= np.linalg.norm(quats, axis=1)[:, None]   # unit to float32 only in PyBullet
        for k in range(1, len(quats)):          # q and -q are one rotation: keep continuous
            if quats[k] @ quats[k - 1] < 0.0:
                quats[k] = -quats[k]
        return Demo(name, data[:, 0], data[:, 1:4], quats, data[:, 8], tuple(query))

    @staticmethod
    def _world(specs) -> World:
        return World(specs, dt=1.0 / RATE)

    def grasp(self, kind: str, xy, approach, name: str) -> Demo:
        """Reach for a ``kind`` standing at ``xy``, close on it, lift it clear."""
        with self._world([ObjectSpec("obj", kind, tuple(xy))]) as world:
            g = grasp_point(world.bodies["obj"], Perception(world).pose("obj").position,
                            from_above=from_above(approach))
            p0, q0 = world.arm.tcp_pose()
            path = Script(p0, q0, 0.08, grasp_waypoints(g, q0, approach, 0.08)[:3])
            velocities = [path(t).velocity for t in np.arange(0.0, path.duration, world.dt)]
            orientation = orientation_from_approach(approach_direction(velocities))
            waypoints = grasp_waypoints(g, orientation, approach, 0.08)
            # the goal of a grasp is the grasp point: vary the way there, not the point
            varied = self._vary(waypoints[:2], keep_last=False) + waypoints[2:]
            demo = self._record(world, varied, name, query=tuple(xy))
            _check(holding(world, "obj"), f"{name}: the {kind} is not held")
            return demo

    def place(self, kind: str, start, goal, approach, name: str) -> Demo:
        """Carry a held ``kind`` from ``start`` to ``goal`` and set it down (still held)."""
        with self._world([ObjectSpec("obj", kind, tuple(start))]) as world:
            orientation = grasp(world, "obj", approach)
            body = world.bodies["obj"]
            down = grasp_point(body, [goal[0], goal[1], 0.0],
                               from_above=from_above(approach)) + [0.0, 0.0, PLACE_GAP]
            waypoints = self._vary([Waypoint(down + [0.0, 0.0, 0.12], orientation, 0.0, 1.5),
                                    Waypoint(down, orientation, 0.0, 1.0)])
            demo = self._record(world, waypoints, name, query=tuple(goal))
            world.settle(0.2)
            _check(holding(world, "obj") and _standing_at(world, "obj", goal),
                   f"{name}: the {kind} does not stand at {tuple(goal)}")
            return demo

    def release(self, name: str) -> Demo:
        """Open the hand around a standing cup and back away up and out."""
        xy = (0.5, 0.0)
        with self._world([ObjectSpec("obj", "cup", xy)]) as world:
            orientation = grasp(world, "obj", CUP_APPROACH, lift=0.003)
            p, _ = world.arm.tcp_pose()
            out = p - 0.10 * CUP_APPROACH + [0.0, 0.0, 0.06]
            opening, back = self._vary([Waypoint(p, orientation, 0.08, 0.4),
                                        Waypoint(out, orientation, 0.08, 0.8)])
            # the hand holds still while the fingers open: a jittered via point here
            # drifts the palm into the cup it lets go (it tips once held lower)
            waypoints = [Waypoint(p, orientation, 0.08, opening.duration), back]
            demo = self._record(world, waypoints, name)
            _check(hand_empty(world) and _standing_at(world, "obj", xy),
                   f"{name}: the cup was not let go standing")
            return demo

    def pour(self, name: str, bottle=BOTTLE_HOME, cup=(0.50, 0.0)) -> Demo:
        """From the bottle lifted at home: to the cup, tilt until it runs, tilt back."""
        specs = [ObjectSpec("bottle", "bottle", tuple(bottle), particles=30),
                 ObjectSpec("cup", "cup", tuple(cup))]
        with self._world(specs) as world:
            orientation = grasp(world, "bottle", BOTTLE_APPROACH)
            carry, tilt, hold = pour_waypoints(orientation, [cup[0], cup[1], 0.0],
                                               short=POUR_SHORT, height=POUR_HEIGHT,
                                               tilt=POUR_TILT, durations=POUR_DURATIONS)
            wait = Waypoint(carry.position, carry.orientation, 0.0, POUR_WAIT)
            back = Waypoint(carry.position, carry.orientation, 0.0, POUR_BACK)
            waypoints = self._vary([carry], keep_last=False) + [wait, tilt, hold, back]
            demo = self._record(world, waypoints, name, query=tuple(cup))
            world.settle(0.3)
            # partial: a twentieth in the cup, at least half left in the bottle (still
            # rolling back to its bottom, so counted whatever their speed)
            water = world.particles
            in_bottle = count_inside(world.client, world.bodies["bottle"], water, None)
            _check(filled(world, "cup", 0.05) and in_bottle >= 0.5 * len(water),
                   f"{name}: not a partial pour into the cup")
            return demo

    def retreat(self, name: str, bottle=BOTTLE_HOME, cup=(0.50, 0.0)) -> Demo:
        """From the pouring posture beside the cup: back home, set the bottle down."""
        with self._world([ObjectSpec("bottle", "bottle", tuple(bottle))]) as world:
            orientation = grasp(world, "bottle", BOTTLE_APPROACH)
            carry, _, _ = pour_waypoints(orientation, [cup[0], cup[1], 0.0],
                                         short=POUR_SHORT, height=POUR_HEIGHT,
                                         tilt=POUR_TILT)
            p, q = world.arm.tcp_pose()
            run(world, Script(p, q, 0.0, [carry]))
            down = grasp_point(world.bodies["bottle"], [bottle[0], bottle[1], 0.0]) + \
                [0, 0, PLACE_GAP]
            waypoints = self._vary([Waypoint(down + [0.0, 0.0, 0.12], orientation, 0.0, 1.5),
                                    Waypoint(down, orientation, 0.0, 1.0)])
            demo = self._record(world, waypoints, name)
            world.settle(0.2)
            _check(_standing_at(world, "bottle", bottle), f"{name}: the bottle is not home")
            return demo


def _standing_at(world, name: str, xy, radius: float = 0.02) -> bool:
    pose = Perception(world).true_pose(name)
    return bool(np.linalg.norm(pose.position[:2] - np.asarray(xy)) <= radius
                and pose.position[2] < 0.01)


def _check(ok: bool, message: str) -> None:
    if not ok:
        raise RuntimeError(f"teacher: {message}")


# The examples of the generalized cup grasp and place (Ude section 3: examples with their
# query points): a cup standing at each point for the grasp; the cup lifted at
# (0.50, 0.00) as by grasp and set down at each point for the place.  LWR blends the
# examples sample by sample in phase, so their timing matters ("appropriate only if
# example trajectories smoothly transition as a function of query points"); the natural
# +-10 % tempo of every segment is kept.  The points cover the arm's side-grasp
# workspace, so that every scene spot (randomized within half its radius) lies among
# them and the regression interpolates: rows 12-15 cm apart.  The outer row at x = 0.67
# stops at y = 0: further left the elbow (panda_link4) touches the table in the
# teacher's grasp (measured at (0.67, 0.12), (0.64, 0.21), (0.61, 0.27), about
# x + y / 2 > 0.727 m), so that corner holds one example, at (0.65, 0.15) beyond spot_d.
GRID = ([(x, y) for x in (0.33, 0.45, 0.57) for y in (-0.31, -0.155, 0.0, 0.14, 0.27)]
        + [(0.67, -0.24), (0.67, -0.12), (0.67, 0.0), (0.65, 0.15)])
# The examples of the generalized bottle grasp and place: where a bottle stands to be
# poured from -- its home, and any spot within pour reach of the cups (serve_far moves
# it) -- 11-15 cm apart over x 0.42-0.66, y -0.30-0.15, home one of them.  Every one is
# taught with the bottle's diagonal approach; the corner (0.66, 0.15) lies beyond the
# elbow's table limit.
BOTTLE_GRID = [(x, y) for x in (0.42, 0.55, 0.66) for y in (-0.30, -0.15, 0.0, 0.15)
               if x + y / 2.0 < 0.727]
# The outer examples, taught after the grids above (their own random stream, so those
# stay as they were): where the task generator's free positions reach beyond the grids
# -- the bottle anywhere the cups may stand (generalized beyond its grid, the bottle
# grasp brought the hand down into the bottle at spot_d and on the coasters), the cup
# 42 cm to the right and 40 cm to the left at the near row (further out to the left the
# teacher's grasp does not hold the cup: (0.45, 0.40)).
BOTTLE_OUTER = [(0.33, -0.30), (0.33, -0.15), (0.33, 0.0), (0.33, 0.15), (0.33, 0.27),
                (0.42, 0.27), (0.55, 0.27), (0.62, 0.20), (0.70, -0.24), (0.70, -0.12),
                (0.70, 0.0), (0.42, -0.42), (0.55, -0.42)]
CUP_OUTER = [(0.33, 0.40), (0.33, -0.42), (0.45, -0.42), (0.57, -0.42)]
# The single demonstrations of the grids' movements and their query points (Pastor's
# one-demonstration baseline of the generalization trials, oacplan.world.trials): the
# cup's grasp at its home and place from there to (0.50, 0.15); the bottle's grasp at
# its home and place from there to (0.45, -0.25).
SINGLE = {"grasp_cup": (0.50, 0.0), "place_cup": (0.50, 0.15),
          "grasp_bottle": BOTTLE_HOME, "place_bottle": (0.45, -0.25)}
APPROACH = {"cup": CUP_APPROACH, "bottle": BOTTLE_APPROACH}
GRIDS = {"grasp_cup": GRID, "place_cup": GRID,
         "grasp_bottle": BOTTLE_GRID, "place_bottle": BOTTLE_GRID}


def read_grid(directory, name: str = "grasp_cup") -> list[Demo]:
    """The ``NAME_K`` demonstrations of ``directory`` (``name`` a key of :data:`GRIDS`)
    with their query points."""
    grid = GRIDS[name]
    demos = [read_csv(Path(directory) / f"{name}_{i}.csv") for i in range(len(grid))]
    return [Demo(d.name, d.t, d.position, d.orientation, d.gripper, tuple(q))
            for d, q in zip(demos, grid, strict=True)]


def record_library(directory, seed: int = 0) -> list[Demo]:
    """Record and write every demonstration of the shipped library into ``directory``."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    teacher = Teacher(seed)
    home = SINGLE["grasp_cup"]
    demos = [teacher.grasp("cup", home, CUP_APPROACH, "grasp_cup"),
             teacher.grasp("bottle", BOTTLE_HOME, BOTTLE_APPROACH, "grasp_bottle"),
             teacher.place("cup", home, SINGLE["place_cup"], CUP_APPROACH, "place_cup"),
             teacher.place("bottle", BOTTLE_HOME, SINGLE["place_bottle"], BOTTLE_APPROACH,
                           "place_bottle"),
             teacher.release("release"),
             teacher.pour("pour"),
             teacher.retreat("retreat")]
    grids = Teacher(seed + 1)      # its own stream: the single demonstrations stay put
    demos += [grids.grasp("cup", xy, CUP_APPROACH, f"grasp_cup_{i}")
              for i, xy in enumerate(GRID)]
    demos += [grids.place("cup", home, xy, CUP_APPROACH, f"place_cup_{i}")
              for i, xy in enumerate(GRID)]
    bottles = Teacher(seed + 2)
    demos += [bottles.grasp("bottle", xy, BOTTLE_APPROACH, f"grasp_bottle_{i}")
              for i, xy in enumerate(BOTTLE_GRID)]
    demos += [bottles.place("bottle", BOTTLE_HOME, xy, BOTTLE_APPROACH, f"place_bottle_{i}")
              for i, xy in enumerate(BOTTLE_GRID)]
    demos += outer_demonstrations(seed)
    demos += from_above_demonstrations(seed)
    demos += from_right_demonstrations(seed)
    for demo in demos:
        write_csv(directory / f"{demo.name}.csv", demo)
    return demos


def outer_demonstrations(seed: int = 0) -> list[Demo]:
    """The outer examples (:data:`CUP_OUTER`, :data:`BOTTLE_OUTER`), numbered on from the
    grids' own."""
    outer = Teacher(seed + 3)
    home = SINGLE["grasp_cup"]
    demos = []
    for kind, grid, points in (("cup", GRID, CUP_OUTER), ("bottle", BOTTLE_GRID, BOTTLE_OUTER)):
        start = home if kind == "cup" else BOTTLE_HOME
        for i, xy in enumerate(points, len(grid)):
            demos.append(outer.grasp(kind, xy, APPROACH[kind], f"grasp_{kind}_{i}"))
            demos.append(outer.place(kind, start, xy, APPROACH[kind], f"place_{kind}_{i}"))
    return demos


def from_above_demonstrations(seed: int = 0) -> list[Demo]:
    """The cup grasped from above at every point of :data:`GRID` and :data:`CUP_OUTER`,
    and set down from above there (lifted at home as by that grasp); their own stream."""
    above = Teacher(seed + 4)
    home = SINGLE["grasp_cup"]
    points = GRID + CUP_OUTER
    return ([above.grasp("cup", xy, FROM_ABOVE, f"grasp_cup_from_above_{i}")
             for i, xy in enumerate(points)]
            + [above.place("cup", home, xy, FROM_ABOVE, f"place_cup_from_above_{i}")
               for i, xy in enumerate(points)])


def from_right_demonstrations(seed: int = 0) -> list[Demo]:
    """The bottle grasped from the right (:data:`BOTTLE_FROM_RIGHT`) at every point of
    :data:`BOTTLE_GRID` and :data:`BOTTLE_OUTER`, and set down there so (lifted at its
    home as by that grasp); their own stream."""
    right = Teacher(seed + 5)
    points = BOTTLE_GRID + BOTTLE_OUTER
    return ([right.grasp("bottle", xy, BOTTLE_FROM_RIGHT, f"grasp_bottle_from_right_{i}")
             for i, xy in enumerate(points)]
            + [right.place("bottle", BOTTLE_HOME, xy, BOTTLE_FROM_RIGHT,
                           f"place_bottle_from_right_{i}") for i, xy in enumerate(points)])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m oacplan.world.teacher",
                                     description="Record the library's demonstrations.")
    parser.add_argument("directory", help="where the CSV files go (library/demos)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    for demo in record_library(args.directory, args.seed):
        query = f"  query {list(demo.query)}" if demo.query else ""
        print(f"{demo.name}.csv  {len(demo.t)} samples  {demo.t[-1]:.2f} s{query}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
