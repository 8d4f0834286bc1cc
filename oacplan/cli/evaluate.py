"""``oacplan evaluate``: run generated (or the shipped) tasks over seeds; count failures.

Exit codes: 0 every run has its record (whatever the success rate); 2 bad input;
130 / 143 stopped by SIGINT / SIGTERM (the table of the runs done so far is printed,
the workers are stopped).
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import sys
from pathlib import Path

from oacplan.cli import non_negative_int, positive_int
from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "evaluate", help=help,
        description="Draw a task per seed (the shipped scene and library: 1-4 cups, 0-3 "
                    "coasters, 0-1 bottle of water, 0-2 obstacles at named spots and free "
                    "positions; a goal of the grammar, symbolically solvable), run each in "
                    "the simulator in a process of its own and print the success table with "
                    "the failure classes.  Generator seeds below 10000 are for tuning; the "
                    "README reports seeds from 10000 on.")
    parser.add_argument("--seeds", metavar="FROM:TO",
                        help="the seeds FROM, FROM+1, ..., TO-1 (TO excluded)")
    parser.add_argument("--first", type=non_negative_int, metavar="N",
                        help="the first seed (with --count)")
    parser.add_argument("--count", type=positive_int, metavar="M",
                        help="how many seeds from --first")
    parser.add_argument("--out", metavar="DIR", required=True,
                        help="a new (or empty) folder for tasks/*.yaml, results.jsonl and "
                             "report.txt")
    parser.add_argument("--workers", type=positive_int, metavar="N",
                        help="runs at once (default 1; with --ray, the cluster's CPUs)")
    parser.add_argument("--perturb", nargs="?", const="push", metavar="KIND",
                        help="a fault per run, seeded: push (the default), move or knock")
    parser.add_argument("--shipped", action="store_true",
                        help="the shipped tasks (domains/*.yaml) at each seed instead "
                             "of generated ones")
    parser.add_argument("--randomize", action="store_true",
                        help="jitter the objects' poses within their places (seeded)")
    parser.add_argument("--ray", nargs="?", const="local", metavar="ADDRESS",
                        help="run each run as a Ray task: on a new local Ray instance, or on "
                             "the cluster at ADDRESS ('auto', 'ray://HOST:10001')")
    parser.set_defaults(func=run)


def _seeds(args) -> range:
    """The seeds from ``--seeds FROM:TO`` or ``--first N --count M`` (exactly one)."""
    if args.seeds is not None:
        if args.first is not None or args.count is not None:
            raise InputError("expected either --seeds FROM:TO or --first N --count M, not "
                             "both", field="--seeds")
        low, _, high = args.seeds.partition(":")
        if not (low.isdigit() and high.isdigit() and int(low) < int(high)):
            raise InputError(f"expected FROM:TO, whole numbers with FROM < TO (TO "
                             f"excluded), got {args.seeds!r}", field="--seeds")
        return range(int(low), int(high))
    if args.first is None and args.count is None:
        raise InputError("expected the seeds: --seeds FROM:TO or --first N --count M",
                         field="--seeds")
    if args.first is None or args.count is None:
        missing = "--count" if args.count is None else "--first"
        raise InputError("expected a value (--first and --count go together)",
                         field=missing)
    return range(args.first, args.first + args.count)


def _check_out(text: str) -> Path:
    """``--out``: a new folder in a writable one, or an empty writable folder."""
    out = Path(text)
    if out.exists():
        if not out.is_dir() or any(out.iterdir()):
            raise InputError(f"{text} exists and is not an empty folder: expected a new "
                             "or empty folder (an evaluation never overwrites another's "
                             "results)", field="--out")
        if not os.access(out, os.W_OK):
            raise InputError(f"cannot write into {text}", field="--out")
        return out
    parent = out.absolute().parent
    if not parent.is_dir() or not os.access(parent, os.W_OK):
        raise InputError(f"cannot create {text}: expected a folder in an existing writable "
                         "folder", field="--out")
    return out


def _check(args) -> tuple[range, Path]:
    """Every argument, before anything runs or is written."""
    from oacplan.execution.perturb import KINDS

    seeds = _seeds(args)
    if args.perturb is not None and args.perturb not in KINDS:
        raise InputError(f"expected one of {', '.join(KINDS)}, got {args.perturb!r}",
                         field="--perturb")
    if args.ray is not None and importlib.util.find_spec("ray") is None:
        raise InputError("needs Ray, the optional extra: pip install 'oacplan[ray]'",
                         field="--ray")
    return seeds, _check_out(args.out)


def run(args: argparse.Namespace) -> int:
    seeds, out = _check(args)
    from oacplan.evaluation import (
        LocalBackend,
        RayBackend,
        evaluate,
        generated_runs,
        seed_range,
        shipped_runs,
        table,
    )
    from oacplan.evaluation.evaluate import RESULTS, TASKS, Interrupted
    from oacplan.execution.interrupts import terminate_as_interrupt

    fault = f"a {args.perturb} at a random step" if args.perturb else "no fault"
    poses = "poses jittered within their places" if args.randomize else "poses as written"
    backend: LocalBackend | RayBackend
    if args.ray is not None:
        backend = RayBackend(None if args.ray == "local" else args.ray, args.workers)
        where = f"Ray at {args.ray}" if args.ray != "local" else "a local Ray instance"
        where += f", {args.workers} workers" if args.workers else ""
    else:
        workers = args.workers or 1
        backend = LocalBackend(workers)
        where = f"{workers} local worker" + ("s" if workers > 1 else "")
    # SIGTERM (a job stopped, ``timeout``) stops the runs as Ctrl-C does: the workers
    # are terminated, not left running without the process that collects their records
    with terminate_as_interrupt(), backend:  # a Ray cluster it cannot reach: no file
        print(f"{seed_range(list(seeds), args.shipped)}; {fault}; {poses}; {where}",
              flush=True)
        specs = shipped_runs(seeds, args.perturb, args.randomize) if args.shipped else \
            generated_runs(seeds, out, args.perturb, args.randomize)
        try:
            records = evaluate(specs, backend, out)
        except Interrupted as stop:
            if stop.records:
                print(table(stop.records))
            print(f"interrupted after {len(stop.records)} of {len(specs)} runs; their "
                  f"records: {out / RESULTS}", file=sys.stderr)
            raise
    print(table(records))
    files = "" if args.shipped else f"; task files: {out / TASKS} (rerun a run from {out} " \
                                    "with its record's 'rerun' command)"
    print(f"records: {out / RESULTS}{files}")
    return 0
