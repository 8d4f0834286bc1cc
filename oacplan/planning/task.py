"""The ground STRIPS task the search runs on: facts are integers, states are bitsets.

A state is a Python ``int`` whose bit ``i`` is set when fact ``i`` holds: immutable,
hashable, and the set operations of STRIPS are loops over machine words in C (``&``,
``|``, ``~``).  Measured against ``frozenset`` states (``benchmarks/
state_representation.py``) the successor generation is about as fast either way (the
trigger index below is what pays, 6-8x); ints win on memory, which bounds how many
states A* can keep: a state of the 1323-fact water-serving task (N = 32) takes about
200 bytes as an int against about 2 KB as a frozenset of its 40-odd facts.

Semantics of one operator ``o`` in state ``s`` (that of
:class:`oacplan.planning.schema.ActionSchema`, delete first, then add)::

    applicable(o, s)  <=>  pre(o) <= s  and  neg(o) & s == {}
    succ(o, s)        =    ((s - D) | A) - K

with ``A``, ``D``, ``K`` the ``add``, ``delete`` and ``kill`` sets of ``o`` and of each
conditional effect of ``o`` whose condition holds in ``s``.  A fact that an operator
both deletes and adds holds afterwards; ``kill`` holds the complement facts ``(not p)``
of the facts ``p`` it adds (:mod:`.grounding`), removed after the adds so that a
complement stays false when one effect deletes ``p`` and another adds it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from oacplan.planning.schema import Atom

if TYPE_CHECKING:
    from oacplan.planning.grounding import GroundAction

try:
    from oacplan.planning._native import Successors as _Successors
except ImportError:  # not compiled: Task.applicable runs in Python
    _Successors = None  # type: ignore[assignment,misc]


def bits(facts) -> int:
    """The bitset of an iterable of fact indices."""
    mask = 0
    for fact in facts:
        mask |= 1 << fact
    return mask


def members(state: int) -> list[int]:
    """The fact indices set in a bitset, ascending."""
    out = []
    while state:
        low = state & -state
        out.append(low.bit_length() - 1)
        state ^= low
    return out


@dataclass
class Effect:
    """A conditional effect: when every ``condition`` fact holds, the effect's
    ``add``/``delete``/``kill`` facts join the operator's."""

    condition: tuple[int, ...]
    add: tuple[int, ...]
    delete: tuple[int, ...]
    kill: tuple[int, ...] = ()
    condition_mask: int = field(init=False, repr=False)
    add_mask: int = field(init=False, repr=False)
    del_mask: int = field(init=False, repr=False)
    kill_mask: int = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.condition_mask = bits(self.condition)
        self.add_mask = bits(self.add)
        self.del_mask = bits(self.delete)
        self.kill_mask = bits(self.kill)


@dataclass
class Operator:
    """A ground action.

    ``pre``/``neg``/``add``/``delete`` are fact indices of the fluent facts only (static
    facts were compiled away by grounding); ``action`` is the ground action it was
    compiled from (None for a hand-built task), whose facts explain a plan step.
    """

    name: str
    schema: str
    args: tuple[str, ...]
    pre: tuple[int, ...]
    neg: tuple[int, ...]
    add: tuple[int, ...]
    delete: tuple[int, ...]
    cost: int = 1
    action: GroundAction | None = field(default=None, repr=False, compare=False)
    effects: tuple[Effect, ...] = ()
    kill: tuple[int, ...] = ()
    pre_mask: int = field(init=False, repr=False)
    neg_mask: int = field(init=False, repr=False)
    add_mask: int = field(init=False, repr=False)
    del_mask: int = field(init=False, repr=False)
    kill_mask: int = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.pre_mask = bits(self.pre)
        self.neg_mask = bits(self.neg)
        self.add_mask = bits(self.add)
        self.del_mask = bits(self.delete)
        self.kill_mask = bits(self.kill)
        if self.effects:  # conditional: the general successor
            self.apply = self._apply_conditional  # type: ignore[method-assign]

    def applicable(self, state: int) -> bool:
        return state & self.pre_mask == self.pre_mask and not state & self.neg_mask

    def apply(self, state: int) -> int:
        return ((state & ~self.del_mask) | self.add_mask) & ~self.kill_mask

    def _apply_conditional(self, state: int) -> int:
        add, delete, kill = self.add_mask, self.del_mask, self.kill_mask
        for e in self.effects:
            if state & e.condition_mask == e.condition_mask:
                add |= e.add_mask
                delete |= e.del_mask
                kill |= e.kill_mask
        return ((state & ~delete) | add) & ~kill


class Task:
    """Facts, initial state, goal and operators of a ground STRIPS task.

    Parameters
    ----------
    name : str
    facts : list of Atom
        Fact ``i`` is ``facts[i]``.
    init : int
        Bitset of the initial state.
    goal, negative_goal : tuple of int
        Facts that must hold / must not hold in a goal state.
    operators : list of Operator
        In a deterministic order; search generates successors in this order.
    unreachable : tuple of Atom
        Goal facts that no state reachable even in the delete relaxation has (and
        negative goal facts that hold forever); non-empty means unsolvable.
    """

    def __init__(self, name: str, facts: list[Atom], init: int, goal: tuple[int, ...],
                 negative_goal: tuple[int, ...], operators: list[Operator],
                 unreachable: tuple[Atom, ...] = ()):
        self.name = name
        self.facts = facts
        self.fact_index = {atom: i for i, atom in enumerate(facts)}
        self.init = init
        self.goal = goal
        self.negative_goal = negative_goal
        self.goal_mask = bits(goal)
        self.neg_goal_mask = bits(negative_goal)
        self.operators = operators
        self.unreachable = unreachable
        self._build_successor_index()

    def _build_successor_index(self) -> None:
        # Each operator is filed under one of its pre-condition facts, the one shared
        # by the fewest operators, so a state only looks at operators whose trigger
        # fact holds instead of testing all of them.
        uses = [0] * len(self.facts)
        for op in self.operators:
            for f in op.pre:
                uses[f] += 1
        self._always: list[int] = []
        self._by_trigger: list[list[int]] = [[] for _ in self.facts]
        trigger = []
        for i, op in enumerate(self.operators):
            if op.pre:
                trigger.append(min(op.pre, key=uses.__getitem__))
                self._by_trigger[trigger[-1]].append(i)
            else:
                trigger.append(-1)
                self._always.append(i)
        self._native = None
        if _Successors is not None and not any(op.neg for op in self.operators):
            self._native = _Successors(len(self.facts), [op.pre for op in self.operators],
                                       trigger)
            self._n_bytes = (len(self.facts) + 8) // 8

    def is_goal(self, state: int) -> bool:
        return state & self.goal_mask == self.goal_mask and not state & self.neg_goal_mask

    def applicable(self, state: int) -> list[int]:
        """Indices of the operators applicable in ``state``, ascending."""
        if self._native is not None:
            return self._native.applicable(state.to_bytes(self._n_bytes, "little"))
        ops = self.operators
        out = [i for i in self._always if ops[i].applicable(state)]
        by_trigger = self._by_trigger
        s = state
        while s:
            low = s & -s
            s ^= low
            for i in by_trigger[low.bit_length() - 1]:
                op = ops[i]
                if state & op.pre_mask == op.pre_mask and not state & op.neg_mask:
                    out.append(i)
        out.sort()
        return out

    def state_atoms(self, state: int) -> list[Atom]:
        return [self.facts[i] for i in members(state)]
