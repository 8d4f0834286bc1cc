"""Monitoring: the OAC effects of each step checked in the world, and the state to replan from.

The planner's model of the world is the set of ground facts its plan predicts.  After a
step the monitor reads the world (:func:`oacplan.world.facts.observe`: ground truth of
the simulator, not the planner's belief) and checks the step's effects: every added
fact must hold, every deleted one must not.  Only the facts the world can be asked about
are checked (:data:`oacplan.world.facts.OBSERVERS`); the library's bookkeeping
(``lifted_from``, ``pouring``: how the hand got where it is) is the plan's and is carried
over.

When a check fails -- the cup slipped, the water missed, someone moved a cup -- the
world's state becomes the new initial state: the observable facts as observed, the
static facts (those no action changes: roles, reachability) as in the task, and the
bookkeeping facts only while they are still consistent with what is observed (a
``lifted_from`` only for an object still held).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from oacplan.planning.fact import Fact, fact_text
from oacplan.planning.schema import Atom, Problem
from oacplan.world.facts import OBSERVERS, observe


@dataclass(frozen=True)
class Check:
    """The outcome of checking one step: each fact with its expected and observed value."""

    step: int
    facts: list[tuple[Fact, bool, bool]]      # (fact, expected, observed)

    @property
    def ok(self) -> bool:
        return all(expected == observed for _, expected, observed in self.facts)

    @property
    def mismatches(self) -> list[str]:
        return [("" if expected else "not ") + fact_text(f)
                for f, expected, observed in self.facts if expected != observed]

    def to_json(self) -> dict:
        return {"step": self.step, "ok": self.ok,
                "facts": [{"fact": fact_text(f), "expected": e, "observed": o}
                          for f, e, o in self.facts]}


class Monitor:
    """Tracks the expected state of a plan and compares it with the world.

    Parameters
    ----------
    world : World
    problem : Problem
        The task's problem (initial facts, goal).
    share : float
        The share of all the water a container needs to be ``filled``.
    supports : list of str
        The objects things stand on (the library's places that are objects: coasters).
    bookkeeping : set of str
        The predicates the plan keeps track of and the world is not asked about.
    """

    def __init__(self, world, domain, problem: Problem, share: float, supports=(),
                 bookkeeping=frozenset()):
        self.world = world
        self.domain = domain
        self.problem = problem
        self.share = float(share)
        self.supports = list(supports)
        self.observable = frozenset(OBSERVERS) - frozenset(bookkeeping)
        fluent = {a.predicate for s in domain.actions for a in (*s.add, *s.delete)}
        self.static = {(a.predicate, *a.args) for a in problem.init
                       if a.predicate not in fluent}
        self.expected: set[Fact] = {(a.predicate, *a.args) for a in problem.init}
        self.objects: dict[str, str] = dict(problem.objects)

    def observe(self) -> set[Fact]:
        return observe(self.world, self.share, self.supports, self.observable)

    def apply(self, step) -> None:
        """Advance the expected state over a plan step (its adds and deletes)."""
        self.expected -= set(step.deletes)
        self.expected |= set(step.adds)

    def check(self, index: int, step, observed: set[Fact] | None = None) -> Check:
        """The step's observable effects against the world now."""
        observed = self.observe() if observed is None else observed
        facts = []
        for fact in sorted(step.adds):          # in the order of the facts, as logged
            if fact[0] in self.observable:
                facts.append((fact, True, fact in observed))
        for fact in sorted(step.deletes):
            if fact[0] in self.observable and fact not in step.adds:
                facts.append((fact, False, fact in observed))
        return Check(index, facts)

    def goal_values(self, observed: set[Fact] | None = None) -> dict[str, bool]:
        """Each goal fact (negative ones as ``not (...)``) and whether it holds now."""
        observed = self.observe() if observed is None else observed
        values = {}
        for atom in self.problem.goal:
            fact = (atom.predicate, *atom.args)
            values[fact_text(fact)] = self._holds(fact, observed)
        for atom in self.problem.negative_goal:
            fact = (atom.predicate, *atom.args)
            values["not " + fact_text(fact)] = not self._holds(fact, observed)
        return values

    def _holds(self, fact: Fact, observed: set[Fact]) -> bool:
        if fact[0] in self.observable:
            return fact in observed
        return fact in self.expected

    def world_state(self, observed: set[Fact] | None = None) -> set[Fact]:
        """The state to replan from: observed, static, and consistent bookkeeping facts."""
        observed = self.observe() if observed is None else observed
        held = {f[1] for f in observed if f[0] == "holding"}
        kept = {f for f in self.expected
                if f[0] not in self.observable and f not in self.static and f[1:2]
                and f[1] in held}
        return set(observed) | self.static | kept

    def replan_problem(self, state: set[Fact], places: dict[str, str] | None = None,
                       static: Iterable[Fact] = frozenset()) -> Problem:
        """The task's problem with ``state`` as the initial facts; ``places`` are new
        objects (name -> type, :mod:`.places`) and ``static`` their static facts."""
        p = self.problem
        # a place made again (the object moved on) replaces its old static facts
        stale = {f for f in self.static for name in places or {} if name in f[1:]}
        self.static = (self.static - stale) | set(static)
        self.objects = {**self.objects, **(places or {})}
        state = (set(state) - stale) | set(static)
        self.expected = state
        init = {Atom(f[0], tuple(f[1:])) for f in state}
        return Problem(p.name, p.domain_name, dict(self.objects), init, list(p.goal),
                       list(p.negative_goal))
