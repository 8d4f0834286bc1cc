"""Wall time of each shipped task run end to end, split into planning, binding and
execution, and the real-time factor of execution (simulated s per wall s), headless.

Usage::

    python benchmarks/run_speed.py [domains/water_serving.yaml ...] [--seed 0]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from oacplan.execution import RunOptions, run_task

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    tasks = args.tasks or sorted(str(p) for p in (ROOT / "domains").glob("*.yaml"))
    print(f"{'task':<22} {'ok':<3} {'total s':>8} {'plan s':>7} {'bind s':>7} {'exec s':>7} "
          f"{'sim s':>6} {'RTF':>5} replans")
    for task in tasks:
        wall = time.perf_counter()
        r = run_task(task, RunOptions(seed=args.seed))
        wall = time.perf_counter() - wall
        print(f"{Path(task).stem:<22} {'yes' if r.success else 'no':<3} {wall:8.2f} "
              f"{r.planning:7.3f} {r.binding:7.3f} {r.execution:7.2f} {r.simulated:6.1f} "
              f"{r.real_time_factor:5.1f} {r.replans}" + ("" if r.success else f"  ({r.reason})"))


if __name__ == "__main__":
    main()
