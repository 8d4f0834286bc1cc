r"""The forcing term's basis: normalized Gaussians in phase (Ude eq. 5, Pastor eq. 3).

.. math::

    f(x) = \frac{\sum_i w_i \Psi_i(x)}{\sum_i \Psi_i(x)}\, x, \qquad
    \Psi_i(x) = \exp(-h_i (x - c_i)^2).

Centres are spaced evenly in *time* over the demonstration, i.e.
:math:`c_i = \exp(-\alpha_x\, i / (N - 1))`, so every part of the movement gets the same
number of basis functions although the phase decays exponentially.  Widths are chosen so
that neighbouring Gaussians overlap at ``OVERLAP``:
:math:`h_i = -\ln(\text{OVERLAP}) / (c_{i+1} - c_i)^2` (the last one takes its
neighbour's width).

The rows of the basis matrix :math:`\Phi_{ji} = \Psi_i(x_j) x_j / \sum_k \Psi_k(x_j)` are
the rows of Ude's :math:`\mathbf{X}` (eq. 10), so :math:`f = \Phi w`.  These functions are
what locally weighted regression over many examples (Ude eq. 11) is built from.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

#: Value of a Gaussian at its neighbour's centre.
OVERLAP = 0.5


def basis_centres(n_basis: int, alpha_x: float) -> np.ndarray:
    """Centres :math:`c_i` (N,), evenly spaced in time from phase 1 to :math:`x(\\tau)`."""
    if int(n_basis) != n_basis or n_basis < 2:
        raise ValueError(f"n_basis: expected an integer >= 2, got {n_basis}")
    return np.exp(-alpha_x * np.linspace(0.0, 1.0, int(n_basis)))


def basis_widths(centres: np.ndarray) -> np.ndarray:
    """Widths :math:`h_i` (N,) so that neighbours overlap at :data:`OVERLAP`."""
    widths = np.empty_like(centres)
    widths[:-1] = -math.log(OVERLAP) / np.diff(centres) ** 2
    widths[-1] = widths[-2]
    return widths


def basis_matrix(x: np.ndarray, centres: np.ndarray, widths: np.ndarray) -> np.ndarray:
    r"""Basis matrix :math:`\Phi` (T, N) at phases ``x`` (T,) (Ude eq. 5 and 10).

    The Gaussians are normalized after subtracting each row's largest exponent, which
    leaves the ratio unchanged and keeps it finite where all of them underflow (phases
    far below the last centre with many narrow basis functions).
    """
    x = np.asarray(x, dtype=float).reshape(-1)
    exponent = _exponents(x, centres, widths)
    exponent -= exponent.max(axis=1, keepdims=True)
    psi = np.exp(exponent)
    return psi * (x / psi.sum(axis=1))[:, None]


def forcing(x: np.ndarray, weights: np.ndarray, centres: np.ndarray,
            widths: np.ndarray) -> np.ndarray:
    r"""Forcing term :math:`f(x) = \Phi(x) w` (T, D) for weights (N, D).

    Computed as :math:`x\, (\Psi w) / (\Psi \mathbf{1})` with one matrix product for
    numerator and denominator, without forming :math:`\Phi` (half the cost in a
    rollout); rows whose Gaussians all underflow are redone with the shifted exponents
    of :func:`basis_matrix`.
    """
    return extended_forcing(x, with_ones(weights), centres, widths)


def with_ones(weights: np.ndarray) -> np.ndarray:
    """Weights (N, D) with a column of ones appended (N, D + 1), the operand of
    :func:`extended_forcing`; a DMP keeps it, so a control tick does not rebuild it."""
    return np.hstack((weights, np.ones((weights.shape[0], 1))))


def extended_forcing(x: ArrayLike, extended: np.ndarray, centres: np.ndarray,
                     widths: np.ndarray) -> np.ndarray:
    """:func:`forcing` with the weights given as :func:`with_ones` of them."""
    x = np.asarray(x, dtype=float).reshape(-1)
    exponent = _exponents(x, centres, widths)
    sums = np.exp(exponent, out=exponent) @ extended
    norm = sums[:, -1]
    if norm.size and not norm.min() > 1e-200:      # true for NaN too, as it should be
        small = ~(norm > 1e-200)
        shifted = _exponents(x[small], centres, widths)
        shifted -= shifted.max(axis=1, keepdims=True)
        sums[small] = np.exp(shifted) @ extended
        norm = sums[:, -1]
    return sums[:, :-1] * (x / norm)[:, None]


def _exponents(x: np.ndarray, centres: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """:math:`-h_i (x_j - c_i)^2` (T, N), in place on one array."""
    exponent = x[:, None] - centres
    exponent *= exponent
    exponent *= -widths
    return exponent
