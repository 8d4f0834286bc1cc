"""Wall time of ``oacplan evaluate`` with 1 and with 2 workers, side by side in one run:
the speed-up of the backend's workers, and whether the records agree.

Usage::

    python benchmarks/evaluate_speed.py [--first 10000] [--count 20] [--backend ray|local]
                                        [--workers 1 2]

Each configuration runs the same generated tasks from scratch (a Ray configuration
includes starting its local Ray instance); the records of every configuration must
equal the first's apart from their ``wall`` fields.
"""

from __future__ import annotations

import argparse
import tempfile
import time

from oacplan.evaluation import (
    LocalBackend,
    RayBackend,
    TaskGenerator,
    evaluate,
    generated_runs,
    without_wall,
)
from oacplan.evaluation.progress import Progress


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--first", type=int, default=10000)
    parser.add_argument("--count", type=int, default=20)
    parser.add_argument("--backend", choices=("ray", "local"), default="ray")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()
    seeds = range(args.first, args.first + args.count)
    generator = TaskGenerator()
    first_records, first_wall = None, None
    print(f"{args.count} generated tasks from seed {args.first}, backend {args.backend}")
    for workers in args.workers:
        with tempfile.TemporaryDirectory() as out:
            specs = generated_runs(seeds, out, generator=generator)
            start = time.perf_counter()
            backend = RayBackend(None, workers) if args.backend == "ray" \
                else LocalBackend(workers)
            with backend:
                records = evaluate(specs, backend, out, Progress(len(specs)))
            wall = time.perf_counter() - start
        plain = [without_wall(r) for r in records]
        first_records = plain if first_records is None else first_records
        first_wall = wall if first_wall is None else first_wall
        ok = sum(r["success"] for r in records)
        print(f"{workers} worker(s): {wall:7.1f} s wall, {ok}/{len(records)} succeeded, "
              f"speed-up {first_wall / wall:.2f}x over {args.workers[0]} worker(s), "
              f"records {'equal' if plain == first_records else 'DIFFER'}", flush=True)


if __name__ == "__main__":
    main()
