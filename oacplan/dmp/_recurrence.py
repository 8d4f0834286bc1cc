r"""Exact fast evaluation of a linear time-invariant recurrence with a known input.

The open-loop joint DMP is linear in its state :math:`s = (y, \dot{y})` with an input
known in advance (the forcing term at the known phase), so any of the integrators turns
it into

.. math::

    X_{n+1} = M X_n + U_n,

with :math:`X` the state (plus, for Adams-Bashforth-Moulton, the derivative history).
By Cayley-Hamilton, with the characteristic polynomial
:math:`p(z) = z^m + c_1 z^{m-1} + \dots + c_m` of :math:`M`, every component obeys

.. math::

    \sum_{k=0}^{m} c_k X_{n-k} = e_{n-m}, \qquad
    e_n = \sum_{j=0}^{m-1} Q_j U_{n+j}, \quad
    Q_j = \sum_{k=j+1}^{m} c_{m-k} M^{k-1-j},

a scalar IIR filter that :func:`scipy.signal.lfilter` runs in C for every component and
DOF at once.  The first :math:`m` states enter through the filter input, so the filter
starts at rest.  This gives the step-by-step numbers to rounding error (the tests check
1e-9) at a fraction of the cost.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import lfilter


def characteristic_polynomial(m: np.ndarray) -> np.ndarray:
    """Coefficients ``[1, c_1, ..., c_m]`` of det(zI - M) (Faddeev-LeVerrier).

    Computed from matrix products and traces, not from eigenvalues, which are
    ill-conditioned here: a critically damped spring has a double eigenvalue.
    """
    size = m.shape[0]
    coefficients = [1.0]
    power = np.zeros_like(m)
    for k in range(1, size + 1):
        power = m @ power + coefficients[-1] * np.eye(size)
        coefficients.append(-np.trace(m @ power) / k)
    return np.array(coefficients)


def linear_recurrence(m: np.ndarray, u: np.ndarray, x0: np.ndarray,
                      rows: slice) -> np.ndarray:
    """States ``X_n[rows]`` for n = 0..N of :math:`X_{n+1} = M X_n + U_n`.

    Parameters
    ----------
    m : array (S, S)
        Transition matrix, shared by all columns.
    u : array (N, S, D)
        Inputs; one column per independent system (DOF).
    x0 : array (S, D)
        Initial state.
    rows : slice
        The state components wanted.

    Returns
    -------
    array (N + 1, R, D)
    """
    size = m.shape[0]
    n_steps = u.shape[0]
    head = [x0]
    for n in range(min(size, n_steps)):
        head.append(m @ head[-1] + u[n])
    if n_steps <= size:
        return np.stack(head)[:, rows]
    c = characteristic_polynomial(m)
    powers = [np.eye(size)]
    for _ in range(size - 1):
        powers.append(m @ powers[-1])
    drive = np.empty((n_steps + 1,) + x0[rows].shape)
    for n in range(size):
        drive[n] = sum(c[k] * head[n - k][rows] for k in range(n + 1))
    excitation = drive[size:]
    excitation[...] = 0.0
    count = n_steps - size + 1
    for j in range(size):
        q = sum(c[size - k] * powers[k - 1 - j] for k in range(j + 1, size + 1))
        excitation += q[rows] @ u[j:j + count]
    return lfilter([1.0], c, drive, axis=0)
