"""What Fast Downward reads beyond STRIPS: conditional effects, universal, existential
and disjunctive pre-conditions, the :adl label alone, action costs, ``either`` types
and undeclared requirements.  Each tiny task (``tests/data/adl``) is solved by Fast
Downward's A* in the test: oacplan's optimal cost must equal it, every oacplan plan
must pass an independent validator, and Fast Downward's plan must pass oacplan's."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from oacplan.planning.formula import And, Imply, Not, Or, Quantified, dnf, expand, holds
from oacplan.planning.pddl import read, requirement_warning
from oacplan.planning.planner import plan
from oacplan.planning.schema import Atom, Parameter
from oacplan.planning.validation import validate_plan
from planning_paths import ROOT

ADL = ROOT / "tests" / "data" / "adl"
# task -> the feature it exercises
TASKS = {"briefcase": "conditional effects (forall + when)",
         "lights": "universal pre-condition",
         "keys": "existential pre-condition",
         "weather": "disjunctive pre-condition and imply",
         "adl-label": ":adl alone, quantified goal",
         "roads": "action costs from a function",
         "fleet": "either types, undeclared :typing"}


def files(task: str) -> tuple[str, str]:
    return str(ADL / f"{task}-domain.pddl"), str(ADL / f"{task}-problem.pddl")


def independently_valid(task: str, steps: list[str]) -> bool:
    """unified-planning's validator; pyperplan's ground task where unified-planning
    cannot read the domain (it rejects ``either`` in a predicate)."""
    pytest.importorskip("unified_planning")
    from benchmarks.planning_peers import validate_with_unified_planning
    if task != "fleet":
        return validate_with_unified_planning(*files(task), steps)
    pytest.importorskip("pyperplan")
    from benchmarks.planning_peers import valid_in_pyperplan
    return valid_in_pyperplan(*files(task), steps)


@pytest.fixture(scope="module")
def fast_downward():
    peers = pytest.importorskip("benchmarks.planning_peers")
    if peers.fast_downward_driver() is None:
        pytest.skip("Fast Downward (up-fast-downward) is not installed")
    return {t: peers.fast_downward_run(*files(t), "fd A*+blind", 60) for t in TASKS}


@pytest.mark.parametrize("task", TASKS)
def test_optimal_cost_equals_fast_downward_and_plans_validate(task, fast_downward):
    reference = fast_downward[task]
    assert reference.status == "solved", reference
    domain, problem = read(*files(task))
    for planner in ("astar-lmcut", "astar-blind"):
        result = plan(domain, problem, planner)
        assert result.cost == reference.cost, (planner, [str(s) for s in result.steps])
        assert independently_valid(task, [str(s) for s in result.steps])
    satisficing = plan(domain, problem, "gbfs-ff")
    assert satisficing.cost >= reference.cost
    assert independently_valid(task, [str(s) for s in satisficing.steps])
    # and oacplan's own validator accepts Fast Downward's plan at Fast Downward's cost
    steps = [(name, tuple(args)) for name, *args in
             (line.strip("()").split() for line in reference.plan)]
    assert validate_plan(domain, problem, steps) == reference.cost


def test_a_plan_one_step_short_fails_the_independent_validator():
    # the validator is not a rubber stamp: the conditional effect moves the dictionary
    result = plan(*read(*files("briefcase")), "astar-lmcut")
    steps = [str(s) for s in result.steps]
    assert independently_valid("briefcase", steps)
    assert not independently_valid("briefcase", steps[:-1])


def test_costs_make_the_cheapest_plan_longer_than_the_shortest():
    domain, problem = read(*files("roads"))
    shortest = plan(domain, problem, "bfs")
    cheapest = plan(domain, problem, "astar-lmcut")
    assert [str(s) for s in shortest.steps] == ["(fly a e)"] and shortest.cost == 50
    assert len(cheapest.steps) == 3 and cheapest.cost == 4 + 3 + 2


def test_conditional_effects_are_reported_as_they_fire():
    domain, problem = read(*files("briefcase"))
    steps = plan(domain, problem, "astar-lmcut").steps
    first_move = next(s for s in steps if s.action == "move")
    carried = {f[1] for f in first_move.adds if f[0] == "at"}
    inside = set()
    for s in steps[:steps.index(first_move)]:
        inside |= {f[1] for f in s.adds if f[0] == "in"}
    assert carried == inside and carried  # exactly what is in the briefcase moves


def test_undeclared_typing_is_one_warning_line_and_the_task_is_solved(cli):
    domain, _ = read(*files("fleet"))
    assert ":typing" in requirement_warning(domain)
    code, out, err = cli("--pddl", *files("fleet"))
    assert code == 0 and out.startswith("step")
    assert len(err.splitlines()) == 1
    assert err.startswith("oacplan: warning: ") and "uses :typing" in err
    assert requirement_warning(read(*files("lights"))[0]) is None  # declares all it uses


# --- the formula compilation against the reference semantics, on random formulas

OBJECTS = ("a", "b")
ATOMS = [Atom("p", ("a",)), Atom("p", ("b",)), Atom("q", ())]


def formulas(depth: int):
    leaf = st.sampled_from(ATOMS + [Atom("p", ("?x",))])
    if depth == 0:
        return leaf
    inner = formulas(depth - 1)
    return st.one_of(
        leaf, inner.map(Not),
        st.tuples(inner, inner).map(lambda t: And(t)),
        st.tuples(inner, inner).map(lambda t: Or(t)),
        st.tuples(inner, inner).map(lambda t: Imply(*t)),
        st.tuples(st.booleans(), inner).map(
            lambda t: Quantified(t[0], (Parameter("?x"),), t[1])))


@settings(max_examples=200, deadline=None)
@given(formulas(3))
def test_dnf_of_the_expansion_is_true_exactly_where_the_formula_is(formula):
    def objects_of(_type: str):
        return OBJECTS

    # free ?x: close the formula with an outer quantifier
    closed = Quantified(True, (Parameter("?x"),), formula)
    disjuncts = dnf(expand(closed, objects_of))
    facts = [(a.predicate, *a.args) for a in ATOMS]
    for bits in itertools.product((False, True), repeat=len(facts)):
        state = {f for f, b in zip(facts, bits, strict=True) if b}
        by_dnf = any(all((a.predicate, *a.args) in state for a in pos) and
                     not any((a.predicate, *a.args) in state for a in neg)
                     for pos, neg, _, _ in disjuncts)
        assert by_dnf == holds(closed, state, objects_of)
