"""Plan and execute a task end to end: plan, bind, run, monitor, replan; the run log.

>>> from oacplan.execution import RunOptions, run_task
>>> result = run_task("domains/pick_and_place.yaml", RunOptions(seed=0, log="run.jsonl"))
>>> result.success, result.reason                                      # doctest: +SKIP

The world is built from the task file's objects (``randomize`` jitters each pose within
its place's radius and turns it about the vertical, seeded, so the plan stays valid);
after that nothing reads the file's poses again, only perception.  Each plan is bound
step by step -- the first from the robot's state now, each next one from its
predecessor's goal -- and run as one sequenced movement (:mod:`.executor`), except that
a step starting far below where its movement was taught to start (a grasp after a
release) begins a new chain from the start posture (:func:`run_plan`).  When a
step fails (a check of its effects, or a collision), the world's state becomes the new
initial state and the planner replans (:mod:`.budget`: at most ``max_replans`` times
after steps that failed); the hand first backs off to its start posture.
"""

from __future__ import annotations

import signal
import time
from dataclasses import dataclass, field
from pathlib import Path

from oacplan.execution.behaviours import BEHAVIOURS
from oacplan.execution.binding import Binder, learned_movements
from oacplan.execution.budget import ReplanBudget
from oacplan.execution.chains import run_plan
from oacplan.execution.exclusions import Attempt, Exclusion, excluding, original_step
from oacplan.execution.executor import Executor
from oacplan.execution.feasibility import FeasibilityCheck
from oacplan.execution.interrupts import deferred, signal_number
from oacplan.execution.monitor import Monitor
from oacplan.execution.parameters import ExecutionParameters
from oacplan.execution.places import stand_in_places, stranded
from oacplan.execution.recorders import Recorder, Recorders
from oacplan.execution.runlog import RunLog
from oacplan.execution.simulation import ScriptedMotions, Simulation, read_simulation
from oacplan.execution.video import check_video_path
from oacplan.oac import Task, load_task
from oacplan.oac.diagnosis import out_of_reach
from oacplan.outputs import check_file
from oacplan.planning.fact import fact_text
from oacplan.planning.planner import DEFAULT_PLANNER, NoPlan, plan
from oacplan.planning.schema import Problem
from oacplan.world import ObjectSpec, World
from oacplan.world.arm_geometry import ArmGeometry
from oacplan.world.geometry import GeometryMirror
from oacplan.world.perception import Perception
from oacplan.world.placement import object_specs

MAX_REPLANS = 3


@dataclass
class RunOptions:
    """How to run a task (the ``oacplan run`` options)."""

    seed: int = 0
    planner: str = DEFAULT_PLANNER
    gui: bool = False
    log: str | Path | None = None
    video: str | Path | None = None
    rerun: str | Path | bool | None = None    # a .rrd path, or True: spawn the viewer
    perturb: str | None = None       # a drawn fault: push, move or knock (perturb.KINDS)
    randomize: bool = False
    max_replans: int = MAX_REPLANS
    avoid: bool = True               # Pastor eq. 10 coupling on (the check runs anyway)
    progress: object = None          # callable(step, action, simulated time)
    faults: list = field(default_factory=list)   # explicit faults (see perturb.Fault)
    parameters: ExecutionParameters = field(default_factory=ExecutionParameters)
    feasibility: bool = True         # check each chain's geometry before it runs


@dataclass
class RunResult:
    """The outcome of a run and where the time went (wall seconds)."""

    success: bool
    reason: str
    goal: dict[str, bool]
    replans: int
    steps: int
    planning: float
    binding: float
    execution: float
    check: float            # the geometric check of the chains before they ran
    simulated: float
    records: list[dict]

    @property
    def real_time_factor(self) -> float:
        return self.simulated / self.execution if self.execution > 0 else float("inf")


@dataclass
class PreparedRun:
    """Everything a run reads, loaded and checked, before it writes anything."""

    task: Task
    options: RunOptions
    simulation: Simulation
    objects: list[ObjectSpec]
    movements: dict
    rerun: Path | None = None       # the recording's checked path (None: the viewer)


