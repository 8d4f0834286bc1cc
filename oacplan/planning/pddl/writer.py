"""Print a :class:`Domain` and :class:`Problem` as PDDL (domain and problem text).

The output is the STRIPS fragment the YAML tasks use (typing, negative pre-conditions,
equality, action costs), which the reader accepts, so ``read(write(task))`` gives the
same task back (tested); requirements are declared as far as the task uses them.  Costs
are written (``(increase (total-cost) c)`` and the metric) only when some action does not
cost 1, as a task without a metric means unit costs.
"""

from __future__ import annotations

from oacplan.planning.schema import ROOT_TYPE, ActionSchema, Domain, Parameter, Problem


def _typed(items: list[tuple[str, str]]) -> str:
    return " ".join(f"{name} - {type_name}" for name, type_name in items)


def _params(params: tuple[Parameter, ...]) -> str:
    return _typed([(p.name, p.type) for p in params])


def _conjunction(parts: list[str]) -> str:
    if len(parts) == 1:
        return parts[0]
    return "(and " + " ".join(parts) + ")" if parts else "(and)"


def uses_costs(domain: Domain) -> bool:
    """Whether some action of ``domain`` costs other than 1."""
    return any(a.cost != 1 or a.cost_term is not None for a in domain.actions)


def _action(action: ActionSchema, costs: bool) -> str:
    pre = [str(a) for a in action.precondition]
    pre += [f"(not {a})" for a in action.negative_precondition]
    pre += [f"(= {a} {b})" for a, b in action.equalities]
    pre += [f"(not (= {a} {b}))" for a, b in action.inequalities]
    effect = [str(a) for a in action.add] + [f"(not {a})" for a in action.delete]
    if costs:
        amount = action.cost if action.cost_term is None else action.cost_term
        effect.append(f"(increase (total-cost) {amount})")
    return (f"  (:action {action.name}\n"
            f"    :parameters ({_params(action.parameters)})\n"
            f"    :precondition {_conjunction(pre)}\n"
            f"    :effect {_conjunction(effect)})\n")


def domain_text(domain: Domain) -> str:
    requirements = [":strips", ":typing"]
    if any(a.negative_precondition for a in domain.actions):
        requirements.append(":negative-preconditions")
    if any(a.equalities or a.inequalities for a in domain.actions):
        requirements.append(":equality")
    costs = uses_costs(domain)
    if costs:
        requirements.append(":action-costs")
    types = [(t, p or ROOT_TYPE) for t, p in domain.types.items() if t != ROOT_TYPE]
    out = [f"(define (domain {domain.name})\n",
           f"  (:requirements {' '.join(requirements)})\n"]
    if types:
        out.append(f"  (:types {_typed(types)})\n")
    if domain.constants:
        out.append(f"  (:constants {_typed(list(domain.constants.items()))})\n")
    out.append("  (:predicates\n")
    out.extend(f"    ({' '.join((p.name, _params(p.parameters))).strip()})\n"
               for p in domain.predicates.values())
    out.append("  )\n")
    if costs:
        out.append("  (:functions (total-cost) - number)\n")
    out.extend(_action(a, costs) for a in domain.actions)
    out.append(")\n")
    return "".join(out)


def problem_text(problem: Problem, domain: Domain) -> str:
    """The problem of ``domain``: with the cost metric when the domain has costs (so a
    problem is never written without the metric its domain's costs call for)."""
    costs = uses_costs(domain) and problem.minimize_cost
    init = sorted(problem.init, key=lambda a: (a.predicate, a.args))
    goal = [str(a) for a in problem.goal] + [f"(not {a})" for a in problem.negative_goal]
    out = [f"(define (problem {problem.name})\n",
           f"  (:domain {problem.domain_name})\n",
           f"  (:objects {_typed(list(problem.objects.items()))})\n",
           "  (:init\n"]
    out.extend(f"    {a}\n" for a in init)
    if costs:
        out.append("    (= (total-cost) 0)\n")
    out.append("  )\n")
    out.append(f"  (:goal {_conjunction(goal)})\n")
    if costs:
        out.append("  (:metric minimize (total-cost))\n")
    out.append(")\n")
    return "".join(out)
