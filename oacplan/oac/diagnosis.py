"""Why a task may have no plan, in the user's terms: objects the arm cannot reach.

The planner proves a goal unreachable over facts; a user wants to know which object is
the cause.  With the library's scene rules, an object at a place out of the arm's reach
(``geometry.arm_reach``) can never be taken, nor can anything be put there.
"""

from __future__ import annotations

import math

from oacplan.oac.task import Task


def out_of_reach(task: Task) -> list[str]:
    """One line for each object standing at a place the arm cannot reach."""
    reach = task.library.geometry.arm_reach
    if reach is None or "reachable" not in task.library.vocabulary.predicates:
        return []
    low, high = reach
    reachable = {a.args[0] for a in task.problem.init if a.predicate == "reachable"}
    found = []
    for name, obj in task.objects.items():
        if obj.at is None or obj.at in reachable:
            continue
        distance = math.hypot(*obj.position)
        found.append(f"{name} stands {distance:.2f} m from the robot's base, beyond the "
                     f"arm's reach ({low:.2f}-{high:.2f} m)")
    return found