def input_files(task: Task) -> set[Path]:
    """Every file a run of ``task`` reads: the task, scene, library, primitives, the
    movements' demonstrations and DMPs, the object kinds (no output may replace one)."""
    files = {task.file, task.scene.file, task.library.file}
    for primitive in task.library.primitives.values():
        files.add(primitive.file)
    for variant in task.library.variants.values():
        movement = variant.movement
        files.update(path for path in (movement.demo, movement.dmp) if path is not None)
        files.update(example.file for example in movement.examples)
    files.update(task.scene.objects_dir.glob("*.yaml"))
    return files


def check_behaviours(task: Task) -> None:
    """Every primitive's behaviour is a known one and fits its movement (at the
    primitive file's ``behaviour:``)."""
    for variant in task.library.variants.values():
        kind = BEHAVIOURS.get(variant.behaviour)
        mark = variant.behaviour_mark
        if kind is None:
            raise mark.error(f"unknown behaviour '{variant.behaviour}' (known: "
                             f"{', '.join(BEHAVIOURS)})", "behaviour")
        problem = kind.check(variant.movement)
        if problem is not None:
            raise mark.error(problem, "behaviour")


def prepare(path_or_task, options: RunOptions) -> PreparedRun:
    """Load and check everything a run will read -- the task, its ``simulation``
    section, the objects against the world's rules, every movement a plan could bind --
    and every path it will write; :class:`InputError` at the first problem, with
    nothing written and no simulator started."""
    task = path_or_task if not isinstance(path_or_task, (str, Path)) else load_task(path_or_task)
    simulation = read_simulation(task)
    objects = object_specs(task.objects, task.scene, options.randomize, options.seed)
    check_behaviours(task)
    movements = learned_movements(task)
    inputs = input_files(task)
    if options.log:
        check_file(options.log, "--log", inputs)
    if options.video:
        check_video_path(options.video, inputs)
    rerun = None
    if options.rerun:
        from oacplan.viz import check_target
        rerun = check_target(options.rerun, "--rerun", inputs)
    return PreparedRun(task, options, simulation, objects, movements, rerun)


def supports(task: Task) -> list[str]:
    """The task's objects other things stand at (the library's place role: coasters)."""
    vocabulary = task.library.vocabulary
    if "at" not in vocabulary.signatures:
        return []
    role = vocabulary.signatures["at"][1]
    return [name for name, obj in task.objects.items() if vocabulary.fits(obj.type, role)]


class _Run:
    """One run's world, readers and log."""

    def __init__(self, prepared: PreparedRun, world: World, log: RunLog):
        task, options = prepared.task, prepared.options
        self.task, self.options, self.world, self.log = task, options, world, log
        self.replans = 0
        self.budget = ReplanBudget(options.max_replans,
                                   options.parameters.feasibility.max_replans)
        self.perception = Perception(self.world)
        self.mirror = GeometryMirror(self.perception)
        self.arm = ArmGeometry(self.world.arm)
        self.binder = Binder(task, self.world, self.perception, prepared.movements,
                             options.parameters)
        self.monitor = Monitor(self.world, task.domain, task.problem,
                               prepared.simulation.fill_share, supports(task),
                               task.library.bookkeeping)
        self.motions = ScriptedMotions(self.world, prepared.simulation.motions)
        recorders: list[Recorder] = []
        if options.video:
            from oacplan.execution.video import VideoRecorder
            recorders.append(VideoRecorder(self.world, options.video))
        if options.rerun:
            from oacplan.viz import RunRecorder
            recorders.append(RunRecorder(self.world, self.log, prepared.rerun))
        self.recorder = Recorders(recorders) if recorders else None
        self.perturber = None
        if options.perturb is not None or options.faults:
            from oacplan.execution.perturb import Perturber
            self.perturber = Perturber(self.world, options.seed, options.faults,
                                       random=options.perturb, log=self.log,
                                       reach=task.library.geometry.arm_reach,
                                       parameters=options.parameters.faults)
        self.executor = Executor(self.world, self.binder, self.perception, self.mirror,
                                 self.arm, self.monitor, self.log, self.motions,
                                 self.perturber, options.progress, self.recorder,
                                 options.avoid, options.parameters)
        self.feasibility = FeasibilityCheck(world, options.parameters, options.avoid) \
            if options.feasibility else None
        self.exclusions: list[Exclusion] = []
        # ground action -> how it failed (a step is not run again as it failed: not in
        # the same state with its objects where they stood)
        self.failures: dict[tuple[str, tuple[str, ...]], Attempt] = {}
        # where each object stood when the running chain was bound
        self.bound_where: dict[str, tuple[float, ...]] = {}
        # the arm as the movements were taught to start (each chain after the first does)
        self.start_posture = world.arm.state()

    @property
    def home(self) -> tuple:
        """The start posture's hand pose (position, orientation): where each chain after
        the first starts and where the hand backs off to before a replan."""
        return self.start_posture.position, self.start_posture.orientation

    def close(self) -> None:
        if self.feasibility is not None:
            self.feasibility.close()


