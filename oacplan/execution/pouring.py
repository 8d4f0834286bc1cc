"""A partial pour, closed on the water delivered: the DMP's phase waits at full tilt.

The taught pour (:data:`oacplan.world.teacher.POUR_TILT`) tilts the bottle just past
level, holds it there briefly and tilts it back.  The water never lies above the lip
below level and all of it does past level, so how much runs out is set by *how long*
the bottle stays past level, not by how far it tilts (``docs/tuning.md``).

So the pour is closed on the water it has given, as a person pours while watching the
stream: at the phase where the demonstration starts tilting back, the DMP's phase is
held -- Pastor's phase stopping (eq. 2 with ``ẋ = -α_x x / (τ (1 + α_px e²))``) with
the shortfall of water as the error, at its limit ``ẋ = 0`` -- until the particles in
the cup or falling (:meth:`PourFeedback.delivered`) reach the share plus a margin; then
the movement goes on and tilts back, quickly at first.  When the stream stalls the hand
tilts the pourer further; a pour that has not delivered after ``max_hold`` seconds (an
empty bottle) lets the movement go on, and its effect check fails
(:class:`~oacplan.execution.parameters.PourParameters`).  Where the hand holds the
pourer at the tilt is set by the goal (:func:`oacplan.execution.arrival.goal_offset_at`).

The movement is the hand's, taught with the pourer upright in it; a pourer that sits
turned or shifted in the hand pours early, late or beside the cup.  So the hand's
command is turned and shifted by the pourer's measured pose in the hand
(:mod:`oacplan.execution.held`, :meth:`PourFeedback.command`): the pourer, not the hand,
follows the taught pour.
"""

from __future__ import annotations

import math

import numpy as np

from oacplan.execution.held import HeldPose
from oacplan.execution.parameters import PourParameters
from oacplan.world.frames import error_vector, from_axis_angle, multiply, to_matrix, z_axis


def full_tilt_time(t: np.ndarray, quaternions: np.ndarray,
                   full_tilt: float = PourParameters.full_tilt) -> float:
    """Time (s) of the last sample within ``full_tilt`` (rad) of the demonstration's
    largest turn from its first sample, past level: where it starts tilting the pourer
    back.  The hold is there, at the taught full tilt, not where the tilt back crosses
    level again, where a low pourer stalls (``docs/tuning.md``)."""
    q = np.asarray(quaternions, dtype=float)
    cosine = np.abs(q @ q[0]) / (np.linalg.norm(q, axis=1) * np.linalg.norm(q[0]))
    turn = 2.0 * np.arccos(np.clip(cosine, 0.0, 1.0))
    if turn.max() <= np.pi / 2.0:
        raise ValueError("quaternions: the pour never tilts past level")
    return float(np.asarray(t)[np.flatnonzero(turn >= turn.max() - full_tilt)[-1]])


