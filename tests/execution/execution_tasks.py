"""Short task files for the execution tests (the shipped scene and library)."""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def write_task(directory: Path, name: str, objects: str, goal: str, extra: str = "",
               library: Path = ROOT / "library") -> Path:
    path = directory / f"{name}.yaml"
    path.write_text(f"name: {name}\nscene: {ROOT / 'sim/scenes/table.yaml'}\n"
                    f"library: {library}\nobjects:\n{objects}goal:\n{goal}{extra}",
                    encoding="utf-8")
    return path


def side_grasps_only(directory: Path) -> Path:
    """The shipped library without the grasp and place from above, in ``directory``
    (its demonstrations and DMPs linked): where a test is about what the planner does
    when a side grasp is blocked, not about the way round it from above."""
    library = directory / "side_library"
    (library / "primitives").mkdir(parents=True)
    shipped = ROOT / "library"
    (library / "library.yaml").write_text((shipped / "library.yaml").read_text())
    for folder in ("demos", "dmps"):
        (library / folder).symlink_to(shipped / folder)
    for primitive in (shipped / "primitives").glob("*.yaml"):
        if "from_above" not in primitive.stem:
            (library / "primitives" / primitive.name).write_text(primitive.read_text())
    return library


@contextmanager
def first_chain(task: Path, approaches: dict | None = None, parameters=None):
    """A run of ``task`` (seed 0) set up in its world, its plan and the plan bound as one
    chain with ``approaches`` (plan index -> :class:`~oacplan.execution.approaches.
    Approach`): ``(run, steps, chain)``, the runner's :class:`_Run` closed after;
    ``parameters``: the run's :class:`~oacplan.execution.parameters.ExecutionParameters`
    (None: the defaults)."""
    from oacplan.execution import RunOptions
    from oacplan.execution.chains import bind_plan
    from oacplan.execution.runlog import RunLog
    from oacplan.execution.runner import _Run, prepare
    from oacplan.planning.planner import plan
    from oacplan.world import World

    options = RunOptions(seed=0) if parameters is None else \
        RunOptions(seed=0, parameters=parameters)
    prepared = prepare(task, options)
    with World(prepared.objects, scene=prepared.task.scene) as world:
        run = _Run(prepared, world, RunLog(None))
        try:
            steps = plan(prepared.task.domain, prepared.task.problem).steps
            yield run, steps, bind_plan(run.binder, world, steps, run.monitor.expected, 0,
                                        approaches)
        finally:
            run.close()


def predicted_first_step(task: Path, approaches: dict | None = None, parameters=None):
    """The plan of ``task`` (seed 0) and its first step's predicted geometry
    (:class:`~oacplan.execution.prediction.StepGeometry`), bound with ``approaches``
    (with ``parameters``: see :func:`first_chain`)."""
    steps, geometry = predicted_steps(task, approaches, parameters)
    return steps, geometry[0]


def predicted_steps(task: Path, approaches: dict | None = None, parameters=None):
    """The plan of ``task`` (seed 0) and its steps' predicted geometry, the plan bound as
    one chain with ``approaches`` (with ``parameters``: see :func:`first_chain`)."""
    with first_chain(task, approaches, parameters) as (run, steps, chain):
        return steps, run.feasibility.predict(chain).steps


def executed_first_chain(task: Path, approaches: dict, parameters=None) -> list[dict]:
    """The plan of ``task`` (seed 0) bound with ``approaches`` and run in the simulator
    as one chain, unchecked (with ``parameters``: see :func:`first_chain`): each step's
    summary (its ``step_end`` fields)."""
    with first_chain(task, approaches, parameters) as (run, steps, chain):
        return [r.summary() for r in run.executor.run(chain, steps).records]


def looked_ahead(task: Path, approaches: dict, following, parameters=None):
    """The plan of ``task`` (seed 0) bound with ``approaches`` as one chain, predicted
    with a look-ahead to ``following`` (a plan step, after the chain), then run in the
    simulator, unchecked, and the arm taken to its start posture: the prediction, the
    chain's outcomes, the objects' poses then and ``following`` bound and predicted as
    it would be then (its :class:`~oacplan.execution.prediction.StepGeometry`; with
    ``parameters``: see :func:`first_chain`)."""
    from oacplan.execution.chains import _prediction, bind_plan

    with first_chain(task, approaches, parameters) as (run, steps, chain):
        prediction = _prediction(run, chain, {"feasibility": 0.0}, approaches,
                                 (len(steps), following))
        outcomes = [r.summary()["outcome"] for r in run.executor.run(chain, steps).records]
        run.executor.go_to(*run.home)
        poses = run.perception.poses()
        then = bind_plan(run.binder, run.world, [following], set(), len(steps))
        return prediction, outcomes, poses, run.feasibility.predict(then).steps[0]


def taken_another_way(result, excluded: str, actions: list[str]) -> list[dict]:
    """Check that run ``result`` succeeded by the steps ``actions`` (each ``ok``, no
    collision) after its first replan excluded ``excluded`` as predicted blocked; its
    ``step_start`` records."""
    # the world's check: the goal's facts observed (``at`` of objects standing)
    assert result.success, result.reason
    replan = next(r for r in result.records if r["record"] == "replan")
    assert replan["excluded"][0]["action"] == excluded
    assert "predicted to" in replan["reason"]
    starts = [r for r in result.records if r["record"] == "step_start"]
    assert [r["action"] for r in starts] == actions
    ends = [r for r in result.records if r["record"] == "step_end"]
    assert all(r["outcome"] == "ok" for r in ends)
    assert not any(r["record"] == "collision" for r in result.records)
    return starts
