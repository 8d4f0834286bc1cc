"""What a search returns, and the limits it runs under."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

SOLVED, UNSOLVABLE, LIMIT = "solved", "unsolvable", "limit"


@dataclass
class Limits:
    """Stop after ``max_expansions`` expanded states or ``max_time`` seconds."""

    max_expansions: int | None = None
    max_time: float | None = None
    start: float = field(default_factory=time.perf_counter)

    def hit(self, expanded: int) -> str | None:
        """Why the search must stop now, or None.  Time is checked every 256 states."""
        if self.max_expansions is not None and expanded >= self.max_expansions:
            return f"expansion limit of {self.max_expansions} states reached"
        if self.max_time is not None and not expanded & 255 and \
                time.perf_counter() - self.start > self.max_time:
            return f"time limit of {self.max_time:g} s reached after {expanded} states"
        return None


@dataclass
class SearchResult:
    """``status`` is ``"solved"``, ``"unsolvable"`` (proven) or ``"limit"``.

    ``plan`` holds operator indices of the task searched.  ``expanded`` counts states
    whose successors were generated (the goal state included, as pyperplan counts),
    ``evaluated`` heuristic evaluations.
    """

    status: str
    plan: list[int] = field(default_factory=list)
    expanded: int = 0
    generated: int = 0
    evaluated: int = 0
    message: str = ""


def trace(parent: dict, state) -> list[int]:
    """The operators on the parent chain from the root to ``state``."""
    plan = []
    while parent[state] is not None:
        state, op = parent[state]
        plan.append(op)
    plan.reverse()
    return plan


def finished(task, state, parent: dict, limits: Limits, expanded: int, generated: int,
             evaluated: int) -> SearchResult | None:
    """The result when the search ends at the state just expanded, or None to go on.

    A goal state is solved (checked first, so a goal found on the last allowed
    expansion counts); otherwise a hit limit ends the search.
    """
    if task.is_goal(state):
        return SearchResult(SOLVED, trace(parent, state), expanded, generated, evaluated)
    why = limits.hit(expanded)
    if why:
        return SearchResult(LIMIT, expanded=expanded, generated=generated,
                            evaluated=evaluated, message=why)
    return None


def exhausted(expanded: int, what: str = "states") -> SearchResult:
    return SearchResult(UNSOLVABLE, expanded=expanded,
                        message=f"search space exhausted after {expanded} {what}: "
                                "the goal is unreachable")
