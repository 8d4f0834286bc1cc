"""``oacplan describe TASK [--plot DIR]``: the task as the planner sees it, before
anything runs (:mod:`oacplan.oac.description`): objects, places (reachable or not, what
stands there), pour reach, the initial facts and the goal; ``--plot`` also writes
``DIR/top_view.png`` (:mod:`oacplan.oac.top_view`).

Exit 0; 2 on bad input (the task, or a folder that cannot be written: nothing is written
then).
"""

from __future__ import annotations


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "describe", help=help,
        description="Load a task and print its objects, its places (with their distance "
                    "from the robot's base, whether the arm reaches them and what stands "
                    "there), which places are in pour reach of which, the initial facts "
                    "derived from the scene and the goal. Nothing is planned or run.")
    parser.add_argument("task", help="task file (domains/*.yaml)")
    parser.add_argument("--plot", metavar="DIR", help="also write DIR/top_view.png")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.oac import load_task
    from oacplan.oac.description import describe
    from oacplan.outputs import check_folder

    if args.plot:
        check_folder(args.plot, "--plot")
    task = load_task(args.task)
    print(describe(task))
    if args.plot:
        from oacplan.oac.top_view import write_top_view
        print(f"wrote {write_top_view(task, args.plot)}")
    return 0
