"""STRIPS planning over object-action complexes.

Symbols in, plans out: nothing here imports the DMP code or PyBullet.

>>> from oacplan.planning import pddl, plan
>>> domain, problem = pddl.read("domain.pddl", "problem.pddl")  # doctest: +SKIP
>>> result = plan(domain, problem, planner="astar-lmcut")         # doctest: +SKIP
>>> [str(step) for step in result.steps]                          # doctest: +SKIP
"""

from oacplan.planning.schema import (ActionSchema, Atom, Domain, Mark, Parameter,
                                     Predicate, Problem, validate)
from oacplan.planning.planner import (DEFAULT_PLANNER, PLANNERS, NoPlan, Plan, Step,
                                      plan)

__all__ = ["ActionSchema", "Atom", "DEFAULT_PLANNER", "Domain", "Mark", "NoPlan",
           "PLANNERS", "Parameter", "Plan", "Predicate", "Problem", "Step", "plan",
           "validate"]
