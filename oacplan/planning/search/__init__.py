"""Search over the ground task: A*, greedy best-first (eager and lazy) and breadth-first.

Every search returns a :class:`SearchResult` and tells apart a solved task, a proven
unsolvable one (the reachable state space was exhausted) and a limit that was hit.
"""

from oacplan.planning.search.astar import astar
from oacplan.planning.search.bfs import breadth_first
from oacplan.planning.search.gbfs import greedy_best_first
from oacplan.planning.search.result import Limits, SearchResult

__all__ = ["Limits", "SearchResult", "astar", "breadth_first", "greedy_best_first"]
