r"""Example throws for Ude et al.'s ball-throwing experiment (section 4.2).

A humanoid-sized arm throws underhand: a yaw joint turns the body towards the basket and
a shoulder and an elbow joint swing the arm in the vertical plane through the basket
(:class:`PlanarArm` in that plane, shoulder at :data:`SHOULDER_HEIGHT`).  For a basket at
horizontal position :math:`(x, y)` the release happens at a fixed arm configuration,
facing the basket, with the hand moving at :data:`RELEASE_ANGLE` above the horizontal and
the speed that eq. 20 requires; the yaw joint is at rest at release, so the ball flies in
the vertical plane through the basket.

Each joint follows the degree-7 polynomial in time that starts at rest, passes the
release position and velocity at :math:`t_r = \rho T` and stops at rest at :math:`T`
after a follow-through: smooth in time and in the basket position, as generalization
needs (Ude, section 3.1).
"""

from __future__ import annotations

import numpy as np

from ._ballistic import landing_point, release_speed
from ._planar_arm import PlanarArm

#: Upper arm and forearm with hand (m), about a human's.
LIMBS = (0.30, 0.46)
SHOULDER_HEIGHT = 1.40
#: Baskets lie on the floor.
BASKET_HEIGHT = 0.0
RELEASE_ANGLE = np.radians(45.0)
#: Start (arm swung back) and release (arm in front, below the shoulder): shoulder
#: and elbow angles in the throwing plane.
START_ARM = np.radians([-150.0, 10.0])
RELEASE_ARM = np.radians([-60.0, 30.0])
#: Release at this fraction of the movement's duration.
RELEASE_FRACTION = 0.5


def duration(distance: float) -> float:
    """Movement duration (s): a longer swing for a farther basket."""
    return 1.0 + 0.04 * distance


class Thrower:
    """Kinematics of the throwing arm: joints (yaw, shoulder, elbow)."""

    def __init__(self):
        self.arm = PlanarArm(LIMBS, elbow=1)

    def hand(self, joints: np.ndarray, joints_d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Hand position and velocity (3,) in the world (z up) for one joint state (3,)."""
        yaw, yaw_d = joints[0], joints_d[0]
        planar = self.arm.forward(joints[1:])[0]
        planar_d = self.arm.velocity(joints[1:], joints_d[1:])[0]
        rho, rho_d = planar[0], planar_d[0]
        c, s = np.cos(yaw), np.sin(yaw)
        position = np.array([rho * c, rho * s, SHOULDER_HEIGHT + planar[1]])
        velocity = np.array([rho_d * c - rho * s * yaw_d, rho_d * s + rho * c * yaw_d,
                             planar_d[1]])
        return position, velocity

    def landing(self, joints: np.ndarray, joints_d: np.ndarray) -> np.ndarray:
        """Where a ball released in this joint state lands on the floor (2,)."""
        return landing_point(*self.hand(joints, joints_d), BASKET_HEIGHT)

    def release_state(self, basket: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint position and velocity (3,) at release that land the ball in ``basket``."""
        yaw = np.arctan2(basket[1], basket[0])
        hand = self.arm.forward(RELEASE_ARM)[0]
        forward = np.hypot(*basket) - hand[0]
        speed = release_speed(forward, SHOULDER_HEIGHT + hand[1] - BASKET_HEIGHT,
                              RELEASE_ANGLE)
        velocity = speed * np.array([np.cos(RELEASE_ANGLE), np.sin(RELEASE_ANGLE)])
        arm_d = np.linalg.solve(self.arm.jacobian(RELEASE_ARM)[0], velocity)
        return np.r_[yaw, RELEASE_ARM], np.r_[0.0, arm_d]

    def example(self, basket: np.ndarray, dt: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float]:
        """The throw into ``basket``: times (T,), joint positions, velocities and
        accelerations (T, 3), and the release time."""
        basket = np.asarray(basket, dtype=float)
        total = duration(float(np.hypot(*basket)))
        release = RELEASE_FRACTION * total
        q_r, qd_r = self.release_state(basket)
        q_s = np.r_[0.0, START_ARM]
        # Follow-through: the arm goes on for half the remaining time at release speed.
        q_f = q_r + qd_r * (total - release) / 2.0
        coefficients = _septic(q_s, q_r, qd_r * total, q_f, RELEASE_FRACTION)
        t = np.arange(int(round(total / dt)) + 1) * dt
        t[-1] = total
        u = t / total
        powers = u[:, np.newaxis] ** np.arange(8)
        y = powers @ coefficients
        d1 = np.arange(1, 8)
        yd = (powers[:, :7] * d1) @ coefficients[1:] / total
        ydd = (powers[:, :6] * d1[1:] * d1[:-1]) @ coefficients[2:] / total ** 2
        return t, y, yd, ydd, release


def _septic(q_s: np.ndarray, q_r: np.ndarray, qd_r: np.ndarray, q_f: np.ndarray,
            u_r: float) -> np.ndarray:
    """Coefficients (8, D) in normalized time u = t / T of the degree-7 polynomials at
    rest at u = 0 (position q_s) and u = 1 (position q_f), passing position q_r with
    velocity qd_r (per unit of u, i.e. T times the velocity per second) at u_r."""
    k = np.arange(8)
    rows = [np.where(k == 0, 1.0, 0.0), np.where(k == 1, 1.0, 0.0), np.where(k == 2, 2.0, 0.0),
            u_r ** k, k * u_r ** np.maximum(k - 1, 0),
            np.ones(8), k.astype(float), k * np.maximum(k - 1, 0).astype(float)]
    rhs = np.stack([q_s, 0 * q_s, 0 * q_s, q_r, qd_r, q_f, 0 * q_s, 0 * q_s])
    return np.linalg.solve(np.array(rows), rhs)
