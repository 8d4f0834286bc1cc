"""Looking ahead across a chain's end: can what a place sets down be taken again?

The check (:mod:`.feasibility`) sweeps one chain.  When the next chain starts by
grasping an object this chain sets down (the bottle set down in pour reach, then picked
up to pour), the place is only worth running if that grasp can be done from where the
object lands.  So the grasp is bound from the start posture (where every chain after
the first starts) against the world with the object where the sweep leaves it, by each
of its behaviour's approaches, and predicted; an approach counts only if it also clears
with the object ``landing_error`` nearer what it passes closest (the object lands a few
mm off where the sweep leaves it, and a grasp passing a neighbour 1-2 cm off is steered
more the nearer it passes).  If none does, the place is blocked
(:attr:`~oacplan.execution.feasibility.StepGeometry.retake`): the runner rules it out
while that grasp's obstacle stands where it does, and the planner puts the object
somewhere else.
"""

from __future__ import annotations

import numpy as np

from oacplan.execution.approaches import TAUGHT
from oacplan.execution.binding import Goal
from oacplan.world.perception import Pose, Supposing


def look_ahead(run, chain: list, prediction, index: int, step) -> None:
    """Set the retake of the place in ``chain`` whose object plan step ``step`` (plan
    index ``index``, the next chain's first) grasps again, if no approach of that
    grasp gets through (``run``: the runner's :class:`~oacplan.execution.runner._Run`;
    ``prediction``: the chain's, which gets the retake)."""
    left = prediction.left
    if not left:
        return
    posture = run.start_posture
    start = Goal(posture.position, posture.orientation, posture.opening)
    taught = _bound(run, left, index, step, start, TAUGHT)
    target = taught.target
    place = next((k for k in range(len(chain) - 1, -1, -1)
                  if chain[k].carried == target and chain[k].behaviour.goal_alone), None)
    if target not in left or place is None:
        return
    p = run.options.parameters.feasibility
    nearest = None
    for approach in (TAUGHT, *taught.behaviour.approaches()):
        bound = taught if approach == TAUGHT else \
            _bound(run, left, index, step, start, approach)
        geometry = run.feasibility.predict([bound], posture, left).steps[0]
        if not geometry.blocked and geometry.followed(p) and geometry.obstacle is not None:
            nearer = {**left, target: _towards(run, left, target, geometry.obstacle,
                                               p.landing_error)}
            bound = _bound(run, nearer, index, step, start, approach)
            geometry = run.feasibility.predict([bound], posture, nearer).steps[0]
        if not geometry.blocked and geometry.followed(p):
            return
        nearest = nearest or geometry
    prediction.steps[place].retake = nearest


def _bound(run, supposed: dict[str, Pose], index: int, step, start: Goal, approach):
    """Plan step ``step`` bound from ``start`` with the objects as ``supposed``."""
    binder = run.binder.seeing(Supposing(run.perception, supposed))
    return binder.bind(index, step.action, step.args, start, None, approach)


def _towards(run, supposed: dict[str, Pose], name: str, other: str,
             distance: float) -> Pose:
    """Object ``name`` as supposed, moved ``distance`` (m) horizontally towards
    object ``other``."""
    pose = supposed[name]
    there = supposed.get(other) or run.perception.pose(other)
    way = (there.position - pose.position)[:2]
    length = float(np.linalg.norm(way))
    if length == 0.0:
        return pose
    shift = np.zeros(3)
    shift[:2] = distance * way / length
    return Pose(pose.position + shift, pose.orientation)