class PourFeedback:
    """Holds a pour at full tilt until ``share`` of the world's water has left the pourer.

    Parameters
    ----------
    world : oacplan.world.World
    pourer : str
        The held pourer's name.
    demo
        The pour's demonstration (``t``, ``orientation``): where the hold is.
    alpha_x : float
        The DMP's canonical-system constant: the hold's phase is
        ``exp(-alpha_x t_back / T)`` for the demonstration's tilt-back time ``t_back``
        and duration ``T`` (Pastor eq. 2; the same at every tau).
    share : float
        The task's fill share (of all particles) a cup needs.
    parameters : PourParameters
    """

    def __init__(self, world, pourer: str, receptacle: str, demo, alpha_x: float,
                 share: float, parameters: PourParameters = PourParameters()):
        self.world, self.pourer, self.receptacle = world, pourer, receptacle
        self.parameters = p = parameters
        self.in_hand = HeldPose(world, pourer, demo.orientation[0])
        self.shift = np.zeros(3)        # m the last command moved the hand
        t_back = full_tilt_time(demo.t, demo.orientation, p.full_tilt)
        self.hold_phase = math.exp(-alpha_x * t_back / float(demo.t[-1]))
        self.before = self._inside(pourer)
        needed = math.ceil(share * len(world.particles) - 1e-9)
        self.target = min(self.before, needed + p.margin)
        self.held = 0.0
        self.released = False
        self.poured_at_release: int | None = None
        self.tilt_at_release: float | None = None
        # the sense of the taught tilt about the hand's z axis (binding: the pourer is
        # held with that axis horizontal and tilted about it)
        hold = int(np.searchsorted(demo.t, t_back))
        turn = error_vector(demo.orientation[hold], demo.orientation[0])
        self.sense = float(np.sign(turn @ z_axis(demo.orientation[0]))) or 1.0
        self.extra = self.extra_at_release = 0.0    # rad of tilt beyond the movement's
        self.tilting_back = False                   # from the release to its quick tilt back
        self.last_poured, self.stalled = 0, 0.0

    def _inside(self, name: str) -> int:
        return self.world.count_inside(name, resting=False)

    def _tilt(self) -> float:
        """Degrees between the pourer's axis and the vertical."""
        axis = z_axis(self.world.pose(self.pourer).orientation)
        return float(np.degrees(np.arccos(np.clip(axis[2], -1.0, 1.0))))

    def poured(self) -> int:
        """Particles that have left the pourer since the pour started."""
        return self.before - self._inside(self.pourer)

    def delivered(self) -> int:
        """Particles in the receptacle or falling (outside every container, above the
        table): counted on arrival, the stream would be stopped too late by the
        particles already on their way; counted on leaving the pourer, the ones that
        land beside the cup would count."""
        world = self.world
        points = world.particle_positions()
        contained = np.zeros(len(points), dtype=bool)
        for name, body in world.bodies.items():
            if body.shape == "container":
                contained |= world.inside(name, points)
        falling = int(np.sum((points[:, 2] > self.parameters.airborne) & ~contained))
        return self._inside(self.receptacle) + falling

    def holds(self, phase: float, dt: float) -> bool:
        """Whether the DMP's phase is held this tick (it has reached the hold's phase and
        the target has not left the pourer yet)."""
        p = self.parameters
        if self.tilting_back:
            self.extra -= p.quick_rate * dt
            self.tilting_back = self.extra > self.extra_at_release - p.quick_back
        if self.released or phase > self.hold_phase:
            if not self.tilting_back:
                self.extra = math.copysign(max(0.0, abs(self.extra) - p.fade_rate * dt),
                                           self.extra)
            return False
        poured, delivered = self.poured(), self.delivered()
        if delivered >= self.target or self.held >= p.max_hold:
            self.released, self.poured_at_release = True, delivered
            self.tilt_at_release, self.extra_at_release = self._tilt(), self.extra
            self.tilting_back = True
            return False
        self.held += dt
        self.stalled = 0.0 if poured > self.last_poured else self.stalled + dt
        self.last_poured = poured
        if self.stalled >= p.stall:
            self.extra = min(p.max_extra, self.extra + p.tilt_rate * dt)
        return True

    def command(self, position, quaternion) -> tuple[np.ndarray, np.ndarray]:
        """The hand's commanded pose: the movement's, moved so that the pourer as held
        follows the taught pour (:class:`~oacplan.execution.held.HeldPose`), then tilted
        by the extra tilt about the hand's z axis.

        The weight of the move is ``w = sin² min(φ, π/2)`` for the taught pourer's tilt
        ``φ`` under the movement's orientation: none upright, where every pour starts and
        ends (so chained steps meet without a jump), all of it from level on, where the
        water runs.  :attr:`shift` keeps how far the hand was moved.
        """
        in_hand = self.in_hand
        rotation = to_matrix(quaternion)
        tilt = math.acos(float(np.clip((rotation @ in_hand.taught_axis)[2], -1.0, 1.0)))
        moved, q = in_hand.hand(position, quaternion, math.sin(min(tilt, math.pi / 2.0)) ** 2)
        self.shift = moved - np.asarray(position, dtype=float)
        if self.extra == 0.0:
            return moved, q
        axis = z_axis(q) * self.sense
        return moved, multiply(from_axis_angle(axis, self.extra), q)

    def summary(self) -> dict:
        """What the pour did, for the run log."""
        return {"pourer": self.pourer, "receptacle": self.receptacle,
                "in_pourer": self.before, "target": self.target,
                "turned_in_hand": round(float(np.degrees(self.in_hand.turn)), 2),
                "delivered_at_release": self.poured_at_release, "poured": self.poured(),
                "in_receptacle": self._inside(self.receptacle), "held": round(self.held, 4),
                "tilt_at_release": None if self.tilt_at_release is None
                else round(self.tilt_at_release, 2),
                "extra_tilt": round(float(np.degrees(self.extra_at_release)), 2)}
