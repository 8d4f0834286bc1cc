"""Planner speed: oacplan against pyperplan and Fast Downward, in one run.

Tasks: the generated water-serving domain (``benchmarks/water_serving.py``: 4N+3-step
optimal plans, about 4N^2 ground operators; its plain STRIPS form, which pyperplan
reads) with N = 2, 4, 8, 16, 32 cups, with free, occupied and buffered serving spots;
the IPC gripper and blocks tasks shipped in ``tests/data/ipc``; and the shipped OAC
water-serving task scaled to N cups (``benchmarks/shipped_water_serving.py``, through
``oacplan.oac``).  ``--grounding`` instead times grounding alone, oacplan's against
pyperplan's, on a typed gripper with one gripper and N balls.

Every run is a separate process with a time limit (best of three for runs under a
second, the machine being shared).  ``time`` is measured inside that process, from
reading the files to the validated plan (pyperplan: parse, ground, search); ``wall`` is
the whole process including interpreter start-up and imports (which ``time`` leaves
out), the only figure Fast Downward (driver + Python translator + C++ search) has.
pyperplan rejects the shipped task's negative pre-conditions (an "error" row).
Ratios: pyperplan time / oacplan time, Fast Downward wall / oacplan wall, both against
oacplan's default planner on the same task.  Once a planner hits the limit at some
size of a task family, it is not run on the larger sizes.

    python benchmarks/planner_speed.py [--limit 40] [--sizes 2,4,8,16,32]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

# run as a script: the root is put on sys.path first
from benchmarks import planning_peers, shipped_water_serving, water_serving  # noqa: E402

IPC = ROOT / "tests" / "data" / "ipc"
IPC_TASKS = {"gripper": ["task01", "task03", "task05", "task10", "task20"],
             "blocks": ["task05", "task10", "task15", "task20", "task30"]}
OURS = ["oacplan gbfs-ff", "oacplan astar-lmcut"]
PYPERPLAN = ["pyperplan GBFS+hFF", "pyperplan A*+LM-cut"]
FAST_DOWNWARD = ["fd greedy FF", "fd eager greedy FF", "fd lama-first", "fd A*+LM-cut"]
PLANNERS = OURS + PYPERPLAN + FAST_DOWNWARD


def child(planner: str, domain: str, problem: str) -> None:
    """Run one planner in this process and print its result as JSON.  The planner's
    modules are imported before the clock starts (pyperplan's likewise, inside
    :func:`planning_peers.pyperplan`)."""
    if planner.startswith("oacplan"):
        from oacplan.planning.pddl import read
        from oacplan.planning.planner import plan
        if domain.endswith(".yaml"):
            from oacplan.oac import load_task
        start = time.perf_counter()
        if domain.endswith(".yaml"):
            task = load_task(domain)
            d, p = task.domain, task.problem
        else:
            d, p = read(domain, problem)
        result = plan(d, p, planner.split()[1])
        out = {"length": len(result.steps), "expanded": result.expanded,
               "time": time.perf_counter() - start}
    else:
        length, expanded, seconds = planning_peers.pyperplan(domain, problem, planner)
        out = {"length": length, "expanded": expanded, "time": seconds}
    print(json.dumps(out))


def run(planner: str, domain: str, problem: str, limit: float) -> dict:
    """Best of up to three runs (the machine is shared: the minimum is the least
    disturbed figure); runs of more than a second are not repeated."""
    best = once(planner, domain, problem, limit)
    for _ in range(2):
        if best["status"] != "solved" or best["wall"] > 1.0:
            break
        again = once(planner, domain, problem, limit)
        if again["status"] == "solved" and again["wall"] < best["wall"]:
            best = again
    return best


def once(planner: str, domain: str, problem: str, limit: float) -> dict:
    if planner.startswith("fd"):
        length, expanded, wall, status = planning_peers.fast_downward(domain, problem,
                                                                     planner, limit)
        return {"length": length, "expanded": expanded, "time": None, "wall": wall,
                "status": status}
    command = [sys.executable, __file__, "--child", planner, domain, problem]
    result, wall, code, last = planning_peers.run_json_child(command, limit)
    if code is None:
        return {"status": "timeout", "wall": limit}
    if code != 0:
        return {"status": "error: " + last[:60], "wall": wall}
    result.update(wall=wall, status="solved" if result["length"] is not None else "no plan")
    return result


def families(sizes: list[int], work: Path):
    """(family, label, domain file, problem file, optimal length or None)."""
    # The plain STRIPS form of the generated domain, which every planner reads.
    domain = work / "water_domain.pddl"
    domain.write_text(water_serving.STRIPS_DOMAIN)
    for layout in ("free", "occupied", "buffered"):
        for n in sizes:
            problem = work / f"water_{layout}_{n}.pddl"
            problem.write_text(water_serving.problem(n, layout, strips=True))
            yield (f"water-{layout}", f"water {layout} N={n}", str(domain), str(problem),
                   water_serving.optimal_length(n, layout))
    for name, tasks in IPC_TASKS.items():
        for task in tasks:
            yield (name, f"{name} {task}", str(IPC / name / "domain.pddl"),
                   str(IPC / name / f"{task}.pddl"), None)
    try:
        from oacplan.oac import load_task
        from oacplan.planning.pddl import domain_text, problem_text
    except ImportError:
        return
    for n in [3] + [n for n in sizes if n > 3]:
        if n == 3:
            yaml_file = ROOT / "domains" / "water_serving.yaml"
        else:
            yaml_file = shipped_water_serving.write_task(n, work / f"shipped_{n}")
        task = load_task(yaml_file)
        d, p = work / f"shipped_{n}_domain.pddl", work / f"shipped_{n}_problem.pddl"
        d.write_text(domain_text(task.domain))
        p.write_text(problem_text(task.problem, task.domain))
        # oacplan reads the YAML itself (its time includes loading the library);
        # the peers read the PDDL export of the same task.
        yield "shipped", f"shipped water N={n}", str(yaml_file), str(p), None, str(d)


TYPED_GRIPPER = """(define (domain gripper-typed)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper)
               (carry ?o - ball ?g - gripper))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (carry ?obj ?gripper) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
