r"""Locally weighted regression of forcing weights from per-example normal equations.

Ude eq. 11 finds the weights of a new movement at the query :math:`\mathbf{q}` as

.. math::

    \mathbf{w}(\mathbf{q}) = \arg\min_{\mathbf{w}} \sum_{k=1}^M
        \|\mathbf{X}_k \mathbf{w} - \mathbf{f}_k\|^2 K_k, \qquad
    K_k = K(d(\mathbf{q}, \mathbf{q}_k) / h),

whose normal equations

.. math::

    \Big(\sum_k K_k \mathbf{A}_k\Big) \mathbf{w} = \sum_k K_k \mathbf{b}_k, \qquad
    \mathbf{A}_k = \mathbf{X}_k^T \mathbf{X}_k, \quad \mathbf{b}_k = \mathbf{X}_k^T \mathbf{f}_k,

only need two small arrays per example that do not depend on the query: they are computed
once, and a query is a weighted sum of them and one :math:`N \times N` solve shared by all
DOFs (the columns of :math:`\mathbf{b}_k`).

The paper's model is locally *constant* in query space.  Local polynomial models
(Atkeson, Moore, Schaal 1997) remove its bias between and at the border of the examples:
fitting :math:`\mathbf{w}_k \approx \mathbf{w} + \mathbf{B}\,\Delta\mathbf{q}_k (+
\text{quadratic terms})` by kernel-weighted least squares gives, at the query, a linear
combination :math:`\mathbf{w}(\mathbf{q}) = \sum_k l_k \hat{\mathbf{w}}_k` of the
examples' own solutions :math:`\hat{\mathbf{w}}_k = \mathbf{A}_k^{-1}\mathbf{b}_k` with the
*equivalent kernel* :math:`l_k` (:func:`equivalent_kernel`; :math:`\sum_k l_k = 1`,
:math:`\sum_k l_k \Delta\mathbf{q}_k = 0`, some :math:`l_k < 0`).  We use :math:`l_k` in
place of :math:`K_k` in the normal equations above: when the examples share
:math:`\mathbf{X}_k` (equal durations) this is exactly the local polynomial fit of
eq. 11's criterion, and otherwise it keeps eq. 11's weighting of each example by its own
:math:`\mathbf{A}_k`, at the cost of the constant model.  On Ude's reaching task (kernel
width 0.15 m) it gave 0.178 degrees average joint error against 0.172 for the full
:math:`N(n+1)`-square system of the linear model, whose solve takes 27 times the flops.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ._learning import REGULARIZATION

#: Polynomial order of the local model in query space, by name.
ORDERS = {"constant": 0, "linear": 1, "quadratic": 2}
#: Ridge on the non-constant coefficients of the local polynomial (ridge regression,
#: Atkeson, Moore, Schaal 1997): each diagonal moment is raised by this fraction of
#: itself, so nearly collinear examples in the support cannot make the fit extrapolate
#: wildly, plus a floor relative to the constant one (offsets are in kernel units, at
#: most 1) so that a coefficient the examples do not determine at all (e.g. a single
#: example, or examples on a line in a 2-D query space) is zero: the model then falls
#: back to a lower order instead of failing.
SLOPE_RIDGE = 1e-3
SLOPE_FLOOR = 1e-9


@lru_cache(maxsize=8)
def _upper(size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Row, column and flat (C order) indices of the upper triangle of a square matrix."""
    rows, columns = np.triu_indices(size)
    return rows, columns, rows * size + columns


