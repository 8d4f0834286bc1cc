"""PDDL in and out: the fragment Fast Downward reads (STRIPS, typing, ADL, action
costs), read into the lifted task of :mod:`oacplan.planning.schema`."""

from oacplan.planning.pddl.reader import (
    parse_domain,
    parse_problem,
    read,
    read_domain,
    read_problem,
)
from oacplan.planning.pddl.requirements import requirement_warning
from oacplan.planning.pddl.writer import domain_text, problem_text

__all__ = ["domain_text", "parse_domain", "parse_problem", "problem_text", "read",
           "read_domain", "read_problem", "requirement_warning"]
