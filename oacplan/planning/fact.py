"""A ground fact: ``(predicate, *args)``, a plain tuple of strings.

The one representation of a ground fact outside the search: plan steps carry their
pre-conditions and effects as facts, and execution (the monitor, the binder) reads
them as they are.  :func:`fact_text` is the one way to print a fact as PDDL.
"""

from __future__ import annotations

Fact = tuple[str, ...]


def fact_text(fact: Fact) -> str:
    """``("at", "cup1", "spot_a")`` -> ``"(at cup1 spot_a)"``."""
    return "(" + " ".join(fact) + ")"
