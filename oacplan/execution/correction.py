"""A movement brought back onto the point where it acts, before it acts there.

The obstacle coupling (Pastor eq. 10) steers a grasp's approach around a neighbour and,
beside it, off its grasp point: at the instant the taught fingers start to close the
movement can have the hand centimetres from where it was bound.  A behaviour that must
act at a point says so (:meth:`~oacplan.execution.behaviours.Behaviour.acting_point`);
the movement's phase is then held (as phase stopping holds it for a lagging arm, Pastor
eq. 2) while the hand goes from where the movement has it to the point, uncoupled, by
the way its behaviour gives (a grasp's: back onto its approach line, then in along it,
as the teacher slid in), on minimum-jerk segments, the first starting with the
movement's velocity, each ending at rest.  The movement resumes from the point at rest,
where the taught movement is at rest too (the teacher's reach ends before its fingers
close), so from then on it is the taught one: the fingers close on the point and the
lift follows.  Each step is checked once, when it first comes to where it acts
(:class:`Corrector`).  The way follows the point while the hand is on it: an object
that a steered finger pushes moves its grasp point, and the hand goes to where the point
is now (its shift since the way began, taken in on the way's own minimum-jerk profile).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from oacplan.dmp import SequenceState
from oacplan.execution.parameters import ChainParameters
from oacplan.world.scripted import min_jerk


@dataclass(frozen=True)
class Correction:
    """The hand's way from ``start`` (moving at ``velocity``) through ``via`` to ``point``
    at rest: one segment per via point and one to the point, of ``durations`` seconds,
    from ``began`` (s of the clock that queries it)."""

    start: np.ndarray
    velocity: np.ndarray
    via: tuple[np.ndarray, ...]
    point: np.ndarray
    durations: tuple[float, ...]
    began: float

    @classmethod
    def toward(cls, state: SequenceState, via, point, now: float,
               parameters: ChainParameters) -> Correction:
        """From where the movement in ``state`` has the hand, at the taught grasps'
        final pace (:attr:`ChainParameters.correction_speed`)."""
        cs = state.cartesian
        points = [cs.position, *via, point]
        durations = tuple(max(parameters.correction_time,
                              float(np.linalg.norm(b - a)) / parameters.correction_speed)
                          for a, b in zip(points[:-1], points[1:], strict=True))
        return cls(cs.position.copy(), cs.velocity.copy(), tuple(via),
                   np.asarray(point, dtype=float), durations, now)

    @property
    def duration(self) -> float:
        """How long (s) the whole way takes."""
        return sum(self.durations)

    @property
    def distance(self) -> float:
        """How far (m) the movement had the hand from the point."""
        return float(np.linalg.norm(self.point - self.start))

    def at(self, now: float) -> tuple[np.ndarray, np.ndarray]:
        """The hand's position and velocity at ``now``: minimum-jerk segments, the first
        a quintic that starts with the movement's velocity (zero acceleration at both
        ends), at rest at each via point and at the point."""
        t = now - self.began
        points = (self.start, *self.via, self.point)
        for k, T in enumerate(self.durations):
            if t <= T or k + 1 == len(self.durations):
                break
            t -= T
        u = min(max(t / T, 0.0), 1.0)
        s, ds = min_jerk(u)
        a, step = points[k], points[k + 1] - points[k]
        position, velocity = a + step * s, step * ds / T
        if k == 0:      # h(u): 0 and at rest at both ends, unit slope at the start
            h, dh = u - 6 * u**3 + 8 * u**4 - 3 * u**5, 1 - 18 * u**2 + 32 * u**3 - 15 * u**4
            position, velocity = position + self.velocity * T * h, velocity + self.velocity * dh
        return position, velocity

    def following(self, now: float, point) -> tuple[np.ndarray, np.ndarray]:
        """The hand's position and velocity at ``now`` on the way to ``point``, where the
        point is now: the way shifted by how far it moved, in proportion to the way's
        minimum-jerk progress (none at its start, all at its end)."""
        position, velocity = self.at(now)
        moved = np.asarray(point, dtype=float) - self.point
        if not moved.any():
            return position, velocity
        s, ds = min_jerk((now - self.began) / self.duration)
        return position + moved * s, velocity + moved * ds / self.duration

    def done(self, now: float) -> bool:
        """Whether the hand's way has ended at ``now``."""
        return now - self.began >= self.duration - 1e-9

    def resume(self, state: SequenceState, point) -> SequenceState:
        """``state`` with its movement at ``point`` (where the point is now), at rest, to
        go on from there."""
        cs = state.cartesian
        lin = cs.linear
        y, yd, ydd = lin.y.copy(), lin.yd.copy(), lin.ydd.copy()
        y[:3], yd[:3], ydd[:3] = point, 0.0, 0.0
        linear = replace(lin, y=y, yd=yd, ydd=ydd, history=())
        return replace(state, state=replace(cs, linear=linear))


class Corrector:
    """The corrections of one chain's steps, as it runs (or is rolled out): each step is
    checked once, when its movement first comes to where it acts."""

    def __init__(self, parameters: ChainParameters):
        self.parameters = parameters
        self.active: Correction | None = None
        self.acted: int | None = None       # the last step that came to where it acts

    def held(self, state: SequenceState, bound, goal, now: float
             ) -> tuple[SequenceState, tuple[np.ndarray, np.ndarray] | None]:
        """The state to go on from, and the hand's position and velocity at ``now``
        while the movement is held for a correction (None: it is not); ``bound`` is the
        active step, ``goal()`` its goal now."""
        if self.active is None and self.acted == state.index:
            return state, None
        point = bound.behaviour.acting_point(bound, state.cartesian, goal)
        if self.active is None:
            if point is None:
                return state, None
            self.acted = state.index
            if np.linalg.norm(point - state.cartesian.position) <= \
                    bound.behaviour.arrival_tolerance:
                return state, None
            via = bound.behaviour.way_back(state.cartesian, point)
            self.active = Correction.toward(state, via, point, now, self.parameters)
        elif point is None:
            point = self.active.point
        if self.active.done(now):
            state, self.active = self.active.resume(state, point), None
            return state, None
        return state, self.active.following(now, point)
