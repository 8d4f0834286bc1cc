"""Least-squares tensor-product B-splines over query points (Ude eq. 12-14).

Ude et al. estimate the time constant ``tau(q)`` (eq. 12) and the goal ``g(q)`` (eq. 13)
as linear combinations of B-spline basis functions over the query space, with the
coefficients fitted by least squares to the examples (eq. 14).  For a query space of
dimension ``n`` the basis is the tensor product of ``n`` univariate clamped B-spline
bases, so one implementation serves ``n = 1, 2, 3``.

The univariate basis is evaluated with de Boor's recurrence (the same values as
:meth:`scipy.interpolate.BSpline.design_matrix`, which the tests check) because one
query evaluates it at a single point, where SciPy's sparse-matrix constructor costs
more than the rest of a query.
"""

from __future__ import annotations

import bisect
from collections.abc import Sequence

import numpy as np


def _span_values(x: float, knots: Sequence[float] | np.ndarray,
                 degree: int) -> tuple[int, list[float]]:
    r"""Index of the first non-zero basis function at ``x`` and the ``degree + 1`` values.

    In the knot span :math:`t_s \le x < t_{s+1}` only :math:`B_{s-k}, \dots, B_s` are
    non-zero; they are built by the Cox-de Boor recurrence

    .. math::

        B_{i,j}(x) = \frac{x - t_i}{t_{i+j} - t_i} B_{i,j-1}(x)
                   + \frac{t_{i+j+1} - x}{t_{i+j+1} - t_{i+1}} B_{i+1,j-1}(x).

    Scalar Python on purpose: one query is one point, and at this size NumPy's per-call
    overhead dominates.  Outside the knot range the end span is continued (extrapolation).
    """
    n_basis = len(knots) - degree - 1
    span = bisect.bisect_right(knots, x) - 1
    span = min(max(span, degree), n_basis - 1)
    t = knots
    values = [1.0] + [0.0] * degree
    left = [0.0] * (degree + 1)
    right = [0.0] * (degree + 1)
    for j in range(1, degree + 1):
        left[j] = x - t[span + 1 - j]
        right[j] = t[span + j] - x
        saved = 0.0
        for r in range(j):
            temp = values[r] / (right[r + 1] + left[j - r])
            values[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        values[j] = saved
    return span - degree, values


def bspline_basis(x: np.ndarray, knots: np.ndarray, degree: int) -> np.ndarray:
    """Values of all B-spline basis functions at the points ``x``.

    Parameters
    ----------
    x : array, shape (P,)
        Evaluation points.  Points outside ``[knots[degree], knots[-degree-1]]`` get the
        polynomial continuation of the first or last knot span (extrapolation).
    knots : array, shape (n_basis + degree + 1,)
        Non-decreasing knot vector.
    degree : int
        Polynomial degree ``k`` (0 for piecewise constant, 3 for cubic).

    Returns
    -------
    basis : array, shape (P, n_basis)
        ``basis[p, i] = B_{i,k}(x_p)``; each row sums to one.
    """
    x = np.atleast_1d(np.asarray(x, dtype=float))
    basis = np.zeros((len(x), len(knots) - degree - 1))
    for p, xp in enumerate(x.tolist()):
        first, values = _span_values(xp, knots, degree)
        basis[p, first:first + degree + 1] = values
    return basis


def clamped_knots(sites: np.ndarray, n_basis: int, degree: int) -> np.ndarray:
    """Clamped knot vector for ``n_basis`` functions of ``degree`` over the data ``sites``.

    The ends are repeated ``degree + 1`` times at the smallest and largest site; the
    interior knots sit at evenly spaced quantiles of the distinct sites, so every knot
    span holds data (the Schoenberg-Whitney condition for a well-posed fit on a grid).
    """
    sites = np.unique(sites)
    n_interior = n_basis - degree - 1
    fractions = np.arange(1, n_interior + 1) / (n_interior + 1)
    interior = np.interp(fractions * (len(sites) - 1), np.arange(len(sites)), sites)
    return np.concatenate([np.full(degree + 1, sites[0]), interior,
                           np.full(degree + 1, sites[-1])])


class TensorBSpline:
    r"""A vector-valued tensor-product B-spline over an ``n``-dimensional query space.

    .. math::

        \mathbf{f}(\mathbf{q}) = \sum_i \mathbf{a}_i B_i(\mathbf{q}), \qquad
        B_i(\mathbf{q}) = \prod_{d=1}^n B^{(d)}_{i_d}(q_d)
        \qquad \text{(Ude eq. 12-13)}

    Build one with :meth:`fit`.

    Parameters
    ----------
    knots : list of arrays
        One knot vector per query dimension.
    degrees : list of int
        Polynomial degree per query dimension.
    coefficients : array, shape (n_coefficients, m)
        The :math:`\mathbf{a}_i`, in C order of the tensor index ``(i_1, ..., i_n)``.
    """

    def __init__(self, knots: Sequence[np.ndarray], degrees: Sequence[int],
                 coefficients: np.ndarray):
        self.knots = [np.asarray(k, dtype=float) for k in knots]
        self.degrees = [int(k) for k in degrees]
        self.coefficients = coefficients

    @property
    def coefficients(self) -> np.ndarray:
        return self._coefficients

    @coefficients.setter
    def coefficients(self, value: np.ndarray) -> None:
        self._coefficients = np.asarray(value, dtype=float)
        shape = [len(k) - d - 1 for k, d in zip(self.knots, self.degrees, strict=True)]
        # Views for evaluation: the coefficients as a tensor, the knots as Python lists.
        self._grid = self._coefficients.reshape(*shape, -1)
        self._knot_lists = [k.tolist() for k in self.knots]

    @classmethod
    def fit(cls, points: np.ndarray, values: np.ndarray, degree: int = 3,
            n_basis: Sequence[int] | None = None) -> TensorBSpline:
        r"""Least-squares fit to values at scattered points (Ude eq. 14).

        Minimizes :math:`\sum_k \|\mathbf{f}(\mathbf{q}_k) - \mathbf{v}_k\|^2`; where the
        basis is rank deficient on the data (more functions than the data determine) the
        minimum-norm coefficients are taken.

        Parameters
        ----------
        points : array, shape (M, n)
            Query points.
        values : array, shape (M, m)
            Values to fit.
        degree : int
            Degree in every dimension, lowered to ``n_distinct - 1`` where a dimension
            has fewer distinct sites (one site gives a constant).
        n_basis : sequence of int, optional
            Basis functions per dimension.  By default the number of distinct sites when
            the data form a grid (then the fit interpolates), else
            ``floor((M / 4) ** (1/n))`` (about four points per coefficient), at least 2
            and at most the distinct sites; the degree is lowered where a dimension has
            fewer than ``degree + 1`` functions.
        """
        points = np.asarray(points, dtype=float)
        values = np.asarray(values, dtype=float)
        n_points, n_dims = points.shape
        distinct = [len(np.unique(points[:, d])) for d in range(n_dims)]
        degrees = [min(degree, c - 1) for c in distinct]
        if n_basis is None:
            if np.prod(distinct) <= n_points:
                n_basis = distinct
            else:
                per_dim = int(np.floor((n_points / 4.0) ** (1.0 / n_dims) + 1e-9))
                n_basis = [min(c, max(2, per_dim)) for c in distinct]
        n_basis = [max(int(b), 1) for b in n_basis]
        # Fewer functions than degree + 1 in a dimension: lower the degree there.
        degrees = [min(k, b - 1) for k, b in zip(degrees, n_basis, strict=True)]
        knots = [clamped_knots(points[:, d], n_basis[d], degrees[d]) for d in range(n_dims)]
        spline = cls(knots, degrees, np.zeros((int(np.prod(n_basis)), values.shape[1])))
        design = spline.design_matrix(points)
        spline.coefficients = np.linalg.lstsq(design, values, rcond=None)[0]
        return spline

    def design_matrix(self, points: np.ndarray) -> np.ndarray:
        """Tensor-product basis values, shape (P, n_coefficients), at points (P, n)."""
        points = np.atleast_2d(points)
        design = np.ones((len(points), 1))
        for d, (knots, degree) in enumerate(zip(self.knots, self.degrees, strict=True)):
            basis = bspline_basis(points[:, d], knots, degree)
            # Row-wise Kronecker product: C order of the tensor index.
            design = (design[:, :, np.newaxis] * basis[:, np.newaxis, :]).reshape(len(points), -1)
        return design

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """Values at points (P, n) -> (P, m).

        Only the ``prod(degree + 1)`` coefficients whose basis functions are non-zero at a
        point are touched.
        """
        points = np.atleast_2d(np.asarray(points, dtype=float))
        out = np.empty((len(points), self._grid.shape[-1]))
        for p, point in enumerate(points.tolist()):
            index = []
            weights = [1.0]
            for x, knots, degree in zip(point, self._knot_lists, self.degrees, strict=True):
                first, values = _span_values(x, knots, degree)
                index.append(slice(first, first + degree + 1))
                weights = [w * v for w in weights for v in values]   # C order
            out[p] = np.dot(weights, self._grid[tuple(index)].reshape(len(weights), -1))
        return out
