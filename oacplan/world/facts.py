"""Checks of OAC facts against the simulated world (ground truth, not perception).

The planner's atoms (the library's vocabulary, ``library/library.yaml``), read off the
physics: the monitor calls :func:`observe` after each step to compare the world with the
step's expected effects, and to build a new initial state when they differ.

- ``holding X``: both fingers touch X.
- ``hand_empty``: no finger touches any object.
- ``on X Y``: X touches Y, stands upright, its bottom centre above Y's top face
  (within Y's radius horizontally and :data:`STACK_TOLERANCE` vertically).
- ``at X P``: for a place P that is an object (a coaster), ``on X P``; for a scene
  location, X stands upright on the table (bottom no higher than :data:`ON_TABLE`, on
  no other object), its bottom centre within P's radius of P's position.  Held or not,
  as the library's ``at`` says: ``place`` sets an object down still holding it.
- ``clear P``: nothing stands at P.
- ``filled C``: at least ``share`` of all water particles rest inside container C.
"""

from __future__ import annotations

import numpy as np

from oacplan.world.frames import to_matrix, z_axis
from oacplan.world.perception import Perception

UPRIGHT = np.radians(15.0)     # largest tilt (rad) of a standing object
ON_TABLE = 0.02                # m: bottom at most this high to be "at" a spot
STACK_TOLERANCE = 0.01         # m between X's bottom and Y's top for "on"


def holding(world, name: str) -> bool:
    """Both fingers are in contact with object ``name``."""
    return all(world.fingers_touching(name))


def hand_empty(world) -> bool:
    """No finger touches any object (water particles do not count)."""
    return not any(any(world.fingers_touching(name)) for name in world.bodies)


def upright(world, name: str) -> bool:
    """Object ``name``'s z axis is within :data:`UPRIGHT` of vertical."""
    pose = Perception(world).true_pose(name)
    return float(to_matrix(pose.orientation)[2, 2]) >= np.cos(UPRIGHT)


def at(world, name: str, place: str) -> bool:
    """Object ``name`` stands at ``place``: a scene location or a support object."""
    if place in world.bodies:
        return on(world, name, place)
    spot = world.layout.locations[place]
    pose = Perception(world).true_pose(name)
    near = np.linalg.norm(pose.position[:2] - spot.position[:2]) <= spot.radius
    low = pose.position[2] - spot.position[2] <= ON_TABLE
    return bool(near and low and upright(world, name)
                and not any(on(world, name, other) for other in world.bodies if other != name))


def clear(world, place: str) -> bool:
    """Nothing stands at ``place`` (a scene location or a support object)."""
    return not any(at(world, other, place) for other in world.bodies if other != place)


def filled(world, name: str, share: float, resting: bool = True) -> bool:
    """At least ``share`` (0 < share <= 1) of all particles rest inside container ``name``
    (are inside it, resting or not, with ``resting=False``: a held container's water
    rolls with the hand)."""
    if not 0.0 < share <= 1.0:
        raise ValueError(f"share: expected 0 < share <= 1, got {share}")
    particles = world.particles
    if not particles:
        return False
    inside = world.count_inside(name, resting=resting)
    return inside >= share * len(particles)


def on(world, name: str, support: str) -> bool:
    """Object ``name`` rests on object ``support``."""
    perception = Perception(world)
    top = perception.true_pose(support)
    pose = perception.true_pose(name)
    base = world.bodies[support]
    surface = top.position + z_axis(top.orientation) * base.height
    near = np.linalg.norm(pose.position[:2] - surface[:2]) <= base.radius
    level = abs(pose.position[2] - surface[2]) <= STACK_TOLERANCE
    return bool(near and level and upright(world, name) and world.touching(name, support))


class _Scene:
    """What the observers of one observation share: its places, and who stands where
    (computed once)."""

    def __init__(self, world, share: float, supports):
        self.world, self.share = world, share
        names = list(world.bodies)
        if supports is None:
            supports = [n for n in names if world.bodies[n].shape == "cylinder"]
        self.names = names
        self.places = list(world.layout.locations) + list(supports)
        self._standing: set[tuple[str, str]] | None = None
        self._held: list[str] | None = None

    @property
    def held(self) -> list[str]:
        if self._held is None:
            self._held = [n for n in self.names if holding(self.world, n)]
        return self._held

    @property
    def standing(self) -> set[tuple[str, str]]:
        if self._standing is None:
            self._standing = {(n, p) for n in self.names for p in self.places
                              if n != p and at(self.world, n, p)}
        return self._standing


def _observe_holding(scene: _Scene) -> set:
    return {("holding", n) for n in scene.held}


def _observe_hand_empty(scene: _Scene) -> set:
    return {("hand_empty",)} if hand_empty(scene.world) else set()


def _observe_at(scene: _Scene) -> set:
    return {("at", n, p) for n, p in scene.standing}


def _observe_clear(scene: _Scene) -> set:
    taken = {q for _, q in scene.standing}
    return {("clear", p) for p in scene.places if p not in taken}


def _observe_filled(scene: _Scene) -> set:
    # a held container's water rolls with the hand: counted inside, resting or not
    return {("filled", n) for n in scene.names if scene.world.bodies[n].shape == "container"
            and filled(scene.world, n, scene.share, resting=n not in scene.held)}


#: predicate -> its observer.  The library's predicates that primitives change must be
#: among these, or listed as bookkeeping (:func:`oacplan.oac.library.load_library`).
OBSERVERS = {"holding": _observe_holding, "hand_empty": _observe_hand_empty,
             "at": _observe_at, "clear": _observe_clear, "filled": _observe_filled}


def observe(world, share: float = 0.5, supports=None,
            predicates=None) -> set[tuple[str, ...]]:
    """Every fact of :data:`OBSERVERS` that holds now, as atoms ``(predicate, *arguments)``.

    Parameters
    ----------
    share : float
        The share of the water that makes a container ``filled``.
    supports : iterable of str, optional
        Objects things can stand on (places besides the scene's locations); by default
        the objects that are not containers, balls or boxes (coasters).
    predicates : iterable of str, optional
        Only these (all by default).

    ``holding``, ``hand_empty``; ``at`` and ``clear`` for every place; ``filled`` for
    containers.  ``on`` is reported as ``at`` with the support as place, the library's
    word for it.
    """
    scene = _Scene(world, share, supports)
    wanted = set(OBSERVERS) if predicates is None else set(predicates)
    facts: set[tuple[str, ...]] = set()
    for name, observer in OBSERVERS.items():
        if name in wanted:
            facts |= observer(scene)
    return facts
