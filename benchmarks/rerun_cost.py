"""What recording a run with Rerun costs: the same task run with and without
``--rerun PATH``, side by side in one process, rounds interleaved (the machine is shared:
compare the ratios).

Per task and mode, the median over the rounds of

- **execution**: wall seconds of the run's execution (:class:`oacplan.execution.RunResult`),
  which is where the recorder's per-tick work lands;
- **total**: wall seconds of :func:`oacplan.execution.run_task`, which adds writing the
  recording when the run ends;
- **CPU**: process CPU seconds of ``run_task`` (steadier than wall under load);
- **in recorder**: CPU seconds of the calling thread inside the recorder's own calls
  (built, per tick, per record, closed) -- its cost without the noise of the rest of
  the run or of other processes; Rerun's batching thread encodes beside it (in CPU);

and the recording's size.  The SDK is imported before the first round: the last line
is its start-up cost, ``import rerun`` in a fresh process, beside ``import numpy`` (best
of three).

Usage::

    python benchmarks/rerun_cost.py [domains/pick_and_place.yaml ...] [--rounds 3]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


SPENT = {"recorder": 0.0}


def timed(method):
    """``method``, adding the CPU time its thread spends in it to ``SPENT``."""
    def wrapper(*args, **kwargs):
        start = time.thread_time()
        try:
            return method(*args, **kwargs)
        finally:
            SPENT["recorder"] += time.thread_time() - start
    return wrapper


def measure(task: Path, recording: Path | None) -> dict:
    from oacplan.execution import RunOptions, run_task

    SPENT["recorder"] = 0.0
    wall, cpu = time.perf_counter(), time.process_time()
    result = run_task(task, RunOptions(seed=0, rerun=recording))
    figures = {"execution": result.execution, "total": time.perf_counter() - wall,
               "cpu": time.process_time() - cpu, "recorder": SPENT["recorder"]}
    if not result.success:
        raise SystemExit(f"{task}: the run failed: {result.reason}")
    if recording is not None:
        figures["size"] = recording.stat().st_size / 2**20
    return figures


def import_time(module: str) -> float:
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", f"import {module}"], check=True)
        best = min(best, time.perf_counter() - start)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*", type=Path,
                        default=[ROOT / "domains/pick_and_place.yaml",
                                 ROOT / "domains/water_serving.yaml"])
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    import rerun  # noqa: F401  (its import is start-up, measured on the last line)

    from oacplan.viz.recorder import RunRecorder
    for name in ("__init__", "tick", "record", "close"):
        setattr(RunRecorder, name, timed(getattr(RunRecorder, name)))
    print(f"{'task':<16} {'mode':<8} {'execution s':>11} {'total s':>8} {'CPU s':>7} "
          f"{'in recorder':>11} {'MiB':>5}   ratio (exec / total / CPU)")
    with tempfile.TemporaryDirectory() as folder:
        recording = Path(folder) / "run.rrd"
        for task in args.tasks:
            runs: dict[str, list[dict]] = {"plain": [], "rerun": []}
            for _ in range(args.rounds):
                runs["plain"].append(measure(task, None))
                runs["rerun"].append(measure(task, recording))
            medians = {mode: {key: statistics.median(r[key] for r in rows)
                              for key in rows[0]} for mode, rows in runs.items()}
            for mode, m in medians.items():
                ratio = "" if mode == "plain" else "   " + " / ".join(
                    f"{m[k] / medians['plain'][k]:.2f}" for k in ("execution", "total", "cpu"))
                size = f"{m['size']:5.1f}" if "size" in m else " " * 5
                print(f"{task.stem:<16} {mode:<8} {m['execution']:11.2f} {m['total']:8.2f} "
                      f"{m['cpu']:7.2f} {m['recorder']:11.2f} {size}{ratio}")
    sdk, numpy = import_time("rerun"), import_time("numpy")
    print(f"import rerun {sdk:.2f} s, import numpy {numpy:.2f} s (fresh process, best of 3)")


if __name__ == "__main__":
    main()
