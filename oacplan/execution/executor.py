"""The control loop: a chain of bound steps run as ONE sequenced movement on the arm.

Per control tick (one physics step), for the active step and its behaviour
(:mod:`.behaviours`):

1. perception re-binds the step's goal position (a moving goal, Pastor Fig. 13) and the
   FCL mirror moves the obstacles to their perceived poses;
2. the sequencer (:class:`oacplan.dmp.Sequencer`, Pastor III-C) advances the active DMP
   with the obstacle coupling of Pastor eq. 10 (:mod:`.avoidance`) and phase stopping on
   the measured hand position, so a pushed arm is waited for -- unless the behaviour
   holds the phase (a pour waiting for its water);
3. the task-space controller tracks the pose the behaviour commands for the movement's
   (Pastor IV-C), the fingers get the behaviour's command;
4. the world steps; scripted object motion and injected faults act; FCL checks the arm
   (and what it holds) against the step's obstacles: a collision fails the step.

Steps hand over to their successor before they end, with position, velocity and
acceleration (no stop), except where the successor opens or closes the gripper or the
step itself comes to rest: there the movement runs to its end.  At each switch the
finished step's effects are checked (:mod:`.monitor`); effects that take time to show
(water coming to rest in a cup, an object settling) are re-checked for a grace period
while the next step runs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from oacplan.dmp import Sequencer, SequenceState
from oacplan.execution.avoidance import coupling_terms
from oacplan.execution.binding import BoundStep, Goal
from oacplan.execution.correction import Corrector
from oacplan.execution.parameters import ChainParameters, ExecutionParameters
from oacplan.execution.recorders import TickSample
from oacplan.world.gripper import CLOSING, MAX_OPENING
from oacplan.world.perception import Pose
from oacplan.world.scripted import Script, Waypoint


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
    extra: dict = field(default_factory=dict)      # what its behaviour reports
    correction: float | None = None     # m the hand was brought back (:mod:`.correction`)

    def summary(self) -> dict:
        e = np.asarray(self.errors) if self.errors else np.zeros(1)
        return {"step": self.index, "outcome": self.outcome,
                "tracking_error": {"rms": float(np.sqrt(np.mean(e ** 2))),
                                   "max": float(np.max(e))},
                "min_clearance": None if not np.isfinite(self.min_clearance)
                else float(self.min_clearance),
                "nearest_obstacle": self.nearest,
                "duration": float((self.end_time or self.start_time) - self.start_time),
                "path": self.path, "clearance": self.clearance,
                **({} if self.correction is None else {"correction": self.correction}),
                **self.extra}


@dataclass
class ChainOutcome:
    """How a chain ended: all steps done, or stopped at a step with a reason."""

    completed: list[int]
    failed: int | None = None
    reason: str = ""
    records: list[StepRecord] = field(default_factory=list)
    infeasible: object = None       # the failed step's predicted geometry (not run)
    # the arguments with which the infeasible step is ruled out (None: any)
    excluded: tuple[str | None, ...] = ()


def sequence(steps: list[BoundStep], parameters: ChainParameters) -> Sequencer:
    """The steps as one sequenced movement (Pastor III-C), each handing over to the next
    in flight, or coming to rest first where the next changes the gripper or the step
    itself ends at rest (``BoundStep.stop``)."""
    sequencer = Sequencer()
    for k, bound in enumerate(steps):
        bound.stop = (k + 1 == len(steps) or steps[k + 1].behaviour.changes_gripper
                      or bound.behaviour.comes_to_rest)
        # By phase, not time: under phase stopping a lagging arm is waited for.
        sequencer.append(bound.dmp, tau=bound.tau,
                         switch_phase=parameters.end_phase if bound.stop else
                         float(np.exp(-bound.dmp.linear.alpha_x * parameters.switch)),
                         goal_position=bound.goal.position,
                         goal_quaternion=bound.goal.quaternion,
                         goal_gripper=[bound.goal.gripper])
    return sequencer


class _Chain:
    """The state of one chain while it runs: the sequencer, the active step and its
    record, the effects still to be checked."""

    def __init__(self, steps: list[BoundStep], plan_steps, sequencer: Sequencer,
                 state: SequenceState, corrector: Corrector):
        self.steps, self.plan_steps = steps, plan_steps
        self.sequencer = sequencer
        self.state = state
        self.outcome = ChainOutcome([])
        self.pending: list[tuple[int, float]] = []       # (chain position, deadline)
        self.clearances: list = []
        self.next_check = 0.0
        self.corrector = corrector

    @property
    def active(self) -> BoundStep:
        return self.steps[self.state.index]

    @property
    def record(self) -> StepRecord:
        return self.outcome.records[-1]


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
    recorder : Recorder or None
        Gets a :class:`~oacplan.execution.recorders.TickSample` after every physics step.
    avoid : bool
        Couple the obstacle avoidance into the movement (the collision check runs
        either way).
    parameters : ExecutionParameters
    """

    def __init__(self, world, binder, perception, mirror, arm_geometry, monitor, log,
                 motions, perturber=None, progress=None, recorder=None, avoid: bool = True,
                 parameters: ExecutionParameters = ExecutionParameters()):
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
        self.parameters = parameters
        self.ticks = 0

    # -- a chain ----------------------------------------------------------------------

    def run(self, steps: list[BoundStep], plan_steps) -> ChainOutcome:
        """Run ``steps`` (bound, in order) as one movement; ``plan_steps`` are the
        planner's steps (their effects are checked)."""
        chain = self._start(steps, plan_steps)
        while True:
            failure = self._tick(chain)
            if failure is not None:
                return failure
            if chain.state.index + 1 == len(steps) and \
                    chain.state.cartesian.linear.phase <= self.parameters.chain.end_phase:
                break
        return self._finish(chain)

    def _start(self, steps: list[BoundStep], plan_steps) -> _Chain:
        """The chain's sequencer, from the arm's state now, with its first step begun."""
        steps[0].behaviour.begin(self, steps[0], None)
        sequencer = sequence(steps, self.parameters.chain)
        arm = self.world.arm.state()
        chain = _Chain(steps, plan_steps, sequencer, sequencer.initial_state(
            start_position=arm.position, start_quaternion=arm.orientation,
            start_gripper=[arm.opening], start_velocity=arm.linear_velocity,
            start_angular_velocity=arm.angular_velocity), Corrector(self.parameters.chain))
        chain.outcome.records.append(StepRecord(steps[0].index, self.world.time))
        self._log_start(steps[0], chain.state.cartesian)
        self.motions.start()
        chain.clearances = self._clearances(steps[0])
        chain.next_check = self.world.time
        return chain

    def _tick(self, chain: _Chain) -> ChainOutcome | None:
        """One control tick; the outcome when the chain fails in it."""
        world = self.world
        k, bound, cs = chain.state.index, chain.active, chain.state.cartesian
        measured = world.arm.state()
        held = chain.corrector.active is not None or \
            bound.behaviour.holds(cs.linear.phase, world.dt)
        goal = None
        if not held:
            goal = self.binder.goal_position(bound)       # perceived now (a moving goal)
            self._advance(chain, k, measured, goal)
        if chain.state.index != k:
            self._switch(chain, k)
            goal = None
        bound = chain.active
        # brought back onto where it acts (the movement held: :mod:`.correction`); the
        # goal read only if the behaviour asks for it
        chain.state, correcting = chain.corrector.held(
            chain.state, bound,
            lambda: goal if goal is not None else self.binder.goal_position(bound),
            world.time)
        if chain.corrector.active is not None:
            chain.record.correction = chain.corrector.active.distance
        cs = chain.state.cartesian
        # held: the phase waits, the hand stays where the movement is (at rest there)
        velocity = (np.zeros(3), np.zeros(3)) if held else (cs.velocity, cs.angular_velocity)
        position, quaternion = bound.behaviour.command(cs.position, cs.quaternion)
        fingers = bound.behaviour.finger_command(bound, cs)
        if correcting is not None:          # the fingers stay as the step began
            position, velocity = correcting[0], (correcting[1], np.zeros(3))
            fingers = bound.start.gripper
        world.controller.tick(position, quaternion, fingers, *velocity, state=measured)
        world.step()
        self.ticks += 1
        if correcting is None:
            bound.behaviour.observe(self, bound, cs, measured)
        self.motions.tick()
        if self.perturber is not None:
            self.perturber.tick(bound.index, world.time - chain.record.start_time)
        return self._observe(chain, bound, Pose(position, quaternion))

    def _advance(self, chain: _Chain, k: int, measured, goal: np.ndarray) -> None:
        """The sequencer's step: ``goal`` from perception now, obstacle coupling, phase
        stopping on the measured hand."""
        bound, cs = chain.steps[k], chain.state.cartesian
        behaviour = bound.behaviour
        terms = coupling_terms(chain.clearances, cs.position, bound.tau,
                               behaviour.coupling_scale(bound, cs),
                               bound.influence, self.parameters.avoidance) \
            if self.avoid else []
        if k + 1 < len(chain.steps) and chain.steps[k + 1].follows_hand:
            chain.sequencer.set_goal(k + 1, goal_quaternion=cs.quaternion)
        # where the movement has the hand: less what the behaviour moved it by
        actual = measured.position - behaviour.hand_shift()
        chain.state = chain.sequencer.step(
            chain.state, self.world.dt, goal_position=goal,
            goal_quaternion=behaviour.goal_quaternion(bound), coupling=terms or None,
            actual_position=actual,
            phase_stop_gain=behaviour.phase_stop_gain(bound, cs, measured))

    def _switch(self, chain: _Chain, k: int) -> None:
        """Step ``k`` is done, its successor starts from the hand-over state."""
        world, done = self.world, chain.steps[k]
        record = chain.record
        record.end_time, record.outcome = world.time, "ok"
        self._end(done, record)
        chain.pending.append((k, world.time + self.parameters.chain.grace))
        chain.outcome.completed.append(k)
        bound, hand = chain.active, chain.state.cartesian
        bound.behaviour.begin(self, bound, Goal(hand.position.copy(), hand.quaternion.copy(),
                                                float(hand.gripper[0])))
        chain.outcome.records.append(StepRecord(bound.index, world.time))
        self._log_start(bound, hand)

    def _observe(self, chain: _Chain, bound: BoundStep, commanded: Pose) -> ChainOutcome | None:
        """Tracking, clearance and the checks after a tick; the outcome on a failure."""
        world, record, p = self.world, chain.record, self.parameters.chain
        tcp, tcp_quaternion = world.arm.tcp_pose()
        record.errors.append(float(np.linalg.norm(commanded.position - tcp)))
        chain.clearances = self._clearances(bound)
        nearest = min(chain.clearances, key=lambda c: c.distance, default=None)
        if self.recorder is not None:
            self.recorder.tick(TickSample(world.time, bound.index, commanded,
                                          Pose(tcp, tcp_quaternion), nearest,
                                          bound.demo.position))
        if nearest is not None and nearest.distance < record.min_clearance:
            record.min_clearance, record.nearest = nearest.distance, nearest.obstacle
        if self.ticks % p.sample_every == 0:
            record.path.append([round(world.time, 4), *np.round(tcp, 4).tolist()])
            if nearest is not None:
                record.clearance.append([round(world.time, 4), round(nearest.distance, 5)])
        if nearest is not None and nearest.distance <= 0.0:
            self.log.write("collision", step=bound.index, obstacle=nearest.obstacle,
                           part=nearest.part, penetration=-nearest.distance,
                           point=nearest.on_obstacle)
            return self._abort(chain, bound, "collision", bound.index,
                               f"step {bound.index + 1} {bound.describe()}: the "
                               f"{nearest.part} hit {nearest.obstacle}")
        if world.time - record.start_time > p.timeout * bound.tau + 1.0:
            return self._abort(chain, bound, "timeout", bound.index,
                               f"step {bound.index + 1} {bound.describe()}: the arm did "
                               f"not follow the movement (phase stopped, tracking error "
                               f"{1e3 * record.errors[-1]:.0f} mm)")
        if self.progress is not None and self.ticks % 60 == 0:
            self.progress(bound.index, bound.action, world.time)
        if chain.pending and world.time >= chain.next_check:
            chain.next_check = world.time + p.check_every
            failure = self._check_pending(chain)
            if failure is not None:
                return self._abort(chain, bound, "aborted", *failure)
        return None

    def _abort(self, chain: _Chain, bound: BoundStep, outcome: str, index: int,
               reason: str) -> ChainOutcome:
        record = chain.record
        record.end_time, record.outcome = self.world.time, outcome
        self._end(bound, record)
        self._hold()
        return self._failed(chain.outcome, index, reason)

    def _finish(self, chain: _Chain) -> ChainOutcome:
        """The last step has ended: hold still, check what is still pending."""
        steps, p = chain.steps, self.parameters.chain
        record = chain.record
        record.end_time, record.outcome = self.world.time, "ok"
        self._end(steps[-1], record)
        self._hold(p.settle)
        chain.outcome.completed.append(len(steps) - 1)
        chain.pending.append((len(steps) - 1, self.world.time + p.grace))
        while chain.pending:
            failure = self._check_pending(chain, final=True)
            if failure is not None:
                return self._failed(chain.outcome, *failure)
            if chain.pending:
                self._hold(p.check_every)
        return chain.outcome

    def _failed(self, outcome: ChainOutcome, index: int, reason: str) -> ChainOutcome:
        outcome.failed, outcome.reason = index, reason
        return outcome

    def _check_pending(self, chain: _Chain, final: bool = False):
        """Check pending effects; drop those that hold; a failure past its deadline."""
        observed = self.monitor.observe()
        steps = chain.steps
        for item in list(chain.pending):
            k, deadline = item
            check = self.monitor.check(steps[k].index, chain.plan_steps[k], observed)
            if check.ok or self.world.time >= deadline:
                chain.pending.remove(item)
                self.log.write("check", **check.to_json())
                if not check.ok:
                    return (steps[k].index, f"step {steps[k].index + 1} "
                            f"{steps[k].describe()}: expected "
                            f"{', '.join(check.mismatches)}")
        return None

    # -- per step ---------------------------------------------------------------------

    def _held(self, bound: BoundStep) -> tuple[str, ...]:
        return (bound.carried,) if bound.carried else ()

    def _clearances(self, bound: BoundStep):
        self.mirror.update()
        self.arm_geometry.update()
        return self.arm_geometry.clearances(self.mirror, bound.obstacles, self._held(bound),
                                            couple=bound.influence)

    def _log_start(self, bound: BoundStep, state) -> None:
        approach = bound.approach.to_json()
        self.log.write("step_start", step=bound.index, primitive=bound.primitive,
                       behaviour=bound.behaviour.name, action=bound.action,
                       arguments=list(bound.args),
                       start={"position": state.position, "quaternion": state.quaternion,
                              "gripper": float(state.gripper[0])},
                       goal={"position": bound.goal.position,
                             "quaternion": bound.goal.quaternion,
                             "gripper": bound.goal.gripper},
                       tau=bound.tau, obstacles=bound.obstacles,
                       obstacle_poses={n: {"position": self.perception.pose(n).position,
                                           "radius": self.world.bodies[n].radius,
                                           "height": self.world.bodies[n].height}
                                       for n in bound.obstacles},
                       **({"approach": approach} if approach else {}))

    def _end(self, bound: BoundStep, record: StepRecord) -> None:
        error = bound.behaviour.goal_error(self, bound)
        if record.outcome == "ok":
            record.outcome = bound.behaviour.outcome(error)
        record.extra = {"goal_error": {"position_mm": round(1e3 * error[0], 2),
                                       "angle_deg": round(float(np.degrees(error[1])), 2)},
                        **bound.behaviour.summary()}
        self.log.write("step_end", primitive=bound.primitive, action=bound.action,
                       arguments=list(bound.args), tau=bound.tau, **record.summary())

    # -- between chains ---------------------------------------------------------------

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
        while world.time - start < seconds + self.parameters.chain.settle - 1e-9:
            s = script(world.time - start)
            world.controller.tick(s.position, s.orientation, command, s.velocity,
                                  s.angular_velocity)
            self._step_world(Pose(s.position, s.orientation))

    def _hold(self, seconds: float = 0.3) -> None:
        """Hold the hand where it is (measured) for ``seconds``."""
        world = self.world
        p, q = world.arm.tcp_pose()
        opening = world.arm.opening()
        command = 0.0 if opening < MAX_OPENING - CLOSING else opening
        for _ in range(int(round(seconds / world.dt))):
            world.controller.tick(p, q, command)
            self._step_world(Pose(p, q))

    def _step_world(self, commanded: Pose) -> None:
        """One physics step outside a movement: scripted motion and the recorder go on."""
        self.world.step()
        self.motions.tick()
        if self.recorder is not None:
            self.recorder.tick(TickSample(self.world.time, None, commanded,
                                          Pose(*self.world.arm.tcp_pose())))
