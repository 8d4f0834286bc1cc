"""PDDL (STRIPS with typing, negative pre-conditions and equality) in and out."""

from oacplan.planning.pddl.reader import parse_domain, parse_problem, read, read_domain, \
    read_problem
from oacplan.planning.pddl.writer import domain_text, problem_text

__all__ = ["domain_text", "parse_domain", "parse_problem", "problem_text", "read",
           "read_domain", "read_problem"]
