"""The tuned parameters of execution, in one place (:class:`ExecutionParameters`).

Each value says in one line why it holds for any layout; how it was measured, and on
which seeds and tasks, is in ``docs/tuning.md``.  A run takes them from
:class:`oacplan.execution.RunOptions` (``parameters``); the defaults are the tuned set.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class ChainParameters:
    """How successive movements are chained and when a step counts as done."""

    # share of tau after which a flowing step hands over: late enough that the movement
    # has reached its goal region, early enough that the hand does not stop (Pastor III-C)
    switch: float = 0.97
    # phase at which a movement has ended: x(tau) = 0.01 for alpha_x = ln 100
    end_phase: float = 0.0101
    # a step taking longer than this many tau (+ 1 s) has failed: phase stopping waits
    # for a pushed arm, but not for one that cannot get there
    timeout: float = 3.0
    grace: float = 1.5            # s an effect may take to show (water settling in a cup)
    check_every: float = 0.1      # s between re-checks of a pending effect
    settle: float = 0.5           # s the arm holds still after the last step
    sample_every: int = 10        # ticks between logged path samples (24 Hz)
    # 1/m^2: phase stopping on the hand's tracking error (Pastor eq. 2 with Ijspeert's
    # error coupling): 1 cm of lag slows the phase 1.1x, a push of 5 cm 3.5x
    phase_stop_gain: float = 1.0e3
    # m above the object's width at which the closing fingers hold it: the pads' travel
    # while they press
    held: float = 0.005
    # 1/m^2: phase stopping while the fingers close (1 cm of lag: 11x slower), so they
    # close where they were taught to, not where the lagging hand is
    closing_gain: float = 1.0e5
    # m from its grasp point at which a hand closing the fingers is off target: an open
    # Panda hand is 8 cm wide and a cup 5.5 cm, 5 mm off either way still centres it
    grasp_tolerance: float = 0.005
    # m/s and s: a grasp the coupling steered off its grasp point is brought back onto
    # it before the fingers close (:mod:`oacplan.execution.correction`) at the taught
    # grasps' final pace: the teacher's last 5 cm take 0.52-0.63 s, its last 2 cm 0.36-0.41 s
    correction_speed: float = 0.095
    correction_time: float = 0.38
    # m back along its approach from the grasp point at which a grasp brought back
    # comes onto its approach line: the fingertips, 1 cm past the TCP, then clear a
    # bottle's 32.5 mm radius by 7 mm (the teacher slid in from 12 cm)
    correction_standoff: float = 0.05
    # m from its place at which a set-down object is off target: a place's 4 cm radius
    # (beyond it the object is at no place) less the arm's 5 mm lag
    place_tolerance: float = 0.035
    # m below its taught start from which a step begins a new chain from the start
    # posture: replayed from there, the taught descent would go into the table
    reposition: float = 0.10


@dataclass(frozen=True)
class AvoidanceParameters:
    """Pastor eq. 10 on the Panda (:mod:`oacplan.execution.avoidance`)."""

    influence: float = 0.10       # m: nearer obstacles couple into the movement
    # m: a grasp's approach couples only what it is about to touch: it must arrive where
    # and as it was bound (a hand turned aside closes off the object's axis); the check
    # rules out a grasp the coupling would steer off its grasp point (FeasibilityCheck)
    grasp_influence: float = 0.02
    gamma: float = 500.0          # half Pastor's 1000 (section II-C): the Panda follows less
    falloff: float = 0.02         # m, distance falloff of the term
    # 1/rad, angular falloff: steering peaks 57 degrees off the heading, so an obstacle
    # beside the path (a wrist over a cup) is avoided too
    beta: float = 1.0
    # m/s^2, bound of the coupling's acceleration: what the arm can follow
    limit: float = 10.0
    # below this phase the term fades linearly to 0: the movement must arrive where it
    # was bound (the collision check guards the last part)
    fade_phase: float = 0.1


@dataclass(frozen=True)
class PourParameters:
    """The closed-loop pour (:mod:`oacplan.execution.pouring`)."""

    max_hold: float = 4.0         # s at full tilt without reaching the target: the pourer is empty
    # rad below the largest taught tilt that still counts as it: the hold is at full tilt
    full_tilt: float = float(np.radians(0.5))
    stall: float = 0.3            # s without a particle leaving: the stream has stalled
    tilt_rate: float = float(np.radians(5.0))    # rad/s of extra tilt on a stall, as a person
    max_extra: float = float(np.radians(12.0))   # rad: at most this much extra tilt
    # rad the hand tilts back quickly at the release, at quick_rate (the Panda wrist's
    # 2.6 rad/s, less a margin): the water layer slides on after a slow start
    quick_back: float = float(np.radians(15.0))
    quick_rate: float = float(np.radians(150.0))
    # rad/s: the extra tilt fades after the release, gone before the taught movement
    # ends, so the next step starts from the movement's own orientation
    fade_rate: float = float(np.radians(30.0))
    margin: int = 1               # particles delivered above the share: one may land beside
    airborne: float = 0.02        # m above the table: a particle outside every container is falling


@dataclass(frozen=True)
class SpeedLimits:
    """The fastest a movement may ask the hand to move and turn
    (:func:`oacplan.execution.binding.shortest_tau`)."""

    # rad/s: the Panda's joints saturate at about 3.2 rad/s of hand rotation at the start
    # posture; 15 % is left to the feedback
    max_turn_rate: float = 2.7
    max_speed: float = 1.5        # m/s: Franka's Cartesian limit, 1.7 m/s, less 15 %


@dataclass(frozen=True)
class FaultParameters:
    """Injected faults (``--perturb``, :mod:`oacplan.execution.perturb`)."""

    push_force: float = 30.0      # N on the hand: a firm shove a person gives
    push_time: float = 0.15       # s
    move_distance: float = 0.06   # m a drawn move shifts an object: beyond a place's 4 cm radius
    # m between the arm and an object a drawn move or knock may take: a person does not
    # take a cup from between opening fingers
    hand_clearance: float = 0.03


@dataclass(frozen=True)
class FeasibilityParameters:
    """The geometric check of a bound chain before it runs
    (:mod:`oacplan.execution.feasibility`)."""

    # m: predicted clearance under which a step is infeasible: the arm lags its
    # reference by up to 5 mm
    margin: float = 0.005
    # m: the same for the hand and fingers of a step that closes them on an object: a
    # hand that passes close closes off its point (its links keep ``margin``)
    grasp_margin: float = 0.012
    # m the arm may be predicted to run into the object it is to grasp before the
    # fingers close: a finger grazing it pushes it aside, and the grasp closes off its
    # point but holds it (8 mm into a cup: closed 16 mm off, held); the hand running
    # 5-7 cm into a bottle knocks it over
    touch_margin: float = 0.02
    # m, the same for a grasp brought back onto its grasp point: a steered finger pushes
    # the object sideways, where a bottle tips, but the hand goes back to where it is
    # pushed (:mod:`.correction`)
    corrected_touch_margin: float = 0.005
    # physics ticks per step of the kinematic rollout: 30 Hz, at which the IK's
    # feedback (40/s, 1.3 per step) still converges and the hand moves at most 5 cm per
    # step, 1-2 cm near its goals, where obstacles are passed closely
    ticks: int = 8
    # replans in a row for steps the check ruled out before the run gives up, counted
    # from the last replan at which more of the goal held than ever before
    # (:mod:`oacplan.execution.budget`): each costs a plan and a rollout, no execution;
    # a blocker moved out of the way takes one or two
    max_replans: int = 8
    # degrees: the other approaches tried, in order, for a grasp or pour the check rules
    # out, its movement turned about the vertical through its goal.  A neighbour blocks
    # the taught approach when it stands in the hand's and wrist's way, within ~20 cm of
    # the goal on the side the hand comes from: 20 degrees moves the wrist 5-7 cm aside,
    # 40 degrees 10-14 cm; 90 degrees comes in from the robot's side or the far side, and
    # beyond, 30 degrees apart, from the side opposite the taught one
    turns: tuple[float, ...] = (20.0, -20.0, 40.0, -40.0, 60.0, -60.0, 90.0, -90.0,
                                120.0, -120.0, 150.0, -150.0, 180.0)
    # m and degrees: the twin's largest lag behind a chain with a turned movement for it
    # to count: the twin follows the taught movements within 8-19 mm and 5.5 degrees at
    # the rollout's 30 Hz; more, a joint is at its limit and the hand would not reach
    # its goal as bound (a bottle grasp turned 60 degrees closed 14.5 degrees over)
    turn_lag: float = 0.02
    turn_lag_angle: float = 8.0
    # m: the twin's largest lag behind any step for it to run.  The taught steps the
    # arm followed were predicted to trail by at most 47 mm, those it did not follow
    # (timed out, or ended 5-17 cm off) by 73-125 mm: beyond, the arm does not reach
    # the movement's poses
    follow_lag: float = 0.06
    # m: a place blocked with the hand this near its goal is blocked at the goal (a hand's
    # length, 10 cm: the descent onto the place), so from wherever the object comes
    goal_region: float = 0.10
    # share of its place's radius by which a place blocked at its goal may set its
    # object down aside (away from what blocks it, and 45 and 90 degrees either side of
    # that): half the 4 cm, so a place that ends 18 mm off its goal (the most seen in
    # tuning runs) still has its object stand at its place
    place_shift: float = 0.5
    # what clearing a step "with room" takes, its margin this many times over: the
    # approach search stops at the first approach that clears the chain with room
    room: float = 2.0
    # m: how much nearer what the next grasp of it passes closest the look-ahead
    # supposes an object set down (:mod:`oacplan.execution.lookahead`): the arm's 5 mm
    # lag (a place's landing, predicted and simulated, 5.5 mm apart in the test)
    landing_error: float = 0.005


@dataclass(frozen=True)
class ExecutionParameters:
    """Every tuned parameter of a run."""

    chain: ChainParameters = field(default_factory=ChainParameters)
    avoidance: AvoidanceParameters = field(default_factory=AvoidanceParameters)
    pour: PourParameters = field(default_factory=PourParameters)
    speed: SpeedLimits = field(default_factory=SpeedLimits)
    faults: FaultParameters = field(default_factory=FaultParameters)
    feasibility: FeasibilityParameters = field(default_factory=FeasibilityParameters)
