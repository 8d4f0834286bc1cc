"""Obstacle avoidance: Pastor eq. 10 with the obstacle point and distance from FCL.

Pastor's coupling term steers the end effector's velocity away from a point obstacle.
Here the point and the distance come from python-fcl against the obstacle's real shape
(:class:`~oacplan.execution.arm_geometry.ArmGeometry`): for each obstacle the nearest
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

from oacplan.dmp import ObstacleAvoidance
from oacplan.execution.arm_geometry import Clearance

INFLUENCE = 0.15        # m: nearer obstacles couple into the movement
GAMMA = 1000.0          # Pastor section II-C
FALLOFF = 0.06          # m, distance falloff of the term (see ObstacleAvoidance)


def coupling_terms(clearances: list[Clearance], tcp, gamma: float = GAMMA,
                   falloff: float = FALLOFF) -> list[ObstacleAvoidance]:
    """One eq. 10 term per obstacle within :data:`INFLUENCE` of the arm."""
    y = np.asarray(tcp, dtype=float)
    terms = []
    for c in clearances:
        if c.distance >= INFLUENCE:
            continue
        gap = c.on_obstacle - c.on_arm
        if np.linalg.norm(gap) < 1e-6:       # touching: no direction to turn away from
            continue
        terms.append(ObstacleAvoidance(y + gap, gamma=gamma, falloff=falloff))
    return terms
