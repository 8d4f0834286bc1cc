"""PDDL reader and writer: errors at line:column, round trips."""

from __future__ import annotations

from itertools import accumulate

import pytest

from benchmarks import water_serving
from oacplan.errors import InputError
from oacplan.planning.pddl import (
    domain_text,
    parse_domain,
    parse_problem,
    problem_text,
    read,
)
from planning_paths import IPC

DOMAIN = """(define (domain d)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types cup - graspable graspable place - object)
  (:constants table - place)
  (:predicates (at ?c - graspable ?p - place) (free ?p - place) (full ?c - cup))
  (:action move
    :parameters (?c - cup ?from ?to - place)
    :precondition (and (at ?c ?from) (free ?to) (not (full ?c)) (not (= ?from ?to)))
    :effect (and (at ?c ?to) (free ?from) (not (at ?c ?from)) (not (free ?to)))))
"""
PROBLEM = """(define (problem p) (:domain d)
  (:objects cup1 - cup a b - place)
  (:init (at cup1 a) (free b) (free table))
  (:goal (and (at cup1 b) (not (full cup1)))))
"""


def error_of(domain_text_: str, problem_text_: str | None = None) -> InputError:
    with pytest.raises(InputError) as caught:
        domain = parse_domain(domain_text_, "d.pddl")
        if problem_text_ is not None:
            parse_problem(problem_text_, domain, "p.pddl")
    return caught.value


def test_reads_typing_negation_equality():
    domain = parse_domain(DOMAIN)
    problem = parse_problem(PROBLEM, domain)
    move = domain.actions[0]
    assert domain.types == {"object": None, "cup": "graspable", "graspable": "object",
                            "place": "object"}
    assert [str(a) for a in move.negative_precondition] == ["(full ?c)"]
    assert move.inequalities == (("?from", "?to"),)
    assert [str(a) for a in problem.negative_goal] == ["(full cup1)"]
    assert domain.constants == {"table": "place"}


def position(text: str, marker: str, occurrence: int = 1) -> tuple[int, int]:
    """1-based line and column of the ``occurrence``-th ``marker`` in ``text``."""
    at = -1
    for _ in range(occurrence):
        at = text.index(marker, at + 1)
    line = text.count("\n", 0, at) + 1
    return line, at - (text.rfind("\n", 0, at) + 1) + 1


@pytest.mark.parametrize("text, marker, words", [
    (DOMAIN.replace("(:types", "(:typess"), ":typess", "not supported"),
    (DOMAIN.replace(":equality", ":durative-actions"), ":durative-actions",
     ":durative-actions is not supported"),
    (DOMAIN.replace("cup - graspable graspable", "cup - graspable"), "graspable",
     "parent type 'graspable'"),
    (DOMAIN.replace("?from ?to - place)", "?from ?to - (either place mug))"), "(either",
     "'mug' is not declared"),
    (DOMAIN.replace("(free ?to) (not", "(fre ?to) (not"), "(fre ", "unknown predicate"),
    (DOMAIN.replace("(free ?to) (not", "(free ?to ?c) (not"), "(free ?to ?c)",
     "2 arguments"),
    (DOMAIN.replace("(at ?c ?to) (free", "(at ?x ?to) (free"), "(at ?x", "?x"),
    (DOMAIN.replace("(not (full ?c))", "(when (full ?c) (free ?to))"), "(when",
     "'when' is not allowed"),
    (DOMAIN.replace("(free ?from) (not", "(free (?from)) (not"), "(?from))",
     "expected an argument"),
    (DOMAIN[:-2], "(define", "never closed"),
    (DOMAIN + ")", "\n)", "unexpected text after"),
    (")" + DOMAIN, ")", "without a matching"),
    (DOMAIN.replace("(:types cup - graspable graspable place - object)",
                    "(:types cup - cup)"), "cup - cup", "cycle"),
    (DOMAIN.replace("(:types cup - graspable graspable place - object)",
                    "(:types cup cup)"), "cup)", "declared twice"),
    (DOMAIN.replace("?from ?to - place", "?from ?from - place"), "?from - place",
     "declared twice"),
])
def test_domain_errors_name_line_and_column(text, marker, words):
    error = error_of(text)
    line, column = position(text, marker)
    if marker == "\n)":
        line, column = line + 1, 1
    assert (error.file, error.line, error.column) == ("d.pddl", line, column), str(error)
    assert words in str(error)
    assert str(error).startswith(f"d.pddl:{line}:{column}: ")


