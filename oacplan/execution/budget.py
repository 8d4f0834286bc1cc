"""How many times a run replans before it gives up.

A step that ran and failed (a check of its effects, a collision) cost an execution:
those replans are the user's ``--max-replans``.  A step the geometric check ruled out
cost a plan and a rollout only, and a plan that ran steps before its block made
progress (a crowded table is cleared one object at a time, each move its own replan),
so those replans are counted in a row, from the last plan that ran a step
(``FeasibilityParameters.max_replans``).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class ReplanBudget:
    """The replans left of each kind (``after_failure``: the user's ``--max-replans``;
    ``in_a_row``: geometric replans with no step run between them)."""

    after_failure: int
    in_a_row: int
    failures: int = 0
    stalled: int = 0

    def spend(self, ran_steps: bool, geometric: bool) -> bool:
        """Count a replan after a plan that ``ran_steps`` (or not) and ended blocked by
        the check (``geometric``) or failed; False, and nothing counted, when the
        budget of its kind is used up."""
        if ran_steps:
            self.stalled = 0
        if geometric:
            if self.stalled >= self.in_a_row:
                return False
            self.stalled += 1
        else:
            if self.failures >= self.after_failure:
                return False
            self.failures += 1
        return True
