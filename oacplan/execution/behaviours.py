"""Step behaviours: what the hand does beyond following a step's movement.

A primitive declares its behaviour in its file (``behaviour: grasp``); the run checks the
declaration against the movement before it starts (:meth:`Behaviour.check`) and binds
each step with an instance (:attr:`oacplan.execution.binding.BoundStep.behaviour`),
which the control loop (:mod:`.executor`) asks, every tick, for what differs from a
plain movement:

=========  ==============================================================================
``move``   follows its movement, carrying what the hand holds (the default)
``grasp``  closes the fingers on its object where they were taught to close: the phase
           waits for a lagging hand (Pastor eq. 2), the obstacle coupling acts only very
           near, a hand it steered off the grasp point is brought back onto it first
           (:mod:`.correction`), and the goal is where the fingers close, not where the
           lift ends
``place``  sets the carried object down upright as it sits in the hand now
           (:class:`~oacplan.execution.held.HeldPose`)
``release``opens the fingers
``pour``   holds the pourer at full tilt until its share of water has left it
           (:class:`~oacplan.execution.pouring.PourFeedback`); its receptacle is an
           obstacle; it comes to rest upright at its end
=========  ==============================================================================

Grasp and release change the gripper: the movement before them comes to rest first.
A behaviour a user adds is a subclass registered in :data:`BEHAVIOURS`.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from oacplan.execution.approaches import Approach
from oacplan.execution.arrival import goal_offset_at, goal_through
from oacplan.execution.held import HeldPose
from oacplan.execution.parameters import ExecutionParameters
from oacplan.execution.pouring import PourFeedback, full_tilt_time
from oacplan.world.frames import angle_between, z_axis
from oacplan.world.gripper import CLOSING, MAX_OPENING, grip_command, reach_end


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
        (:mod:`.approaches`): none for a plain movement."""
        return ()

    def _turned(self) -> tuple[Approach, ...]:
        """The movement turned by each of the parameters' ``turns``."""
        return tuple(Approach(turn=a) for a in self.parameters.feasibility.turns)

    def _pitched(self) -> tuple[Approach, ...]:
        """The movement pitched by the parameters' ``pitch``, as taught and turned."""
        p = self.parameters.feasibility
        return tuple(Approach(turn=a, pitch=p.pitch) for a in (0.0, *p.turns))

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
        than :attr:`arrival_tolerance` is brought back onto it first (:mod:`.correction`)."""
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
        # (an arm link passing 1-2 cm from a neighbour); or from another side, or from
        # higher up: the grasp point does not depend on where the hand comes from
        return (Approach(coupled=False),) + self._turned() + self._pitched()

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
        # set down from another side, or with the wrist higher (its grasp pitched too)
        return (Approach(coupled=False),) + self._turned() + self._pitched()

    def begin(self, executor, bound, start) -> None:
        super().begin(executor, bound, start)
        if bound.carried is not None:
            set_down_upright(executor.world, bound)

    def goal_quaternion(self, bound):
        # moved at the switch by set_down_upright
        return bound.goal.quaternion if bound.carried is not None else None

    def end_arrival(self, bound, state) -> float | None:
        # where it sets the object down: the coupling may have steered it off there
        return float(np.linalg.norm(state.position - bound.goal.position))

    @property
    def arrival_tolerance(self) -> float:
        return self.parameters.chain.place_tolerance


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


def fingers_closing(bound, state) -> bool:
    """Whether the movement in ``state`` has begun to close the fingers: its opening
    has fallen ``CLOSING`` below the one the step started with."""
    return float(state.gripper[0]) < bound.start.gripper - CLOSING


def set_down_upright(world, bound) -> None:
    """Move a place's goal so that the carried object, as it sits in the hand now, ends
    upright where the taught place sets it (:class:`~oacplan.execution.held.HeldPose`,
    at full weight: the goal moves before the movement does)."""
    position, quaternion = HeldPose(world, bound.carried, bound.demo.orientation[-1]).hand(
        bound.goal.position, bound.goal.quaternion)
    bound.offset = bound.offset + (position - bound.goal.position)
    bound.goal = replace(bound.goal, position=position, quaternion=quaternion)


#: behaviour name (a primitive's ``behaviour:``) -> class.
BEHAVIOURS: dict[str, type[Behaviour]] = {
    cls.name: cls for cls in (Move, Grasp, Release, Place, Pour)}
