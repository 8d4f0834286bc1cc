"""``oacplan reproduce NAME [--json] [--plot DIR]``: the papers' tables, measured.

Prints each table with the paper's figure in parentheses beside the measured one;
``--json`` prints the report as JSON instead; ``--plot DIR`` also writes the figures
(PNG) and the report (``NAME.json``) into DIR.
"""

from __future__ import annotations

import json
from pathlib import Path

from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    from oacplan.reproduce import EXPERIMENTS

    parser = subparsers.add_parser(
        "reproduce", help=help,
        description="Run one of the papers' experiments and print the paper's figures "
                    "beside the measured ones.")
    parser.add_argument("name", choices=sorted(EXPERIMENTS), metavar="NAME",
                        help="experiment: " + ", ".join(sorted(EXPERIMENTS)))
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--plot", metavar="DIR",
                        help="write the figures (PNG) and NAME.json into DIR")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.reproduce import run as run_experiment

    plot_dir = None
    if args.plot is not None:
        plot_dir = Path(args.plot)
        if plot_dir.exists() and not plot_dir.is_dir():
            raise InputError("expected a directory", file=str(plot_dir), field="--plot")
        plot_dir.mkdir(parents=True, exist_ok=True)
    report = run_experiment(args.name, plot_dir)
    if plot_dir is not None:
        path = plot_dir / f"{args.name}.json"
        path.write_text(json.dumps(report.to_dict(), indent=2) + "\n")
        report.figures.append(str(path))
    print(json.dumps(report.to_dict(), indent=2) if args.json else report.format())
    return 0
