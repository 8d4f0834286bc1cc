"""Injected faults (``oacplan run --perturb``): push the arm, move or knock over an object.

A fault acts once, at a time into a step:

``push``   an external force on the hand for 0.15 s mid-movement (the DMP's phase
           stopping waits for the arm, the controller brings it back);
``move``   an object teleported by ``offset`` (m) on the table (a cup moved by a person);
``knock``  an object tipped over on its side.

With ``random`` (``--perturb``) one push is drawn per run from the seed: the step, the
time into it and the force's direction.  Explicit faults (tests) are :class:`Fault` s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet

from oacplan.world.arm import TCP_LINK
from oacplan.world.frames import from_axis_angle, to_pybullet
from oacplan.world.perception import Perception

PUSH_FORCE = 30.0       # N on the hand
PUSH_TIME = 0.15        # s


@dataclass(frozen=True)
class Fault:
    """One fault: ``kind`` at ``at`` seconds into plan step ``step`` (0-based)."""

    kind: str
    step: int
    at: float
    target: str | None = None
    offset: tuple[float, float] = (0.0, 0.0)
    direction: tuple[float, float, float] = (1.0, 0.0, 0.0)


class Perturber:
    """Applies faults as the executor ticks."""

    def __init__(self, world, seed: int, faults=(), random: bool = False, log=None):
        self.world = world
        self.log = log
        self.faults = list(faults)
        if random:
            rng = np.random.default_rng([seed, 7])
            direction = rng.normal(size=3)
            direction[2] = 0.0
            direction /= np.linalg.norm(direction)
            self.faults.append(Fault("push", int(rng.integers(0, 2)),
                                     float(rng.uniform(0.3, 0.8)),
                                     direction=tuple(direction)))
        self.done: set[int] = set()
        self.pushing: tuple[float, np.ndarray] | None = None

    def tick(self, step: int, elapsed: float) -> None:
        """Called after each physics step with the step running and its elapsed time."""
        world = self.world
        if self.pushing is not None:
            until, force = self.pushing
            if world.time < until:
                pybullet.applyExternalForce(world.arm.body, TCP_LINK, force.tolist(),
                                            world.arm.tcp_pose()[0].tolist(),
                                            pybullet.WORLD_FRAME,
                                            physicsClientId=world.client)
            else:
                self.pushing = None
        for k, fault in enumerate(self.faults):
            if k in self.done or fault.step != step or elapsed < fault.at:
                continue
            self.done.add(k)
            self.apply(fault)

    def apply(self, fault: Fault) -> None:
        world = self.world
        if self.log is not None:
            self.log.write("perturb", fault=fault.kind, step=fault.step, target=fault.target,
                           offset=list(fault.offset), direction=list(fault.direction))
        if fault.kind == "push":
            self.pushing = (world.time + PUSH_TIME,
                            PUSH_FORCE * np.asarray(fault.direction, dtype=float))
            return
        body = world.bodies[fault.target]
        pose = Perception(world).true_pose(fault.target)
        if fault.kind == "move":
            position = pose.position + [fault.offset[0], fault.offset[1], body.com_height]
            orientation = pose.orientation
        elif fault.kind == "knock":
            position = pose.position + [0.0, 0.0, body.radius + 0.002]
            orientation = from_axis_angle([1.0, 0.0, 0.0], np.pi / 2.0)
        else:
            raise ValueError(f"fault.kind: expected push, move or knock, got {fault.kind!r}")
        pybullet.resetBasePositionAndOrientation(body.id, position.tolist(),
                                                 to_pybullet(orientation),
                                                 physicsClientId=world.client)
        pybullet.resetBaseVelocity(body.id, [0, 0, 0], [0, 0, 0], physicsClientId=world.client)
