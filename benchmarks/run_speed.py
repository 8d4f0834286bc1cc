"""Where a run's time goes, per shipped task: start-up, binding, execution, and the
physics alone, headless.

Each task runs as ``oacplan run TASK`` (:func:`oacplan.cli.main`) in a fresh Python
process, so start-up is what a user waits for:

- **start-up**: from spawning the process to its first control tick (the first call of
  :meth:`oacplan.dmp.Sequencer.step`, noticed by a wrapper the child installs), wall
  seconds, and the child's CPU seconds until then (the machine is shared: CPU time is
  the steadier figure when other processes run);
- **binding**, **check**, **execution**: the run's own figures
  (:class:`oacplan.execution.RunResult`; the check is the geometric check of each chain
  before it runs, the kinematic twin's rollouts);
- **physics-only**: as many ``pybullet.stepSimulation`` calls as the run made from its
  first control tick on, on the same world built afresh (the task's objects at the
  same poses), nothing else; **exec/phys** is execution over physics-only (1.0 would be
  a control loop that costs nothing), **in-run** the share of execution spent inside
  ``stepSimulation`` during the run itself (its contacts and water as they were);
- **RTF**: simulated seconds per execution wall second.

The last line times ``oacplan --help`` (best of three).

Usage::

    python benchmarks/run_speed.py [domains/water_serving.yaml ...] [--seed 0]
        [--randomize] [--perturb push]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MARK = "run_speed: "         # the child's line of figures (the simulator prints too)


def child(task: str, seed: int, randomize: bool, perturb: str | None) -> None:
    """Run ``task`` as the CLI does and print the figures as one JSON line."""
    import pybullet

    import oacplan.execution
    from oacplan.cli import main
    from oacplan.dmp import Sequencer

    figures: dict = {"calls": 0, "inside": 0.0}
    step, simulate, run_task = Sequencer.step, pybullet.stepSimulation, oacplan.execution.run_task

    def first_tick(self, *args, **kwargs):
        if "first_tick" not in figures:
            figures["first_tick"], figures["cpu"] = time.time(), time.process_time()
        return step(self, *args, **kwargs)

    def counted(*args, **kwargs):
        if "first_tick" not in figures:
            return simulate(*args, **kwargs)
        start = time.perf_counter()
        result = simulate(*args, **kwargs)
        figures["inside"] += time.perf_counter() - start
        figures["calls"] += 1
        return result

    def recorded(*args, **kwargs):
        result = run_task(*args, **kwargs)
        figures["result"] = result
        return result

    Sequencer.step, pybullet.stepSimulation = first_tick, counted  # type: ignore[method-assign]
    oacplan.execution.run_task = recorded
    argv = ["run", task, "--quiet", "--seed", str(seed)] + (["--randomize"] if randomize
                                                           else [])
    code = main(argv + (["--perturb", perturb] if perturb else []))
    result = figures.pop("result")
    figures.update(code=code, binding=result.binding, check=result.check,
                   execution=result.execution,
                   simulated=result.simulated, success=result.success,
                   physics_only=physics_only(task, seed, randomize, figures["calls"],
                                             simulate))
    print(MARK + json.dumps(figures), flush=True)


def physics_only(task: str, seed: int, randomize: bool, calls: int, simulate) -> float:
    """Wall seconds of ``calls`` bare ``stepSimulation`` calls on the task's world."""
    from oacplan.oac import load_task
    from oacplan.world import World
    from oacplan.world.placement import object_specs

    loaded = load_task(task)
    world = World(object_specs(loaded.objects, loaded.scene, randomize, seed),
                  scene=loaded.scene.file)
    try:
        start = time.perf_counter()
        for _ in range(calls):
            simulate(physicsClientId=world.client)
        return time.perf_counter() - start
    finally:
        world.close()


def measure(task: str, args) -> dict:
    """Spawn the child for ``task``; its figures and the start-up measured from here."""
    command = [sys.executable, __file__, "--child", task, "--seed", str(args.seed)]
    command += (["--randomize"] if args.randomize else []) + (
        ["--perturb", args.perturb] if args.perturb else [])
    spawned = time.time()
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, check=False)
    lines = [line for line in done.stdout.splitlines() if line.startswith(MARK)]
    if done.returncode != 0 or not lines:
        raise SystemExit(f"{task}: the run failed:\n{done.stderr[-2000:]}")
    figures = json.loads(lines[0][len(MARK):])
    figures["startup"] = figures["first_tick"] - spawned
    return figures


def help_time() -> float:
    """Best wall seconds of three ``oacplan --help``."""
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "oacplan", "--help"], capture_output=True,
                       cwd=ROOT, check=True)
        best = min(best, time.perf_counter() - start)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--randomize", action="store_true")
    parser.add_argument("--perturb", metavar="KIND")
    parser.add_argument("--child", metavar="TASK", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.child, args.seed, args.randomize, args.perturb)
        return
    tasks = args.tasks or sorted(str(p.relative_to(ROOT)) for p in (ROOT / "domains").glob(
        "*.yaml"))
    print(f"{'task':<16} {'ok':<3} {'start-up s':>10} {'(cpu s)':>8} {'bind s':>7} "
          f"{'check s':>7} {'exec s':>7} {'phys s':>7} {'exec/phys':>9} {'in-run':>7} {'steps':>6} "
          f"{'sim s':>6} {'RTF':>5}")
    for task in tasks:
        f = measure(task, args)
        print(f"{Path(task).stem:<16} {'yes' if f['success'] else 'no':<3} "
              f"{f['startup']:10.2f} {f['cpu']:8.2f} {f['binding']:7.3f} "
              f"{f['check']:7.2f} {f['execution']:7.2f} {f['physics_only']:7.2f} "
              f"{f['execution'] / f['physics_only']:9.1f} "
              f"{f['inside'] / f['execution']:7.0%} {f['calls']:6d} {f['simulated']:6.1f} "
              f"{f['simulated'] / f['execution']:5.1f}")
    print(f"oacplan --help: {help_time():.2f} s")


if __name__ == "__main__":
    main()
