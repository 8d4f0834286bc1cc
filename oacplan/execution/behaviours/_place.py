"""``place`` and ``release``: set the carried object down upright, open the fingers."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from oacplan.execution.approaches import Approach
from oacplan.execution.behaviours._base import Behaviour
from oacplan.execution.held import HeldPose


class Release(Behaviour):
    """Open the fingers (``gripper: open``)."""

    name = "release"
    changes_gripper = True

    @classmethod
    def check(cls, movement) -> str | None:
        gripper = movement.goal.get("gripper")
        if gripper is None or not (gripper.kind == "keyword" and gripper.value == "open"):
            return "a release opens the fingers: expected gripper: open"
        return None


class Place(Behaviour):
    """Set the carried object down at a place (``position: pose(?place).top``)."""

    name = "place"
    # its hand ends on the side of the object it was taught from: turned, the grasp that
    # took the object (in its chain) turns with it, or the carry would turn the wrist
    turns_its_grasp = True
    goal_alone = True

    @classmethod
    def check(cls, movement) -> str | None:
        position = movement.goal["position"]
        if position.kind != "pose" or position.attribute != "top":
            return "a place sets the held object on a place: expected position: pose(?to).top"
        return super().check(movement)

    def approaches(self) -> tuple[Approach, ...]:
        # as taught without the coupling, if it would steer the object off its place; or
        # set down from another side
        return (Approach(coupled=False),) + self._turned()

    def begin(self, executor, bound, start) -> None:
        super().begin(executor, bound, start)
        if bound.carried is not None:
            set_down_upright(executor.world, bound)

    def goal_quaternion(self, bound):
        # moved at the switch by set_down_upright
        return bound.goal.quaternion if bound.carried is not None else None

    def end_arrival(self, bound, state) -> float | None:
        # where it sets the object down: the coupling may have steered it off there;
        # against its place's centre if it is set down aside
        return float(np.linalg.norm(state.position - bound.goal.position
                                    + bound.approach.aside))

    @property
    def arrival_tolerance(self) -> float:
        return self.parameters.chain.place_tolerance


def set_down_upright(world, bound) -> None:
    """Move a place's goal so that the carried object, as it sits in the hand now, ends
    upright where the taught place sets it (:class:`~oacplan.execution.held.HeldPose`,
    at full weight: the goal moves before the movement does)."""
    position, quaternion = HeldPose(world, bound.carried, bound.demo.orientation[-1]).hand(
        bound.goal.position, bound.goal.quaternion)
    bound.offset = bound.offset + (position - bound.goal.position)
    bound.goal = replace(bound.goal, position=position, quaternion=quaternion)
