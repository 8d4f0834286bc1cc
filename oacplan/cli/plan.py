"""``oacplan plan TASK.yaml`` / ``oacplan plan --pddl DOMAIN PROBLEM``: print a plan.

Exit codes: 0 a validated plan was printed; 1 no plan (proven unsolvable, or a limit
hit; the reason on stderr); 2 bad input.
"""

from __future__ import annotations

import json
import sys

from oacplan.cli import positive_float, positive_int
from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    from oacplan.planning.planners import DEFAULT_PLANNER, PLANNERS

    parser = subparsers.add_parser(
        "plan", help=help,
        description="Ground the task, search for a plan, validate it by simulating the "
                    "STRIPS semantics and print it.  Exit 0 with a plan, 1 without one "
                    "(unsolvable or limit hit, reason on stderr), 2 on bad input.")
    parser.add_argument("task", nargs="?", help="task file (domains/*.yaml)")
    parser.add_argument("--pddl", nargs=2, metavar=("DOMAIN", "PROBLEM"),
                        help="plan a PDDL task instead of a YAML one")
    parser.add_argument("--planner", choices=PLANNERS, default=DEFAULT_PLANNER,
                        help=f"search and heuristic (default {DEFAULT_PLANNER}; "
                             "astar-* give optimal plans)")
    parser.add_argument("--max-expansions", type=positive_int, metavar="N",
                        help="give up after expanding N states")
    parser.add_argument("--max-time", type=positive_float, metavar="SECONDS",
                        help="give up after SECONDS of planning")
    parser.add_argument("--no-symmetry", action="store_true",
                        help="A*: do not reduce over interchangeable objects")
    parser.add_argument("--json", action="store_true",
                        help='print {"plan": [...], "cost": ..., "expanded": ..., '
                             '"time_s": ...}')
    parser.add_argument("--causal-graph", metavar="FILE.graphml",
                        help="also write the plan's causal links as GraphML")
    parser.set_defaults(func=run)


def _load(args):
    """The domain, the problem and the YAML task they came from (None for PDDL)."""
    if args.pddl and args.task:
        raise InputError("give either a TASK.yaml or --pddl DOMAIN PROBLEM, not both",
                         field="task")
    if args.pddl:
        from oacplan.planning.pddl import read, requirement_warning
        domain, problem = read(*args.pddl)
        warning = requirement_warning(domain)
        if warning:
            print(f"oacplan: warning: {warning}", file=sys.stderr)
        return domain, problem, None
    if not args.task:
        raise InputError("expected a task file or --pddl DOMAIN PROBLEM", field="task")
    from oacplan.oac import load_task  # the YAML layer is only needed on this path
    task = load_task(args.task)
    return task.domain, task.problem, task


def _table(plan) -> str:
    from oacplan.planning.fact import fact_text

    rows = [("step", "primitive", "arguments", "relies on", "adds")]
    for number, step in enumerate(plan.steps, 1):
        relies = [fact_text(f) for f in step.conditions]
        relies += [f"(not {fact_text(f)})" for f in step.forbidden]
        rows.append((str(number), step.action, " ".join(step.args), " ".join(relies),
                     " ".join(fact_text(f) for f in step.adds)))
    widths = [max(len(row[k]) for row in rows) for k in range(4)]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(row[:4], widths, strict=True))
             + "  " + row[4] for row in rows]
    lines.append(f"cost {plan.cost}, {len(plan.steps)} steps, planner {plan.planner}"
                 f"{' (optimal)' if plan.optimal else ''}, {plan.expanded} states "
                 f"expanded, {plan.time_s:.3f} s")
    return "\n".join(line.rstrip() for line in lines)


def run(args) -> int:
    from oacplan.planning.planner import NoPlan, plan

    domain, problem, task = _load(args)
    try:
        result = plan(domain, problem, args.planner, args.max_expansions, args.max_time,
                      symmetry=not args.no_symmetry)
    except NoPlan as failure:
        hints = ""
        if task is not None:
            from oacplan.oac.diagnosis import out_of_reach
            hints = "".join(f"; {hint}" for hint in out_of_reach(task))
        print(f"oacplan: no plan: {failure.message}{hints}", file=sys.stderr)
        return 1
    if args.causal_graph:
        from oacplan.planning.causal_links import causal_graph, write_graphml
        try:
            write_graphml(causal_graph(domain, problem, result), args.causal_graph)
        except OSError as error:
            raise InputError(f"cannot write the graph: {error.strerror or error}",
                             field="--causal-graph") from None
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        print(_table(result))
    return 0
