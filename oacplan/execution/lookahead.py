"""Looking ahead across a chain's end: does what a place sets down spoil the next step?

The check (:mod:`.feasibility`) sweeps one chain; the next one starts from the start
posture with a grasp.  Where this chain sets an object down can make that grasp
impossible: the bottle set down in pour reach, then to be picked up again beside a
cup; a cup moved out of the way to a park, where it is in the way of the next cup's
grasp.  So the next chain's first grasp is bound from the start posture against the
world with this chain's objects where the sweep leaves them, by each of its
behaviour's approaches, and predicted; an approach that gets through counts only if it
also gets through with the object set down ``landing_error`` nearer the other (the
object lands a few mm off where the sweep leaves it, and a grasp passing a neighbour
1-2 cm off is steered the more the nearer it passes).  If none does, and the grasp is
blocked by an object this chain set down or is of one, that object's place is blocked
(:attr:`~oacplan.execution.prediction.StepGeometry.spoils`): the runner rules it out,
from anywhere, while the other object stands where it does, and the planner puts the
object somewhere else.
"""

from __future__ import annotations

import numpy as np

from oacplan.execution.approaches import TAUGHT
from oacplan.execution.binding import Goal
from oacplan.world.perception import Pose, Supposing


def look_ahead(run, chain: list, prediction, index: int, step) -> None:
    """Mark the place in ``chain`` that spoils plan step ``step`` (plan index
    ``index``, the next chain's first), if one does (``run``: the runner's
    :class:`~oacplan.execution.runner._Run`; ``prediction``: the chain's)."""
    left = prediction.left
    if not left:
        return
    posture = run.start_posture
    start = Goal(posture.position, posture.orientation, posture.opening)
    taught = _bound(run, left, index, step, start, TAUGHT)
    target = taught.target
    if target is None:
        return
    p = run.options.parameters.feasibility
    nearest = None
    for approach in (TAUGHT, *taught.behaviour.approaches()):
        bound = taught if approach == TAUGHT else \
            _bound(run, left, index, step, start, approach)
        geometry = run.feasibility.predict([bound], posture, left).steps[0]
        moved, other = _moved(target, geometry.obstacle, left)
        if not geometry.blocked and geometry.followed(p) and moved and other:
            nearer = {**left, moved: _towards(run, left, moved, other, p.landing_error)}
            bound = _bound(run, nearer, index, step, start, approach)
            geometry = run.feasibility.predict([bound], posture, nearer).steps[0]
        if not geometry.blocked and geometry.followed(p):
            return
        # the nearest-taught approach's geometry, blocked if one is (else: not followed)
        if nearest is None or (geometry.blocked and not nearest.blocked):
            nearest = geometry
    if nearest is None:
        return
    moved, _ = _moved(target, nearest.obstacle, left)
    place = next((k for k in range(len(chain) - 1, -1, -1)
                  if chain[k].carried == moved and chain[k].behaviour.goal_alone), None)
    if moved is None or place is None:
        return
    record = prediction.steps[place]
    record.spoils = nearest
    # the grasp of what it set down, blocked by what stands there; or a grasp its
    # object stands in the way of
    record.spoiled_for = nearest.blocker if moved == target else target


def _moved(target: str, obstacle: str | None, left: dict) -> tuple[str | None, str | None]:
    """Of a grasp of ``target`` passing ``obstacle``: the one this chain set down (in
    ``left``), and the other (None: neither was set down, or there is no other)."""
    if target in left:
        return target, obstacle
    if obstacle in left:
        return obstacle, target
    return None, None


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
