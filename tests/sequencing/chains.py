"""Primitives, hand-made chains and jump measures shared by the sequencing tests."""

from __future__ import annotations

import numpy as np

from oacplan.dmp import DMP
from oacplan.reproduce._minimum_jerk import minimum_jerk

TAU = 1.0
DT = 0.002
#: The unit square of Pastor Fig. 5, visited from the origin.
CORNERS = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]])


def primitive(formulation: str = "pastor", goal=(1.0, 1.0)) -> DMP:
    """One minimum-jerk primitive, (0, 0) to ``goal`` in TAU seconds."""
    t = np.arange(0.0, TAU + 1e-9, DT)
    y, yd, ydd = minimum_jerk(np.zeros(2), np.asarray(goal, float), TAU, t)
    return DMP.learn(t, y, n_basis=50, formulation=formulation, yd=yd, ydd=ydd)


def jump(a: np.ndarray, s: int) -> float:
    """Discontinuity of the sampled signal ``a`` (T, D) at sample ``s``: ``a[s]`` minus
    the quadratic extrapolation of ``a[s-3 : s]``.  For a smooth signal this is
    ``dt^3 |a'''|`` (third difference); a jump of size J at ``s`` adds J."""
    return float(np.abs(a[s] - (3 * a[s - 1] - 3 * a[s - 2] + a[s - 3])).max())


def smooth_floor(a: np.ndarray, s: int, width: int = 25) -> float:
    """The largest :func:`jump` over samples near ``s`` whose stencil does not touch
    ``s`` (the residual of the extrapolation where the signal is smooth)."""
    near = [i for i in range(s - width, s + width + 4) if not i - 3 <= s <= i]
    return max(jump(a, i) for i in near)


def hand_made_chain(dmp: DMP, goals, switch: float, velocity: bool):
    """The chain without acceleration hand-over, built from the core alone: each
    successor starts at the predecessor's position with its velocity (Pastor's
    x and v hand-over) or at rest (``velocity=False``, a restart).  Returns positions,
    velocities, accelerations and the switch samples."""
    n = round(switch / DT)
    start, start_velocity = np.zeros(2), np.zeros(2)
    ys, yds, ydds, switches = [], [], [], []
    for k, goal in enumerate(goals):
        last = k + 1 == len(goals)
        piece = dmp.rollout(DT, start=start, goal=goal, start_velocity=start_velocity,
                            duration=(1.5 * TAU if last else n * DT))
        end = None if last else n
        ys.append(piece.y[:end])
        yds.append(piece.yd[:end])
        ydds.append(piece.ydd[:end])
        if not last:
            switches.append(sum(len(y) for y in ys))
            start = piece.y[n]
            start_velocity = piece.yd[n] if velocity else np.zeros(2)
    return np.concatenate(ys), np.concatenate(yds), np.concatenate(ydds), switches


def cartesian_primitive():
    """A Cartesian minimum-jerk primitive: a 0.3 m line, a 90 degree turn about z and a
    gripper closing from 0.08 to 0.02 m, in TAU seconds."""
    from oacplan.dmp import CartesianDMP
    from oacplan.dmp import _quaternion as quat

    t = np.arange(0.0, TAU + 1e-9, DT)
    position = minimum_jerk(np.array([0.4, 0.0, 0.3]), np.array([0.7, 0.0, 0.3]), TAU, t)[0]
    angle = minimum_jerk(np.zeros(1), np.array([np.pi / 2]), TAU, t)[0]
    base = np.array([0.0, 1.0, 0.0, 0.0])                    # gripper pointing down
    quaternion = quat.multiply(quat.exp_rotation(angle * np.array([0.0, 0.0, 1.0])), base)
    gripper = minimum_jerk(np.array([0.08]), np.array([0.02]), TAU, t)[0]
    return CartesianDMP.learn(t, position, quaternion, gripper, n_basis=50)


def rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation vectors (..., 3) taking unit quaternions ``a`` to ``b`` (b = exp(r/2) a)."""
    from oacplan.dmp import _quaternion as quat

    return quat.log_rotation(quat.multiply(b, quat.conjugate(a)))
