"""Ground actions the world has ruled out, told to the planner as pre-conditions.

When the geometry of a bound step is infeasible (:mod:`.feasibility`) or a step failed
with the same binding in the same state before, the runner does not try it again as it
is: the replanned task excludes that ground action -- and where an obstacle blocked it,
only while the obstacle stands at its place.  The planner can then choose another way,
or move the obstacle first.

Both stay plain STRIPS with negation.  For a schema ``S(x)`` with excluded groundings,
``S`` gains the pre-condition ``(not (excluded_S x))``.  A grounding excluded only while
obstacles stand at places -- ``k`` of them, each (object ``b_i``, place ``p_i``) -- has
a copy ``S__clear<k>(x, b_1, p_1, ..., b_k, p_k)`` that applies once none of them is
there: ``(excluded_while<k>_S x b_1 p_1 ... b_k p_k)`` and every ``(not (at b_i p_i))``.
(One copy per condition would lift the exclusion as soon as any one obstacle left.)
The initial state lists the exclusions; a plan's copies are named back to their schema
(:func:`original_step`).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace

from oacplan.planning.schema import ROOT_TYPE, Atom, Domain, Parameter, Predicate, Problem

CLEAR_SUFFIX = "__clear"


@dataclass(frozen=True)
class Exclusion:
    """Ground action ``action(args)`` is not to be done (while ``obstacle`` stands at
    ``place``, when both are known); ``reason`` says why, for the run log.  An argument
    None stands for any object (of the parameter's type)."""

    action: str
    args: tuple[str | None, ...]
    reason: str
    obstacle: str | None = None
    place: str | None = None

    @property
    def condition(self) -> str | None:
        """The fact while which it holds (``(at box1 spot_b)``), or None: always."""
        return None if self.place is None else f"(at {self.obstacle} {self.place})"

    def describe(self) -> str:
        """``(place_cup cup1 * home) while (at box1 spot_b)``."""
        return "(" + " ".join((self.action, *(a or "*" for a in self.args))) + ")" + \
            (f" while {self.condition}" if self.condition else "")

    def to_json(self) -> dict:
        return {"action": self.action, "arguments": [a or "*" for a in self.args],
                "reason": self.reason, "while": self.condition}


@dataclass(frozen=True)
class Attempt:
    """A ground action that failed: the state it was tried in and where its objects
    stood (x, y in m) when it was bound."""

    state: frozenset
    where: dict

    def repeated_by(self, state: frozenset, where: dict, tolerance: float) -> bool:
        """Whether trying it again now would be the same attempt: the same state, and
        each of its objects within ``tolerance`` of where it stood (an object nudged
        further by the failed attempt gives another binding, worth one more try)."""
        return state == self.state and all(
            name in where and math.dist(xy, where[name]) <= tolerance
            for name, xy in self.where.items())


def excluding(domain: Domain, problem: Problem,
              exclusions: list[Exclusion]) -> tuple[Domain, Problem]:
    """Copies of ``domain`` and ``problem`` in which the exclusions hold."""
    if not exclusions:
        return domain, problem
    schemas = {s.name for s in domain.actions}
    assert all(e.action in schemas for e in exclusions), "an exclusion names no schema"
    actions, predicates = [], dict(domain.predicates)
    init = set(problem.init)
    for schema in domain.actions:
        mine = [e for e in exclusions if e.action == schema.name]
        if not mine:
            actions.append(schema)
            continue
        excluded = f"excluded_{schema.name}"
        predicates[excluded] = Predicate(excluded, schema.parameters)
        names = tuple(p.name for p in schema.parameters)
        actions.append(replace(schema, negative_precondition=(
            *schema.negative_precondition, Atom(excluded, names))))
        # grounding -> the (obstacle, place) pairs while which it is excluded; None: always
        conditions: dict[tuple[str, ...], set | None] = {}
        for e in mine:
            for args in _groundings(e.args, schema, domain, problem):
                init.add(Atom(excluded, args))
                known = conditions.get(args, set())
                conditions[args] = None if known is None or e.place is None or \
                    e.obstacle is None else known | {(e.obstacle, e.place)}
        for k in sorted({len(c) for c in conditions.values() if c is not None}):
            copy, fact = _clearing_copy(schema, k, predicates)
            actions.append(copy)
            for args, pairs in conditions.items():
                if pairs is not None and len(pairs) == k:
                    init.add(Atom(fact, (*args, *itertools.chain(*sorted(pairs)))))
    return (replace(domain, predicates=predicates, actions=actions),
            replace(problem, init=init))


def _clearing_copy(schema, k: int, predicates: dict):
    """``schema``'s copy for groundings excluded while ``k`` obstacles stand at their
    places, and the name of the fact that lists them (added to ``predicates``)."""
    pairs = [(Parameter(f"?oacplan_obstacle{i}", ROOT_TYPE),
              Parameter(f"?oacplan_place{i}", ROOT_TYPE)) for i in range(k)]
    extra = tuple(itertools.chain(*pairs))
    fact = f"excluded_while{k}_{schema.name}"
    predicates[fact] = Predicate(fact, (*schema.parameters, *extra))
    names = tuple(p.name for p in (*schema.parameters, *extra))
    copy = replace(
        schema, name=f"{schema.name}{CLEAR_SUFFIX}{k}", parameters=(*schema.parameters, *extra),
        precondition=(*schema.precondition, Atom(fact, names)),
        negative_precondition=(*schema.negative_precondition,
                               *(Atom("at", (b.name, p.name)) for b, p in pairs)))
    return copy, fact


def _groundings(args: tuple[str | None, ...], schema, domain: Domain,
                problem: Problem) -> list[tuple[str, ...]]:
    """``args`` with each None replaced by every object of its parameter's type."""
    choices = [[a] if a is not None else
               sorted(o for o, kind in {**domain.constants, **problem.objects}.items()
                      if domain.is_subtype(kind, p.type))
               for a, p in zip(args, schema.parameters, strict=True)]
    return list(itertools.product(*choices))


def original_step(step):
    """A plan step of an excluding domain as a step of the task's own (a copy's name
    and extra arguments dropped)."""
    name, suffix, k = step.action.rpartition(CLEAR_SUFFIX)
    if not (suffix and k.isdigit()):
        return step
    return replace(step, action=name, args=step.args[:len(step.args) - 2 * int(k)])
