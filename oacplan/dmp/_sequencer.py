r"""Sequencing DMPs without stopping between them (Pastor section III-C, Fig. 5).

A chain of DMP instances, each with its goal and temporal scaling; segment k + 1 starts
when segment k reaches its switching time or phase, before it has finished, from the
predecessor's position and velocity (:math:`x_\mathrm{pred} \to x_\mathrm{succ}`,
:math:`v_\mathrm{pred} \to v_\mathrm{succ}`).

The successor also takes over the predecessor's acceleration, by a constant offset of
its forcing weights: the maths is in :mod:`._handover`.

No goal filtering is needed at a switch: the successor is a new instance whose goal is
its own from its first tick (eq. 6's goal and start terms cancel at :math:`x = 1`
whatever the goal), and the offset absorbs the rest.  Goals changed during a segment go
through the core's goal filter.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ._cartesian import CartesianDMP, CartesianState
from ._coupling import CouplingTerm
from ._dmp import DMP
from ._handover import Target, linear_part, linear_state, start_of, take_over
from ._integrators import DEFAULT_INTEGRATOR
from ._state import DMPState
from ._trajectory import CartesianTrajectory, Trajectory
from ._validation import as_quaternion, as_vector, positive

#: Keyword names of a segment's goal, per kind of DMP (the names of the core's rollouts).
_GOAL_NAMES = {DMP: ("goal",), CartesianDMP: ("goal_position", "goal_quaternion",
                                              "goal_gripper")}
_TIME_TOLERANCE = 1e-9


@dataclass
class Segment:
    """One DMP instance of a chain.

    Attributes
    ----------
    dmp : DMP or CartesianDMP
    goal : dict
        Goal keywords of the DMP's ``initial_state`` (``goal`` for a :class:`DMP`;
        ``goal_position``, ``goal_quaternion``, ``goal_gripper`` for a
        :class:`CartesianDMP`); missing ones are the demonstration's goal.
    tau : float or None
        Temporal scaling (default: the DMP's).
    switch_time : float or None
        Time after the segment's start at which the next one starts.
    switch_phase : float or None
        Phase at or below which the next one starts (differs from a time under phase
        stopping).  Without either the next segment starts at ``t = tau``.
    """

    dmp: DMP | CartesianDMP
    goal: dict = field(default_factory=dict)
    tau: float | None = None
    switch_time: float | None = None
    switch_phase: float | None = None

    @property
    def duration(self) -> float:
        """Temporal scaling in use."""
        return self.dmp.tau if self.tau is None else self.tau

    def switch_steps(self, dt: float) -> int:
        """Ticks of length ``dt`` until the switch in open loop (the first tick at which
        the time or phase condition holds)."""
        if self.switch_phase is not None:
            alpha = linear_part(self.dmp).alpha_x
            time = self.duration * math.log(1.0 / self.switch_phase) / alpha
        else:
            time = self.duration if self.switch_time is None else self.switch_time
        return max(1, math.ceil(time / dt - _TIME_TOLERANCE))

    def switch_due(self, state: DMPState | CartesianState) -> bool:
        """Whether the next segment starts after the tick that gave ``state``."""
        linear = linear_state(state)
        if self.switch_phase is not None:
            return linear.phase <= self.switch_phase * (1.0 + _TIME_TOLERANCE)
        time = self.duration if self.switch_time is None else self.switch_time
        return linear.t >= time - _TIME_TOLERANCE * max(1.0, time)


@dataclass(frozen=True)
class SequenceState:
    """State of a chain between control ticks.

    Attributes
    ----------
    index : int
        The active segment.
    dmp : DMP or CartesianDMP
        The active segment's DMP with its hand-over offset (see :mod:`._handover`).
    state : DMPState or CartesianState
        The active DMP's state (``state.t`` is the time since the segment started).
    t : float
        Time since the chain started.
    switch_times : tuple of float
        Chain times at which segments 1, 2, ... started so far.
    """

    index: int
    dmp: DMP | CartesianDMP
    state: DMPState | CartesianState
    t: float
    switch_times: tuple[float, ...] = ()

    @property
    def cartesian(self) -> CartesianState:
        """:attr:`state` of a chain of :class:`CartesianDMP` s."""
        if not isinstance(self.state, CartesianState):
            raise TypeError("the chain's segments are joint DMPs, not Cartesian ones")
        return self.state


@dataclass(frozen=True)
class SequenceRollout:
    """An open-loop rollout of a chain: the trajectory and where segments start.

    ``switches[k]`` is the sample index at which segment k + 1 starts (its first sample
    is the predecessor's state at the switching time).
    """

    trajectory: Trajectory | CartesianTrajectory
    switches: np.ndarray

    @property
    def switch_times(self) -> np.ndarray:
        return self.trajectory.t[self.switches]


class Sequencer:
    """A chain of DMP instances run as one movement with velocity and acceleration
    hand-off (Pastor section III-C).

    All segments are joint :class:`DMP` s with the same number of DOFs, or all are
    :class:`CartesianDMP` s with the same number of gripper DOFs.

    Examples
    --------
    >>> seq = Sequencer()
    >>> seq.append(dmp, goal=[1.0, 0.0], switch_time=0.8)   # doctest: +SKIP
    >>> seq.append(dmp, goal=[1.0, 1.0])                    # doctest: +SKIP
    >>> out = seq.rollout(dt=0.002, start=[0.0, 0.0])       # doctest: +SKIP
    >>> state = seq.initial_state(start=[0.0, 0.0])         # doctest: +SKIP
    >>> state = seq.step(state, 0.002, coupling=terms)      # doctest: +SKIP
    """

    def __init__(self) -> None:
        self.segments: list[Segment] = []

    def __len__(self) -> int:
        return len(self.segments)

    def append(self, dmp: DMP | CartesianDMP, *, tau: float | None = None,
               switch_time: float | None = None, switch_phase: float | None = None,
               **goal: ArrayLike | None) -> int:
        """Add a segment at the end; returns its index.

        ``goal`` keywords are those of the DMP's rollout (``goal=`` for a :class:`DMP`;
        ``goal_position=``, ``goal_quaternion=``, ``goal_gripper=`` for a
        :class:`CartesianDMP`).  ``switch_time`` (s, > 0) or ``switch_phase`` (in (0, 1))
        sets when the next segment starts; it is ignored on the last segment.
        """
        kind = _kind(dmp)
        if self.segments:
            first = self.segments[0].dmp
            if _kind(first) is not kind or linear_part(first).n_dims != linear_part(dmp).n_dims:
                raise ValueError(f"dmp: expected a {_kind_name(first)} like the chain's "
                                 f"first segment, got a {_kind_name(dmp)}")
        if tau is not None:
            tau = positive(tau, "tau")
        if switch_time is not None and switch_phase is not None:
            raise ValueError("switch_time, switch_phase: expected at most one of them")
        if switch_time is not None:
            switch_time = positive(switch_time, "switch_time")
        if switch_phase is not None and not 0.0 < float(switch_phase) < 1.0:
            raise ValueError(f"switch_phase: expected a phase in (0, 1), got {switch_phase}")
        segment = Segment(dmp, {}, tau, switch_time,
                          None if switch_phase is None else float(switch_phase))
        self.segments.append(segment)
        self.set_goal(len(self.segments) - 1, **goal)
        return len(self.segments) - 1

    def set_goal(self, index: int, **goal: ArrayLike | None) -> None:
        """Replace goal keywords of segment ``index`` (for the active segment, pass the
        goal to :meth:`step` instead: it goes through the goal filter)."""
        segment = self.segments[index]
        names = _GOAL_NAMES[_kind(segment.dmp)]
        unknown = sorted(set(goal) - set(names))
        if unknown:
            raise ValueError(f"{unknown[0]}: not a goal of a {_kind_name(segment.dmp)}; "
                             f"expected {', '.join(names)}")
        # Checked now, not at the switch in the middle of a movement.
        _check_goal(segment.dmp, goal)
        segment.goal.update({k: np.array(v, dtype=float) for k, v in goal.items()
                             if v is not None})

    # -- closed loop ---------------------------------------------------------------

    def initial_state(self, *, start_acceleration: ArrayLike | None = None,
                      start_angular_acceleration: ArrayLike | None = None,
                      **start: ArrayLike | None) -> SequenceState:
        """State at the chain's start.

        ``start`` keywords are those of the first DMP's ``initial_state`` (``start``,
        ``start_velocity`` for a :class:`DMP`; ``start_position``, ``start_quaternion``,
        ``start_gripper``, ``start_velocity``, ``start_angular_velocity``,
        ``start_gripper_velocity`` for a :class:`CartesianDMP`).  With
        ``start_acceleration`` (and ``start_angular_acceleration``) the first segment
        also takes over a measured acceleration, like any successor.
        """
        if not self.segments:
            raise ValueError("segments: the chain is empty; append a segment first")
        first = self.segments[0]
        state = _initial(first.dmp, first.tau, first.goal, start)
        if start_acceleration is None and start_angular_acceleration is None:
            return SequenceState(0, first.dmp, state, 0.0)
        target = Target.of_state(state, start_acceleration, start_angular_acceleration)
        dmp, state, _ = take_over(first.dmp, first.tau, first.goal, target, None)
        return SequenceState(0, dmp, state, 0.0)

    def step(self, state: SequenceState, dt: float, **kwargs) -> SequenceState:
        """Advance one control tick of length ``dt``.

        ``kwargs`` go to the active DMP's ``step`` (goal keywords, ``coupling``,
        ``integrator``, ``actual`` / ``actual_position``, ``phase_stop_gain``).  When the
        tick ends at the active segment's switching time or phase, the returned state is
        the successor's first one, with the predecessor's position, velocity and
        acceleration (coupling included).  Goal keywords act on the segment active at
        the start of the tick; rebind later segments with :meth:`set_goal`.
        """
        new = _step(state.dmp, state.state, dt, **kwargs)
        t = state.t + float(dt)
        segment = self.segments[state.index]
        if state.index + 1 == len(self.segments) or not segment.switch_due(new):
            return SequenceState(state.index, state.dmp, new, t, state.switch_times)
        successor = self.segments[state.index + 1]
        coupling = kwargs.get("coupling")
        dmp, first, _ = take_over(successor.dmp, successor.tau, successor.goal,
                                  Target.of_state(new), coupling)
        return SequenceState(state.index + 1, dmp, first, t, state.switch_times + (t,))

    def finished(self, state: SequenceState) -> bool:
        """Whether the last segment has run for its tau."""
        last = self.segments[-1]
        return (state.index + 1 == len(self.segments)
                and linear_state(state.state).t >= last.duration - _TIME_TOLERANCE)

    # -- open loop -----------------------------------------------------------------

    def rollout(self, dt: float = 0.002, *, duration: float | None = None,
                integrator: str = DEFAULT_INTEGRATOR,
                coupling: Sequence[CouplingTerm] | None = None,
                **start: ArrayLike | None) -> SequenceRollout:
        """Open-loop trajectory of the whole chain at 0, dt, 2 dt, ... up to ``duration``.

        ``duration`` defaults to the last segment's start plus its tau.  Each segment is
        one call of its DMP's (vectorized) rollout; the numbers are those of
        :meth:`step` called in a loop.  ``start`` keywords as in :meth:`initial_state`.
        """
        h = positive(dt, "dt")
        first = self.initial_state(**start)         # checks the chain and the start
        dmp, start = first.dmp, start_of(first.state)
        steps = [segment.switch_steps(h) for segment in self.segments[:-1]]
        total = (sum(steps) + round(self.segments[-1].duration / h + _TIME_TOLERANCE)
                 if duration is None else
                 math.floor(positive(duration, "duration") / h + _TIME_TOLERANCE))
        if total < 1:
            raise ValueError(f"duration: expected at least one step of dt = {h}, "
                             f"got {duration}")
        pieces: list[Trajectory | CartesianTrajectory] = []
        switches: list[int] = []
        done = 0
        extra: np.ndarray | None = None
        target: Target | None = None
        for k, segment in enumerate(self.segments):
            if k > 0:
                assert target is not None, "set at the end of the predecessor's segment"
                dmp, _, extra = take_over(segment.dmp, segment.tau, segment.goal, target,
                                          coupling)
                start = target.start
            n = total - done if k == len(steps) else min(steps[k], total - done)
            piece = _rollout(dmp, segment, start, h, n, integrator, coupling, extra)
            if done + n == total:
                pieces.append(piece)
                break
            pieces.append(_slice(piece, n))
            done += n
            switches.append(done)
            target = _target_at(piece, n, dmp, segment, start, h, integrator)
        return SequenceRollout(_concatenate(pieces, h), np.array(switches, dtype=int))


# -- the two kinds of DMP ----------------------------------------------------------


def _kind(dmp) -> type:
    if isinstance(dmp, CartesianDMP):
        return CartesianDMP
    if isinstance(dmp, DMP):
        return DMP
    raise ValueError(f"dmp: expected a DMP or CartesianDMP, got {type(dmp).__name__}")


def _step(dmp: DMP | CartesianDMP, state: DMPState | CartesianState, dt: float,
          **kwargs: Any) -> DMPState | CartesianState:
    """``dmp.step`` of ``state``, which is of the DMP's own kind."""
    if isinstance(dmp, CartesianDMP):
        assert isinstance(state, CartesianState)
        return dmp.step(state, dt, **kwargs)
    assert isinstance(state, DMPState)
    return dmp.step(state, dt, **kwargs)


