"""``pour``: hold the pourer at full tilt until its share of water has left it."""

from __future__ import annotations

import numpy as np

from oacplan.execution.approaches import Approach
from oacplan.execution.arrival import goal_offset_at
from oacplan.execution.behaviours._base import Behaviour
from oacplan.execution.parameters import ExecutionParameters
from oacplan.execution.pouring import PourFeedback, full_tilt_time


class Pour(Behaviour):
    """Pour from the carried pourer into a receptacle (``position: pose(?cup).pour_point``)."""

    name = "pour"
    comes_to_rest = True        # upright at its end: its water settles, the next tilt starts level

    def __init__(self, parameters: ExecutionParameters):
        super().__init__(parameters)
        self.feedback: PourFeedback | None = None

    @classmethod
    def check(cls, movement) -> str | None:
        position = movement.goal["position"]
        if position.kind != "pose" or position.attribute != "pour_point":
            return "a pour holds the pourer over its receptacle: expected position: " \
                   "pose(?cup).pour_point"
        return super().check(movement)

    def approaches(self) -> tuple[Approach, ...]:
        # over the cup from another side, tilted about the hand's z
        return self._turned()

    def may_touch(self, args, values: dict[str, str], movement) -> set[str]:
        # Its receptacle is an obstacle: chained from the previous pour (5 cm below the
        # taught start), eq. 6's start term dips and bends the carry into the cup.
        return set(args) - {values[movement.goal["position"].variable]}

    def goal_offset(self, dmp, demo, start_position, point) -> np.ndarray | None:
        # at the taught full tilt the pourer is where the taught one was, over the cup
        return goal_offset_at(dmp, full_tilt_time(demo.t, demo.orientation),
                              start_position, point)

    def begin(self, executor, bound, start) -> None:
        super().begin(executor, bound, start)
        if bound.carried is not None:
            receptacle = executor.binder.argument(bound, bound.movement.goal["position"].variable)
            self.feedback = PourFeedback(executor.world, bound.carried, receptacle, bound.demo,
                                         bound.dmp.linear.alpha_x, executor.monitor.share,
                                         self.parameters.pour)

    def holds(self, phase: float, dt: float) -> bool:
        return self.feedback is not None and self.feedback.holds(phase, dt)

    def hand_shift(self):
        return self.feedback.shift if self.feedback is not None else 0.0

    def command(self, position, quaternion) -> tuple[np.ndarray, np.ndarray]:
        if self.feedback is None:
            return position, quaternion
        return self.feedback.command(position, quaternion)

    def summary(self) -> dict:
        return {"pour": self.feedback.summary()} if self.feedback is not None else {}
