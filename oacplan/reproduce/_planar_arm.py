r"""A planar two-link arm: forward kinematics, analytic inverse kinematics, and the joint
velocities and accelerations of a Cartesian motion.

With joint angles :math:`(\theta_1, \theta_2)` (shoulder from the x axis, elbow relative
to the upper arm) and limb lengths :math:`l_1, l_2`,

.. math::

    \mathbf{p} = \begin{pmatrix} l_1 c_1 + l_2 c_{12} \\ l_1 s_1 + l_2 s_{12} \end{pmatrix},
    \qquad
    \dot{\mathbf{p}} = J \dot{\theta}, \qquad
    \ddot{\mathbf{p}} = J \ddot{\theta} + \dot{J} \dot{\theta}.

The inverse kinematics has two branches (elbow sign); one branch is used for every
sample so the joint trajectories are continuous and smooth in the target.
"""

from __future__ import annotations

import numpy as np


class PlanarArm:
    """Two revolute joints in a plane, the shoulder at the origin.

    Parameters
    ----------
    lengths : (float, float)
        Upper-arm and forearm lengths in metres.
    elbow : {+1, -1}
        Sign of the elbow angle used by :meth:`inverse`.
    """

    def __init__(self, lengths: tuple[float, float], elbow: int = 1):
        self.l1, self.l2 = (float(v) for v in lengths)
        self.elbow = 1 if elbow >= 0 else -1

    def forward(self, theta: np.ndarray) -> np.ndarray:
        """End-point positions (T, 2) of joint angles (T, 2)."""
        theta = np.atleast_2d(theta)
        a1, a12 = theta[:, 0], theta[:, 0] + theta[:, 1]
        return np.stack([self.l1 * np.cos(a1) + self.l2 * np.cos(a12),
                         self.l1 * np.sin(a1) + self.l2 * np.sin(a12)], axis=1)

    def jacobian(self, theta: np.ndarray) -> np.ndarray:
        """Jacobians (T, 2, 2) of :meth:`forward`."""
        theta = np.atleast_2d(theta)
        a1, a12 = theta[:, 0], theta[:, 0] + theta[:, 1]
        j = np.empty((len(theta), 2, 2))
        j[:, 0, 1] = -self.l2 * np.sin(a12)
        j[:, 1, 1] = self.l2 * np.cos(a12)
        j[:, 0, 0] = -self.l1 * np.sin(a1) + j[:, 0, 1]
        j[:, 1, 0] = self.l1 * np.cos(a1) + j[:, 1, 1]
        return j

    def velocity(self, theta: np.ndarray, theta_d: np.ndarray) -> np.ndarray:
        """End-point velocities (T, 2)."""
        return np.einsum("tij,tj->ti", self.jacobian(theta), np.atleast_2d(theta_d))

    def inverse(self, p: np.ndarray) -> np.ndarray:
        """Joint angles (T, 2) reaching positions (T, 2) on the arm's elbow branch."""
        p = np.atleast_2d(p)
        r2 = (p ** 2).sum(axis=1)
        c2 = (r2 - self.l1 ** 2 - self.l2 ** 2) / (2.0 * self.l1 * self.l2)
        if np.any(np.abs(c2) > 1.0):
            raise ValueError("p: a position is outside the arm's reach")
        t2 = self.elbow * np.arccos(c2)
        t1 = np.arctan2(p[:, 1], p[:, 0]) - np.arctan2(self.l2 * np.sin(t2),
                                                       self.l1 + self.l2 * np.cos(t2))
        return np.stack([t1, t2], axis=1)

    def joint_motion(self, p: np.ndarray, pd: np.ndarray, pdd: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        r"""Joint positions, velocities and accelerations (T, 2) of a Cartesian motion,
        analytically: :math:`\dot\theta = J^{-1}\dot{\mathbf{p}}`,
        :math:`\ddot\theta = J^{-1}(\ddot{\mathbf{p}} - \dot{J}\dot\theta)`."""
        theta = self.inverse(p)
        jac = self.jacobian(theta)
        theta_d = np.linalg.solve(jac, pd[:, :, np.newaxis])[:, :, 0]
        a1, a12 = theta[:, 0], theta[:, 0] + theta[:, 1]
        w1, w12 = theta_d[:, 0], theta_d[:, 0] + theta_d[:, 1]
        # J-dot theta-dot: the centripetal terms of the two links.
        jd_td = -np.stack([self.l1 * np.cos(a1) * w1 ** 2 + self.l2 * np.cos(a12) * w12 ** 2,
                           self.l1 * np.sin(a1) * w1 ** 2 + self.l2 * np.sin(a12) * w12 ** 2],
                          axis=1)
        theta_dd = np.linalg.solve(jac, (pdd - jd_td)[:, :, np.newaxis])[:, :, 0]
        return theta, theta_d, theta_dd
