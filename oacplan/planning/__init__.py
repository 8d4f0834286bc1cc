"""STRIPS planning over object-action complexes.

Symbols in, plans out: nothing here imports the DMP code or PyBullet.

>>> from oacplan.planning import pddl, plan
>>> domain, problem = pddl.read("domain.pddl", "problem.pddl")  # doctest: +SKIP
>>> result = plan(domain, problem, planner="astar-lmcut")         # doctest: +SKIP
>>> [str(step) for step in result.steps]                          # doctest: +SKIP

The names below are imported when first used, so that importing a submodule (the
command line reads :mod:`.planners`) does not load the whole planner.
"""

from __future__ import annotations

import importlib

_HOMES = {"ActionSchema": "schema", "Atom": "schema", "Domain": "schema", "Mark": "schema",
          "Parameter": "schema", "Predicate": "schema", "Problem": "schema",
          "validate": "schema", "NoPlan": "planner", "Plan": "planner", "Step": "planner",
          "plan": "planner", "DEFAULT_PLANNER": "planners", "PLANNERS": "planners"}

__all__ = ["DEFAULT_PLANNER", "PLANNERS", "ActionSchema", "Atom", "Domain", "Mark", "NoPlan",
           "Parameter", "Plan", "Predicate", "Problem", "Step", "plan", "validate"]


def __getattr__(name: str):
    if name in _HOMES:
        return getattr(importlib.import_module(f"oacplan.planning.{_HOMES[name]}"), name)
    raise AttributeError(f"module 'oacplan.planning' has no attribute {name!r}")
