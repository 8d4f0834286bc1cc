"""``oacplan show LOG``: the plan and each step's outcome of a run log, as a table.

``--plot DIR`` also draws the end-effector path with the switching points and the
clearance to the nearest obstacle over time; ``--rerun PATH`` writes the log as a Rerun
recording (:func:`oacplan.viz.record_log`; without PATH it opens in a viewer).  Exit 0;
2 when the log cannot be read or is not a run log (at its line), or an output cannot be
written there (or rerun-sdk is not installed).  A log cut in its last
line (a run stopped while writing) is shown up to it, with a note on stderr.
"""

from __future__ import annotations

import sys
from pathlib import Path


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "show", help=help,
        description="Print the plan and each step's outcome of an `oacplan run` log.")
    parser.add_argument("log", help="run log (JSON Lines) written by oacplan run --log")
    parser.add_argument("--plot", metavar="DIR",
                        help="write path.png and clearance.png into DIR")
    parser.add_argument("--rerun", nargs="?", const=True, metavar="PATH",
                        help="write the log as a Rerun recording (.rrd; needs oacplan[viz]); "
                             "without PATH, open it in a Rerun viewer on this display")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.execution.logfile import read_log_file
    from oacplan.outputs import check_folder

    if args.plot:
        check_folder(args.plot, "--plot")
    rerun = None
    if args.rerun:
        from oacplan.viz import check_target
        rerun = check_target(args.rerun, "--rerun", [Path(args.log)])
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
    if args.rerun:
        from oacplan.viz import record_log
        record_log(log.records, rerun)
        print(f"wrote {rerun}" if rerun is not None else "sent the recording to the viewer")
    return 0
