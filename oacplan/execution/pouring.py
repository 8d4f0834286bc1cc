"""A partial pour, closed on the water delivered: the DMP's phase waits at full tilt.

The taught pour (:data:`oacplan.world.teacher.POUR_TILT`) tilts the bottle just past
level, holds it there briefly and tilts it back.  The water -- a layer of particles on
the bottle's bottom, far below its rim -- never lies above the lip line at any tilt
below level, and past level all of it does; so how much runs out is set by *how long*
the bottle stays past level, not by how far it tilts (measured: none at 80-90
degrees, all of it at 93 degrees and more, given time).  Timed open loop, with the
duration from a first-order outflow model, water_serving succeeded at 9 of 20
randomized seeds: the pours varied by about 2 particles and a cup's share had no
margin.

So the pour is closed on the water it has given, as a person pours while watching the
stream: at the phase where the demonstration starts tilting back, the DMP's phase is
held -- Pastor's phase stopping (eq. 2 with ``ẋ = -α_x x / (τ (1 + α_px e²))``) with
the shortfall of water as the error, at its limit ``ẋ = 0`` -- until the particles in
the cup or falling (:meth:`PourFeedback.delivered`) reach the share plus
:data:`MARGIN`; then the movement goes on and tilts back.  When the stream stalls the
hand tilts the pourer further (:data:`STALL`); a pour that has not delivered after
:data:`MAX_HOLD` seconds (an empty bottle) lets the movement go on, and its effect
check fails.  Where the hand holds the pourer at the tilt is set by the goal
(:func:`pour_goal_offset`).

The movement is the hand's, taught with the pourer upright in it; a pourer that sits
turned in the hand (a grasp turned by the obstacle coupling, or closed on a bottle that
was moved while the hand came in: 3-9 degrees, measured) pours that much earlier or
later, and the pour gushes or stalls; one that sits shifted in the hand (1 cm, measured)
pours beside the cup.  So the hand's command is turned and shifted by the pourer's
measured pose in the hand (:mod:`oacplan.execution.held`, :meth:`PourFeedback.command`):
the pourer, not the hand, follows the taught pour.
"""

from __future__ import annotations

import math

import numpy as np

from oacplan.execution.held import HeldPose
from oacplan.world.frames import error_vector, from_axis_angle, multiply, to_matrix

MAX_HOLD = 4.0          # s at full tilt without reaching the target: give up
FULL_TILT = np.radians(0.5)     # rad below the largest taught tilt that still counts as it
# When the stream stalls (nothing has left the pourer for STALL seconds) the hand tilts
# the pourer further, at TILT_RATE up to MAX_EXTRA, as a person does; after the hold the
# extra tilt fades.  Measured: a bottle turned in the hand by a push,
# or poured from a replanned start, stood at 88-89 degrees and gave 0-3 particles in
# the whole hold.
STALL = 0.3             # s
TILT_RATE = np.radians(5.0)     # rad/s
MAX_EXTRA = np.radians(12.0)    # rad
# At the release the hand first tilts the pourer back by QUICK_BACK at QUICK_RATE (the
# Panda's wrist, joint 7, turns at most 2.6 rad/s), on top of the taught tilt back, whose
# start from rest is slow: the water layer slides on and leaves the pourer for 0.2 s
# after the release (measured, water_serving: 3-10 particles after a target of 7).
# Measured on water_serving seeds 0, 1, 9 and 18 with the push: pours of 9-17 particles
# become 8-15, and 9 and 18 no longer run dry.  Then the extra fades at FADE_RATE: gone
# 0.6 s after the release, before the taught movement ends (0.9 s), so the next step
# starts from the movement's own orientation.
QUICK_BACK = np.radians(15.0)   # rad
QUICK_RATE = np.radians(150.0)  # rad/s
FADE_RATE = np.radians(30.0)    # rad/s
# Particles delivered above the share (in the cup or on their way): one may still land
# beside it.
MARGIN = 1
AIRBORNE = 0.02         # m above the table: a particle outside every container is falling


def is_pour(movement) -> bool:
    """Whether ``movement`` (:class:`oacplan.oac.movement.Movement`) pours: its goal is
    bound to a receptacle's pour point."""
    return movement.goal["position"].attribute == "pour_point"


def full_tilt_time(t: np.ndarray, quaternions: np.ndarray) -> float:
    """Time (s) of the last sample within :data:`FULL_TILT` of the demonstration's largest
    turn from its first sample, past level: where it starts tilting the pourer back.

    The hold is there, at the taught full tilt, not where the tilt back crosses level
    again: held at 90 degrees, a bottle with 25 particles or fewer stalled, the extra
    tilt then started it as a gush and most of it landed short of the cup (measured in
    serve_far: 23 poured, 2 in the cup); held at full tilt, serve_far 19/20 and
    water_serving 20/20 (from 19/20 each), with no stall.
    """
    q = np.asarray(quaternions, dtype=float)
    cosine = np.abs(q @ q[0]) / (np.linalg.norm(q, axis=1) * np.linalg.norm(q[0]))
    turn = 2.0 * np.arccos(np.clip(cosine, 0.0, 1.0))
    if turn.max() <= np.pi / 2.0:
        raise ValueError("quaternions: the pour never tilts past level")
    return float(np.asarray(t)[np.flatnonzero(turn >= turn.max() - FULL_TILT)[-1]])


