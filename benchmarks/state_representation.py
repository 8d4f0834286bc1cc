"""States as int bitsets vs frozensets of fact indices: the operations search repeats.

On the ground water-serving task (N = 32, 4460 operators) and the states along a plan:
find the applicable operators (testing every operator, or through the trigger-fact
index of :class:`~oacplan.planning.task.Task`), apply them, and look the successors up
in a dict (duplicate detection).  Same work, two representations.

    python benchmarks/state_representation.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks import water_serving  # noqa: E402
from oacplan.planning.grounding import ground  # noqa: E402
from oacplan.planning.pddl import parse_domain, parse_problem  # noqa: E402
from oacplan.planning.planner import plan  # noqa: E402
from oacplan.planning.task import members  # noqa: E402


def main() -> None:
    domain = parse_domain(water_serving.DOMAIN)
    problem = parse_problem(water_serving.problem(32), domain)
    task = ground(domain, problem)
    by_name = {op.name: op for op in task.operators}
    states = [task.init]
    for step in plan(domain, problem).steps:
        states.append(by_name[str(step)].apply(states[-1]))
    ops = task.operators

    def with_ints() -> int:
        seen, n = {}, 0
        for s in states:
            for op in ops:
                if s & op.pre_mask == op.pre_mask:
                    seen[(s & ~op.del_mask) | op.add_mask] = 1
                    n += 1
        return n

    sets = [frozenset(members(s)) for s in states]
    fops = [(frozenset(op.pre), frozenset(op.add), frozenset(op.delete)) for op in ops]

    def with_frozensets() -> int:
        seen, n = {}, 0
        for s in sets:
            for pre, add, delete in fops:
                if pre <= s:
                    seen[(s - delete) | add] = 1
                    n += 1
        return n

    by_trigger = task._by_trigger

    def triggered_ints() -> int:  # what Task.applicable does
        seen, n = {}, 0
        for s in states:
            for i in task.applicable(s):
                op = ops[i]
                seen[(s & ~op.del_mask) | op.add_mask] = 1
                n += 1
        return n

    def triggered_frozensets() -> int:  # the same index, frozenset states
        seen, n = {}, 0
        for s in sets:
            found = [i for f in s for i in by_trigger[f] if fops[i][0] <= s]
            found.sort()
            for i in found:
                pre, add, delete = fops[i]
                seen[(s - delete) | add] = 1
                n += 1
        return n

    timings = {}
    for name, fn in (("int bitset, every operator tested", with_ints),
                     ("frozenset, every operator tested", with_frozensets),
                     ("int bitset, trigger index", triggered_ints),
                     ("frozenset, trigger index", triggered_frozensets)):
        best = float("inf")
        for _ in range(3):
            start = time.perf_counter()
            count = fn()
            best = min(best, time.perf_counter() - start)
        timings[name] = best
        print(f"{name:34} {best * 1e3:8.1f} ms  ({len(states)} states, {len(ops)} "
              f"operators, {count} successors)")


if __name__ == "__main__":
    main()
