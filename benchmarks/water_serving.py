"""Generate the water-serving task with N cups as PDDL (domain and problem text).

One hand, a bottle standing at ``home``, N empty cups on a ``shelf`` (a region that
holds any number of objects) and N empty serving ``spot``s, each holding one object.
Goal: every cup filled and served (standing on a spot), the bottle back at home.
Cups are filled at a spot by pouring from the bottle held over that spot, and the held
bottle is carried from location to location:

    per cup: grasp (shelf), serve (spot), carry bottle over the spot, pour   4 N
    grasp the bottle, carry it home, place it                                  3

so the optimal plan has 4N + 3 steps, and there are about 4 N^2 ground operators
(carry: (N+2)^2, grasp/serve/pour: N (N+2) each).

Layout ``occupied``: the first ``ceil(N/2)`` spots hold used cups that must first be
cleared to the ``tray`` (2 more steps each: 4N + 3 + 2 ceil(N/2)).

Layout ``buffered``: the N cups already stand on the N serving spots, each on the
wrong one (cup i on spot i, to be served on spot i + 1, cup N on spot 1), and one spare
spot is free: the cups must move round through the spare spot, one of them twice.  A
plan fills every cup where it stands (grasp the bottle, N + 1 carries, N pours, place
it: 2N + 3) and then moves the cups (2N + 2), 4N + 5 steps.

``DOMAIN`` states "not filled" and "from != to" as a negative pre-condition and an
inequality; ``STRIPS_DOMAIN`` is the same task in plain STRIPS, which pyperplan reads:
an ``(empty ?c)`` fact that pouring deletes, and static ``(distinct ?a ?b)`` facts.
"""

from __future__ import annotations

DOMAIN = """(define (domain water-serving)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types graspable location - object
          cup bottle - graspable
          spot region - location)
  (:predicates (at ?o - graspable ?l - location) (holding ?o - graspable) (handempty)
               (clear ?l - location) (over ?b - bottle ?l - location)
               (filled ?c - cup) (served ?c - cup))
  (:action grasp
    :parameters (?c - cup ?l - location)
    :precondition (and (handempty) (at ?c ?l))
    :effect (and (holding ?c) (clear ?l) (not (handempty)) (not (at ?c ?l))
                 (not (served ?c))))
  (:action serve
    :parameters (?c - cup ?s - spot)
    :precondition (and (holding ?c) (clear ?s))
    :effect (and (at ?c ?s) (served ?c) (handempty) (not (holding ?c)) (not (clear ?s))))
  (:action stow
    :parameters (?c - cup ?r - region)
    :precondition (holding ?c)
    :effect (and (at ?c ?r) (handempty) (not (holding ?c))))
  (:action grasp-bottle
    :parameters (?b - bottle ?l - location)
    :precondition (and (handempty) (at ?b ?l))
    :effect (and (holding ?b) (over ?b ?l) (clear ?l) (not (handempty)) (not (at ?b ?l))))
  (:action carry
    :parameters (?b - bottle ?from ?to - location)
    :precondition (and (holding ?b) (over ?b ?from) (not (= ?from ?to)))
    :effect (and (over ?b ?to) (not (over ?b ?from))))
  (:action pour
    :parameters (?b - bottle ?c - cup ?s - spot)
    :precondition (and (holding ?b) (over ?b ?s) (at ?c ?s) (not (filled ?c)))
    :effect (filled ?c))
  (:action place-bottle
    :parameters (?b - bottle ?l - location)
    :precondition (and (holding ?b) (over ?b ?l) (clear ?l))
    :effect (and (at ?b ?l) (handempty) (not (holding ?b)) (not (over ?b ?l))
                 (not (clear ?l))))
)
"""


STRIPS_DOMAIN = (DOMAIN.replace(":negative-preconditions :equality", "")
                 .replace("(served ?c - cup))", "(served ?c - cup)\n               "
                          "(empty ?c - cup) (distinct ?a ?b - location))")
                 .replace("(not (= ?from ?to))", "(distinct ?from ?to)")
                 .replace("(not (filled ?c)))\n    :effect (filled ?c))",
                          "(empty ?c))\n    :effect (and (filled ?c) (not (empty ?c))))"))


def problem(n: int, layout: str = "free", strips: bool = False) -> str:
    """The problem text for ``n`` cups; ``layout`` is ``"free"`` or ``"occupied"``;
    ``strips`` for :data:`STRIPS_DOMAIN`."""
    if n < 1:
        raise ValueError(f"n: expected at least 1 cup, got {n}")
    if layout not in ("free", "occupied", "buffered"):
        raise ValueError(f"layout: expected 'free', 'occupied' or 'buffered', got {layout!r}")
    cups = [f"cup{i}" for i in range(1, n + 1)]
    spots = [f"spot{i}" for i in range(1, n + 1 + (layout == "buffered"))]
    used = [f"used{i}" for i in range(1, (n + 1) // 2 + 1)] if layout == "occupied" else []
    init = ["(handempty)", "(at bottle home)"]
    if layout == "buffered":
        init += [f"(at {c} {s})" for c, s in zip(cups, spots, strict=False)]
        init.append(f"(clear {spots[-1]})")
    else:
        init += [f"(at {c} shelf)" for c in cups]
        init += [f"(at {u} {s})" for u, s in zip(used, spots, strict=False)]
        init += [f"(clear {s})" for s in spots[len(used):]]
    if strips:
        places = ["home", "shelf", "tray", *spots]
        init += [f"(empty {c})" for c in cups + used]
        init += [f"(distinct {a} {b})" for a in places for b in places if a != b]
    goal = [f"(filled {c})" for c in cups] + [f"(served {c})" for c in cups]
    goal += [f"(at {u} tray)" for u in used] + ["(at bottle home)"]
    if layout == "buffered":
        goal += [f"(at {c} {spots[i % n]})" for i, c in enumerate(cups, 1)]
    return (f"(define (problem water-{layout}-{n})\n  (:domain water-serving)\n"
            f"  (:objects bottle - bottle {' '.join(cups + used)} - cup home - location\n"
            f"            shelf tray - region {' '.join(spots)} - spot)\n"
            f"  (:init {' '.join(init)})\n"
            f"  (:goal (and {' '.join(goal)})))\n")


def optimal_length(n: int, layout: str = "free") -> int:
    """4N + 3, plus 2 per used cup in the occupied layout; 4N + 5 buffered (see the
    module docstring: for ``buffered`` the length of the plan described there)."""
    if layout == "buffered":
        return 4 * n + 5
    return 4 * n + 3 + (2 * ((n + 1) // 2) if layout == "occupied" else 0)