def _kind_name(dmp) -> str:
    kind = _kind(dmp)
    return f"{kind.__name__} with {linear_part(dmp).n_dims} linear DOFs"


def _check_goal(dmp, goal: dict) -> None:
    """Raise the ValueError the DMP's ``initial_state`` would for these goal keywords.

    Called every tick for a successor that follows the hand, so only the given values
    are checked (as the DMP checks them), no state is built.
    """
    for name, value in goal.items():
        if value is None:
            continue
        if name == "goal_quaternion":
            as_quaternion(value, name)
        elif name == "goal_position":
            as_vector(value, 3, name)
        elif name == "goal_gripper":
            as_vector(value, dmp.n_gripper, name)
        else:                       # a DMP's goal (the names are checked before)
            as_vector(value, dmp.n_dims, name)


def _initial(dmp, tau, goal: dict, start: dict) -> DMPState | CartesianState:
    return dmp.initial_state(tau=tau, **goal, **start)


def _target_at(piece, i: int, dmp, segment: Segment, start: dict, h: float,
               integrator: str) -> Target:
    """What the successor takes over at sample ``i`` of a segment's rollout."""
    if isinstance(piece, CartesianTrajectory):
        state = {"start_position": piece.position[i], "start_quaternion": piece.quaternion[i],
                 "start_gripper": piece.gripper[i], "start_velocity": piece.velocity[i],
                 "start_angular_velocity": piece.angular_velocity[i],
                 "start_gripper_velocity": piece.gripper_velocity[i]}
        # CartesianTrajectory has no gripper acceleration: the linear part's rollout
        # (the same recurrence, so the same numbers) gives it.
        acceleration = piece.acceleration[i]
        if dmp.n_gripper:
            gripper = _linear_rollout_of(dmp, segment, start, h, i, integrator).ydd[i, 3:]
            acceleration = np.concatenate((acceleration, gripper))
        return Target(state, acceleration, piece.angular_acceleration[i])
    return Target({"start": piece.y[i], "start_velocity": piece.yd[i]}, piece.ydd[i], None)


