"""The goal grammar of generated tasks: a rule, what layout it needs, its goal facts.

Rules (:data:`RULES`; a generated task names its rule):

``fill``
    Fill k of the cups from the bottle and put the bottle back where it stood (when
    that is a named place: a free position has no name to write in a goal).
``coaster``
    Put m cups on m coasters (a coaster may hold another cup, which must go first).
``bottle``
    Bring the bottle to a named spot (which may be taken by a cup that must go first).
``serve_clear``
    Serve, then clear away: fill k cups, and each served cup ends on a coaster or at a
    spot other than where it stood.
``A+B``
    Two of ``fill``, ``coaster`` and ``bottle`` at once, on different cups; with
    ``fill+bottle`` the bottle goes to the spot after serving instead of back.

Every goal ends with ``hand_empty``: the hand puts down what it took.  A rule is drawn
first (the five kinds equally often, a combination's pair equally often), then a layout
with at least what it :func:`needs`, then the goal (:func:`draw_goal`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from oacplan.evaluation.layout import OBSTACLES, Counts, Placement

BASE_RULES = ("fill", "coaster", "bottle", "serve_clear")
COMBINED = ("fill+coaster", "fill+bottle", "coaster+bottle")
RULES = BASE_RULES + COMBINED
# The least a rule's layout has: (cups, coasters, bottle).
_NEEDS = {"fill": (1, 0, True), "coaster": (1, 1, False), "bottle": (0, 0, True),
          "serve_clear": (1, 0, True), "fill+coaster": (2, 1, True),
          "fill+bottle": (1, 0, True), "coaster+bottle": (1, 1, True)}
MAX_CUPS, MAX_COASTERS, MAX_OBSTACLES = 4, 3, 2


@dataclass(frozen=True)
class Goal:
    """A drawn goal: the rule, the goal facts (``hand_empty`` last) and a sentence."""

    rule: str
    facts: tuple[str, ...]
    description: str


def draw_rule(rng: np.random.Generator) -> str:
    """A rule: each base rule and "a combination" equally often, then the pair."""
    kind = int(rng.integers(len(BASE_RULES) + 1))
    if kind < len(BASE_RULES):
        return BASE_RULES[kind]
    return COMBINED[int(rng.integers(len(COMBINED)))]


def draw_counts(rule: str, rng: np.random.Generator) -> Counts:
    """How many cups (1-4), coasters (0-3), bottles (0-1) and obstacles (0-2, each a
    ball or a box), uniformly from what ``rule`` needs up."""
    cups, coasters, bottle = _NEEDS[rule]
    n_cups = int(rng.integers(max(cups, 1), MAX_CUPS + 1))
    n_coasters = int(rng.integers(coasters, MAX_COASTERS + 1))
    has_bottle = bottle or bool(rng.integers(2))
    obstacles = tuple(("ball", "box")[int(rng.integers(2))]
                      for _ in range(int(rng.integers(MAX_OBSTACLES + 1))))
    return Counts(n_cups, n_coasters, has_bottle, obstacles)


def _names(placements: list[Placement], kind: str) -> list[str]:
    return [p.name for p in placements if p.kind == kind]


def _pick(rng: np.random.Generator, names: list[str], count: int) -> list[str]:
    """``count`` of ``names`` drawn without replacement, in name order."""
    chosen = rng.choice(len(names), size=count, replace=False)
    return sorted(names[int(k)] for k in chosen)


def _listed(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _fill(chosen: list[str], bottle: Placement, back: bool) -> tuple[list[str], str]:
    facts = [f"(filled {c})" for c in chosen]
    text = f"fill {_listed(chosen)} from the bottle"
    if back and bottle.at is not None:
        facts.append(f"(at bottle {bottle.at})")
        text += f" and put it back at {bottle.at}"
    return facts, text


def _coaster(cups: list[str], placements: list[Placement], rng) -> tuple[list[str], str] | None:
    coasters = _names(placements, "coaster")
    count = int(rng.integers(1, min(len(cups), len(coasters)) + 1))
    chosen = _pick(rng, cups, count)
    targets = [coasters[int(k)] for k in rng.permutation(len(coasters))[:count]]
    where = {p.name: p.at for p in placements}
    if all(where[c] == t for c, t in zip(chosen, targets, strict=True)):
        return None                  # already so: nothing to do
    facts = [f"(at {c} {t})" for c, t in zip(chosen, targets, strict=True)]
    return facts, "put " + _listed([f"{c} on {t}" for c, t in zip(chosen, targets, strict=True)])


def _open_spots(placements: list[Placement], spots: list[str]) -> list[str]:
    """The spots no obstacle stands at (nothing moves an obstacle away)."""
    blocked = {p.at for p in placements if p.kind in OBSTACLES}
    return [s for s in spots if s not in blocked]


def _bottle(bottle: Placement, spots: list[str], rng) -> tuple[list[str], str]:
    targets = [s for s in spots if s != bottle.at]
    target = targets[int(rng.integers(len(targets)))]
    return [f"(at bottle {target})"], f"bring the bottle to {target}"


def _clear(served: list[str], placements: list[Placement], spots: list[str],
           bottle: Placement, rng) -> tuple[list[str], str]:
    """Each served cup to a coaster or spot other than its own and the bottle's."""
    where = {p.name: p.at for p in placements}
    supports = _names(placements, "coaster") + spots
    moves: list[str] = []
    for cup in served:
        options = [s for s in supports if s not in (where[cup], bottle.at, *moves)]
        moves.append(options[int(rng.integers(len(options)))])
    return ([f"(at {c} {d})" for c, d in zip(served, moves, strict=True)],
            "then clear " + _listed([f"{c} to {d}" for c, d in zip(served, moves, strict=True)]))


def draw_goal(rule: str, placements: list[Placement], spots: list[str],
              rng: np.random.Generator) -> Goal | None:
    """The goal of ``rule`` over ``placements`` (``spots``: the scene's location names);
    None when the drawn goal already holds."""
    spots = _open_spots(placements, spots)
    rest = _names(placements, "cup")
    bottle = next((p for p in placements if p.kind == "bottle"), None)
    if bottle is None and rule not in ("coaster",):
        raise ValueError(f"rule {rule!r} needs a bottle in the layout")
    parts: list[tuple[list[str], str]] = []
    for part in rule.split("+"):
        if part in ("fill", "serve_clear") and bottle is not None:
            # a combination with "coaster" leaves it a cup
            most = len(rest) - ("coaster" in rule)
            chosen = _pick(rng, rest, int(rng.integers(1, most + 1)))
            rest = [c for c in rest if c not in chosen]
            parts.append(_fill(chosen, bottle, back="bottle" not in rule))
            if part == "serve_clear":
                parts.append(_clear(chosen, placements, spots, bottle, rng))
        elif part == "coaster":
            coaster = _coaster(rest, placements, rng)
            if coaster is None:
                return None
            parts.append(coaster)
        elif part == "bottle" and bottle is not None:
            parts.append(_bottle(bottle, spots, rng))
    facts = tuple(f for part_facts, _ in parts for f in part_facts) + ("hand_empty",)
    sentence = "; ".join(text for _, text in parts).replace("; then", ", then")
    return Goal(rule, facts, sentence[:1].upper() + sentence[1:] + ".")
