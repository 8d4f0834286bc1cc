"""Injected faults (``oacplan run --perturb``): push the arm, move or knock over an object.

A fault acts once, at a time into a step:

``push``   an external force on the hand for 0.15 s mid-movement (the DMP's phase
           stopping waits for the arm, the controller brings it back);
``move``   an object teleported by ``offset`` (m) on the table (a cup moved by a person);
``knock``  an object tipped over on its side.

With ``random`` (``--perturb [push|move|knock]``) one fault of that kind is drawn per run
from the seed: the step (any of the first plan's, uniformly), the time into it, and the
push's direction or the move's; a move or knock acts on a container the hand does not
hold then, drawn when it acts.  Explicit faults (tests) are :class:`Fault` s.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from oacplan.execution.parameters import FaultParameters
from oacplan.world.facts import holding
from oacplan.world.frames import from_axis_angle
from oacplan.world.perception import Perception

KINDS = ("push", "move", "knock")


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

    def __init__(self, world, seed: int, faults=(), random: str | None = None, log=None,
                 reach: tuple[float, float] | None = None,
                 parameters: FaultParameters = FaultParameters()):
        self.world = world
        self.log = log
        self.parameters = parameters
        # where a moved object may be set down: the library's arm reach, if it gives one
        self.reach = (0.0, float("inf")) if reach is None else reach
        self.faults = list(faults)
        self.rng = np.random.default_rng([seed, 7])
        if random is not None and random not in KINDS:
            raise ValueError(f"random: expected one of {', '.join(KINDS)}, got {random!r}")
        self.random = random            # a fault of this kind is drawn with the first plan
        self.done: set[int] = set()
        self.pushing: tuple[float, np.ndarray] | None = None

    def draw(self, steps: int) -> None:
        """Draw the random fault for a plan of ``steps`` steps (once, for the first plan):
        the step it hits, uniformly, the time into it and the direction."""
        if self.random is None:
            return
        direction = self.rng.normal(size=3)
        direction[2] = 0.0
        direction /= np.linalg.norm(direction)
        step, at = int(self.rng.integers(0, max(1, steps))), float(self.rng.uniform(0.3, 0.8))
        self.faults.append(Fault(self.random, step, at, direction=tuple(direction),
                                 offset=tuple(self.parameters.move_distance * direction[:2])))
        self.random = None

    def tick(self, step: int, elapsed: float) -> None:
        """Called after each physics step with the step running and its elapsed time."""
        world = self.world
        if self.pushing is not None:
            until, force = self.pushing
            if world.time < until:
                world.push_hand(force.tolist())
            else:
                self.pushing = None
        for k, fault in enumerate(self.faults):
            if k in self.done or step < fault.step or (step == fault.step
                                                       and elapsed < fault.at):
                continue
            if self.apply(fault):
                self.done.add(k)

    def _clear_of_hand(self, name: str) -> bool:
        """Not held, and the arm at least ``hand_clearance`` away (a person does not take
        a cup from between opening fingers)."""
        world = self.world
        return not holding(world, name) and \
            not world.arm_within(name, self.parameters.hand_clearance)

    def _free_offset(self, name: str, offset: np.ndarray) -> np.ndarray | None:
        """The drawn offset, or it turned by 45 degree steps, that sets ``name`` down on
        free table: clear of every other object by 1 cm, within the arm's reach."""
        world, seen = self.world, Perception(self.world)
        body = world.bodies[name]
        here = seen.true_pose(name).position[:2]
        others = [(seen.true_pose(n).position[:2], b.radius) for n, b in world.bodies.items()
                  if n != name]
        low, high = self.reach
        for k in range(8):
            c, s = np.cos(k * np.pi / 4.0), np.sin(k * np.pi / 4.0)
            turned = np.array([c * offset[0] - s * offset[1], s * offset[0] + c * offset[1]])
            there = here + turned
            if low <= float(np.hypot(*there)) <= high and all(
                    np.linalg.norm(there - p) >= body.radius + r + 0.01 for p, r in others):
                return turned
        return None

    def apply(self, fault: Fault) -> bool:
        """Act out ``fault``; False when it must wait (every container is held)."""
        world = self.world
        if fault.kind in ("move", "knock") and fault.target is None:
            free = sorted(n for n, b in world.bodies.items()
                          if b.shape == "container" and self._clear_of_hand(n))
            if not free:
                return False
            drawn = free[int(self.rng.integers(0, len(free)))]
            fault = replace(fault, target=drawn)
            if fault.kind == "move":
                offset = self._free_offset(drawn, np.asarray(fault.offset))
                if offset is None:
                    return False
                fault = replace(fault, offset=tuple(offset))
        if self.log is not None:
            self.log.write("perturb", fault=fault.kind, step=fault.step, target=fault.target,
                           offset=list(fault.offset), direction=list(fault.direction))
        if fault.kind == "push":
            self.pushing = (world.time + self.parameters.push_time,
                            self.parameters.push_force * np.asarray(fault.direction, dtype=float))
            return True
        target = fault.target
        if target is None:          # a move or knock without one has drawn it above
            raise ValueError(f"fault.kind: expected push, move or knock, got {fault.kind!r}")
        body = world.bodies[target]
        pose = Perception(world).true_pose(target)
        if fault.kind == "move":
            position = pose.position + [fault.offset[0], fault.offset[1], body.com_height]
            orientation = pose.orientation
        elif fault.kind == "knock":
            position = pose.position + [0.0, 0.0, body.radius + 0.002]
            orientation = from_axis_angle([1.0, 0.0, 0.0], np.pi / 2.0)
        else:
            raise ValueError(f"fault.kind: expected push, move or knock, got {fault.kind!r}")
        # the water inside goes with its container (the particles are bodies of their own)
        world.move_object(target, position, orientation, water=True)
        return True
