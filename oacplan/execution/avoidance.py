"""Obstacle avoidance: Pastor eq. 10 with the obstacle point and distance from FCL.

Pastor's coupling term steers the end effector's velocity away from a point obstacle.
Here the point and the distance come from python-fcl against the obstacle's real shape
(:class:`~oacplan.world.arm_geometry.ArmGeometry`): for each obstacle the nearest
pair of points ``a`` on the arm (the hand, or the wrist and forearm, or the held object)
and ``o`` on the obstacle.  The term acts on the DMP's position ``y`` (the TCP), so the
obstacle is presented to it as seen from the arm's nearest point:

.. math:: o_\\mathrm{eff} = y + (o - a), \\qquad \\lVert o_\\mathrm{eff} - y\\rVert = d_\\mathrm{FCL}

and :class:`oacplan.dmp.ObstacleAvoidance` (eq. 10 with its distance falloff) is evaluated
at that point: the arm part moves with the hand, so turning the hand's velocity away
from ``o_eff`` turns the part away from the obstacle.  Obstacles farther than
:data:`INFLUENCE` contribute nothing (the falloff has made the term negligible there).
"""

from __future__ import annotations

import numpy as np

from oacplan.dmp import CouplingTerm, ObstacleAvoidance
from oacplan.world.arm_geometry import Clearance

INFLUENCE = 0.10        # m: nearer obstacles couple into the movement
# m: a grasp's approach couples only what it is about to touch: it must arrive where and
# as it was bound, and a hand turned aside by a cup it passes closes off the object's
# axis and tilts it in the fingers (measured in serve_far: the bottle grasped at spot_a,
# the hand passing 21-28 mm from the cup at spot_c, sat 5.8 degrees over in the hand,
# and its pours ran out in gushes; with this influence, 0.0 degrees)
GRASP_INFLUENCE = 0.02
GAMMA = 500.0           # half Pastor's 1000 (section II-C): the Panda follows less
FALLOFF = 0.02          # m, distance falloff of the term (see ObstacleAvoidance)
BETA = 1.0              # 1/rad, angular falloff: steering peaks 57 degrees off the heading,
                        # so an obstacle beside the path (a wrist over a cup) is avoided too
LIMIT = 10.0            # m/s^2, bound of the coupling's acceleration
FADE_PHASE = 0.1        # below this phase the term fades linearly to 0


class BoundedAvoidance(CouplingTerm):
    """The sum of eq. 10 terms, its acceleration bounded by ``limit`` (m/s^2).

    The arm point's gap closes the loop through the measured arm: unbounded, a term
    near contact asks for more acceleration than the arm can follow, and the DMP runs
    away from it.  ``tau`` converts the bound to Pastor's units (``p / tau^2`` is the
    acceleration, eq. 9).
    """

    def __init__(self, terms: list[ObstacleAvoidance], tau: float, limit: float,
                 scale: float = 1.0):
        self.terms, self.bound, self.scale = terms, limit * tau ** 2, scale

    def __call__(self, y: np.ndarray, v: np.ndarray) -> np.ndarray:
        p = self.scale * sum(term(y, v) for term in self.terms)
        norm = float(np.linalg.norm(p))
        return p if norm <= self.bound else p * (self.bound / norm)


def coupling_terms(clearances: list[Clearance], tcp, tau: float, phase: float = 1.0,
                   influence: float = INFLUENCE, gamma: float = GAMMA,
                   falloff: float = FALLOFF, beta: float = BETA,
                   limit: float = LIMIT) -> list[CouplingTerm]:
    """Eq. 10 terms for the obstacles within ``influence`` of the arm (bounded).

    The term fades with the phase (linearly below FADE_PHASE): near its
    goal the movement must arrive where it was bound to (a grasp beside an obstacle),
    and the collision check still guards that last part.
    """
    y = np.asarray(tcp, dtype=float)
    terms = []
    for c in clearances:
        if c.distance >= influence:
            continue
        gap = c.on_obstacle - c.on_arm
        if np.linalg.norm(gap) < 1e-6:       # touching: no direction to turn away from
            continue
        terms.append(ObstacleAvoidance(y + gap, gamma=gamma, beta=beta, falloff=falloff))
    return [BoundedAvoidance(terms, tau, limit, min(1.0, phase / FADE_PHASE))] \
        if terms else []
