"""One run of an evaluation: what to run (:class:`RunSpec`) and its record (:func:`execute`).

:func:`execute` is what a worker process runs, on whichever backend: it writes the task
file into a folder of its own (a generated task names the worker's own scene and
library, so a remote worker needs nothing from the driver's disk), runs it through the
public API (:func:`oacplan.execution.run_task`) and returns the run's record, plain JSON
data.  Every field but ``wall`` follows from the spec alone; ``wall`` holds how the run
went on the machine (seconds, attempts, host), the one field that differs between
backends (:func:`without_wall`).
"""

from __future__ import annotations

import platform
import tempfile
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from oacplan.errors import InputError
from oacplan.evaluation.failures import Event, failure_events
from oacplan.evaluation.generator import (
    ROOT,
    SHIPPED_LIBRARY,
    SHIPPED_SCENE,
    GeneratedTask,
)

if TYPE_CHECKING:
    from oacplan.execution import RunResult

SHIPPED_TASKS = ROOT / "domains"
HELD_OUT_SHIPPED = 1000     # shipped-task seeds from here on are never tuned on (issue 14)
WALL = "wall"


@dataclass(frozen=True)
class RunSpec:
    """What one run runs.

    Attributes
    ----------
    run : int
        Its number in the evaluation (0-based, the order of the seeds).
    seed : int
        The run's seed (``--seed`` of ``oacplan run``); a generated task's generator seed.
    task : str
        The task's name: a generated task's, or a shipped task's file stem.
    file : str
        Where the driver wrote the task file (``oacplan run FILE`` reruns it).
    generated : GeneratedTask or None
        The generated task; None for a shipped task (``domains/TASK.yaml``).
    perturb : str or None
        The drawn fault's kind (``--perturb``).
    randomize : bool
        Jitter the objects' poses within their places (``--randomize``).
    """

    run: int
    seed: int
    task: str
    file: str
    generated: GeneratedTask | None = None
    perturb: str | None = None
    randomize: bool = False

    @property
    def held_out(self) -> bool:
        if self.generated is not None:
            return self.generated.held_out
        return self.seed >= HELD_OUT_SHIPPED

    def rerun(self) -> str:
        """The command that runs this run again."""
        return " ".join(["oacplan run", self.file, f"--seed {self.seed}"]
                        + ([f"--perturb {self.perturb}"] if self.perturb else [])
                        + (["--randomize"] if self.randomize else []))

    def describe(self) -> dict:
        """The record's fields that name the run."""
        g = self.generated
        return {"run": self.run, "seed": self.seed, "task": self.task,
                "source": "shipped" if g is None else "generated",
                "rule": None if g is None else g.rule, "held_out": self.held_out,
                "perturb": self.perturb, "randomize": self.randomize,
                "plan_length": None if g is None else len(g.plan),
                "free_positions": None if g is None else [p.name for p in g.placements
                                                          if p.free],
                "digest": None if g is None else g.digest, "rerun": self.rerun()}


def movable(task) -> list[str]:
    """The graspable objects a loaded task places at a place: those a run gives a place
    of its own when it finds them standing elsewhere (:mod:`oacplan.execution.places`),
    so that one at no place then lies on its side."""
    placed = {a.args[0] for a in task.problem.init if a.predicate == "at"}
    return sorted(n for n in placed
                  if task.library.vocabulary.fits(task.objects[n].type, "graspable"))


def _innermost(error: BaseException) -> str:
    """Where in oacplan an exception was raised, as ``module.py:LINE``."""
    frames = [f for f in traceback.extract_tb(error.__traceback__)
              if "oacplan" in Path(f.filename).parts]
    frame = frames[-1] if frames else traceback.extract_tb(error.__traceback__)[-1]
    return f"{Path(frame.filename).name}:{frame.lineno}"


def outcome(events: list[Event], reason: str, result: RunResult | None = None) -> dict:
    """The record's verdict: success, the class of the first failure, every failure,
    and what the run did (nothing, when it did not run: ``result`` None)."""
    success = result is not None and result.success
    return {"success": success,
            "failure": None if success or not events else events[0].kind,
            "events": [str(e) for e in events], "reason": reason,
            "goal": {} if result is None else result.goal,
            "replans": 0 if result is None else result.replans,
            "steps": 0 if result is None else result.steps,
            "simulated": 0.0 if result is None else round(result.simulated, 3)}


def execute(spec: RunSpec) -> dict:
    """Run ``spec`` and return its record (see the module docstring).  Bad input and
    exceptions become records with their class; nothing is raised but
    ``KeyboardInterrupt``."""
    from oacplan.execution import RunOptions, run_task
    from oacplan.oac import load_task

    start = time.perf_counter()
    record = spec.describe()
    timing: dict[str, float] = {}
    with tempfile.TemporaryDirectory(prefix="oacplan-run-") as work:
        if spec.generated is not None:
            path = Path(work) / f"{spec.task}.yaml"
            path.write_text(spec.generated.text(SHIPPED_SCENE, SHIPPED_LIBRARY),
                            encoding="utf-8")
        else:
            path = SHIPPED_TASKS / f"{spec.task}.yaml"
        try:
            task = load_task(path)
            result = run_task(task, RunOptions(seed=spec.seed, perturb=spec.perturb,
                                               randomize=spec.randomize))
            events = failure_events(result.records, movable(task))
            record.update(outcome(events, result.reason, result))
            timing = {"planning": result.planning, "binding": result.binding,
                      "check": result.check, "execution": result.execution}
        except InputError as error:
            reason = str(error).replace(str(path), spec.file)
            record.update(outcome([Event("rejected", reason)], reason))
        except Exception as error:  # noqa: BLE001  (a bug: the record says where)
            reason = f"{type(error).__name__} at {_innermost(error)}: {error}"
            record.update(outcome([Event("exception", reason)], reason))
    record[WALL] = {"seconds": round(time.perf_counter() - start, 3), "attempts": 1,
                    "host": platform.node(),
                    **{k: round(v, 3) for k, v in timing.items()}}
    return record


def lost(spec: RunSpec, why: str, attempts: int) -> dict:
    """The record of a run whose worker died ``attempts`` times."""
    record = spec.describe()
    record.update(outcome([Event("worker lost", why)], why))
    record[WALL] = {"seconds": None, "attempts": attempts, "host": None}
    return record


def without_wall(record: dict) -> dict:
    """The record less ``wall``: what any backend gives for the same spec."""
    return {k: v for k, v in record.items() if k != WALL}