def pour_goal_offset(dmp, hold_time: float, start, pour_point, dt: float = 0.01) -> np.ndarray:
    r"""Offset of the goal from the pour point that puts the hand at the taught hold pose.

    A pour must hold the pourer over the cup at the *tilt* -- three quarters of the way
    through its movement -- not only at its end.  Pastor's transformation system
    (eq. 6: ``τ v̇ = K (g - x) - D v - K (g - x_0) s + K f(s)``) is linear in start and
    goal, and shifting both by the same vector translates the whole path, so at time
    ``t_h`` of a movement from ``x_0`` to ``g``

    .. math:: y(t_h) = Y_h + \Delta x_0 + B(t_h)\,(\Delta g - \Delta x_0),

    with ``Y_h`` the reproduction at ``t_h``, ``Δ`` the shifts from the demonstration's
    start ``X_0`` and goal ``G`` and ``B(t_h)`` the response at ``t_h`` to a unit goal
    shift (below 1: the ``K (g - x_0) s`` term has not faded yet).  A pour chained from
    the previous cup starts 0.2-0.3 m from the taught start, so at the tilt the hand
    was 1-2 cm off its place relative to the cup (measured; the stream then missed).
    Asking ``y(t_h) = P + (Y_h - G)`` -- the taught hold pose relative to the pour
    point ``P`` -- gives the goal

    .. math:: g = G + \Delta x_0 + (P - G - \Delta x_0) / B(t_h)

    returned as ``g - P`` (kept as the step's offset while perception moves ``P``).
    """
    start, pour_point = np.asarray(start, dtype=float), np.asarray(pour_point, dtype=float)
    taught = dmp.rollout(dt=dt)
    k = min(int(round(hold_time / dt)), len(taught.t) - 1)
    taught_goal = dmp.linear.goal[:3]
    unit = dmp.rollout(dt=dt, goal_position=taught_goal + [1.0, 0.0, 0.0])
    response = float(unit.position[k, 0] - taught.position[k, 0])
    shift = start - taught.position[0]
    goal = taught_goal + shift + (pour_point - taught_goal - shift) / response
    return goal - pour_point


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
    """

    def __init__(self, world, pourer: str, receptacle: str, demo, alpha_x: float,
                 share: float):
        self.world, self.pourer, self.receptacle = world, pourer, receptacle
        self.in_hand = HeldPose(world, pourer, demo.orientation[0])
        self.shift = np.zeros(3)        # m the last command moved the hand
        t_back = full_tilt_time(demo.t, demo.orientation)
        self.hold_phase = math.exp(-alpha_x * t_back / float(demo.t[-1]))
        self.before = self._inside(pourer)
        needed = math.ceil(share * len(world.particles) - 1e-9)
        self.target = min(self.before, needed + MARGIN)
        self.held = 0.0
        self.released = False
        self.poured_at_release: int | None = None
        self.tilt_at_release: float | None = None
        # the sense of the taught tilt about the hand's z axis (binding: the pourer is
        # held with that axis horizontal and tilted about it)
        hold = int(np.searchsorted(demo.t, t_back))
        turn = error_vector(demo.orientation[hold], demo.orientation[0])
        self.sense = float(np.sign(turn @ to_matrix(demo.orientation[0])[:, 2])) or 1.0
        self.extra = self.extra_at_release = 0.0    # rad of tilt beyond the movement's
        self.tilting_back = False                   # from the release to QUICK_BACK
        self.last_poured, self.stalled = 0, 0.0

    def _inside(self, name: str) -> int:
        return self.world.count_inside(name, resting=False)

    def _tilt(self) -> float:
        """Degrees between the pourer's axis and the vertical."""
        axis = to_matrix(self.world.pose(self.pourer).orientation)[:, 2]
        return float(np.degrees(np.arccos(np.clip(axis[2], -1.0, 1.0))))

    def poured(self) -> int:
        """Particles that have left the pourer since the pour started."""
        return self.before - self._inside(self.pourer)

    def delivered(self) -> int:
        """Particles in the receptacle or falling (outside every container, above the
        table): counted on arrival, the stream would be stopped too late by the
        particles already on their way; counted on leaving the pourer, the ones that
        land beside the cup would count (measured: a quarter of them at spot_g)."""
        world = self.world
        points = world.particle_positions()
        contained = np.zeros(len(points), dtype=bool)
        for name, body in world.bodies.items():
            if body.shape == "container":
                contained |= world.inside(name, points)
        falling = int(np.sum((points[:, 2] > AIRBORNE) & ~contained))
        return self._inside(self.receptacle) + falling

    def holds(self, phase: float, dt: float) -> bool:
        """Whether the DMP's phase is held this tick (it has reached the hold's phase and
        the target has not left the pourer yet)."""
        if self.tilting_back:
            self.extra -= QUICK_RATE * dt
            self.tilting_back = self.extra > self.extra_at_release - QUICK_BACK
        if self.released or phase > self.hold_phase:
            if not self.tilting_back:
                self.extra = math.copysign(max(0.0, abs(self.extra) - FADE_RATE * dt),
                                           self.extra)
            return False
        poured, delivered = self.poured(), self.delivered()
        if delivered >= self.target or self.held >= MAX_HOLD:
            self.released, self.poured_at_release = True, delivered
            self.tilt_at_release, self.extra_at_release = self._tilt(), self.extra
            self.tilting_back = True
            return False
        self.held += dt
        self.stalled = 0.0 if poured > self.last_poured else self.stalled + dt
        self.last_poured = poured
        if self.stalled >= STALL:
            self.extra = min(MAX_EXTRA, self.extra + TILT_RATE * dt)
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
        axis = to_matrix(q)[:, 2] * self.sense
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
