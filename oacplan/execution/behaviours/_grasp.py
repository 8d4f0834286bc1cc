"""``grasp``: close the fingers on the step's object where they were taught to close."""

from __future__ import annotations

import numpy as np

from oacplan.execution.approaches import Approach
from oacplan.execution.arrival import goal_through
from oacplan.execution.behaviours._base import Behaviour, fingers_closing
from oacplan.execution.parameters import ExecutionParameters
from oacplan.world.frames import angle_between, z_axis
from oacplan.world.gripper import CLOSING, MAX_OPENING, reach_end


class Grasp(Behaviour):
    """Close the fingers on the step's object (``gripper: width(?obj)``)."""

    name = "grasp"
    changes_gripper = True

    @classmethod
    def check(cls, movement) -> str | None:
        gripper = movement.goal.get("gripper")
        if gripper is None or gripper.kind != "width":
            return "a grasp closes the fingers on its object: expected gripper: width(?obj)"
        return None

    def approaches(self) -> tuple[Approach, ...]:
        # as taught without the coupling, if it would steer the hand off the grasp point
        # (an arm link passing 1-2 cm from a neighbour); or from another side: the grasp
        # point does not depend on where the hand comes from
        return (Approach(coupled=False),) + self._turned()

    def goal_anchor(self, demo) -> int:
        # the demonstration goes on after the fingers close (the lift): its goal is the
        # grasp point plus what it did after that instant (Pastor II)
        return max(reach_end(demo.gripper) - 1, 0)

    def carried(self, holding: str | None) -> str | None:
        return None

    def target(self, values: dict[str, str], movement) -> str | None:
        return values[movement.goal["gripper"].variable]

    def goal_offset(self, dmp, demo, start_position, point) -> np.ndarray | None:
        # The goal that has the hand at the grasp point when the fingers start to close
        # (eq. 6's linearity, arrival.py): started elsewhere than taught (turned, or
        # after a release), eq. 6's start term has not faded then (20-30 mm off at 20
        # degrees), and a blend of examples beyond the grid (a bottle at spot_e) does
        # not reach where its nearest example did (27 mm)
        taught = demo.t[self.goal_anchor(demo)] - demo.t[0]
        return goal_through(dmp, dmp.tau * taught / (demo.t[-1] - demo.t[0]),
                            start_position, point)

    @property
    def influence(self) -> float:
        return self.parameters.avoidance.grasp_influence

    @property
    def clearance_margin(self) -> float:
        return self.parameters.feasibility.grasp_margin

    def __init__(self, parameters: ExecutionParameters):
        super().__init__(parameters)
        self.closing_error: tuple[float, float] | None = None

    def acting_point(self, bound, state, goal) -> np.ndarray | None:
        # the grasp point, once the movement starts to close the fingers: the coupling
        # may have steered the hand off it (a cup 14-17 mm beside the way: 28-31 mm)
        return goal() - bound.offset if fingers_closing(bound, state) else None

    def way_back(self, state, point) -> list[np.ndarray]:
        # as the teacher came in: along the hand's approach axis (its z) for the last
        # part, so the open fingers do not sweep sideways through the object: first onto
        # that line, backed off to ``correction_standoff`` if nearer
        axis = z_axis(state.quaternion)
        offset = state.position - point
        depth = max(-float(offset @ axis), self.parameters.chain.correction_standoff)
        aside = offset - (offset @ axis) * axis
        if np.linalg.norm(aside) <= self.arrival_tolerance:
            return []
        return [point - depth * axis]

    def coupling_scale(self, bound, state) -> float:
        # none once the fingers close: the hand is on the grasp point
        return 0.0 if fingers_closing(bound, state) else super().coupling_scale(bound, state)

    def arrival(self, bound, state) -> float | None:
        # the movement's hand when the fingers start to close, against the grasp point
        # (brought back onto it if the coupling steered it off: :meth:`acting_point`)
        if not fingers_closing(bound, state):
            return None
        return float(np.linalg.norm(state.position - (bound.goal.position - bound.offset)))

    def observe(self, executor, bound, state, measured) -> None:
        # where the hand is when the fingers start to close, against the grasp point
        if self.closing_error is None and fingers_closing(bound, state):
            point = executor.binder.goal_position(bound) - bound.offset
            self.closing_error = (float(np.linalg.norm(measured.position - point)),
                                  angle_between(measured.orientation, bound.goal.quaternion))

    def goal_error(self, executor, bound) -> tuple[float, float]:
        return self.closing_error if self.closing_error is not None \
            else super().goal_error(executor, bound)

    @property
    def arrival_tolerance(self) -> float:
        return self.parameters.chain.grasp_tolerance

    def phase_stop_gain(self, bound, state, measured) -> float:
        # The demonstration is the *measured* hand path of the teacher, replayed as the
        # desired path the arm lags it, and the fingers would close that far short of
        # the object: while they close and have not reached it, the phase waits hard.
        closing = (bound.goal.gripper < MAX_OPENING - CLOSING
                   and fingers_closing(bound, state)
                   and measured.opening > bound.goal.gripper + self.parameters.chain.held)
        chain = self.parameters.chain
        return chain.closing_gain if closing else chain.phase_stop_gain
