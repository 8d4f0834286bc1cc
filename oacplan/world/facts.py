"""Checks of OAC facts against the simulated world (ground truth, not perception).

The planner's atoms, read off the physics: the monitor calls :func:`observe` after each
step to compare the world with the step's expected effects, and to build a new initial
state when they differ.

- ``holding X``: both fingers touch X.
- ``hand_empty``: no finger touches any object.
- ``at X L``: X stands upright, not held, its bottom centre within L's radius of L's
  position and no higher than :data:`ON_TABLE` above the table (on the table or on a
  coaster lying there).
- ``filled C``: at least ``share`` of all water particles rest inside container C.
- ``on X Y``: X touches Y, stands upright, not held, its bottom centre above Y's top
  face (within Y's radius horizontally and :data:`STACK_TOLERANCE` vertically).
"""

from __future__ import annotations

import numpy as np
import pybullet

from oacplan.world.arm import FINGER_JOINTS
from oacplan.world.particles import count_inside
from oacplan.world.perception import Perception
from oacplan.world.frames import to_matrix

UPRIGHT = np.radians(15.0)     # largest tilt (rad) of a standing object
ON_TABLE = 0.02                # m: bottom at most this high to be "at" a spot
STACK_TOLERANCE = 0.01         # m between X's bottom and Y's top for "on"


def _touches(world, a: int, b: int, link: int | None = None) -> bool:
    kwargs = {} if link is None else {"linkIndexA": link}
    return bool(pybullet.getContactPoints(bodyA=a, bodyB=b, physicsClientId=world.client,
                                          **kwargs))


def holding(world, name: str) -> bool:
    """Both fingers are in contact with object ``name``."""
    body = world.bodies[name].id
    return all(_touches(world, world.arm.body, body, link) for link in FINGER_JOINTS)


def hand_empty(world) -> bool:
    """No finger touches any object (water particles do not count)."""
    return not any(_touches(world, world.arm.body, b.id, link)
                   for b in world.bodies.values() for link in FINGER_JOINTS)


def upright(world, name: str) -> bool:
    """Object ``name``'s z axis is within :data:`UPRIGHT` of vertical."""
    pose = Perception(world).true_pose(name)
    return float(to_matrix(pose.orientation)[2, 2]) >= np.cos(UPRIGHT)


def at(world, name: str, location: str) -> bool:
    """Object ``name`` stands at the scene location ``location``."""
    spot = world.layout.locations[location]
    pose = Perception(world).true_pose(name)
    near = np.linalg.norm(pose.position[:2] - spot.position[:2]) <= spot.radius
    low = pose.position[2] - spot.position[2] <= ON_TABLE
    return bool(near and low and upright(world, name) and not holding(world, name))


def filled(world, name: str, share: float) -> bool:
    """At least ``share`` (0 < share <= 1) of all particles rest inside container ``name``."""
    if not 0.0 < share <= 1.0:
        raise ValueError(f"share: expected 0 < share <= 1, got {share}")
    particles = world.particles
    if not particles:
        return False
    return count_inside(world.client, world.bodies[name], particles) >= share * len(particles)


def on(world, name: str, support: str) -> bool:
    """Object ``name`` rests on object ``support``."""
    perception = Perception(world)
    top = perception.true_pose(support)
    pose = perception.true_pose(name)
    base = world.bodies[support]
    surface = top.position + to_matrix(top.orientation)[:, 2] * base.height
    near = np.linalg.norm(pose.position[:2] - surface[:2]) <= base.radius
    level = abs(pose.position[2] - surface[2]) <= STACK_TOLERANCE
    return bool(near and level and upright(world, name) and not holding(world, name)
                and _touches(world, world.bodies[name].id, base.id))


def observe(world, share: float = 0.5) -> set[tuple[str, ...]]:
    """Every fact above that holds now, as atoms ``(predicate, *arguments)``.

    ``filled`` is checked for containers only (bodies of shape ``container``), ``on`` for
    every ordered pair of objects, ``at`` for every object and location.
    """
    facts: set[tuple[str, ...]] = set()
    names = list(world.bodies)
    held = [n for n in names if holding(world, n)]
    facts.update(("holding", n) for n in held)
    if hand_empty(world):
        facts.add(("hand_empty",))
    for n in names:
        if n in held:
            continue
        facts.update(("at", n, loc) for loc in world.layout.locations if at(world, n, loc))
        facts.update(("on", n, m) for m in names if m != n and on(world, n, m))
    facts.update(("filled", n) for n in names
                 if world.bodies[n].shape == "container" and filled(world, n, share))
    return facts