def run_task(path_or_task, options: RunOptions | None = None) -> RunResult:
    """Plan and execute a task; see the module docstring.

    Raises
    ------
    InputError
        Bad input (the task, its library, its ``simulation`` section, an output path),
        found before anything is written (:func:`prepare`).
    OutputError
        The log or video could not be written during the run.
    KeyboardInterrupt
        After the log's ``done`` record (``interrupted``) is written; one that comes
        after the run's own ``done`` record (as the run closes) leaves the log as it is.
    """
    options = options or RunOptions()
    prepared = prepare(path_or_task, options)
    world, log, run = None, None, None
    try:
        # the arm's visual meshes only for what looks at it (the GUI, a video camera)
        world = run_world = World(prepared.objects, scene=prepared.task.scene,
                                  gui=options.gui, visuals=bool(options.video))
        # The log and its first record come into being with interrupts deferred, inside
        # this try: a stopped run leaves no log, or one that ends with its done record.
        with deferred():
            log = RunLog(options.log, clock=lambda: run_world.time)
            log.write("start", task=str(prepared.task.file), seed=options.seed,
                      planner=options.planner, perturb=options.perturb,
                      randomize=options.randomize)
        run = _Run(prepared, world, log)
        result = _plan_and_execute(run)
        if run.recorder is not None:
            run.recorder.close()
        return result
    except KeyboardInterrupt as interrupt:
        # after the done record (the signal came as the run closed) the log stands
        if log is not None and not log.ended:
            log.write("done", success=False, reason="interrupted", goal={},
                      replans=run.replans if run is not None else 0, interrupted=True,
                      signal=signal.Signals(signal_number(interrupt)).name)
        raise
    finally:
        if run is not None:
            run.close()
        if log is not None:
            log.close()
        if world is not None:
            world.close()


def _exclusions(run: _Run, steps, outcome, failed_in: frozenset, state: set,
                why: str) -> list[Exclusion]:
    """What the next plan may not do: every step predicted to be blocked so far, while
    its obstacle stands where it stood (an obstacle moved away and back blocks it
    again); any step that failed before in the state replanned from now."""
    if outcome.failed is not None and outcome.infeasible is None:
        step = steps[outcome.failed]
        run.failures[(step.action, tuple(step.args))] = Attempt(
            failed_in, {a: run.bound_where[a] for a in step.args if a in run.bound_where})
    now = frozenset(state)
    where = {name: tuple(run.perception.pose(name).position[:2]) for name in run.world.bodies}
    tolerance = run.options.parameters.chain.grasp_tolerance
    kept = list(run.exclusions)
    if outcome.infeasible is not None:
        step, blocked = steps[outcome.failed], outcome.infeasible
        place = next((f[2] for f in state if f[0] == "at" and f[1] == blocked.blocker), None)
        new = Exclusion(step.action, outcome.excluded or tuple(step.args), why,
                        blocked.blocker, place)
        if not any((e.action, e.args, e.obstacle, e.place) ==
                   (new.action, new.args, new.obstacle, new.place) for e in kept):
            kept.append(new)
    for (action, args), attempt in run.failures.items():
        if attempt.repeated_by(now, where, tolerance) and \
                not any(e.action == action and e.args == args for e in kept):
            kept.append(Exclusion(action, args, "it failed in this state before"))
    return kept


