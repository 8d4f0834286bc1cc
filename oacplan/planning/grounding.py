"""Grounding: the lifted :class:`~oacplan.planning.schema.Domain` and
:class:`~oacplan.planning.schema.Problem` -> a compact STRIPS :class:`Task` (with
conditional effects where the task has them).

ADL is compiled away first (:mod:`.normalize`); relaxed reachability
(:mod:`.reachability`) then finds the facts that can hold and the bindings of each
schema that can be applied, and only those are instantiated.

What is left is compiled: facts true initially and deleted by no operator (among them
every fact of a static predicate) are dropped from pre-conditions and effect
conditions; an operator whose negative pre-condition is such a fact is dropped, and so
is a conditional effect whose condition can never hold; a negative condition on a fact
outside the reachable set always holds and is dropped.  The remaining negative
conditions and negative goals become positive ones on complement facts ``(not p)``
that the operators keep equal to the negation of ``p`` (as Fast Downward's translator
does), so that the delete-relaxation heuristics take them into account.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from operator import itemgetter

from oacplan.planning.fact import Fact, fact_text
from oacplan.planning.formula import conjunction_literals
from oacplan.planning.normalize import GOAL_ACTION, compile_adl
from oacplan.planning.reachability import objects_by_type, relaxed_reachability
from oacplan.planning.schema import Atom, Domain, Problem, is_variable
from oacplan.planning.task import Effect, Operator, Task, bits

__all__ = ["GroundAction", "GroundEffect", "ground", "is_complement", "objects_by_type",
           "relaxed_reachability"]


@dataclass(frozen=True)
class GroundEffect:
    """A conditional effect of a ground action: when every ``condition`` fact holds and
    no ``negative_condition`` fact does, ``delete`` and ``add`` take effect."""

    condition: tuple[Fact, ...]
    negative_condition: tuple[Fact, ...]
    add: tuple[Fact, ...]
    delete: tuple[Fact, ...]


@dataclass(frozen=True)
class GroundAction:
    """One action schema instantiated with objects: its ground pre-conditions and
    effects as facts (Fast Downward's translator calls it a propositional action).

    ``precondition`` keeps every positive ground pre-condition, static ones included
    (what a plan step relies on); ``delete`` only facts that can hold at all.
    ``args`` are all the schema's parameters; ``shown`` those a plan prints.
    """

    schema: str
    args: tuple[str, ...]
    precondition: tuple[Fact, ...]
    negative_precondition: tuple[Fact, ...]
    add: tuple[Fact, ...]
    delete: tuple[Fact, ...]
    cost: int = 1
    effects: tuple[GroundEffect, ...] = ()
    shown: tuple[str, ...] | None = None

    @property
    def name(self) -> str:
        """``(schema arg ...)``, as a plan prints the step."""
        return fact_text((self.schema, *self.printed_args))

    @property
    def printed_args(self) -> tuple[str, ...]:
        return self.args if self.shown is None else self.shown

    def fired(self, state: set[Fact]) -> tuple[set[Fact], set[Fact]]:
        """(added, deleted) facts when applied in ``state``, conditional effects
        included (delete first, then add: a fact in both holds afterwards)."""
        add, delete = set(self.add), set(self.delete)
        for e in self.effects:
            if all(f in state for f in e.condition) and \
                    not any(f in state for f in e.negative_condition):
                add.update(e.add)
                delete.update(e.delete)
        return add, delete - add


Maker = Callable[[tuple[str, ...]], Fact]


def _maker(atom: Atom, position: dict[str, int]) -> Maker:
    """The function from an action's parameter tuple to ``atom`` ground."""
    pred = atom.predicate
    if not all(is_variable(x) for x in atom.args):  # a constant among the arguments
        spec = [(position[x], "") if is_variable(x) else (-1, x) for x in atom.args]

        def with_constants(args: tuple[str, ...]) -> Fact:
            return (pred, *(args[i] if i >= 0 else x for i, x in spec))
        return with_constants
    if len(atom.args) == 1:
        i = position[atom.args[0]]

        def unary(args: tuple[str, ...]) -> Fact:
            return (pred, args[i])
        return unary
    # itemgetter of several positions returns a tuple, in C
    get = itemgetter(*(position[x] for x in atom.args)) if atom.args else None

    def general(args: tuple[str, ...]) -> Fact:
        return (pred, *get(args)) if get is not None else (pred,)
    return general


def _template(atoms, position: dict[str, int]) -> list[Maker]:
    return [_maker(atom, position) for atom in atoms]


def _instantiate(template: list[Maker], args: tuple[str, ...]) -> tuple[Fact, ...]:
    return tuple([make(args) for make in template])


COMPLEMENT = "not "  # prefix of the complement facts' predicate (no name has a space)


def _complement(fact: Fact) -> Fact:
    return (COMPLEMENT + fact[0], *fact[1:])


def is_complement(atom: Atom) -> bool:
    """Whether ``atom`` is a complement fact ``(not p ...)`` made by grounding."""
    return atom.predicate.startswith(COMPLEMENT)


def _instantiate_actions(domain: Domain, problem: Problem,
                         found: dict[int, list[tuple[str, ...]]]) -> list[GroundAction]:
    actions = []
    for k, schema in enumerate(domain.actions):
        position = {p.name: i for i, p in enumerate(schema.parameters)}
        parts = [_template(part, position) for part in
                 (schema.precondition, schema.negative_precondition, schema.add,
                  schema.delete)]
        effects = []
        for e in schema.effects:
            atoms, negative, equal, unequal = conjunction_literals(e.condition)
            effects.append((_template(atoms, position), _template(negative, position),
                            _template(e.add, position), _template(e.delete, position),
                            equal, unequal))
        names = [p.name for p in schema.parameters]
        for args in found[k]:
            pre, neg, add, delete = [_instantiate(part, args) for part in parts]
            value = dict(zip(names, args, strict=True))
            ground_effects = tuple(
                GroundEffect(_instantiate(c, args), _instantiate(n, args),
                             _instantiate(a, args), _instantiate(d, args))
                for c, n, a, d, equal, unequal in effects
                if all(value.get(x, x) == value.get(y, y) for x, y in equal)
                and all(value.get(x, x) != value.get(y, y) for x, y in unequal))
            cost = 0 if schema.name == GOAL_ACTION else problem.cost_of(schema, value)
            actions.append(GroundAction(schema.name, args, pre, neg, add, delete, cost,
                                        ground_effects,
                                        None if schema.shown is None
                                        else schema.display_args(args)))
    return actions


def _simplify(action: GroundAction, reached: set[Fact],
              constant: set[Fact]) -> GroundAction | None:
    """The action with what always holds dropped; None if it can never apply."""
    if any(a in constant for a in action.negative_precondition):
        return None
    if not action.effects and not action.negative_precondition and \
            all(a in reached for a in action.delete):
        return action  # the common STRIPS case: nothing to drop
    add, delete = list(action.add), [a for a in action.delete if a in reached]
    effects = []
    for e in action.effects:
        if any(f not in reached for f in e.condition) or \
                any(f in constant for f in e.negative_condition):
            continue  # can never fire
        condition = tuple(f for f in e.condition if f not in constant)
        negative = tuple(f for f in e.negative_condition if f in reached)
        e_delete = tuple(f for f in e.delete if f in reached)
        if not condition and not negative:
            add += e.add
            delete += e_delete
        elif e.add or e_delete:
            effects.append(GroundEffect(condition, negative, e.add, e_delete))
    return replace(action,
                   negative_precondition=tuple(a for a in action.negative_precondition
                                               if a in reached),
                   add=tuple(dict.fromkeys(add)), delete=tuple(dict.fromkeys(delete)),
                   effects=tuple(effects))


def ground(domain: Domain, problem: Problem) -> Task:
    """Ground and compile the task; see the module docstring.

    Goal facts unreachable even in the delete relaxation are kept as facts no operator
    adds (so the task stays exact: unsolvable) and listed in ``task.unreachable``, with
    negative goal facts that are true initially and never deleted.
    """
    domain, problem = compile_adl(domain, problem)
    reached, found = relaxed_reachability(domain, problem)
    init = {(a.predicate, *a.args) for a in problem.init}
    candidates = _instantiate_actions(domain, problem, found)
    deleted = {f for a in candidates for f in a.delete}
    deleted.update(f for a in candidates for e in a.effects for f in e.delete)
    constant = init - deleted
    kept = [s for s in (_simplify(a, reached, constant) for a in candidates)
            if s is not None]

    goal = [(a.predicate, *a.args) for a in problem.goal]
    negative_goal = [(a.predicate, *a.args) for a in problem.negative_goal]
    unreachable = [a for a in goal if a not in reached]
    unreachable += [a for a in negative_goal if a in constant]
    goal_fluent = [a for a in goal if a not in constant]
    neg_goal_fluent = [a for a in negative_goal if a in reached]

    negated = {f for a in kept for f in a.negative_precondition}
    negated.update(f for a in kept for e in a.effects for f in e.negative_condition)
    negated.update(neg_goal_fluent)
    needed: set[Fact] = set(goal_fluent) | set(neg_goal_fluent) | (init - constant)
    for a in kept:
        needed.update(f for f in a.precondition if f not in constant)
        needed.update(a.negative_precondition, a.add, a.delete)
        for e in a.effects:
            needed.update(e.condition, e.negative_condition, e.add, e.delete)
    needed.update(_complement(f) for f in negated)
    facts = sorted(needed)
    number = {f: i for i, f in enumerate(facts)}

    def ids(fs) -> tuple[int, ...]:
        return tuple(sorted({number[f] for f in fs}))

    def compiled(pre, neg, add, delete) -> tuple[tuple[int, ...], ...]:
        """(pre, add, delete, kill) ids with the complements kept up to date: deleting
        p adds "not p"; adding p deletes it, after every add (``kill``)."""
        return (ids([*(f for f in pre if f not in constant),
                     *(_complement(f) for f in neg)]),
                ids([*add, *(_complement(f) for f in delete if f in negated)]),
                ids(delete), ids(_complement(f) for f in add if f in negated))

    operators = []
    for a in kept:
        pre, add, delete, kill = compiled(a.precondition, a.negative_precondition, a.add,
                                          a.delete)
        effects = tuple(Effect(*compiled(e.condition, e.negative_condition, e.add,
                                         e.delete)) for e in a.effects)
        operators.append(Operator(a.name, a.schema, a.printed_args, pre, (), add, delete,
                                  a.cost, a, effects=effects, kill=kill))
    init_true = init | {_complement(f) for f in negated if f not in init}
    goal_ids = goal_fluent + [_complement(f) for f in neg_goal_fluent]
    return Task(problem.name, [Atom(f[0], f[1:]) for f in facts],
                bits(number[f] for f in init_true if f in number),
                tuple(number[f] for f in goal_ids), (), operators,
                unreachable=tuple(Atom(f[0], f[1:]) for f in unreachable))
