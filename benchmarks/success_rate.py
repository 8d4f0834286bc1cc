"""Success rate of each shipped task over seeds, with randomized object poses (each
object within half its place's radius, random yaw) and an injected fault (--perturb:
a push on the arm mid-movement).

Usage::

    python benchmarks/success_rate.py [--seeds 20] [--no-perturb | --perturb KIND] [--why]
                                      [tasks ...]
"""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path

from oacplan.execution import RunOptions, run_task
from oacplan.execution.perturb import KINDS

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--no-perturb", action="store_true")
    parser.add_argument("--perturb", choices=KINDS, default="push",
                        help="the kind of the drawn fault (default push)")
    parser.add_argument("--why", action="store_true",
                        help="print each failed seed with its whole reason")
    args = parser.parse_args()
    tasks = args.tasks or sorted(str(p) for p in (ROOT / "domains").glob("*.yaml"))
    for task in tasks:
        reasons = Counter()
        ok = 0
        for seed in range(args.seeds):
            r = run_task(task, RunOptions(seed=seed, randomize=True,
                                          perturb=None if args.no_perturb else args.perturb))
            ok += r.success
            if not r.success:
                reasons[r.reason.split(":")[0][:60]] += 1
                if args.why:
                    print(f"  {Path(task).stem} seed {seed}: {r.reason}", flush=True)
        print(f"{Path(task).stem:<22} {ok}/{args.seeds} = {100.0 * ok / args.seeds:5.1f} %"
              + (f"  failures: {dict(reasons)}" if reasons else ""), flush=True)


if __name__ == "__main__":
    main()
