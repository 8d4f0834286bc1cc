"""Kernel, metric and support search for locally weighted regression (Ude eq. 16-17).

An example ``k`` influences a query ``q`` with the weight ``K(d(q, q_k) / h)``: the
tricube kernel (eq. 16) of the weighted Euclidean distance (eq. 17) divided by the kernel
width ``h``.  The tricube kernel is zero beyond ``d = h``, so only the examples inside
that ball matter.  Up to :data:`TREE_SIZE` examples they are found by one pass over the
scaled query points, which costs no more than a k-d tree's search there and spares a
run importing SciPy's (a fifth of a second of start-up); larger libraries build
:class:`scipy.spatial.cKDTree` (a pass over 10,000 examples costs ten times its search).
The pass computes the distances as the tree does (the squares summed in order), so the
support, the distances and the order of the nearest examples are the same either way (a
test checks them).
"""

from __future__ import annotations

import numpy as np

#: The most examples searched by a pass over them rather than a k-d tree.
TREE_SIZE = 256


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
        self._tree = None
        if len(self.points) > TREE_SIZE:
            from scipy.spatial import cKDTree
            self._tree = cKDTree(self._scaled)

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
        if self._tree is None:
            inside = self._squared(z) <= 1.0
            if exclude is not None:
                inside[exclude] = False
            index = np.flatnonzero(inside)
        else:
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
        if self._tree is not None:
            distance, found = self._tree.query(np.atleast_2d(points) * self._factor, k=2)
            return found[:, 1], distance[:, 1] * self.width
        index, gap = zip(*(self.nearest(point, 2) for point in np.atleast_2d(points)), strict=True)
        return np.array([i[1] for i in index]), np.array([d[1] for d in gap])

    def nearest(self, query: np.ndarray, k: int = 3) -> tuple[np.ndarray, np.ndarray]:
        """The ``k`` nearest examples (the lower index first among equally near ones) and
        their distances in metric units (eq. 17)."""
        if self._tree is not None:
            distance, found = self._tree.query(query * self._factor, k=min(k, len(self.points)))
            return np.atleast_1d(found), np.atleast_1d(distance) * self.width
        squared = self._squared(query * self._factor)
        index = np.argsort(squared, kind="stable")[:k]
        return index, np.sqrt(squared[index]) * self.width
