"""``oacplan show LOG``: the plan and each step's outcome of a run log, as a table.

``--plot DIR`` also draws the end-effector path with the switching points and the
clearance to the nearest obstacle over time.  Exit 0; 2 when the log cannot be read.
"""

from __future__ import annotations

from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "show", help=help,
        description="Print the plan and each step's outcome of an `oacplan run` log.")
    parser.add_argument("log", help="run log (JSON Lines) written by oacplan run --log")
    parser.add_argument("--plot", metavar="DIR",
                        help="write path.png and clearance.png into DIR")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.execution.runlog import read_log
    from oacplan.execution.show import plot, table

    try:
        records = read_log(args.log)
    except OSError as error:
        raise InputError(f"cannot read the log: {error.strerror or error}",
                         file=args.log) from None
    except ValueError as error:
        raise InputError(str(error), field="log") from None
    if not records or any("record" not in r for r in records):
        raise InputError("expected records of oacplan run --log", file=args.log)
    print(table(records))
    if args.plot:
        for path in plot(records, args.plot):
            print(f"wrote {path}")
    return 0
