"""Heuristics over the ground task: blind, hmax, hadd, hFF and LM-cut.

Each is built once per task and then called with a state bitset; it returns the
estimated cost to the goal, ``math.inf`` when the goal is unreachable even in the delete
relaxation.  Grounding turns negative pre-conditions and goals into positive conditions
on complement facts, so the heuristics see them; the ``neg`` conditions an operator of a
hand-built task may carry are ignored, which only lowers the estimate (and so keeps
hmax and LM-cut admissible).

hmax, hFF and LM-cut run in the C extension :mod:`oacplan.planning._native` where it is
built (the same algorithms: the Python code here is what runs without it).
"""

from oacplan.planning.heuristics.blind import BlindHeuristic
from oacplan.planning.heuristics.lm_cut import LmCutHeuristic
from oacplan.planning.heuristics.relaxation import (
                                                    FFHeuristic,
                                                    HAddHeuristic,
                                                    HMaxHeuristic,
)

__all__ = ["BlindHeuristic", "FFHeuristic", "HAddHeuristic", "HMaxHeuristic",
           "LmCutHeuristic"]