@pytest.mark.parametrize("text, marker, words", [
    (PROBLEM.replace("(:domain d)", "(:domain e)"), "(:domain", "(:domain d)"),
    (PROBLEM.replace("cup1 - cup", "cup1 - mug"), "mug", "'mug' is not declared"),
    (PROBLEM.replace("(at cup1 b)", "(at cup2 b)"), "(at cup2", "'cup2'"),
    (PROBLEM.replace("(free b)", "(free cup1)"), "(free cup1)", "expects a place"),
    (PROBLEM.replace("(:goal", "(:goal (at cup1 a)) (:goal"), "(:goal (and", "given twice"),
])
def test_problem_errors_name_line_and_column(text, marker, words):
    error = error_of(DOMAIN, text)
    assert (error.file, error.line, error.column) == ("p.pddl", *position(text, marker)), \
        str(error)
    assert words in str(error)


def round_trip(domain, problem):
    domain2 = parse_domain(domain_text(domain))
    return domain2, parse_problem(problem_text(problem, domain), domain2)


@pytest.mark.parametrize("domain_name, task", [("gripper", "task03"), ("blocks", "task10")])
def test_round_trip_of_ipc_tasks(domain_name, task):
    domain, problem = read(IPC / domain_name / "domain.pddl", IPC / domain_name / f"{task}.pddl")
    assert round_trip(domain, problem) == (domain, problem)


def test_round_trip_with_constants_negation_equality():
    domain = parse_domain(DOMAIN)
    problem = parse_problem(PROBLEM, domain)
    assert round_trip(domain, problem) == (domain, problem)
    domain = parse_domain(water_serving.DOMAIN)
    problem = parse_problem(water_serving.problem(3, "occupied"), domain)
    assert round_trip(domain, problem) == (domain, problem)


def test_unreadable_file_is_input_error(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        read(tmp_path / "missing.pddl", tmp_path / "p.pddl")


def test_action_costs_survive_the_round_trip_and_keep_the_optimal_cost():
    from dataclasses import replace

    from oacplan.planning.planner import plan

    domain = parse_domain(water_serving.DOMAIN)
    problem = parse_problem(water_serving.problem(2), domain)
    # carrying the bottle costs 3: still every carry is needed, so the optimal cost is
    # that of the 4N + 3 steps with each of the N + 1 carries counted 3 times
    domain.actions = [replace(a, cost=3 if a.name == "carry" else 1) for a in domain.actions]
    problem.minimize_cost = True
    text = domain_text(domain)
    assert ":action-costs" in text and "(increase (total-cost) 3)" in text
    domain2 = parse_domain(text)
    problem2 = parse_problem(problem_text(problem, domain), domain2)
    expected = water_serving.optimal_length(2) + 2 * (2 + 1)
    assert plan(domain, problem, "astar-lmcut").cost == expected
    assert plan(domain2, problem2, "astar-lmcut").cost == expected


def test_a_goal_nested_beyond_any_domain_is_refused_where_it_deepens():
    # 20,000 nested (and ...): refused at the 101st '(' of the goal, not by Python's stack
    depth = 20000
    text = PROBLEM[:PROBLEM.index("(:goal")] + "(:goal " + "(and " * depth + "(full cup1)" \
        + ")" * depth + "))"
    with pytest.raises(InputError) as caught:
        parse_problem(text, parse_domain(DOMAIN), "deep.pddl")
    levels = accumulate((char == "(") - (char == ")") for char in text)
    offset = next(k for k, level in enumerate(levels) if level > 100)   # the 101st open '('
    line = text.count("\n", 0, offset) + 1
    column = offset - text.rfind("\n", 0, offset)
    assert (caught.value.line, caught.value.column) == (line, column)
    assert "nested more than 100 levels deep" in str(caught.value)