def _plan_and_execute(run: _Run) -> RunResult:
    """Plan, execute and replan until the goal holds or replanning gives up."""
    task, options = run.task, run.options
    timing = {"planning": 0.0, "binding": 0.0, "execution": 0.0, "feasibility": 0.0}
    log, monitor = run.log, run.monitor
    success, reason, total_steps = False, "", 0
    problem = task.problem
    while True:
        clock = time.perf_counter()
        try:
            result = plan(*excluding(task.domain, problem, run.exclusions), options.planner)
        except NoPlan as failure:
            timing["planning"] += time.perf_counter() - clock
            reason = _no_plan_reason(run, failure)
            break
        timing["planning"] += time.perf_counter() - clock
        result.steps = [original_step(s) for s in result.steps]
        log.write("plan", steps=[str(s) for s in result.steps], cost=result.cost,
                  planner=result.planner, optimal=result.optimal,
                  expanded=result.expanded, generated=result.generated,
                  time_s=result.time_s)
        if run.perturber is not None:
            run.perturber.draw(len(result.steps))
        if not result.steps:
            values = monitor.goal_values()
            success = all(values.values())
            reason = "" if success else "the plan is empty but the goal does not hold"
            break
        outcome = run_plan(run, result.steps, timing)
        total_steps += len(outcome.records)
        values = monitor.goal_values()
        if outcome.failed is None and all(values.values()):
            success = True
            break
        why = outcome.reason or ("the goal does not hold: " + ", ".join(
            f for f, v in values.items() if not v))
        if not run.budget.spend(sum(values.values()), outcome.infeasible is not None):
            reason = f"gave up after {run.replans} replans: {why}"
            break
        problem = _replan(run, result.steps, outcome, why)
    values = monitor.goal_values()
    log.write("done", success=success, reason=reason, goal=values, replans=run.replans,
              interrupted=False, timing=timing)
    return RunResult(success, reason, values, run.replans, total_steps, timing["planning"],
                     timing["binding"], timing["execution"], timing["feasibility"],
                     run.world.time,
                     list(log.records))


def _no_plan_reason(run: _Run, failure: NoPlan) -> str:
    """Why there is no plan, with what stands out of reach or at no place."""
    reason = f"no plan: {failure.message}"
    reason += "".join(f"; {hint}" for hint in out_of_reach(run.task))
    if run.replans:
        reason += "".join(f"; {where}" for where in
                          stranded(run.world, run.task, run.monitor.expected))
    if run.exclusions:
        reason += "; ruled out: " + ", ".join(e.describe() for e in run.exclusions)
    return reason


def _replan(run: _Run, steps, outcome, why: str) -> Problem:
    """Count and log a replan; the problem from the world's state now."""
    monitor = run.monitor
    run.replans += 1
    failed_in = frozenset(monitor.expected)
    # Back off to the start posture: the movements were taught from there, and
    # a hand stuck at an obstacle must leave it before anything else.
    run.executor.back_off(*run.home)
    state = monitor.world_state()
    static, places = stand_in_places(run.world, run.task, state)
    if places:          # observed again: the new places' at and clear
        state = monitor.world_state()
    problem = monitor.replan_problem(state, places, static)
    state = monitor.expected
    run.exclusions = _exclusions(run, steps, outcome, failed_in, state, why)
    run.log.write("replan", count=run.replans, reason=why,
                  init=sorted(fact_text(f) for f in state),
                  excluded=[e.to_json() for e in run.exclusions])
    return problem
