"""An evaluation end to end: the runs of some seeds, their task files, their records.

>>> from oacplan.evaluation import LocalBackend, evaluate, generated_runs
>>> specs = generated_runs(range(10000, 10010), "out")           # doctest: +SKIP
>>> with LocalBackend(workers=2) as backend:                      # doctest: +SKIP
...     records = evaluate(specs, backend, "out")

``DIR`` (``--out``) receives ``tasks/generated_SEED.yaml`` (the generated task files,
each runnable with ``oacplan run`` from ``DIR``), ``results.jsonl`` (one record per run,
flushed as it arrives, in the order the runs finish: sort by ``run``) and ``report.txt``
(the table ``oacplan evaluate`` prints).
"""

from __future__ import annotations

import json
import os
import signal
from collections.abc import Iterable
from pathlib import Path

from oacplan.evaluation.generator import SHIPPED_LIBRARY, SHIPPED_SCENE, TaskGenerator
from oacplan.evaluation.progress import Progress
from oacplan.evaluation.report import table
from oacplan.evaluation.runs import SHIPPED_TASKS, RunSpec
from oacplan.execution.interrupts import signal_number

RESULTS = "results.jsonl"
REPORT = "report.txt"
TASKS = "tasks"


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (or SIGTERM: ``signum``) during :func:`evaluate`; ``records`` are those
    that had arrived (run order)."""

    def __init__(self, records: list[dict], signum: int = int(signal.SIGINT)):
        super().__init__()
        self.records, self.signum = records, signum


def _relative(path: Path, start: Path) -> str:
    """``path`` relative to the folder ``start`` (absolute when it cannot be)."""
    try:
        return os.path.relpath(path.resolve(), start.resolve())
    except ValueError:                   # another drive
        return str(path.resolve())


def generated_runs(seeds: Iterable[int], out: str | Path, perturb: str | None = None,
                   randomize: bool = False,
                   generator: TaskGenerator | None = None) -> list[RunSpec]:
    """A run per seed of a generated task, its file written to ``out/tasks``."""
    generator = generator or TaskGenerator()
    folder = Path(out) / TASKS
    folder.mkdir(parents=True, exist_ok=True)
    specs = []
    for run, seed in enumerate(seeds):
        task = generator.generate(seed)
        path = folder / f"{task.name}.yaml"
        path.write_text(task.text(_relative(SHIPPED_SCENE, folder),
                                  _relative(SHIPPED_LIBRARY, folder)), encoding="utf-8")
        specs.append(RunSpec(run, seed, task.name, f"{TASKS}/{path.name}", task, perturb,
                             randomize))
    return specs


def shipped_tasks() -> list[str]:
    """The shipped tasks' names (``domains/*.yaml``)."""
    return sorted(p.stem for p in SHIPPED_TASKS.glob("*.yaml"))


def shipped_runs(seeds: Iterable[int], perturb: str | None = None,
                 randomize: bool = False) -> list[RunSpec]:
    """A run of every shipped task per seed."""
    pairs = [(seed, name) for seed in seeds for name in shipped_tasks()]
    return [RunSpec(run, seed, name, str((SHIPPED_TASKS / f"{name}.yaml").resolve()),
                    None, perturb, randomize) for run, (seed, name) in enumerate(pairs)]


def evaluate(specs: list[RunSpec], backend, out: str | Path,
             progress: Progress | None = None) -> list[dict]:
    """Run ``specs`` on ``backend`` (:mod:`.backends`, entered), the longest first, each
    record appended to ``out/results.jsonl`` as it arrives; ``out/report.txt`` at the
    end.  Returns the records in run order."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    progress = progress or Progress(len(specs))
    records: list[dict] = []
    with open(out / RESULTS, "w", encoding="utf-8") as results:
        def deliver(record: dict) -> None:
            results.write(json.dumps(record) + "\n")
            results.flush()
            records.append(record)
            progress.update(record)

        # Longest first (a generated task's plan length stands for its run's): the last
        # runs to start are short ones, and the workers finish together.
        queue = sorted(specs, key=lambda s: -len(s.generated.plan) if s.generated else 0)
        try:
            backend.run(queue, deliver)
        except KeyboardInterrupt as interrupt:
            raise Interrupted(sorted(records, key=lambda r: r["run"]),
                              signal_number(interrupt)) from None
        finally:
            progress.close()
    records.sort(key=lambda r: r["run"])
    (out / REPORT).write_text(table(records) + "\n", encoding="utf-8")
    return records
