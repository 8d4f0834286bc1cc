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

a scalar IIR filter run for every component and DOF (:func:`all_pole_filter`).  The
first :math:`m` states enter through the filter input, so the filter starts at rest.
This gives the step-by-step numbers to rounding error (the tests check 1e-9) at a
fraction of the cost.
"""

from __future__ import annotations

import numpy as np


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
    return all_pole_filter(c, drive)


def all_pole_filter(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    r"""The all-pole filter :math:`y_n = x_n - \sum_{k=1}^{m} c_k y_{n-k}` (``c[0]`` = 1),
    from rest, along the first axis of ``x`` (N, ...): the arithmetic of
    ``scipy.signal.lfilter([1.0], c, x, axis=0)``, operation for operation.

    That is the direct form II transposed with the numerator padded by zeros,

    .. math::

        y_n = z_{0} + 1 \cdot x_n, \quad z_{i} \leftarrow (z_{i+1} + 0 \cdot x_n) - c_{i+1} y_n,
        \quad z_{m-1} \leftarrow 0 \cdot x_n - c_m y_n,

    so the numbers are SciPy's to the last bit (a test checks it) without importing
    ``scipy.signal``, which costs more than half a second at start-up.  The loop is plain
    float arithmetic over each column: a column is one scalar recurrence.
    """
    a = [float(v) for v in c[1:]]
    columns = x.reshape(x.shape[0], -1).T.tolist()
    out = [_second_order(column, a[0], a[1]) if len(a) == 2 else _any_order(column, a)
           for column in columns]
    # C order, as SciPy returns it: later reductions over the result (means, gradients)
    # take other summation orders on other memory layouts.
    return np.ascontiguousarray(np.array(out).T).reshape(x.shape)


def _second_order(x: list[float], a1: float, a2: float) -> list[float]:
    """:func:`all_pole_filter` of one column for m = 2 (Euler, RK4), unrolled.

    ``1 * x`` is ``x`` exactly and is left out; ``0 * x`` is kept: it is what sets the
    sign of a zero sum, as in SciPy.
    """
    z0 = z1 = 0.0
    y: list[float] = []
    append = y.append
    for xn in x:
        yn = z0 + xn
        zero = xn * 0.0
        z0 = z1 + zero - yn * a1
        z1 = zero - yn * a2
        append(yn)
    return y


def _any_order(x: list[float], a: list[float]) -> list[float]:
    """:func:`all_pole_filter` of one column for any m >= 1 (see :func:`_second_order`)."""
    m = len(a)
    z = [0.0] * m
    y: list[float] = []
    for xn in x:
        yn = z[0] + xn
        zero = xn * 0.0
        for i in range(m - 1):
            z[i] = z[i + 1] + zero - yn * a[i]
        z[m - 1] = zero - yn * a[m - 1]
        y.append(yn)
    return y
