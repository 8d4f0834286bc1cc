"""``oacplan run TASK.yaml``: plan the task and execute it on the simulated arm.

Exit codes: 0 the goal holds in the world at the end; 1 the run failed (no plan, a step
failed and replanning gave up, an output could not be written), the reason on stderr;
2 bad input (nothing written); 130 / 143 stopped by SIGINT / SIGTERM (the log ends with
its ``done`` record, ``interrupted: true``).
"""

from __future__ import annotations

import sys
import time

from oacplan.cli import STARTED, non_negative_int
from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    from oacplan.planning.planners import DEFAULT_PLANNER, PLANNERS

    parser = subparsers.add_parser(
        "run", help=help,
        description="Plan the task, bind each step to its learned movement and execute "
                    "the plan as one sequenced movement on the simulated Panda, with "
                    "obstacle avoidance, monitoring of each step's effects and "
                    "replanning.  Exit 0 when the goal holds, 1 when the run failed "
                    "(reason on stderr), 2 on bad input, 130/143 when stopped by "
                    "SIGINT/SIGTERM.")
    parser.add_argument("task", help="task file (domains/*.yaml)")
    parser.add_argument("--gui", action="store_true", help="show PyBullet's window")
    parser.add_argument("--log", metavar="PATH", help="write the run log (JSON Lines)")
    parser.add_argument("--seed", type=non_negative_int, default=0,
                        help="seed of --randomize and --perturb (default 0)")
    parser.add_argument("--video", metavar="PATH", help="write a .gif (or .mp4) of the run")
    parser.add_argument("--rerun", nargs="?", const=True, metavar="PATH",
                        help="write a Rerun recording of the run (.rrd; needs oacplan[viz]); "
                             "without PATH, stream it to a Rerun viewer opened on this "
                             "display")
    parser.add_argument("--planner", choices=PLANNERS, default=DEFAULT_PLANNER,
                        help=f"search and heuristic (default {DEFAULT_PLANNER})")
    parser.add_argument("--perturb", nargs="?", const="push", metavar="KIND",
                        help="inject a fault, seeded: push the arm mid-movement (push, the "
                             "default), move or knock over an object the hand does not hold")
    parser.add_argument("--randomize", action="store_true",
                        help="jitter the objects' poses within their places (seeded)")
    parser.add_argument("--max-replans", type=non_negative_int, default=3, metavar="N",
                        help="give up after N replans for steps that failed (default 3; "
                             "steps the check rules out have a budget of their own)")
    parser.add_argument("--no-avoidance", action="store_true",
                        help="no obstacle coupling (collisions are still checked)")
    parser.add_argument("--no-check", action="store_true",
                        help="run each chain without first predicting its geometry")
    parser.add_argument("--quiet", action="store_true", help="no progress line")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.execution import RunOptions, run_task
    from oacplan.execution.interrupts import terminate_as_interrupt
    from oacplan.execution.perturb import KINDS

    if args.perturb is not None and args.perturb not in KINDS:
        raise InputError(f"expected one of {', '.join(KINDS)}, got {args.perturb!r}",
                         field="--perturb")

    interactive = sys.stderr.isatty()
    shown: list[tuple[int, str]] = []

    def progress(step: int, action: str, t: float) -> None:
        # On a terminal one line rewritten in place; in a log file one line per step.
        if interactive:
            print(f"\rstep {step + 1} {action:<16} t = {t:6.2f} s", end="", file=sys.stderr,
                  flush=True)
        elif shown[-1:] != [(step, action)]:
            shown.append((step, action))
            print(f"step {step + 1} {action} from t = {t:.2f} s", file=sys.stderr, flush=True)

    options = RunOptions(seed=args.seed, planner=args.planner, gui=args.gui, log=args.log,
                         video=args.video, rerun=args.rerun, perturb=args.perturb,
                         randomize=args.randomize,
                         max_replans=args.max_replans, avoid=not args.no_avoidance,
                         feasibility=not args.no_check,
                         progress=None if args.quiet else progress)
    with terminate_as_interrupt():
        result = run_task(args.task, options)
    if interactive and not args.quiet:
        print(file=sys.stderr)
    goal = " ".join(("" if v else "NOT ") + k for k, v in result.goal.items())
    if result.success:
        # the whole process's wall time beside the movements': start-up, learning and
        # planning are the user's wait too
        print(f"success: {goal} ({result.steps} steps, {result.replans} replans, "
              f"{result.simulated:.1f} s simulated in {result.execution:.1f} s; "
              f"{time.perf_counter() - STARTED:.1f} s wall in all)")
        return 0
    print(f"oacplan: run failed: {result.reason}; goal: {goal}", file=sys.stderr)
    return 1
