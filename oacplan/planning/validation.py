"""Plan validation by simulating the lifted semantics.

Independent of grounding and of the ADL compilation: each step is checked against its
action schema directly, with the step's arguments substituted, on a state that is a
set of ground facts.  A step is applicable when its parameters are bound to objects of
fitting types, every positive pre-condition holds, no negative one does, the
(in)equalities are satisfied and the ADL pre-condition holds
(:func:`oacplan.planning.formula.holds`, quantifiers over the problem's objects).  Its
successor is ``(state - D) | A`` (delete first, then add, as
:class:`~oacplan.planning.schema.ActionSchema` states), where ``A`` and ``D`` include
the conditional effects whose condition holds in ``state``, for every binding of their
own parameters.
"""

from __future__ import annotations

from itertools import product

from oacplan.planning.fact import Fact, fact_text
from oacplan.planning.formula import And, Not, holds, substitute
from oacplan.planning.schema import ActionSchema, Atom, Domain, Problem


class InvalidPlan(ValueError):
    """A plan that does not execute or does not reach the goal; says which step, why."""


def _objects_of(domain: Domain, problem: Problem):
    every = {**domain.constants, **problem.objects}

    def objects_of(type_name: str) -> list[str]:
        return sorted(o for o, t in every.items() if domain.is_subtype(t, type_name))
    return objects_of


def _fact(atom: Atom, binding: dict[str, str]) -> Fact:
    return (atom.predicate, *(binding.get(a, a) for a in atom.args))


def _step(schema: ActionSchema, binding: dict[str, str], state: set[Fact], objects_of,
          where: str) -> set[Fact]:
    """The successor of ``state``; raises :class:`InvalidPlan` if not applicable."""
    missing = [fact_text(_fact(a, binding)) for a in schema.precondition
               if _fact(a, binding) not in state]
    forbidden = [fact_text(_fact(a, binding)) for a in schema.negative_precondition
                 if _fact(a, binding) in state]
    value = binding.get
    unequal = [f"{a} != {b}" for a, b in schema.inequalities if value(a, a) == value(b, b)]
    equal = [f"{a} = {b}" for a, b in schema.equalities if value(a, a) != value(b, b)]
    formula = [] if schema.formula is None or holds(substitute(schema.formula, binding), state,
                                                     objects_of) else ["its condition"]
    if missing or forbidden or unequal or equal or formula:
        raise InvalidPlan(f"{where} is not applicable: missing {missing}, true but "
                          f"negated {forbidden}, violated {unequal + equal + formula}")
    add = {_fact(a, binding) for a in schema.add}
    delete = {_fact(a, binding) for a in schema.delete}
    for effect in schema.effects:
        names = [p.name for p in effect.parameters]
        for objs in product(*(objects_of(p.type) for p in effect.parameters)):
            inner = {**binding, **dict(zip(names, objs, strict=True))}
            if effect.condition is None or holds(substitute(effect.condition, inner), state,
                                                 objects_of):
                add.update(_fact(a, inner) for a in effect.add)
                delete.update(_fact(a, inner) for a in effect.delete)
    return (state - delete) | add


def validate_plan(domain: Domain, problem: Problem,
                  steps: list[tuple[str, tuple[str, ...]]]) -> int:
    """Simulate ``steps`` (action name, arguments) from the initial state.

    Returns the plan's cost (:meth:`Problem.cost_of`); raises :class:`InvalidPlan` at
    the first failure.
    """
    schemas = {a.name: a for a in domain.actions}
    objects = {**domain.constants, **problem.objects}
    objects_of = _objects_of(domain, problem)
    state = {(a.predicate, *a.args) for a in problem.init}
    cost = 0
    for number, (name, args) in enumerate(steps, 1):
        where = f"step {number} ({' '.join((name, *args))})"
        schema = schemas.get(name)
        if schema is None:
            raise InvalidPlan(f"{where}: no action named '{name}'")
        if len(args) != len(schema.parameters):
            raise InvalidPlan(f"{where}: takes {len(schema.parameters)} arguments")
        binding = {}
        for param, arg in zip(schema.parameters, args, strict=True):
            if arg not in objects or not domain.is_subtype(objects[arg], param.type):
                raise InvalidPlan(f"{where}: '{arg}' is not an object of type {param.type}")
            binding[param.name] = arg
        state = _step(schema, binding, state, objects_of, where)
        cost += problem.cost_of(schema, binding)
    goal = And((*problem.goal, *(Not(a) for a in problem.negative_goal),
                *(() if problem.goal_formula is None else (problem.goal_formula,))))
    if not holds(goal, state, objects_of):
        missing = [str(a) for a in problem.goal if (a.predicate, *a.args) not in state]
        present = [str(a) for a in problem.negative_goal
                   if (a.predicate, *a.args) in state]
        raise InvalidPlan(f"the plan does not reach the goal: missing {missing}, "
                          f"true but must not be {present}")
    return cost
