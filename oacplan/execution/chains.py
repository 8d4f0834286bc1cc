"""A plan run as chains: each bound, its geometry checked, then executed.

A plan runs as one sequenced movement (:mod:`.executor`), except before a step that
would start far below its taught start (:func:`far_below_taught_start`, a grasp after a
release near the table): the chain ends before it, the hand goes to the start posture
the movements were taught from, and the rest is bound from there.  Before a chain runs,
its geometry is predicted (:mod:`.feasibility`): a step predicted to pass an obstacle
closer than the margin, or a grasp the coupling steers off its grasp point, tries other
approaches (:func:`_other_approaches`); if none gets through it is not run -- the steps
before it are, up to the last one after which the hand is empty, and the chain outcome
names it, so the runner can exclude it and replan.
"""

from __future__ import annotations

import time

import numpy as np

from oacplan.execution.approaches import TAUGHT, Approach
from oacplan.execution.binding import Binder, Goal
from oacplan.execution.executor import ChainOutcome
from oacplan.execution.lookahead import look_ahead


def bind_plan(binder: Binder, world, steps, expected: set, first: int = 0,
              approaches: dict[int, Approach] | None = None) -> list:
    """Bind every plan step: the first from the robot now, the rest from their
    predecessor's goal; ``expected`` is the planner's state before the first step,
    ``first`` the first step's index in the plan, ``approaches`` the steps (by plan
    index) bound with another approach than the taught one."""
    approaches = approaches or {}
    arm = world.arm.state()
    start = Goal(arm.position, arm.orientation, arm.opening)
    holding = next((f[1] for f in expected if f[0] == "holding"), None)
    bound = []
    for index, step in enumerate(steps, first):
        b = binder.bind(index, step.action, step.args, start, holding,
                        approaches.get(index, TAUGHT))
        bound.append(b)
        start = b.goal
        if any(d[0] == "holding" for d in step.deletes):
            holding = None
        holding = next((a[1] for a in step.adds if a[0] == "holding"), holding)
    return bound


def far_below_taught_start(bound, reposition: float) -> bool:
    """Whether a step starts ``reposition`` (m) or more below where its movement was
    taught to start (a grasp chained after a release near the table): replayed from
    there, the taught descent would go into the table."""
    return bound.start.position[2] < bound.demo.position[0][2] - reposition


def run_plan(run, steps, timing: dict) -> ChainOutcome:
    """Execute a plan as checked chains, applying each completed step to the monitor's
    expected state (``run``: the runner's :class:`~oacplan.execution.runner._Run`)."""
    done = ChainOutcome([])
    first = 0
    reposition = run.options.parameters.chain.reposition
    while first < len(steps):
        clock = time.perf_counter()
        bound = bind_plan(run.binder, run.world, steps[first:], run.monitor.expected, first)
        end = next((k for k in range(1, len(bound))
                    if far_below_taught_start(bound[k], reposition)), len(bound))
        chain = bound[:end]
        following = (first + end, steps[first + end]) if end < len(bound) else None
        timing["binding"] += time.perf_counter() - clock
        blocked = _predicted_block(run, chain, timing, following)
        if blocked is not None and blocked.spoils is None:
            chain, blocked = _other_approaches(run, steps[first:first + end], first, chain,
                                               blocked, timing, following)
        if blocked is not None:
            chain = chain[:_empty_handed(steps[first:blocked.step], run.monitor.expected)]
        if chain:
            run.bound_where = {name: tuple(run.perception.pose(name).position[:2])
                               for name in run.world.bodies}
            clock = time.perf_counter()
            outcome = run.executor.run(chain, steps[first:first + len(chain)])
            timing["execution"] += time.perf_counter() - clock
            for k in outcome.completed:
                if outcome.failed is None or first + k != outcome.failed:
                    run.monitor.apply(steps[first + k])
            done.records += outcome.records
            if outcome.failed is not None:
                done.failed, done.reason = outcome.failed, outcome.reason
                return done
        if blocked is not None:
            step = bound[blocked.step - first]
            done.failed, done.infeasible = blocked.step, blocked
            done.excluded = _excluded(run, step, blocked)
            done.reason = f"step {blocked.step + 1} {step.describe()}: {_predicted(blocked)}"
            return done
        first += end
        if first < len(steps):
            run.executor.go_to(*run.home)
    return done


