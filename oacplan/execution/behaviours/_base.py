"""The hooks every step behaviour answers, and the plain movement (``move``)."""

from __future__ import annotations

import numpy as np

from oacplan.execution.approaches import Approach
from oacplan.execution.parameters import ExecutionParameters
from oacplan.world.frames import angle_between
from oacplan.world.gripper import CLOSING, MAX_OPENING, grip_command


class Behaviour:
    """A plain movement (``move``), and the hooks every behaviour answers.

    Parameters
    ----------
    parameters : ExecutionParameters
        The run's tuned parameters.
    """

    name = "move"
    changes_gripper = False     # the fingers open or close: the step before stops first
    # turned, the grasp that took the object turns with it, and turns with that grasp
    turns_its_grasp = False
    # its goal is where it puts the object, wherever that came from: blocked at its goal,
    # it is blocked from anywhere
    goal_alone = False
    comes_to_rest = False       # the movement ends at rest, not handed over in flight

    def __init__(self, parameters: ExecutionParameters):
        self.parameters = parameters

    # -- before the run --------------------------------------------------------------

    @classmethod
    def check(cls, movement) -> str | None:
        """What is wrong with declaring this behaviour for ``movement`` (None: nothing)."""
        gripper = movement.goal.get("gripper")
        if gripper is not None and not (gripper.kind == "keyword" and gripper.value == "start"):
            return (f"a {cls.name} keeps the fingers as they are (gripper: start); a "
                    "movement that opens or closes them is a grasp or a release")
        return None

    # -- binding ---------------------------------------------------------------------

    def goal_anchor(self, demo) -> int:
        """The sample of the demonstration its bound goal point stands for."""
        return len(demo.t) - 1

    def carried(self, holding: str | None) -> str | None:
        """What the hand carries during the step, given what it holds before it."""
        return holding

    def may_touch(self, args, values: dict[str, str], movement) -> set[str]:
        """The objects the step may touch (the others are its obstacles)."""
        return set(args)

    def target(self, values: dict[str, str], movement) -> str | None:
        """The object the step closes the fingers on (None: none)."""
        return None

    def goal_offset(self, dmp, demo, start_position, point) -> np.ndarray | None:
        """The goal's offset (m) from ``point``, where the movement of ``dmp`` from
        ``start_position`` acts (None: what the taught movement did after it)."""
        return None

    def approaches(self) -> tuple[Approach, ...]:
        """The other approaches to try, in order, when the taught one is blocked
        (:mod:`oacplan.execution.approaches`): none for a plain movement."""
        return ()

    def _turned(self) -> tuple[Approach, ...]:
        """The movement turned by each of the parameters' ``turns``."""
        return tuple(Approach(turn=a) for a in self.parameters.feasibility.turns)

    # -- running ---------------------------------------------------------------------

    def begin(self, executor, bound, start) -> None:
        """The step becomes the active one; ``start`` is the hand-over state (None for
        the first step of a chain, which starts where it was bound from).  Bound before
        the chain ran, its start and the objects were predicted: the goal's offset is
        bound again from where the hand and the objects are now."""
        if start is None:
            return
        bound.start = start
        point = executor.binder.goal_position(bound) - bound.offset
        offset = self.goal_offset(bound.dmp, bound.demo, start.position, point)
        if offset is not None:
            bound.offset = offset

    def holds(self, phase: float, dt: float) -> bool:
        """Whether the movement's phase is held this tick."""
        return False

    def acting_point(self, bound, state, goal) -> np.ndarray | None:
        """Where (m) the movement in ``state`` is about to act, its goal being at
        ``goal()`` now (None: not yet, or nowhere in particular): a hand off it by more
        than :attr:`arrival_tolerance` is brought back onto it first
        (:mod:`oacplan.execution.correction`)."""
        return None

    def way_back(self, state, point) -> list[np.ndarray]:
        """The via points (m) of the hand's way from where the movement in ``state`` has
        it to ``point``, where it acts (:meth:`acting_point`): none, straight there."""
        return []

    def coupling_scale(self, bound, state) -> float:
        """The share of the obstacle coupling for the movement in ``state``: it fades
        linearly below phase ``fade_phase``, as near its goal the movement must arrive
        where it was bound (the collision check still guards that last part)."""
        return min(1.0, state.linear.phase / self.parameters.avoidance.fade_phase)

    def arrival(self, bound, state) -> float | None:
        """How far (m) from where it acts the movement in ``state`` has the hand, once it
        acts there (None: not yet, or no such point)."""
        return None

    def end_arrival(self, bound, state) -> float | None:
        """How far (m) from where it acts the movement has the hand when it hands over in
        ``state`` (None: it acts elsewhere, or nowhere)."""
        return None

    @property
    def arrival_tolerance(self) -> float:
        """The most (m) the movement may be off where it acts (:meth:`arrival`)."""
        return float("inf")

    @property
    def influence(self) -> float:
        """How near (m) an obstacle must be to couple into the movement."""
        return self.parameters.avoidance.influence

    @property
    def clearance_margin(self) -> float:
        """The predicted clearance (m) of the hand, the fingers or what they hold under
        which the step may not run."""
        return self.parameters.feasibility.margin

    @property
    def link_margin(self) -> float:
        """The same for the arm's links (the wrist and forearm)."""
        return self.parameters.feasibility.margin

    def goal_quaternion(self, bound):
        """The goal orientation to follow this tick (None: the sequencer's)."""
        return None

    def hand_shift(self):
        """How far (m) the hand's command is moved from the movement (phase stopping
        compares the movement with the hand less this)."""
        return 0.0

    def command(self, position, quaternion) -> tuple[np.ndarray, np.ndarray]:
        """The hand's commanded pose for the movement's pose."""
        return position, quaternion

    def finger_command(self, bound, state) -> float:
        """The fingers' command from the movement's opening.

        Opening: wide open at once, so the fingers let go before the hand backs away
        (the taught opening is the fingers' measured one, which lags their command).
        Closing on an object: the value pressed (:func:`~oacplan.world.gripper.grip_command`)
        until the fingers reach the object's width; from then on, and through every
        step that carries it, 0, so the fingers squeeze with their force limit, as the
        teacher held what it carried.
        """
        value = float(state.gripper[0])
        if bound.goal.gripper >= MAX_OPENING - CLOSING:
            return MAX_OPENING
        if bound.start.gripper < MAX_OPENING - CLOSING or \
                value <= bound.goal.gripper + self.parameters.chain.held:
            return 0.0
        return grip_command(value, MAX_OPENING)

    def phase_stop_gain(self, bound, state, measured) -> float:
        """Phase stopping gain (1/m^2) this tick."""
        return self.parameters.chain.phase_stop_gain

    def observe(self, executor, bound, state, measured) -> None:
        """After each tick of the step: what the behaviour keeps track of."""

    def goal_error(self, executor, bound) -> tuple[float, float]:
        """How far (m, rad) the hand is from the step's goal now, at the step's end."""
        tcp, quaternion = executor.world.arm.tcp_pose()
        return (float(np.linalg.norm(tcp - executor.binder.goal_position(bound))),
                angle_between(quaternion, bound.goal.quaternion))

    def outcome(self, error: tuple[float, float]) -> str:
        """The step's outcome when it ended with ``error``: off target beyond
        :attr:`arrival_tolerance`."""
        return "off target" if error[0] > self.arrival_tolerance else "ok"

    def summary(self) -> dict:
        """What the step's behaviour adds to its ``step_end`` record."""
        return {}


class Move(Behaviour):
    """A plain movement."""


def fingers_closing(bound, state) -> bool:
    """Whether the movement in ``state`` has begun to close the fingers: its opening
    has fallen ``CLOSING`` below the one the step started with."""
    return float(state.gripper[0]) < bound.start.gripper - CLOSING
