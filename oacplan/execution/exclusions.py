"""Ground actions the world has ruled out, told to the planner as pre-conditions.

When the geometry of a bound step is infeasible (:mod:`.feasibility`) or a step failed
with the same binding in the same state before, the runner does not try it again as it
is: the replanned task excludes that ground action -- and where an obstacle blocked it,
only while the obstacle stands at its place.  The planner can then choose another way,
or move the obstacle first.

Both stay plain STRIPS with negation.  For a schema ``S(x)`` with excluded groundings,
``S`` gains the pre-condition ``(not (excluded_S x))``, and a copy ``S__clear(x, b, p)``
applies to an excluded grounding once its obstacle ``b`` is no longer at ``p``:
``(excluded_while_S x b p)`` and ``(not (at b p))``.  The initial state lists the
exclusions; a plan's copies are named back to their schema (:func:`original_step`).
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
    schemas = {s.name: s for s in domain.actions}
    actions, predicates = [], dict(domain.predicates)
    init = set(problem.init)
    for schema in domain.actions:
        mine = [e for e in exclusions if e.action == schema.name]
        if not mine:
            actions.append(schema)
            continue
        names = tuple(p.name for p in schema.parameters)
        excluded, excluded_while = f"excluded_{schema.name}", f"excluded_while_{schema.name}"
        obstacle = Parameter("?oacplan_obstacle", ROOT_TYPE)
        place = Parameter("?oacplan_place", ROOT_TYPE)
        predicates[excluded] = Predicate(excluded, schema.parameters)
        predicates[excluded_while] = Predicate(excluded_while,
                                               (*schema.parameters, obstacle, place))
        actions.append(replace(schema, negative_precondition=(
            *schema.negative_precondition, Atom(excluded, names))))
        actions.append(replace(
            schema, name=schema.name + CLEAR_SUFFIX,
            parameters=(*schema.parameters, obstacle, place),
            precondition=(*schema.precondition,
                          Atom(excluded_while, (*names, obstacle.name, place.name))),
            negative_precondition=(*schema.negative_precondition,
                                   Atom("at", (obstacle.name, place.name)))))
        ground = [(e, args) for e in mine for args in _groundings(e.args, schema, domain,
                                                                   problem)]
        # a grounding excluded whatever stands where has no copy that lifts it
        always = {args for e, args in ground if e.place is None}
        for e, args in ground:
            init.add(Atom(excluded, args))
            if e.obstacle is not None and e.place is not None and args not in always:
                init.add(Atom(excluded_while, (*args, e.obstacle, e.place)))
    assert all(e.action in schemas for e in exclusions), "an exclusion names no schema"
    return (replace(domain, predicates=predicates, actions=actions),
            replace(problem, init=init))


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
    if not step.action.endswith(CLEAR_SUFFIX):
        return step
    return replace(step, action=step.action[:-len(CLEAR_SUFFIX)], args=step.args[:-2])