def _excluded(run, bound, blocked) -> tuple[str | None, ...]:
    """The arguments with which a blocked step is ruled out: its own; but a step whose
    goal is where it puts its object (:attr:`Behaviour.goal_alone`) blocked near that
    goal, or where its object spoils the next step (:mod:`.lookahead`), is ruled out
    from anywhere (its other arguments None)."""
    region = run.options.parameters.feasibility.goal_region
    at_goal = blocked.spoils is not None or (blocked.goal_distance is not None
                                             and blocked.goal_distance <= region)
    if not (bound.behaviour.goal_alone and at_goal):
        return bound.args
    goal = run.binder.argument(bound, bound.movement.goal["position"].variable)
    return tuple(a if a in (goal, bound.carried) else None for a in bound.args)


def _predicted(blocked) -> str:
    """What the check predicted of a blocked step (its :class:`StepGeometry`)."""
    return f"predicted to {blocked.prediction()}: not run"


def _empty_handed(prefix, expected: set) -> int:
    """How many steps of ``prefix`` (the steps before a blocked one) to run: up to the
    last point where the hand is empty, so that the replan starts where any step can
    follow (a cup set down but still held can only be released, and that release may be
    the blocked step); all of them where the hand is not empty before the first."""
    holding = any(f[0] == "holding" for f in expected)
    if holding:
        return len(prefix)
    last = 0
    for k, step in enumerate(prefix, 1):
        if any(d[0] == "holding" for d in step.deletes):
            holding = False
        if any(a[0] == "holding" for a in step.adds):
            holding = True
        if not holding:
            last = k
    return last


def _other_approaches(run, steps, first: int, chain: list, blocked, timing: dict,
                      following=None):
    """``chain`` with other approaches for its blocked steps, and its first step still
    blocked (or None).

    A blocked step is bound again with each of its behaviour's approaches (turned,
    uncoupled: :mod:`.approaches`) and the steps that turn with it (:func:`_trials`),
    then, a place blocked at its goal, set down aside (:func:`_set_aside`), the steps
    after it bound from its new goal.  Of the approaches with which the twin follows
    every step it sweeps (:meth:`StepGeometry.followed`) and the step clears its
    margin, the one that gets the chain farthest is kept, and of those the one with the
    most clearance; the first (the nearest the taught movement) that gets the whole
    chain through with room (``room`` times its margin) ends the search.  Then the next
    blocked step is tried likewise.
    """
    p = run.options.parameters.feasibility
    chosen: dict[int, Approach] = {}
    while blocked is not None and blocked.step not in chosen:
        best = None
        k = blocked.step - first
        for approaches in (*_trials(chain, k, first), *_set_aside(run, chain[k], blocked)):
            trial = {**chosen, **approaches}
            clock = time.perf_counter()
            candidate = bind_plan(run.binder, run.world, steps, run.monitor.expected, first,
                                  trial)
            timing["binding"] += time.perf_counter() - clock
            prediction = _prediction(run, candidate, timing, trial, following)
            step = prediction.steps[blocked.step - first]
            now = prediction.infeasible
            reach = now.step if now is not None else first + len(steps)
            followed = all(g.followed(p) for g in prediction.steps
                           if np.isfinite(g.clearance))
            if not step.blocked and followed and reach > blocked.step and \
                    (best is None or (reach, step.clearance) > best[0]):
                best = ((reach, step.clearance), trial, candidate, now)
                if now is None and step.clearance >= p.room * step.margin:
                    break       # the nearest the taught one that gets through with room
        if best is None:
            break
        _, chosen, chain, blocked = best
    return chain, blocked


