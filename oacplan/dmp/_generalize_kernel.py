"""Kernel, metric and support search for locally weighted regression (Ude eq. 16-17).

An example ``k`` influences a query ``q`` with the weight ``K(d(q, q_k) / h)``: the
tricube kernel (eq. 16) of the weighted Euclidean distance (eq. 17) divided by the kernel
width ``h``.  The tricube kernel is zero beyond ``d = h``, so only the examples inside
that ball matter.  They are found by one pass over the scaled query points: a library
holds tens to hundreds of examples, for which a k-d tree saves nothing, and importing
SciPy's costs a fifth of a second at start-up.  The pass computes the distances as
:class:`scipy.spatial.cKDTree` does (the squares summed in order), so the support, the
distances and the order of the nearest examples are the tree's (a test checks them).
"""

from __future__ import annotations

import numpy as np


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
        # The points are held as D q / h, so the support is the unit ball and the distance
        # to an example is already the kernel's argument.
        self._factor = self.scale / self.width
        self._scaled = self.points * self._factor

    def _squared(self, z: np.ndarray) -> np.ndarray:
        """Squared distances (M,) of the scaled points from ``z``, summed dimension by
        dimension (as the k-d tree does)."""
        offset = self._scaled - z
        return (offset * offset).sum(axis=1)

    def weights(self, query: np.ndarray, exclude: int | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
        """Indices of the examples with non-zero kernel weight at ``query``, and the weights.

        ``exclude`` leaves one example out (leave-one-out cross-validation).
        """
        z = query * self._factor
        inside = self._squared(z) <= 1.0
        if exclude is not None:
            inside[exclude] = False
        index = np.flatnonzero(inside)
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
        index, distance = zip(*(self.nearest(point, 2) for point in np.atleast_2d(points)))
        return np.array([i[1] for i in index]), np.array([d[1] for d in distance])

    def nearest(self, query: np.ndarray, k: int = 3) -> tuple[np.ndarray, np.ndarray]:
        """The ``k`` nearest examples (the lower index first among equally near ones) and
        their distances in metric units (eq. 17)."""
        squared = self._squared(query * self._factor)
        index = np.argsort(squared, kind="stable")[:k]
        return index, np.sqrt(squared[index]) * self.width