def equivalent_kernel(kernel: np.ndarray, offsets: np.ndarray, order: int) -> np.ndarray:
    r"""Weights :math:`l_k` of the local polynomial fit's value at the query.

    Parameters
    ----------
    kernel : array, shape (S,)
        Kernel weights :math:`K_k > 0` of the examples in the support.
    offsets : array, shape (S, n)
        :math:`\Delta\mathbf{q}_k = D(\mathbf{q}_k - \mathbf{q}) / h`.
    order : {0, 1, 2}
        Polynomial order.

    Returns
    -------
    array, shape (S,)
        :math:`l = W Z (Z^T W Z + \Lambda)^{-1} e_1`, with :math:`Z` the monomials of the
        offsets (rows :math:`(1, \Delta q, \Delta q_i \Delta q_j)`), :math:`W =
        \operatorname{diag}(K)` and :math:`\Lambda` the slope ridge, scaled so that
        :math:`\sum_k l_k = \sum_k K_k`.  Order 0 (or a numerically singular moment
        matrix) gives :math:`K` itself.
    """
    if order == 0:
        return kernel
    n_support, n = offsets.shape
    rows, columns, _ = _upper(n)
    z = np.empty((n_support, 1 + n + (len(rows) if order == 2 else 0)))
    z[:, 0] = 1.0
    z[:, 1:1 + n] = offsets
    if order == 2:
        z[:, 1 + n:] = offsets[:, rows] * offsets[:, columns]
    kz = kernel[:, np.newaxis] * z
    moments = z.T @ kz
    slopes = np.arange(1, len(moments))
    moments[slopes, slopes] = (moments[slopes, slopes] * (1.0 + SLOPE_RIDGE)
                               + SLOPE_FLOOR * moments[0, 0])
    unit = np.zeros(len(moments))
    unit[0] = moments[0, 0]          # scaled so that l has the magnitude of K
    solution = solve_positive_definite(moments, unit)
    return kernel if solution is None else kz @ solution


def pack(gram: np.ndarray) -> np.ndarray:
    """The upper triangle (..., N (N + 1) / 2), row by row, of symmetric matrices
    (..., N, N): half the memory a query has to read."""
    rows, columns, _ = _upper(gram.shape[-1])
    return gram[..., rows, columns]


def blend(weights: np.ndarray, gram: np.ndarray, moment: np.ndarray) -> np.ndarray | None:
    r"""Solve :math:`(\sum_k l_k \mathbf{A}_k)\,\mathbf{w} = \sum_k l_k \mathbf{b}_k`.

    Parameters
    ----------
    weights : array, shape (S,)
        :math:`l_k` (kernel or equivalent-kernel weights).
    gram : array, shape (S, N (N + 1) / 2)
        :math:`\mathbf{A}_k`, packed by :func:`pack`.
    moment : array, shape (S, N, D)
        :math:`\mathbf{b}_k`, one column per DOF.

    Returns
    -------
    array, shape (N, D), or None
        The forcing weights; None when the blended matrix is not positive definite
        (possible only with negative :math:`l_k`), so the caller can fall back to the
        kernel weights.
    """
    n_support, n_basis = moment.shape[:2]
    # Sums as matrix-vector products over the flattened terms (one BLAS call each).
    lhs = np.empty((n_basis, n_basis))
    lhs.ravel()[_upper(n_basis)[2]] = weights @ gram
    rhs = (weights @ moment.reshape(n_support, -1)).reshape(n_basis, -1)
    # The same relative ridge as learning one demonstration (._learning).
    diagonal = lhs.ravel()[::n_basis + 1]               # a view: updated in place
    diagonal += REGULARIZATION * max(diagonal.sum() / n_basis, np.finfo(float).tiny)
    # The Cholesky factorization reads one triangle (the other is left uninitialized):
    # the upper one of lhs is the lower one of its transpose, a view.
    return solve_positive_definite(lhs.T, rhs)


def solve_positive_definite(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray | None:
    """``matrix^-1 rhs`` through the Cholesky factor ``L`` of ``matrix`` (its lower
    triangle and diagonal are read); None when ``matrix`` is not positive definite.

    numpy's LAPACK, not scipy's: scipy.linalg takes longer to import than a run takes to
    start without it.
    """
    try:
        lower = np.linalg.cholesky(matrix)
    except np.linalg.LinAlgError:
        return None
    return np.linalg.solve(lower.T, np.linalg.solve(lower, rhs))


def residual(weights: np.ndarray, gram: np.ndarray, moment: np.ndarray,
             energy: np.ndarray) -> float:
    r"""Squared fitting error of one example, :math:`\|\mathbf{X}_k \mathbf{w} - \mathbf{f}_k\|^2`,
    summed over DOFs, from its normal-equation terms (``gram`` packed) and
    :math:`c_k = \|\mathbf{f}_k\|^2`:

    .. math::

        \mathbf{w}^T \mathbf{A}_k \mathbf{w} - 2\, \mathbf{w}^T \mathbf{b}_k + c_k.
    """
    n_basis = weights.shape[0]
    rows, columns, _ = _upper(n_basis)
    products = (weights @ weights.T)[rows, columns]
    products[rows != columns] *= 2.0                 # each off-diagonal pair twice
    return float(products @ gram - 2.0 * np.sum(weights * moment) + np.sum(energy))
