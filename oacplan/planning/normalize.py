"""Compile ADL away, as Fast Downward's translator does (Helmert 2009, section 5):
every action becomes one or more schemas whose pre-condition is a conjunction of
literals and whose conditional effects have no parameters and conjunctions of literals
as conditions.

For an action with pre-condition ``phi`` over the problem's objects:

1. Existential quantifiers at the top of ``phi`` (under ``and`` only) become extra
   parameters: ``exists ?y: psi`` holds iff some binding of ``?y`` satisfies ``psi``, and
   grounding enumerates exactly those bindings.  The plan prints the action's own
   parameters only (:attr:`ActionSchema.shown`).
2. The rest is expanded (:func:`oacplan.planning.formula.expand`: negation normal form,
   the remaining quantifiers as finite conjunctions and disjunctions) and put in
   disjunctive normal form ``D_1 or ... or D_k``; the action becomes ``k`` schemas of
   the same name, the ``i``-th with pre-condition ``D_i``.  A ground action is then
   applicable iff one of its copies is.
3. A conditional effect ``forall ?x: (when c e)`` becomes one parameter-free effect per
   object tuple for ``?x`` and per disjunct of ``c``: ``e`` happens iff some disjunct of
   ``c`` holds for that tuple, and adding (or deleting) a fact twice is adding it once.

Goals are compiled the same way into one artificial action ``(reach-goal)`` when they
are more than a conjunction of literals: its pre-condition is the goal and its only
effect the fact ``(goal-reached)``, which becomes the goal (Fast Downward does this with
an axiom).
"""

from __future__ import annotations

from dataclasses import replace

from oacplan.planning.formula import And, Formula, Quantified, dnf, expand, substitute
from oacplan.planning.schema import (
    ActionSchema,
    Atom,
    ConditionalEffect,
    Domain,
    Parameter,
    Predicate,
    Problem,
)

GOAL_ACTION = "<reach goal>"
GOAL_FACT = "<goal reached>"


def _lift_existentials(formula: Formula, taken: set[str]) -> tuple[Formula,
                                                                    list[Parameter]]:
    """Pull the existential quantifiers under the top ``and`` into parameters."""
    if isinstance(formula, And):
        parts, params = [], []
        for part in formula.parts:
            inner, more = _lift_existentials(part, taken)
            parts.append(inner)
            params += more
        return And(tuple(parts)), params
    if isinstance(formula, Quantified) and not formula.universal:
        binding = {}
        params = []
        for p in formula.parameters:
            name, k = p.name, 0
            while name in taken:
                k += 1
                name = f"{p.name}-{k}"
            taken.add(name)
            binding[p.name] = name
            params.append(Parameter(name, p.type, p.mark))
        body, more = _lift_existentials(substitute(formula.body, binding), taken)
        return body, params + more
    return formula, []


def _objects_of(domain: Domain, problem: Problem):
    every = {**domain.constants, **problem.objects}
    cache: dict[str, list[str]] = {}

    def objects_of(type_name: str) -> list[str]:
        if type_name not in cache:
            cache[type_name] = sorted(o for o, t in every.items()
                                      if domain.is_subtype(t, type_name))
        return cache[type_name]
    return objects_of


def _effects(action: ActionSchema, objects_of) -> tuple[ConditionalEffect, ...]:
    out: list[ConditionalEffect] = []
    for effect in action.effects:
        names = [p.name for p in effect.parameters]
        tuples: list[tuple[str, ...]] = [()]
        for p in effect.parameters:
            tuples = [t + (o,) for t in tuples for o in objects_of(p.type)]
        for objs in tuples:
            binding = dict(zip(names, objs, strict=True))
            add = tuple(a.substitute(binding) for a in effect.add)
            delete = tuple(a.substitute(binding) for a in effect.delete)
            if effect.condition is None:
                out.append(ConditionalEffect((), None, add, delete))
                continue
            condition = expand(substitute(effect.condition, binding), objects_of)
            for pos, neg, eq, neq in dnf(condition):
                literals = (*pos, *(_not(a) for a in neg), *(_eq(a, b) for a, b in eq),
                            *(_not(_eq(a, b)) for a, b in neq))
                out.append(ConditionalEffect((), And(literals), add, delete))
    return tuple(out)


def _not(part):
    from oacplan.planning.formula import Not
    return Not(part)


def _eq(a: str, b: str):
    from oacplan.planning.formula import Equals
    return Equals(a, b)


def compile_action(action: ActionSchema, objects_of) -> list[ActionSchema]:
    """The schemas of one action (see the module docstring); [action] if it is STRIPS."""
    if action.is_strips:
        return [action]
    effects = _effects(action, objects_of)
    if action.formula is None:
        return [replace(action, effects=effects)]
    taken = {p.name for p in action.parameters}
    body, extra = _lift_existentials(action.formula, taken)
    out = []
    for pos, neg, eq, neq in dnf(expand(body, objects_of)):
        out.append(replace(
            action, parameters=action.parameters + tuple(extra),
            precondition=action.precondition + pos,
            negative_precondition=action.negative_precondition + neg,
            equalities=action.equalities + eq, inequalities=action.inequalities + neq,
            formula=None, effects=effects,
            shown=len(action.parameters) if extra else action.shown))
    return out


def compile_adl(domain: Domain, problem: Problem) -> tuple[Domain, Problem]:
    """The task with ADL compiled away (see the module docstring); the same objects
    if it was STRIPS already."""
    if all(a.is_strips for a in domain.actions) and problem.goal_formula is None:
        return domain, problem
    objects_of = _objects_of(domain, problem)
    actions = [s for a in domain.actions for s in compile_action(a, objects_of)]
    predicates = dict(domain.predicates)
    if problem.goal_formula is not None:
        predicates[GOAL_FACT] = Predicate(GOAL_FACT)
        goal = And((*problem.goal, *(_not(a) for a in problem.negative_goal),
                    problem.goal_formula))
        reach = ActionSchema(GOAL_ACTION, formula=goal, add=(Atom(GOAL_FACT),), cost=0)
        actions += compile_action(reach, objects_of)
        problem = replace(problem, goal=[Atom(GOAL_FACT)], negative_goal=[],
                          goal_formula=None)
    return replace(domain, predicates=predicates, actions=actions), problem
