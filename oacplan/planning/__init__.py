"""STRIPS planning over object-action complexes.

Symbols in, plans out: nothing here imports the DMP code or PyBullet.
"""

from oacplan.planning.schema import (ActionSchema, Atom, Domain, Mark, Parameter,
                                     Predicate, Problem, validate)

__all__ = ["ActionSchema", "Atom", "Domain", "Mark", "Parameter", "Predicate", "Problem",
           "validate"]
