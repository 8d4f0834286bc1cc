"""The IPC benchmark: oacplan against pyperplan and Fast Downward on the 105 IPC tasks
shipped in ``tests/data/ipc`` (21 domains, tasks 01-05), in one run.

Satisficing (default): ``oacplan plan --pddl`` with gbfs-ff through the CLI, one process
per task (start-up included, as a user runs it), against pyperplan's GBFS + hFF (its
library in a fresh process per task) and Fast Downward's lama-first (its driver: the
Python translator and the C++ search).  ``--optimal``: A* + LM-cut of all three on tasks
01-03, with each planner's h(init) (oacplan's and Fast Downward's must agree).

Every plan is validated independently: by unified-planning's plan validator, or, for
the domains it cannot read (``either`` in a predicate), by executing it on pyperplan's
ground task.  A plan that fails is counted as not solved and printed.  Per domain the
table gives coverage, the total wall time and the ratios oacplan / Fast Downward of
the total wall time and of the summed plan lengths (over the tasks both solved).

    python benchmarks/ipc.py [--limit 60] [--domains gripper,blocks] [--optimal]
                             [--without pyperplan]
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks import planning_peers  # noqa: E402 (run as a script: the root is put on sys.path first)

IPC = ROOT / "tests" / "data" / "ipc"


@dataclass
class Outcome:
    status: str                 # solved, invalid, timeout, no plan, error: ...
    wall: float
    plan: list[str] | None = None
    cost: int | None = None
    h_init: int | None = None


def tasks(domains: list[str] | None, numbers: list[str]):
    """(domain name, domain file, problem file) of the shipped tasks."""
    for folder in sorted(p for p in IPC.iterdir() if p.is_dir()):
        if domains and folder.name not in domains:
            continue
        for number in numbers:
            problem = folder / f"task{number}.pddl"
            if not problem.exists():
                continue
            domain = folder / f"domain{number}.pddl"
            if not domain.exists():
                domain = folder / "domain.pddl"
            yield folder.name, str(domain), str(problem)


def run_oacplan(domain: str, problem: str, planner: str, limit: float) -> Outcome:
    """The CLI for gbfs-ff; the child below (which also reports h(init)) for A*."""
    if planner == "gbfs-ff":
        command = [sys.executable, "-m", "oacplan", "plan", "--pddl", domain, problem,
                   "--planner", planner, "--json"]
    else:
        command = [sys.executable, __file__, "--child", planner, domain, problem]
    result, wall, code, last = planning_peers.run_json_child(command, limit)
    if code is None:
        return Outcome("timeout", limit)
    if code != 0:
        return Outcome("no plan" if code == 1 else f"error: {last[:70]}", wall)
    return Outcome("solved", wall, result["plan"], result["cost"], result.get("h_init"))


def child(planner: str, domain: str, problem: str) -> None:
    """oacplan's A* in this process, printing the CLI's JSON plus h(init)."""
    from oacplan.planning.grounding import ground
    from oacplan.planning.heuristics import LmCutHeuristic
    from oacplan.planning.pddl import read
    from oacplan.planning.planner import plan

    d, p = read(domain, problem)
    task = ground(d, p)
    h_init = LmCutHeuristic(task)(task.init)
    out = plan(d, p, planner).to_json()
    out["h_init"] = h_init
    print(json.dumps(out))


def run_pyperplan(domain: str, problem: str, config: str, limit: float) -> Outcome:
    code = ("import json, sys; from benchmarks import planning_peers as p; "
            "r = p.pyperplan_plan(*sys.argv[1:]); print(json.dumps(r))")
    result, wall, exit_code, last = planning_peers.run_json_child(
        [sys.executable, "-c", code, domain, problem, config], limit, cwd=ROOT)
    if exit_code is None:
        return Outcome("timeout", limit)
    if exit_code != 0:
        return Outcome(f"error: {last[:70]}", wall)
    if result["plan"] is None:
        return Outcome("no plan", wall)
    return Outcome("solved", wall, result["plan"], len(result["plan"]), result["h_init"])


def run_fast_downward(domain: str, problem: str, config: str, limit: float) -> Outcome:
    run = planning_peers.fast_downward_run(domain, problem, config, limit)
    return Outcome(run.status, run.wall or limit, run.plan, run.cost, run.initial_h)


class Validator:
    """unified-planning's validator, pyperplan's ground task where it cannot read."""

    def __init__(self) -> None:
        self.unreadable: set[str] = set()

    def valid(self, domain: str, problem: str, steps: list[str]) -> bool:
        if domain not in self.unreadable:
            try:
                return planning_peers.validate_with_unified_planning(domain, problem, steps)
            except Exception:  # noqa: BLE001  # its reader rejects the domain
                self.unreadable.add(domain)
        return planning_peers.valid_in_pyperplan(domain, problem, steps)


def fmt(value, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=float, default=60.0, help="seconds per run")
    parser.add_argument("--domains", help="comma-separated domain names (default all)")
    parser.add_argument("--optimal", action="store_true",
                        help="A* + LM-cut on tasks 01-03 instead of satisficing search")
    parser.add_argument("--without", choices=["pyperplan"],
                        help="leave a peer out (its A* times out on many tasks)")
    parser.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(*args.child)
        return
    domains = args.domains.split(",") if args.domains else None
    if args.optimal:
        numbers = ["01", "02", "03"]
        planners = {"oacplan": ("astar-lmcut", run_oacplan),
                    "pyperplan": ("pyperplan A*+LM-cut", run_pyperplan),
                    "fd": ("fd A*+LM-cut", run_fast_downward)}
    else:
        numbers = ["01", "02", "03", "04", "05"]
        planners = {"oacplan": ("gbfs-ff", run_oacplan),
                    "pyperplan": ("pyperplan GBFS+hFF", run_pyperplan),
                    "fd": ("fd lama-first", run_fast_downward)}
    if args.without:
        del planners[args.without]
    validator = Validator()
    print(f"per-run limit {args.limit:g} s; wall = whole process; "
          + " / ".join(f"{k}: {c}" for k, (c, _) in planners.items()))
    rows: dict[str, dict[str, list[tuple[str, Outcome]]]] = {}
    for name, domain, problem in tasks(domains, numbers):
        line = [f"{name} {Path(problem).stem}"]
        for key, (config, runner) in planners.items():
            outcome = runner(domain, problem, config, args.limit)
            if outcome.status == "solved" and not validator.valid(domain, problem,
                                                                   outcome.plan or []):
                outcome.status = "INVALID"
            rows.setdefault(name, {}).setdefault(key, []).append((problem, outcome))
            extra = f" h0={outcome.h_init}" if args.optimal else ""
            line.append(f"{key} {outcome.status} {fmt(outcome.cost, 'd')} "
                        f"{outcome.wall:.2f}s{extra}")
        print("  " + " | ".join(line), flush=True)
    summary(rows, list(planners), args.optimal)


def summary(rows, keys: list[str], optimal: bool) -> None:
    header = (f"{'domain':12} " + " ".join(f"{k + ' cov':>10}" for k in keys)
              + " " + " ".join(f"{k + ' wall':>13}" for k in keys)
              + f" {'wall ratio':>10} {'len ratio':>9}")
    print()
    print(header)
    print("-" * len(header))
    totals = {k: [0, 0.0] for k in keys}
    count = 0
    for name, by in rows.items():
        n = len(by[keys[0]])
        count += n
        cov = {k: sum(o.status == "solved" for _, o in by[k]) for k in keys}
        wall = {k: sum(o.wall for _, o in by[k]) for k in keys}
        for k in keys:
            totals[k][0] += cov[k]
            totals[k][1] += wall[k]
        both = [(a, b) for (_, a), (_, b) in zip(by["oacplan"], by["fd"], strict=True)
                if a.status == b.status == "solved"]
        length = (sum(len(a.plan) for a, _ in both) / sum(len(b.plan) for _, b in both)
                  if both and sum(len(b.plan) for _, b in both) else None)
        print(f"{name:12} " + " ".join(f"{cov[k]:>6}/{n:<3}" for k in keys) + " "
              + " ".join(f"{wall[k]:>12.2f}s" for k in keys)
              + f" {wall['oacplan'] / wall['fd']:>10.2f} {fmt(length, '.2f'):>9}")
        if optimal:
            for (_, a), (_, b) in zip(by["oacplan"], by["fd"], strict=True):
                if a.h_init is not None and b.h_init is not None and a.h_init != b.h_init:
                    print(f"  h(init) differs: oacplan {a.h_init}, fd {b.h_init}")
    print("-" * len(header))
    print(f"{'total':12} " + " ".join(f"{totals[k][0]:>6}/{count:<3}" for k in keys) + " "
          + " ".join(f"{totals[k][1]:>12.2f}s" for k in keys)
          + f" {totals['oacplan'][1] / totals['fd'][1]:>10.2f}")


if __name__ == "__main__":
    main()
