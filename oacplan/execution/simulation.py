"""The ``simulation`` section of a task file: settings of the execution and scripted motion.

Format (every key optional)::

    simulation:
      fill_share: 0.25     # share of all the water a container needs to count as filled
      motions:             # objects that move by themselves after the movement starts
        - object: green_coaster   # an object of the task
          after: 1.0              # s after the onset of the first movement
          move: [0.0, 0.05]       # displacement (dx, dy) on the table (m)
          duration: 1.5           # s, along a minimum-jerk profile

A scripted motion is kinematic -- the object is carried along its path each tick,
whatever the physics would do -- so a goal or obstacle moves exactly as written and
the run stays deterministic (Pastor Fig. 13: the goal moves after the movement started).
The loader passes this section through unchecked; it is checked here, with the file,
line and column of every problem.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from oacplan.oac.keys.task import MOTION, SIMULATION
from oacplan.oac.source import read_yaml
from oacplan.world.scripted import min_jerk

KEYS = SIMULATION.names
DEFAULT_FILL_SHARE: float = SIMULATION.default("fill_share")


@dataclass(frozen=True)
class Motion:
    """One scripted object motion."""

    object: str
    after: float
    move: tuple[float, float]
    duration: float


@dataclass(frozen=True)
class Simulation:
    """The checked ``simulation`` section."""

    fill_share: float = DEFAULT_FILL_SHARE
    motions: tuple[Motion, ...] = field(default_factory=tuple)


def read_simulation(task) -> Simulation:
    """Check and read ``task``'s ``simulation`` section (:class:`InputError` if bad)."""
    if not task.simulation:
        return Simulation()
    root = read_yaml(task.file, None, "task file").mapping()
    node = root["simulation"]
    entries = node.mapping(KEYS)
    share = DEFAULT_FILL_SHARE
    if "fill_share" in entries:
        share = entries["fill_share"].number(positive=True)
        if share > 1.0:
            raise entries["fill_share"].error(f"expected a share in (0, 1], got {share}")
    motions = []
    if "motions" in entries and not entries["motions"].is_null():
        for item in entries["motions"].sequence():
            fields = item.mapping(MOTION.names, required=MOTION.required)
            name = fields["object"].name("an object name")
            if name not in task.objects:
                raise fields["object"].error(f"'{name}' is not an object of the task "
                                             f"(objects: {', '.join(task.objects)})")
            after = fields["after"].number(minimum=0.0) if "after" in fields \
                else MOTION.default("after")
            move = fields["move"].numbers((2,), "displacements [dx, dy] (m)")
            duration = fields["duration"].number(positive=True)
            motions.append(Motion(name, after, (move[0], move[1]), duration))
    return Simulation(share, tuple(motions))


class ScriptedMotions:
    """Plays the scripted motions in a world, tick by tick, from the movement onset."""

    def __init__(self, world, motions: tuple[Motion, ...]):
        self.world = world
        self.motions = motions
        self.onset: float | None = None
        self.origins: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def start(self) -> None:
        """The movement starts now (idempotent: the first call counts)."""
        if self.onset is None:
            self.onset = self.world.time

    def tick(self) -> None:
        if self.onset is None:
            return
        t = self.world.time - self.onset
        for motion in self.motions:
            if not motion.after <= t <= motion.after + motion.duration + self.world.dt:
                continue
            body = self.world.bodies[motion.object]
            if motion.object not in self.origins:
                pose = self.world.pose(motion.object)
                self.origins[motion.object] = (pose.position, pose.orientation)
            origin, orientation = self.origins[motion.object]
            s, ds = min_jerk((t - motion.after) / motion.duration)
            move = np.array([*motion.move, 0.0])
            position = origin + s * move + [0.0, 0.0, body.com_height]
            velocity = (ds / motion.duration) * move
            self.world.move_object(motion.object, position, orientation, velocity.tolist())
