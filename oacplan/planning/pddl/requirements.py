"""PDDL requirements: which the reader supports, which a domain uses, and the one
warning line for those it uses without declaring them (Fast Downward reads such a
domain as if they were declared, and so does oacplan)."""

from __future__ import annotations

from oacplan.planning.formula import And, Equals, Formula, Imply, Not, Or, Quantified
from oacplan.planning.schema import Atom, Domain

SUPPORTED_REQUIREMENTS = (
    ":strips", ":typing", ":negative-preconditions", ":equality", ":adl",
    ":disjunctive-preconditions", ":existential-preconditions", ":universal-preconditions",
    ":quantified-preconditions", ":conditional-effects", ":action-costs")
# What a declared requirement implies (PDDL 1.2 section 15).
IMPLIED = {":adl": (":strips", ":typing", ":negative-preconditions", ":equality",
                    ":disjunctive-preconditions", ":existential-preconditions",
                    ":universal-preconditions", ":quantified-preconditions",
                    ":conditional-effects"),
           ":quantified-preconditions": (":existential-preconditions",
                                         ":universal-preconditions")}


def used_requirements(domain: Domain) -> set[str]:
    """The requirements the domain's constructs need."""
    used: set[str] = set()
    if domain.functions:  # only the total cost and the functions costs read
        used.add(":action-costs")
    if len(domain.types) > 1 or domain.either:
        used.add(":typing")
    for action in domain.actions:
        if action.negative_precondition:
            used.add(":negative-preconditions")
        if action.equalities or action.inequalities:
            used.add(":equality")
        if action.formula is not None:
            _formula_requirements(action.formula, used)
        if action.effects:
            used.add(":conditional-effects")
            for effect in action.effects:
                if effect.condition is not None:
                    _formula_requirements(effect.condition, used)
        if action.cost_term is not None:
            used.add(":action-costs")
    return used


def _formula_requirements(formula: Formula, used: set[str]) -> None:
    if isinstance(formula, Equals):
        used.add(":equality")
    elif isinstance(formula, Not):
        inner = formula.part
        used.add(":negative-preconditions" if isinstance(inner, Atom) else
                 ":equality" if isinstance(inner, Equals) else ":disjunctive-preconditions")
        _formula_requirements(inner, used)
    elif isinstance(formula, (Or, Imply)):
        used.add(":disjunctive-preconditions")
        for part in (formula.parts if isinstance(formula, Or)
                     else (formula.condition, formula.consequence)):
            _formula_requirements(part, used)
    elif isinstance(formula, And):
        for part in formula.parts:
            _formula_requirements(part, used)
    elif isinstance(formula, Quantified):
        used.add(":universal-preconditions" if formula.universal
                 else ":existential-preconditions")
        _formula_requirements(formula.body, used)


def undeclared_requirements(domain: Domain) -> list[str]:
    """The requirements the domain uses but does not declare (none when it declares
    no ``:requirements`` at all: STRIPS by default, and the rest read as it is)."""
    if domain.requirements is None:
        return []
    declared = set(domain.requirements)
    for requirement in domain.requirements:
        declared.update(IMPLIED.get(requirement, ()))
    return sorted(used_requirements(domain) - declared)


def requirement_warning(domain: Domain) -> str | None:
    """One line naming the requirements used but not declared, or None."""
    missing = undeclared_requirements(domain)
    if not missing:
        return None
    where = domain.mark.file or domain.name
    if domain.mark.line is not None:
        where += f":{domain.mark.line}:{domain.mark.column}"
    return (f"{where}: :requirements: the domain uses {' '.join(missing)} but does not "
            "declare it; read as if declared")