"""


def typed_gripper_problem(n: int) -> str:
    """One gripper, ``n`` balls in room a, all wanted in room b."""
    balls = [f"ball{i}" for i in range(1, n + 1)]
    return (f"(define (problem gripper-{n}) (:domain gripper-typed)\n"
            f"  (:objects rooma roomb - room left - gripper {' '.join(balls)} - ball)\n"
            f"  (:init (at-robby rooma) (free left) {' '.join(f'(at {b} rooma)' for b in balls)})\n"
            f"  (:goal (and {' '.join(f'(at {b} roomb)' for b in balls)})))\n")


GROUND_CHILD = {
    "oacplan": ("from oacplan.planning.grounding import ground; import oacplan.planning.pddl",
                "len(ground(*oacplan.planning.pddl.read(d, p)).operators)"),
    "pyperplan": ("from benchmarks.planning_peers import pyperplan_task",
                  "len(pyperplan_task(d, p).operators)"),
}


def grounding(sizes: list[int], limit: float) -> None:
    """Reading and grounding time (in a fresh process each, imports excluded)."""
    print(f"{'balls':>6} {'planner':10} {'operators':>9} {'time s':>8}")
    with tempfile.TemporaryDirectory() as tmp:
        domain = Path(tmp) / "domain.pddl"
        domain.write_text(TYPED_GRIPPER)
        for n in sizes:
            problem = Path(tmp) / f"p{n}.pddl"
            problem.write_text(typed_gripper_problem(n))
            for name, (imports, call) in GROUND_CHILD.items():
                code = (f"import json, sys, time; {imports}; d, p = sys.argv[1:]; "
                        f"t = time.perf_counter(); n = {call}; "
                        "print(json.dumps([n, time.perf_counter() - t]))")
                try:
                    done = subprocess.run([sys.executable, "-c", code, str(domain),
                                           str(problem)], capture_output=True, text=True,
                                          timeout=limit, cwd=ROOT, check=True)
                    ops, seconds = json.loads(done.stdout.strip().splitlines()[-1])
                    print(f"{n:>6} {name:10} {ops:>9} {seconds:>8.3f}", flush=True)
                except subprocess.TimeoutExpired:
                    print(f"{n:>6} {name:10} {'timeout':>9}", flush=True)


def fmt(value, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=float, default=40.0, help="seconds per run")
    parser.add_argument("--sizes", default="2,4,8,16,32", help="cup counts N")
    parser.add_argument("--grounding", action="store_true",
                        help="time grounding of a typed gripper with --balls balls")
    parser.add_argument("--balls", default="50,100,200,300", help="ball counts")
    parser.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(*args.child)
        return
    if args.grounding:
        grounding([int(n) for n in args.balls.split(",")], args.limit)
        return
    sizes = [int(n) for n in args.sizes.split(",")]
    gave_up: set[tuple[str, str]] = set()
    results: dict[tuple[str, str], dict] = {}
    print(f"per-run limit {args.limit:g} s; time = in-process, wall = whole process")
    header = (f"{'task':24} {'planner':22} {'length':>6} {'optimal':>7} {'expanded':>9} "
              f"{'time s':>8} {'wall s':>8} {'ratio':>7}")
    print(header)
    print("-" * len(header))
    with tempfile.TemporaryDirectory() as tmp:
        for family, label, domain, problem, optimal, *peer_domain in families(sizes,
                                                                               Path(tmp)):
            for planner in PLANNERS:
                d, p = domain, problem
                if peer_domain and not planner.startswith("oacplan"):
                    d = peer_domain[0]  # the PDDL export for the peers
                if (family, planner) in gave_up:
                    print(f"{label:24} {planner:22} skipped (limit hit on a smaller size)")
                    continue
                r = run(planner, d, p, args.limit)
                results[label, planner] = r
                if r["status"] in ("timeout",) or r["status"].startswith("error"):
                    if r["status"] == "timeout":
                        gave_up.add((family, planner))
                    print(f"{label:24} {planner:22} {r['status']} "
                          f"(wall {fmt(r.get('wall'), '.2f')} s)")
                    continue
                ours = results.get((label, "oacplan gbfs-ff"), {})
                ratio = None
                if planner.startswith("pyperplan") and ours.get("time") and r.get("time"):
                    ratio = r["time"] / ours["time"]
                elif planner.startswith("fd") and ours.get("wall") and r.get("wall"):
                    ratio = r["wall"] / ours["wall"]
                print(f"{label:24} {planner:22} {fmt(r.get('length'), 'd'):>6} "
                      f"{fmt(optimal, 'd'):>7} {fmt(r.get('expanded'), 'd'):>9} "
                      f"{fmt(r.get('time'), '.3f'):>8} {fmt(r.get('wall'), '.3f'):>8} "
                      f"{fmt(ratio, '.1f'):>7}", flush=True)
            print()
    summary(results, sizes)


def summary(results: dict, sizes: list[int]) -> None:
    def get(label, planner, key):
        return results.get((label, planner), {}).get(key)

    print("targets (issues 4 and 15):")
    big = max(sizes)
    label = f"water buffered N={big}"
    ours_wall, fd_wall = get(label, OURS[0], "wall"), get(label, "fd eager greedy FF", "wall")
    if ours_wall is not None and fd_wall is not None:
        print(f"  {label}: oacplan wall {ours_wall:.3f} s vs fd eager greedy FF "
              f"{fd_wall:.3f} s ({'no slower' if ours_wall <= fd_wall else 'SLOWER'})")
    for layout in ("free", "occupied"):
        label = f"water {layout} N={big}"
        ours_wall, ours_len = get(label, OURS[0], "wall"), get(label, OURS[0], "length")
        for fd in ("fd greedy FF", "fd lama-first"):
            fd_wall, fd_len = get(label, fd, "wall"), get(label, fd, "length")
            if None not in (ours_wall, fd_wall, ours_len, fd_len):
                print(f"  {label}: oacplan wall {ours_wall:.3f} s vs {fd} {fd_wall:.3f} s"
                      f" ({'below' if ours_wall < fd_wall else 'NOT below'}); length "
                      f"{ours_len} vs {fd_len} ({'no longer' if ours_len <= fd_len else 'LONGER'})")
        for n in sizes:
            label = f"water {layout} N={n}"
            ours_t, peer_t = get(label, OURS[0], "time"), get(label, PYPERPLAN[0], "time")
            if ours_t and peer_t:
                print(f"  {label}: pyperplan GBFS+hFF / oacplan time = {peer_t / ours_t:.0f}x")
    for n in sizes:
        if n <= 8:
            label = f"water free N={n}"
            t, length = get(label, OURS[1], "time"), get(label, OURS[1], "length")
            if length is not None:
                print(f"  {label}: oacplan A*+LM-cut length {length} (optimal "
                      f"{water_serving.optimal_length(n)}) in {t:.3f} s")


if __name__ == "__main__":
    main()