def _rollout(dmp, segment: Segment, start: dict, h: float, n: int, integrator: str,
             coupling, extra: np.ndarray | None) -> Trajectory | CartesianTrajectory:
    """A segment's rollout; a successor's first acceleration gets the coupling ``extra``
    (as in :func:`._handover.take_over`)."""
    piece = dmp.rollout(h, tau=segment.tau, duration=n * h, integrator=integrator,
                        coupling=coupling, **segment.goal, **start)
    if extra is None or not np.any(extra):
        return piece
    if isinstance(piece, CartesianTrajectory):
        acceleration = piece.acceleration.copy()
        acceleration[0] += extra[:3]
        return replace(piece, acceleration=acceleration)
    ydd = piece.ydd.copy()
    ydd[0] += extra
    return replace(piece, ydd=ydd)


def _linear_rollout_of(dmp: CartesianDMP, segment: Segment, start: dict, h: float, n: int,
                       integrator: str) -> Trajectory:
    """The position + gripper part of a Cartesian segment's rollout, on its own."""
    default = dmp.linear.goal
    joint_goal = np.concatenate([segment.goal.get(name, part) for name, part in
                                 (("goal_position", default[:3]),
                                  ("goal_gripper", default[3:]))])
    joint_start = np.concatenate((start["start_position"], start["start_gripper"]))
    velocity = np.concatenate((start["start_velocity"], start["start_gripper_velocity"]))
    return dmp.linear.rollout(h, start=joint_start, goal=joint_goal, tau=segment.tau,
                              duration=n * h, integrator=integrator,
                              start_velocity=velocity)


def _slice(piece, n: int):
    """The first ``n`` samples of a trajectory."""
    return type(piece)(*(getattr(piece, f)[:n] for f in piece.__dataclass_fields__))


def _concatenate(pieces: list, h: float):
    kind = type(pieces[0])
    fields = {f: np.concatenate([getattr(p, f) for p in pieces])
              for f in kind.__dataclass_fields__}
    fields["t"] = np.arange(fields["t"].shape[0]) * h
    return kind(**fields)
