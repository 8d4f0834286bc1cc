"""``oacplan show LOG``: the plan and each step's outcome of a run log, as a table.

``--plot DIR`` also draws the end-effector path with the switching points and the
clearance to the nearest obstacle over time.  Exit 0; 2 when the log cannot be read or is
not a run log (at its line), or the folder cannot be written.  A log cut in its last
line (a run stopped while writing) is shown up to it, with a note on stderr.
"""

from __future__ import annotations

import sys


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "show", help=help,
        description="Print the plan and each step's outcome of an `oacplan run` log.")
    parser.add_argument("log", help="run log (JSON Lines) written by oacplan run --log")
    parser.add_argument("--plot", metavar="DIR",
                        help="write path.png and clearance.png into DIR")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.execution.logfile import read_log_file
    from oacplan.outputs import check_folder

    if args.plot:
        check_folder(args.plot, "--plot")
    log = read_log_file(args.log)
    if log.cut_at is not None:
        print(f"oacplan show: {args.log}:{log.cut_at}: the last line is cut (the run was "
              f"stopped while writing it); showing the {len(log.records)} records before "
              "it", file=sys.stderr)
    from oacplan.execution.show import plot, table

    print(table(log.records))
    if args.plot:
        for path in plot(log.records, args.plot):
            print(f"wrote {path}")
    return 0
