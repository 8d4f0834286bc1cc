"""Scripted teacher motions: minimum-jerk segments through via poses.

Used by the tests and the benchmark to move the arm before the DMPs exist, and by the
demonstration recorder as the "human-like teacher".  A minimum-jerk segment of duration
``T`` from ``a`` to ``b`` (Flash and Hogan 1985; the movements Ude section 4.1 learns):

.. math:: s(t) = 10 u^3 - 15 u^4 + 6 u^5, \\quad u = t / T, \\qquad
          y(t) = a + (b - a)\\, s(t), \\quad \\dot y = (b - a)\\, \\dot s

Orientations move along the great circle (slerp) with the same profile ``s``, so the
angular velocity is ``omega = s_dot * theta * axis``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from oacplan.world.frames import conjugate, from_axis_angle, multiply, slerp, z_axis
from oacplan.world.grasp import (
    approach_direction,
    from_above,
    grasp_point,
    orientation_from_approach,
)
from oacplan.world.gripper import MAX_OPENING
from oacplan.world.perception import Perception


def min_jerk(u: float) -> tuple[float, float]:
    """Profile ``s(u)`` and ``ds/du`` for ``u`` in [0, 1] (clipped outside)."""
    u = min(max(u, 0.0), 1.0)
    return (10 * u**3 - 15 * u**4 + 6 * u**5, 30 * u**2 - 60 * u**3 + 30 * u**4)


@dataclass(frozen=True)
class Waypoint:
    """A via pose reached at the end of a segment of ``duration`` seconds."""

    position: np.ndarray
    orientation: np.ndarray    # (w, x, y, z)
    opening: float
    duration: float


@dataclass(frozen=True)
class Sample:
    """Desired TCP pose, velocities and finger opening at one instant."""

    position: np.ndarray
    orientation: np.ndarray
    opening: float
    velocity: np.ndarray
    angular_velocity: np.ndarray


class Script:
    """Minimum-jerk segments from a start pose through ``waypoints``; query by time.

    The finger opening changes with the same profile as the pose within each segment.
    """

    def __init__(self, position, orientation, opening: float, waypoints: list[Waypoint]):
        self.start = Waypoint(np.asarray(position, float), np.asarray(orientation, float),
                              float(opening), 0.0)
        self.waypoints = list(waypoints)
        self.ends = np.cumsum([w.duration for w in self.waypoints])
        self.duration = float(self.ends[-1]) if len(self.ends) else 0.0

    def __call__(self, t: float) -> Sample:
        i = int(np.searchsorted(self.ends, t, side="right"))
        if i >= len(self.waypoints):
            last = self.waypoints[-1] if self.waypoints else self.start
            return Sample(last.position, last.orientation, last.opening, np.zeros(3), np.zeros(3))
        a = self.start if i == 0 else self.waypoints[i - 1]
        b = self.waypoints[i]
        t0 = self.ends[i] - b.duration
        s, ds = min_jerk((t - t0) / b.duration)
        ds /= b.duration
        position = a.position + (b.position - a.position) * s
        velocity = (b.position - a.position) * ds
        rel = multiply(b.orientation, conjugate(a.orientation))
        if rel[0] < 0.0:
            rel = -rel
        sine = np.linalg.norm(rel[1:])
        angle = 2.0 * np.arctan2(sine, rel[0])
        axis = rel[1:] / sine if sine > 1e-12 else np.zeros(3)
        return Sample(position, slerp(a.orientation, b.orientation, s),
                      a.opening + (b.opening - a.opening) * s, velocity, axis * angle * ds)


def run(world, script: Script, seconds: float | None = None, on_tick=None) -> None:
    """Drive ``world``'s controller along ``script`` for ``seconds`` (its duration by default).

    ``on_tick(world, sample)`` is called after each physics step.
    """
    end = world.time + (script.duration if seconds is None else seconds)
    start = world.time
    while world.time < end - 1e-9:
        s = script(world.time - start)
        world.controller.tick(s.position, s.orientation, s.opening, s.velocity,
                              s.angular_velocity)
        world.step()
        if on_tick is not None:
            on_tick(world, script(world.time - start))


def grasp_waypoints(grasp, orientation, approach, opening: float, standoff: float = 0.12,
                    clearance: float = 0.08, lift: float = 0.15) -> list[Waypoint]:
    """Pre-grasp above and behind the grasp point, slide in along ``approach``, close, lift.

    ``opening`` is the open width before closing; the fingers then close to 0 and squeeze
    with their force limit.
    """
    g = np.asarray(grasp, dtype=float)
    d = np.asarray(approach, dtype=float) / np.linalg.norm(approach)
    behind = g - standoff * d
    return [Waypoint(behind + [0.0, 0.0, clearance], orientation, opening, 2.0),
            Waypoint(behind, orientation, opening, 0.8),
            Waypoint(g, orientation, opening, 1.0),
            Waypoint(g, orientation, 0.0, 0.5),
            Waypoint(g + [0.0, 0.0, lift], orientation, 0.0, 1.0)]


def pour_waypoints(orientation, cup, side: float = 1.0, short: float = 0.12,
                   height: float = 0.20, tilt: float = np.radians(110.0),
                   durations=(1.5, 1.5, 1.5)) -> list[Waypoint]:
    """Carry a held bottle next to ``cup``, tilt it to pour, hold.

    The bottle is held by a side grasp with the hand's z axis horizontal; the tilt is a
    roll about that axis (the wrist's last joint, the widest range), so the pour
    direction is ``u = side * e_z x z_hand``.  The grasp point stops ``short`` metres
    before the cup's axis along ``u`` at ``height`` above the table: the stream leaves
    the mouth with the bottle's swing and lands about that far ahead (measured: 0.12 m
    for the shipped bottle held at mid-height and a 110 degree tilt over 1.5 s: all 30
    particles in the cup; 0.135 m: 27; 0.18 m: none).
    """
    z_hand = z_axis(orientation)
    u = side * np.cross([0.0, 0.0, 1.0], z_hand)
    u /= np.linalg.norm(u)
    over = np.array([cup[0], cup[1], height]) - short * u
    tilted = multiply(from_axis_angle(np.cross([0.0, 0.0, 1.0], u), tilt), orientation)
    carry, turn, hold = durations
    return [Waypoint(over, orientation, 0.0, carry),
            Waypoint(over, tilted, 0.0, turn),
            Waypoint(over, tilted, 0.0, hold)]


def grasp(world, name: str, approach, lift: float = 0.15, opening: float = MAX_OPENING):
    """Scripted grasp and lift of object ``name`` along ``approach``; returns the orientation.

    The hand orientation is Pastor IV-B's: the approach path is propagated first and the
    direction of its final velocities gives the orientation
    (:func:`oacplan.world.grasp.approach_direction`).  The object's pose is perceived.
    """
    g = grasp_point(world.bodies[name], Perception(world).pose(name).position,
                    from_above=from_above(approach))
    p0, q0 = world.arm.tcp_pose()
    path = Script(p0, q0, opening, grasp_waypoints(g, q0, approach, opening)[:3])
    velocities = [path(t).velocity for t in np.arange(0.0, path.duration, world.dt)]
    orientation = orientation_from_approach(approach_direction(velocities))
    run(world, Script(p0, q0, opening, grasp_waypoints(g, orientation, approach, opening,
                                                       lift=lift)))
    return orientation
