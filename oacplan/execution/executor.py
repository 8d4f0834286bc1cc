"""The control loop: a chain of bound steps run as ONE sequenced movement on the arm.

Per control tick (one physics step):

1. perception re-binds the active step's goal position (a moving goal, Pastor Fig. 13)
   and the FCL mirror moves the obstacles to their perceived poses;
2. the sequencer (:class:`oacplan.dmp.Sequencer`, Pastor III-C) advances the active DMP
   with the obstacle coupling of Pastor eq. 10 (:mod:`.avoidance`) and phase stopping
   on the measured hand position, so a pushed arm is waited for;
3. the task-space controller tracks the DMP's pose and velocity (Pastor IV-C); the
   fingers get the DMP's gripper value, pressing when it closes on an object;
4. the world steps; scripted object motion and injected faults act; FCL checks the arm
   (and what it holds) against the step's obstacles: a collision fails the step.

Steps hand over to their successor before they end, with position, velocity and
acceleration (no stop), except where the successor opens or closes the gripper: there
the movement runs to its end (:data:`SWITCH` otherwise).  At each switch the finished
step's effects are checked (:mod:`.monitor`); effects that take time to show (water
coming to rest in a cup, an object settling) are re-checked for up to :data:`GRACE`
seconds while the next step runs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from oacplan.dmp import Sequencer
from oacplan.dmp._dmp import DEFAULT_PHASE_STOP_GAIN
from oacplan.execution.avoidance import GRASP_INFLUENCE, INFLUENCE, coupling_terms
from oacplan.execution.binding import BoundStep, set_down_upright, sets_down
from oacplan.execution.pouring import PourFeedback, is_pour
from oacplan.world.scripted import Script, Waypoint
from oacplan.world.gripper import CLOSING, MAX_OPENING, grip_command

SWITCH = 0.97          # share of tau after which a flowing step hands over
END_PHASE = 0.0101     # phase at which a movement has ended (x(tau) = 0.01)
TIMEOUT = 3.0          # a step taking longer than this many tau (+ 1 s) has failed
GRACE = 1.5            # s an effect may take to show
CHECK_EVERY = 0.1      # s between re-checks of a pending effect
SETTLE = 0.5           # s the arm holds still after the last step
SAMPLE_EVERY = 10      # ticks between logged path samples
HELD = 0.005           # m above the object's width at which the fingers hold it
CLOSING_GAIN = 1.0e5   # 1/m^2: phase stopping while the fingers close (1 cm: 11x slower)


@dataclass
class StepRecord:
    """What one step did: tracking error, clearance, path, outcome."""

    index: int
    start_time: float
    end_time: float | None = None
    outcome: str = "running"
    errors: list[float] = field(default_factory=list)
    min_clearance: float = float("inf")
    nearest: str | None = None
    path: list[list[float]] = field(default_factory=list)
    clearance: list[list[float]] = field(default_factory=list)
    pour: PourFeedback | None = None        # a pouring step's feedback

    def summary(self) -> dict:
        e = np.asarray(self.errors) if self.errors else np.zeros(1)
        extra = {"pour": self.pour.summary()} if self.pour is not None else {}
        return {"step": self.index, "outcome": self.outcome,
                "tracking_error": {"rms": float(np.sqrt(np.mean(e ** 2))),
                                   "max": float(np.max(e))},
                "min_clearance": None if not np.isfinite(self.min_clearance)
                else float(self.min_clearance),
                "nearest_obstacle": self.nearest,
                "duration": float((self.end_time or self.start_time) - self.start_time),
                "path": self.path, "clearance": self.clearance, **extra}


@dataclass
class ChainOutcome:
    """How a chain ended: all steps done, or stopped at a step with a reason."""

    completed: list[int]
    failed: int | None = None
    reason: str = ""
    records: list[StepRecord] = field(default_factory=list)


def changes_gripper(bound: BoundStep) -> bool:
    """Whether a step opens or closes the hand (its predecessor must stop first)."""
    binding = bound.movement.goal.get("gripper")
    return binding is not None and (binding.kind != "keyword"
                                    or binding.value in ("open", "closed"))


def closes_on_object(bound: BoundStep) -> bool:
    """Whether a step closes the open hand on an object (a grasp: its avoidance couples
    only obstacles within :data:`.avoidance.GRASP_INFLUENCE`)."""
    return (bound.start.gripper >= MAX_OPENING - CLOSING
            and bound.goal.gripper < MAX_OPENING - CLOSING)


def keeps_orientation(bound: BoundStep) -> bool:
    binding = bound.movement.goal.get("orientation")
    return binding is not None and binding.kind == "keyword" and binding.value == "start"


def finger_command(bound: BoundStep, state) -> float:
    """The fingers' command from the DMP's opening.

    Opening: wide open at once, so the fingers let go before the hand backs away (the
    taught opening is the fingers' measured one, which lags their command).  Closing
    on an object: the value pressed
    (:func:`oacplan.world.gripper.grip_command`) until the fingers reach the object's
    width; from then on, and through every step that carries it, the command is 0 so
    the fingers squeeze with their force limit, as the teacher held what it carried.
    """
    value = float(state.gripper[0])
    if bound.goal.gripper >= MAX_OPENING - CLOSING:
        return MAX_OPENING
    if bound.start.gripper < MAX_OPENING - CLOSING or value <= bound.goal.gripper + HELD:
        return 0.0
    return grip_command(value, MAX_OPENING)


def phase_stop_gain(bound: BoundStep, state, measured) -> float:
    """Phase stopping gain (1/m^2) for this tick.

    The demonstration is the *measured* hand path of the teacher, so replayed as the
    desired path the arm lags it by its tracking lag, and the fingers would close that
    far short of the object.  While a step's fingers close and have not reached the
    object yet, the phase waits for the arm much harder (:data:`CLOSING_GAIN`), so
    they close where they were taught to.
    """
    closing = (bound.goal.gripper < MAX_OPENING - CLOSING
               and float(state.gripper[0]) < bound.start.gripper - CLOSING
               and measured.opening > bound.goal.gripper + HELD)
    return CLOSING_GAIN if closing else DEFAULT_PHASE_STOP_GAIN


class Executor:
    """Runs chains of bound steps in a world.

    Parameters
    ----------
    world, binder, perception, mirror, arm_geometry
        The world and what reads it (see :mod:`.runner`).
    monitor : Monitor
    log : RunLog
    motions : ScriptedMotions
    perturber : Perturber or None
    progress : callable (step, action, time) or None
    recorder : VideoRecorder or None
    avoid : bool
        Couple the obstacle avoidance into the movement (the collision check runs
        either way).
    """

    def __init__(self, world, binder, perception, mirror, arm_geometry, monitor, log,
                 motions, perturber=None, progress=None, recorder=None, avoid: bool = True):
        self.world = world
        self.binder = binder
        self.perception = perception
        self.mirror = mirror
        self.arm_geometry = arm_geometry
        self.monitor = monitor
        self.log = log
        self.motions = motions
        self.perturber = perturber
        self.progress = progress
        self.recorder = recorder
        self.avoid = avoid
        self.ticks = 0

    def _held(self, bound: BoundStep) -> tuple[str, ...]:
        return (bound.carried,) if bound.carried else ()

    def _clearances(self, bound: BoundStep):
        self.mirror.update()
        self.arm_geometry.update()
        return self.arm_geometry.clearances(self.mirror, bound.obstacles, self._held(bound))

    def _log_start(self, bound: BoundStep, state) -> None:
        self.log.write("step_start", step=bound.index, primitive=bound.primitive,
                       action=bound.action, arguments=list(bound.args),
                       start={"position": state.position, "quaternion": state.quaternion,
                              "gripper": float(state.gripper[0])},
                       goal={"position": bound.goal.position,
                             "quaternion": bound.goal.quaternion,
                             "gripper": bound.goal.gripper},
                       tau=bound.tau, obstacles=bound.obstacles,
                       obstacle_poses={n: {"position": self.perception.pose(n).position,
                                           "radius": self.world.bodies[n].radius,
                                           "height": self.world.bodies[n].height}
                                       for n in bound.obstacles})

    def run(self, steps: list[BoundStep], plan_steps) -> ChainOutcome:
        """Run ``steps`` (bound, in order) as one movement; ``plan_steps`` are the
        planner's steps (their effects are checked)."""
        world, dt = self.world, self.world.dt
        if sets_down(steps[0]):         # it holds the object now: see how
            set_down_upright(world, steps[0])
        sequencer = Sequencer()
        for k, bound in enumerate(steps):
            # a pour comes to rest upright: its water settles, the next tilt starts level
            bound.stop = (k + 1 == len(steps) or changes_gripper(steps[k + 1])
                          or is_pour(bound.movement))
            # By phase, not time: under phase stopping a lagging arm is waited for.
            sequencer.append(bound.dmp, tau=bound.tau,
                             switch_phase=END_PHASE if bound.stop else
                             float(np.exp(-bound.dmp.linear.alpha_x * SWITCH)),
                             goal_position=bound.goal.position,
                             goal_quaternion=bound.goal.quaternion,
                             goal_gripper=[bound.goal.gripper])
        arm = world.arm.state()
        state = sequencer.initial_state(start_position=arm.position,
                                        start_quaternion=arm.orientation,
                                        start_gripper=[arm.opening],
                                        start_velocity=arm.linear_velocity,
                                        start_angular_velocity=arm.angular_velocity)
        outcome = ChainOutcome([])
        record = StepRecord(steps[0].index, world.time)
        outcome.records.append(record)
        self._log_start(steps[0], state.state)
        self.motions.start()
        pending: list[tuple[int, float]] = []       # (chain position, deadline)
        record.pour = pour = self._pour(steps[0])
        clearances = self._clearances(steps[0])
        next_check = world.time
        while True:
            k = state.index
            bound = steps[k]
            cs = state.state
            measured = world.arm.state()
            held = pour is not None and pour.holds(cs.linear.phase, dt)
            if not held:
                goal = self.binder.goal_position(bound)
                terms = coupling_terms(clearances, cs.position, bound.tau, cs.linear.phase,
                                       GRASP_INFLUENCE if closes_on_object(bound) else
                                       INFLUENCE) if self.avoid else []
                if k + 1 < len(steps) and keeps_orientation(steps[k + 1]):
                    # "start": the successor keeps the hand's orientation when it starts
                    sequencer.set_goal(k + 1, goal_quaternion=cs.quaternion)
                # where the movement has the hand: less the pour's shift for its pourer
                actual = measured.position - (pour.shift if pour is not None else 0.0)
                # a place's orientation goal moved at its switch (binding.set_down_upright)
                state = sequencer.step(state, dt, goal_position=goal,
                                       goal_quaternion=bound.goal.quaternion
                                       if sets_down(bound) else None,
                                       coupling=terms or None, actual_position=actual,
                                       phase_stop_gain=phase_stop_gain(bound, cs, measured))
            if state.index != k:              # switch: step k is done, k + 1 starts
                record.end_time = world.time
                record.outcome = "ok"
                self._end(bound, record)
                pending.append((k, world.time + GRACE))
                outcome.completed.append(k)
                bound = steps[state.index]
                self.binder.restart(bound, type(bound.start)(state.state.position.copy(),
                                                             state.state.quaternion.copy(),
                                                             float(state.state.gripper[0])))
                record = StepRecord(bound.index, world.time)
                outcome.records.append(record)
                self._log_start(bound, state.state)
                record.pour = pour = self._pour(bound)
            cs = state.state
            # held: the phase waits, the hand stays where the movement is (at rest there)
            velocity = (np.zeros(3), np.zeros(3)) if held else (cs.velocity,
                                                                cs.angular_velocity)
            position, quaternion = (pour.command(cs.position, cs.quaternion)
                                    if pour is not None else (cs.position, cs.quaternion))
            world.controller.tick(position, quaternion, finger_command(bound, cs),
                                  *velocity, state=measured)
            world.step()
            self.ticks += 1
            self.motions.tick()
            if self.perturber is not None:
                self.perturber.tick(bound.index, world.time - record.start_time)
            if self.recorder is not None:
                self.recorder.tick()
            tcp = world.arm.tcp_pose()[0]
            record.errors.append(float(np.linalg.norm(position - tcp)))
            clearances = self._clearances(bound)
            nearest = min(clearances, key=lambda c: c.distance, default=None)
            if nearest is not None and nearest.distance < record.min_clearance:
                record.min_clearance, record.nearest = nearest.distance, nearest.obstacle
            if self.ticks % SAMPLE_EVERY == 0:
                record.path.append([round(world.time, 4), *np.round(tcp, 4).tolist()])
                if nearest is not None:
                    record.clearance.append([round(world.time, 4),
                                             round(nearest.distance, 5)])
            if nearest is not None and nearest.distance <= 0.0:
                self.log.write("collision", step=bound.index, obstacle=nearest.obstacle,
                               part=nearest.part, penetration=-nearest.distance,
                               point=nearest.on_obstacle)
                record.end_time, record.outcome = world.time, "collision"
                self._end(bound, record)
                self._hold()
                return self._failed(outcome, bound.index,
                                    f"step {bound.index + 1} {bound.describe()}: the "
                                    f"{nearest.part} hit {nearest.obstacle}")
            if world.time - record.start_time > TIMEOUT * bound.tau + 1.0:
                record.end_time, record.outcome = world.time, "timeout"
                self._end(bound, record)
                self._hold()
                return self._failed(outcome, bound.index,
                                    f"step {bound.index + 1} {bound.describe()}: the arm "
                                    f"did not follow the movement (phase stopped, tracking "
                                    f"error {1e3 * record.errors[-1]:.0f} mm)")
            if self.progress is not None and self.ticks % 60 == 0:
                self.progress(bound.index, bound.action, world.time)
            if pending and world.time >= next_check:
                next_check = world.time + CHECK_EVERY
                failure = self._check_pending(pending, steps, plan_steps)
                if failure is not None:
                    record.end_time, record.outcome = world.time, "aborted"
                    self._end(bound, record)
                    self._hold()
                    return self._failed(outcome, failure[0], failure[1])
            if state.index + 1 == len(steps) and state.state.linear.phase <= END_PHASE:
                break
        record.end_time, record.outcome = world.time, "ok"
        self._end(steps[-1], record)
        self._hold(SETTLE)
        outcome.completed.append(len(steps) - 1)
        pending.append((len(steps) - 1, world.time + GRACE))
        while pending:
            failure = self._check_pending(pending, steps, plan_steps, final=True)
            if failure is not None:
                return self._failed(outcome, failure[0], failure[1])
            if pending:
                self._hold(CHECK_EVERY)
        return outcome

    def _failed(self, outcome: ChainOutcome, index: int, reason: str) -> ChainOutcome:
        outcome.failed, outcome.reason = index, reason
        return outcome

    def _check_pending(self, pending, steps, plan_steps, final: bool = False):
        """Check pending effects; drop those that hold; a failure past its deadline."""
        observed = self.monitor.observe()
        for item in list(pending):
            k, deadline = item
            check = self.monitor.check(steps[k].index, plan_steps[k], observed)
            if check.ok or self.world.time >= deadline:
                pending.remove(item)
                self.log.write("check", **check.to_json())
                if not check.ok:
                    return (steps[k].index, f"step {steps[k].index + 1} "
                            f"{steps[k].describe()}: expected "
                            f"{', '.join(check.mismatches)}")
        return None

    def _pour(self, bound: BoundStep) -> PourFeedback | None:
        """The feedback of a pouring step (None for any other step)."""
        if not is_pour(bound.movement) or bound.carried is None:
            return None
        receptacle = self.binder.argument(bound, bound.movement.goal["position"].variable)
        return PourFeedback(self.world, bound.carried, receptacle, bound.demo,
                            bound.dmp.linear.alpha_x, self.monitor.share)

    def _end(self, bound: BoundStep, record: StepRecord) -> None:
        self.log.write("step_end", primitive=bound.primitive, action=bound.action,
                       arguments=list(bound.args), tau=bound.tau, **record.summary())

    def back_off(self, position, orientation) -> None:
        """Go to the start posture's pose before a replan; a closed hand (it may hold
        a bottle of water) keeps its orientation."""
        closed = self.world.arm.opening() < MAX_OPENING - CLOSING
        self.go_to(position, self.world.arm.tcp_pose()[1] if closed else orientation)

    def go_to(self, position, orientation, seconds: float = 2.0) -> None:
        """Move the hand to a pose along a minimum-jerk path (backing off to the start
        posture before a replan), the fingers as they are."""
        world = self.world
        p, q = world.arm.tcp_pose()
        opening = world.arm.opening()
        command = 0.0 if opening < MAX_OPENING - CLOSING else opening
        script = Script(p, q, command, [Waypoint(np.asarray(position), np.asarray(orientation),
                                                  command, seconds)])
        start = world.time
        while world.time - start < seconds + SETTLE - 1e-9:
            s = script(world.time - start)
            world.controller.tick(s.position, s.orientation, command, s.velocity,
                                  s.angular_velocity)
            world.step()
            self.motions.tick()
            if self.recorder is not None:
                self.recorder.tick()

    def _hold(self, seconds: float = 0.3) -> None:
        """Hold the hand where it is (measured) for ``seconds``."""
        world = self.world
        p, q = world.arm.tcp_pose()
        opening = world.arm.opening()
        command = 0.0 if opening < MAX_OPENING - CLOSING else opening
        for _ in range(int(round(seconds / world.dt))):
            world.controller.tick(p, q, command)
            world.step()
            self.motions.tick()
            if self.recorder is not None:
                self.recorder.tick()
