"""Kernel, metric and support search for locally weighted regression (Ude eq. 16-17).

An example ``k`` influences a query ``q`` with the weight ``K(d(q, q_k) / h)``: the
tricube kernel (eq. 16) of the weighted Euclidean distance (eq. 17) divided by the kernel
width ``h``.  The tricube kernel is zero beyond ``d = h``, so only the examples inside
that ball matter; a k-d tree over the scaled query points finds them in logarithmic time.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def tricube(d: np.ndarray) -> np.ndarray:
    r"""Tricube kernel (Ude eq. 16).

    .. math::

        K(d) = \begin{cases} (1 - |d|^3)^3 & |d| < 1 \\ 0 & \text{otherwise} \end{cases}

    Finite support, :math:`K(0) = 1`, continuous first and second derivatives.
    """
    d = np.minimum(np.abs(np.asarray(d, dtype=float)), 1.0)
    return (1.0 - d ** 3) ** 3


def weighted_distance(q: np.ndarray, q_k: np.ndarray, scale: np.ndarray) -> np.ndarray:
    r"""Weighted Euclidean distance (Ude eq. 17), :math:`\|D(\mathbf{q} - \mathbf{q}_k)\|`,
    :math:`D = \operatorname{diag}(a_i)`, for ``q_k`` of shape (n,) or (M, n)."""
    return np.linalg.norm((np.asarray(q_k) - np.asarray(q)) * scale, axis=-1)


class KernelSupport:
    """The examples inside the kernel's support around a query, and their weights.

    Parameters
    ----------
    points : array, shape (M, n)
        The examples' query points ``q_k``.
    scale : array, shape (n,)
        Metric weights ``a_i > 0`` of eq. 17.
    width : float
        Kernel width ``h > 0`` in metric units: ``K(d / h)``.
    """

    def __init__(self, points: np.ndarray, scale: np.ndarray, width: float):
        self.points = np.asarray(points, dtype=float)
        self.scale = np.asarray(scale, dtype=float)
        self.width = float(width)
        # The tree holds D q / h, so the support is the unit ball and the distance to an
        # example is already the kernel's argument.
        self._factor = self.scale / self.width
        self._scaled = self.points * self._factor
        self._tree = cKDTree(self._scaled)

    def weights(self, query: np.ndarray, exclude: int | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        """Indices of the examples with non-zero kernel weight at ``query``, and the weights.

        ``exclude`` leaves one example out (leave-one-out cross-validation).
        """
        z = query * self._factor
        found = self._tree.query_ball_point(z, 1.0, return_sorted=True)
        if exclude in found:
            found.remove(exclude)
        index = np.array(found, dtype=np.intp)
        offset = self._scaled[index] - z
        squared = np.einsum("ij,ij->i", offset, offset)
        kernel = (1.0 - squared * np.sqrt(squared)) ** 3        # tricube, eq. 16
        if len(kernel) and kernel.min() <= 0.0:                 # exactly on the border
            keep = kernel > 0.0
            return index[keep], kernel[keep]
        return index, kernel

    def offsets(self, query: np.ndarray, points: np.ndarray) -> np.ndarray:
        r"""Offsets :math:`D(\mathbf{q}_k - \mathbf{q}) / h` (S, n) of ``points`` from the
        query, in kernel units (the support is the unit ball)."""
        return (points - query) * self._factor

    def nearest_other(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """For each of ``points`` (P, n), taken from this support's examples, the nearest
        *other* example and its distance in metric units."""
        distance, index = self._tree.query(np.atleast_2d(points) * self._factor, k=2)
        return index[:, 1], distance[:, 1] * self.width

    def nearest(self, query: np.ndarray, k: int = 3) -> tuple[np.ndarray, np.ndarray]:
        """The ``k`` nearest examples and their distances in metric units (eq. 17)."""
        k = min(k, len(self.points))
        distance, index = self._tree.query(query * self._factor, k=k)
        return np.atleast_1d(index), np.atleast_1d(distance) * self.width
