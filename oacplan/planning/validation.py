"""Plan validation by simulating the lifted STRIPS semantics.

Independent of grounding: each step is checked against its action schema directly, with
the step's arguments substituted, on a state that is a set of ground atoms.  A step is
applicable when its parameters are bound to objects of fitting types, every positive
pre-condition holds, no negative one does and the (in)equalities are satisfied; its
successor is ``(state - delete) | add`` (delete first, then add, as
:class:`~oacplan.planning.schema.ActionSchema` states).
"""

from __future__ import annotations

from oacplan.planning.schema import Atom, Domain, Problem


class InvalidPlan(ValueError):
    """A plan that does not execute or does not reach the goal; says which step, why."""


def validate_plan(domain: Domain, problem: Problem,
                  steps: list[tuple[str, tuple[str, ...]]]) -> int:
    """Simulate ``steps`` (action name, arguments) from the initial state.

    Returns the plan's cost; raises :class:`InvalidPlan` at the first failure.
    """
    schemas = {a.name: a for a in domain.actions}
    objects = {**domain.constants, **problem.objects}
    state = {Atom(a.predicate, a.args) for a in problem.init}
    cost = 0
    for number, (name, args) in enumerate(steps, 1):
        where = f"step {number} ({' '.join((name, *args))})"
        schema = schemas.get(name)
        if schema is None:
            raise InvalidPlan(f"{where}: no action named '{name}'")
        if len(args) != len(schema.parameters):
            raise InvalidPlan(f"{where}: takes {len(schema.parameters)} arguments")
        binding = {}
        for param, arg in zip(schema.parameters, args):
            if arg not in objects or not domain.is_subtype(objects[arg], param.type):
                raise InvalidPlan(f"{where}: '{arg}' is not an object of type {param.type}")
            binding[param.name] = arg

        def ground(atom: Atom) -> Atom:
            sub = atom.substitute(binding)
            return Atom(sub.predicate, sub.args)

        missing = [str(ground(a)) for a in schema.precondition if ground(a) not in state]
        forbidden = [str(ground(a)) for a in schema.negative_precondition
                     if ground(a) in state]
        value = binding.get
        unequal = [f"{a} != {b}" for a, b in schema.inequalities
                   if value(a, a) == value(b, b)]
        equal = [f"{a} = {b}" for a, b in schema.equalities if value(a, a) != value(b, b)]
        if missing or forbidden or unequal or equal:
            raise InvalidPlan(f"{where} is not applicable: missing {missing}, true but "
                              f"negated {forbidden}, violated {unequal + equal}")
        state = (state - {ground(a) for a in schema.delete}) | {ground(a) for a in schema.add}
        cost += schema.cost
    missing = [str(a) for a in problem.goal if Atom(a.predicate, a.args) not in state]
    present = [str(a) for a in problem.negative_goal if Atom(a.predicate, a.args) in state]
    if missing or present:
        raise InvalidPlan(f"the plan does not reach the goal: missing {missing}, "
                          f"true but must not be {present}")
    return cost
