"""Grounding: semantics of one action, negation, (in)equality, compilation, and the
pre-condition-driven join checked against brute-force enumeration."""

from __future__ import annotations

import itertools

from hypothesis import given, settings
from hypothesis import strategies as st

from oacplan.planning.grounding import ground, objects_by_type
from oacplan.planning.pddl import parse_domain, parse_problem, read
from oacplan.planning.planner import NoPlan, plan
from oacplan.planning.schema import (
    ActionSchema,
    Atom,
    Domain,
    Parameter,
    Predicate,
    Problem,
)
from planning_paths import IPC
from test_planning_pddl import DOMAIN, PROBLEM

REFRESH = """(define (domain r) (:requirements :strips)
  (:predicates (p ?x) (q ?x))
  (:action refresh :parameters (?x) :precondition (p ?x)
    :effect (and (not (p ?x)) (p ?x) (q ?x))))"""


def test_delete_then_add_keeps_a_fact_both_deleted_and_added():
    domain = parse_domain(REFRESH)
    problem = parse_problem("(define (problem r1) (:domain r) (:objects a) (:init (p a))"
                            " (:goal (and (p a) (q a))))", domain)
    task = ground(domain, problem)
    op = task.operators[0]
    p, q = task.fact_index[Atom("p", ("a",))], task.fact_index[Atom("q", ("a",))]
    assert p in op.add and p in op.delete
    after = op.apply(task.init)
    assert after >> p & 1 and after >> q & 1
    # The planner (and its lifted validation) agree: one step reaches both goals.
    assert [str(s) for s in plan(domain, problem).steps] == ["(refresh a)"]


def test_inequality_excludes_moving_onto_the_same_place():
    domain = parse_domain(DOMAIN)
    problem = parse_problem(PROBLEM, domain)
    names = {op.name for op in ground(domain, problem).operators}
    assert "(move cup1 a b)" in names
    assert not any(op.split()[2] == op.split()[3].rstrip(")") for op in names)


def test_negative_precondition_blocks_and_is_respected():
    domain = parse_domain(DOMAIN)
    problem = parse_problem(PROBLEM.replace("(free table))", "(free table) (full cup1))")
                            .replace("(and (at cup1 b) (not (full cup1)))", "(at cup1 b)"),
                            domain)
    # (full cup1) holds forever, so no move is applicable: proven unsolvable.
    assert ground(domain, problem).operators == []
    try:
        plan(domain, problem)
    except NoPlan as failure:
        assert failure.reason == "unsolvable"
        assert failure.message.endswith("(relaxed reachability): (at cup1 b)")
    else:
        raise AssertionError("expected NoPlan")


def test_static_facts_are_compiled_away():
    domain, problem = read(IPC / "gripper" / "domain.pddl", IPC / "gripper" / "task01.pddl")
    task = ground(domain, problem)
    assert {a.predicate for a in task.facts} == {"at-robby", "at", "free", "carry"}
    pick = next(op for op in task.operators if op.schema == "pick")
    assert ("ball", "ball1") in pick.action.precondition or pick.args[0] != "ball1"
    # ball/room/gripper typing facts restrict the parameters: 4 balls x 2 rooms x 2 grippers
    assert sum(op.schema == "pick" for op in task.operators) == 16


# --- brute force: every typed parameter tuple, the relaxed fixpoint by plain iteration

def brute_force_operators(domain: Domain, problem: Problem) -> set[str]:
    objects = objects_by_type(domain, problem)
    tuples = {a.name: list(itertools.product(*(objects[p.type] for p in a.parameters)))
              for a in domain.actions}

    def sub(atom, binding):
        return Atom(atom.predicate, tuple(binding.get(x, x) for x in atom.args))

    def fine(action, binding):
        def value(term):
            return binding.get(term, term)

        return all(value(a) != value(b) for a, b in action.inequalities) and \
            all(value(a) == value(b) for a, b in action.equalities)

    reached = set(problem.init)
    while True:
        new = set(reached)
        for action in domain.actions:
            for args in tuples[action.name]:
                binding = dict(zip((p.name for p in action.parameters), args, strict=True))
                if fine(action, binding) and all(sub(a, binding) in reached
                                                 for a in action.precondition):
                    new |= {sub(a, binding) for a in action.add}
        if new == reached:
            break
        reached = new
    applicable = []
    for action in domain.actions:
        for args in tuples[action.name]:
            binding = dict(zip((p.name for p in action.parameters), args, strict=True))
            if fine(action, binding) and all(sub(a, binding) in reached
                                             for a in action.precondition):
                applicable.append((action, args, binding))
    deleted = {sub(a, b) for action, _, b in applicable for a in action.delete}
    forever = set(problem.init) - deleted
    return {"(" + " ".join((action.name, *args)) + ")" for action, args, b in applicable
            if not any(sub(a, b) in forever for a in action.negative_precondition)}


@st.composite
def lifted_tasks(draw):
    types = {"object": None, "a": "object", "b": "a"}
    predicates = {"p": ("a",), "q": ("object", "b"), "r": ()}
    objects = {f"o{i}": draw(st.sampled_from(["object", "a", "b"])) for i in range(4)}
    params = ["?x", "?y", "?z"]

    def atoms(ptypes):
        out = []
        for _ in range(draw(st.integers(0, 3))):
            name = draw(st.sampled_from(sorted(predicates)))
            # an argument fits when the parameter's type is a subtype of the slot's
            fitting = [v for v in params
                       if all(domain_sub(ptypes[v], t) for t in predicates[name][:1])]
            args = []
            for slot in predicates[name]:
                fitting = [v for v in params if domain_sub(ptypes[v], slot)]
                if not fitting:
                    break
                args.append(draw(st.sampled_from(fitting)))
            else:
                out.append(Atom(name, tuple(args)))
        return tuple(out)

    def domain_sub(child, ancestor):
        while child is not None:
            if child == ancestor:
                return True
            child = types[child]
        return False

    actions = []
    for k in range(draw(st.integers(1, 3))):
        ptypes = {v: draw(st.sampled_from(["object", "a", "b"])) for v in params}
        neq = (("?x", "?y"),) if draw(st.booleans()) else ()
        actions.append(ActionSchema(f"act{k}", tuple(Parameter(v, ptypes[v]) for v in params),
                                    atoms(ptypes), atoms(ptypes), (), neq, atoms(ptypes),
                                    atoms(ptypes)))
    domain = Domain("random", types,
                    {n: Predicate(n, tuple(Parameter(f"?v{i}", t) for i, t in enumerate(s)))
                     for n, s in predicates.items()}, {}, actions)
    init = set()
    for name, slots in predicates.items():
        for args in itertools.product(*([o for o, t in objects.items()
                                          if domain_sub(t, s)] for s in slots)):
            if draw(st.booleans()):
                init.add(Atom(name, args))
    return domain, Problem("random", "random", objects, init, [Atom("r")])


@settings(max_examples=60, deadline=None)
@given(lifted_tasks())
def test_join_finds_exactly_the_brute_force_operators(task):
    domain, problem = task
    assert {op.name for op in ground(domain, problem).operators} == \
        brute_force_operators(domain, problem)