def _trials(chain: list, k: int, first: int):
    """The approaches to try for step ``k`` of ``chain`` (plan index ``first + k``), in
    order, each with the other steps that turn with it (by plan index): each of its
    behaviour's approaches; turned, a place takes the grasp of the object it carries
    along (:attr:`Behaviour.turns_its_grasp`), and a grasp is tried alone (the carry
    turns the wrist back to the place's taught side), then with the places of its object
    turned with it, when those are in the chain."""
    step = chain[k]
    grasp, places = _grasp_of(chain, k), _places_of(chain, k)
    for approach in step.behaviour.approaches():
        own = {first + k: approach}
        if not approach.turn:
            yield own
        elif grasp is not None:
            yield {first + grasp: Approach(turn=approach.turn), **own}
        else:
            yield own
            if places:
                yield {**own, **{first + j: Approach(turn=approach.turn) for j in places}}


def _set_aside(run, step, blocked):
    """The approaches to try for a ``step`` that sets its object down at a named place
    (not on an object), ``blocked`` at its goal (within ``goal_region``) by passing an
    obstacle under its margin: the taught movement with its goal moved ``place_shift``
    of the place's radius away from the obstacle, then 45 and 90 degrees either side of
    that (by plan index)."""
    p = run.options.parameters.feasibility
    if not step.behaviour.goal_alone or blocked.clearance >= blocked.margin or \
            blocked.goal_distance is None or blocked.goal_distance > p.goal_region:
        return
    place = run.world.layout.locations.get(
        run.binder.argument(step, step.movement.goal["position"].variable))
    if place is None:
        return
    away = step.goal.position[:2] - run.perception.pose(blocked.obstacle).position[:2]
    heading = float(np.arctan2(away[1], away[0]))
    length = p.place_shift * place.radius
    for side in (0.0, 45.0, -45.0, 90.0, -90.0):
        angle = heading + np.radians(side)
        shift = (round(length * float(np.cos(angle)), 4), round(length * float(np.sin(angle)), 4))
        yield {step.index: Approach(shift=shift)}


def _grasp_of(chain: list, k: int) -> int | None:
    """The step of ``chain`` that took the object a place ``k`` turning with its grasp
    carries (None: it is not one, or the grasp is before the chain)."""
    step = chain[k]
    if not (step.behaviour.turns_its_grasp and step.carried):
        return None
    return next((j for j in range(k - 1, -1, -1) if chain[j].target == step.carried), None)


def _places_of(chain: list, k: int) -> list[int]:
    """The steps of ``chain`` after a grasp ``k`` that set its object down and turn with
    their grasp, up to its next grasp."""
    target = chain[k].target
    if target is None:
        return []
    places = []
    for j in range(k + 1, len(chain)):
        if chain[j].target == target:
            break       # grasped again: the later places are that grasp's
        if chain[j].carried == target and chain[j].behaviour.turns_its_grasp:
            places.append(j)
    return places


def _predicted_block(run, chain: list, timing: dict, following=None):
    """The first step of ``chain`` predicted to be infeasible (logged), or None."""
    if run.feasibility is None:
        return None
    return _prediction(run, chain, timing, following=following).infeasible


def _prediction(run, chain: list, timing: dict,
                approaches: dict[int, Approach] | None = None, following=None):
    """The chain's predicted geometry, logged (with the steps' other approaches), looked
    ahead to the ``following`` step (its plan index and step, or None: the plan ends)."""
    clock = time.perf_counter()
    prediction = run.feasibility.predict(chain)
    if following is not None and prediction.infeasible is None:
        look_ahead(run, chain, prediction, *following)
    timing["feasibility"] += time.perf_counter() - clock
    run.log.write("feasibility", margin=prediction.margin,
                  steps=[g.to_json() for g in prediction.steps],
                  **({"approaches": {str(k): a.to_json() for k, a in approaches.items()}}
                     if approaches else {}))
    return prediction
