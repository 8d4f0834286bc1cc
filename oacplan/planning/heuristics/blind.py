"""The blind heuristic: 0 in goal states, the cheapest operator cost elsewhere."""

from __future__ import annotations

from oacplan.planning.task import Task


class BlindHeuristic:
    def __init__(self, task: Task) -> None:
        self.task = task
        self.min_cost = min((op.cost for op in task.operators), default=0)

    def __call__(self, state: int) -> int:
        return 0 if self.task.is_goal(state) else self.min_cost
