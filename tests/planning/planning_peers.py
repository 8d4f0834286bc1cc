"""Helpers for the cross-checks against pyperplan (an independent planner)."""

from __future__ import annotations

from oacplan.planning.schema import Atom
from oacplan.planning.task import Operator, Task, bits


def pyperplan_task(domain_file: str, problem_file: str):
    """pyperplan's own ground task of a PDDL task."""
    from pyperplan import grounding
    from pyperplan.pddl.parser import Parser

    parser = Parser(domain_file, problem_file)
    domain = parser.parse_domain()
    return grounding.ground(parser.parse_problem(domain))


def _atom(text: str) -> Atom:
    name, *args = text.strip("()").split()
    return Atom(name, tuple(args))


def from_pyperplan(task) -> Task:
    """The same ground task (same facts, same operator order) as an oacplan Task, so
    both searches generate successors in the same order."""
    facts = sorted(task.facts)
    number = {f: i for i, f in enumerate(facts)}
    ops = [Operator(op.name, op.name.strip("()").split()[0],
                    tuple(op.name.strip("()").split()[1:]),
                    tuple(sorted(number[f] for f in op.preconditions)), (),
                    tuple(sorted(number[f] for f in op.add_effects)),
                    tuple(sorted(number[f] for f in op.del_effects)))
           for op in task.operators]
    return Task(task.name, [_atom(f) for f in facts], bits(number[f] for f in task.initial_state),
                tuple(sorted(number[f] for f in task.goals)), (), ops)


def pyperplan_astar(task, heuristic_class):
    """(plan length, expansions) of pyperplan's A*; expansions counted by wrapping
    the successor generator, which its A* calls once per expanded non-goal state."""
    from pyperplan.search import astar_search

    calls = [0]
    original = task.get_successor_states

    def counted(state):
        calls[0] += 1
        return original(state)

    task.get_successor_states = counted
    plan = astar_search(task, heuristic_class(task))
    return (None if plan is None else len(plan)), calls[0] + (plan is not None)
