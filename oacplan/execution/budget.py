"""How many times a run replans before it gives up.

A step that ran and failed (a check of its effects, a collision) cost an execution:
those replans are the user's ``--max-replans``.  A step the geometric check ruled out
cost a plan and a rollout only, and is counted in a row: from the last replan at which
more of the goal held than ever before in the run.  A crowded table is cleared one
object at a time, each move a replan of its own, and the goal's facts come true as it
goes; a plan that only carries objects from place to place never brings a new one, so
the run stops within ``in_a_row`` replans of its best, and within ``in_a_row`` times
the goal's facts plus one in all.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class ReplanBudget:
    """The limits of each kind of replan (``after_failure``: the user's
    ``--max-replans``; ``in_a_row``: geometric replans since more of the goal held than
    ever before) and what was spent of them."""

    after_failure: int
    in_a_row: int
    failures: int = 0
    stalled: int = 0
    best: int = -1          # the most goal facts that held at a replan so far

    def spend(self, goal_held: int, geometric: bool) -> bool:
        """Count a replan with ``goal_held`` of the goal's facts holding, after a step
        the check ruled out (``geometric``) or one that failed; False, and nothing
        counted, when the budget of its kind is used up."""
        if goal_held > self.best:
            self.best, self.stalled = goal_held, 0
        if geometric:
            if self.stalled >= self.in_a_row:
                return False
            self.stalled += 1
        else:
            if self.failures >= self.after_failure:
                return False
            self.failures += 1
        return True
