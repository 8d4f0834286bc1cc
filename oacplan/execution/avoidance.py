"""Obstacle avoidance: Pastor eq. 10 with the obstacle point and distance from FCL.

Pastor's coupling term steers the end effector's velocity away from a point obstacle.
Here the point and the distance come from python-fcl against the obstacle's real shape
(:class:`~oacplan.world.arm_geometry.ArmGeometry`): for each obstacle the nearest
pair of points ``a`` on the arm (the hand, or the wrist and forearm, or the held object)
and ``o`` on the obstacle.  The term acts on the DMP's position ``y`` (the TCP), so the
obstacle is presented to it as seen from the arm's nearest point:

.. math:: o_\\mathrm{eff} = y + (o - a), \\qquad
          \\lVert o_\\mathrm{eff} - y\\rVert = d_\\mathrm{FCL}

and :class:`oacplan.dmp.ObstacleAvoidance` (eq. 10 with its distance falloff) is evaluated
at that point: the arm part moves with the hand, so turning the hand's velocity away
from ``o_eff`` turns the part away from the obstacle.  Obstacles farther than the
step's influence contribute nothing (the falloff has made the term negligible there);
the gains are :class:`~oacplan.execution.parameters.AvoidanceParameters`.
"""

from __future__ import annotations

import numpy as np

from oacplan.dmp import CouplingTerm, ObstacleAvoidance
from oacplan.execution.parameters import AvoidanceParameters
from oacplan.world.arm_geometry import Clearance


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
        p = self.scale * sum((term(y, v) for term in self.terms), np.zeros(len(y)))
        norm = float(np.linalg.norm(p))
        return p if norm <= self.bound else p * (self.bound / norm)


def coupling_terms(clearances: list[Clearance], tcp, tau: float, scale: float,
                   influence: float,
                   parameters: AvoidanceParameters = AvoidanceParameters()
                   ) -> list[CouplingTerm]:
    """Eq. 10 terms for the obstacles within ``influence`` (m) of the arm (bounded),
    times ``scale`` (the step's behaviour fades them near its goal:
    :meth:`~oacplan.execution.behaviours.Behaviour.coupling_scale`)."""
    if influence <= 0.0 or scale <= 0.0:           # an uncoupled movement
        return []
    p = parameters
    y = np.asarray(tcp, dtype=float)
    terms = []
    for c in clearances:
        if c.distance >= influence:
            continue
        gap = c.on_obstacle - c.on_arm
        if np.linalg.norm(gap) < 1e-6:       # touching: no direction to turn away from
            continue
        terms.append(ObstacleAvoidance(y + gap, gamma=p.gamma, beta=p.beta,
                                       falloff=p.falloff))
    return [BoundedAvoidance(terms, tau, p.limit, scale)] if terms else []
