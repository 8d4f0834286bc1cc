"""The planners' names, apart from their code, so that a command line can offer them
without importing the planner (``oacplan plan --help`` starts in a fraction of a
second); :mod:`.planner` says what each one does."""

OPTIMAL_PLANNERS = ("astar-lmcut", "astar-hmax", "astar-blind")
PLANNERS = ("gbfs-ff", "gbfs-ff-eager", *OPTIMAL_PLANNERS, "bfs")
DEFAULT_PLANNER = "gbfs-ff"
