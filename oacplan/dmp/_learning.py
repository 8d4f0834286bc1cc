r"""Least-squares learning of forcing weights from demonstrations (Ude eq. 9-10).

For one demonstration the weights minimize :math:`\lVert \Phi w - f \rVert^2`
(Ude eq. 10, Pastor's criterion :math:`J`), solved through the normal equations

.. math::

    (\Phi^T \Phi + \lambda I)\, w = \Phi^T f,

where :math:`\lambda` is a tiny ridge (relative to the trace) that only matters when a
basis function sees (almost) no samples.  The normal-equation terms of each example are
what Ude's locally weighted regression (eq. 11) sums with kernel weights, so they are
exposed on their own.
"""

from __future__ import annotations

import numpy as np

#: Ridge relative to the mean diagonal of :math:`\Phi^T \Phi`.
REGULARIZATION = 1e-10


def derivatives(t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Velocity and acceleration (T, D) of samples ``y`` (T, D) at times ``t`` (T,).

    First and second derivative of the cubic spline through the samples (not-a-knot
    ends, any spacing of ``t``): exact for cubics, and at the ends far more accurate
    than differencing twice (:func:`numpy.gradient` applied twice reproduces a
    minimum-jerk demonstration's final acceleration with an error of 6e-2 at 1 kHz,
    the spline with 2e-4), which is what sets the end-point error of a rollout.
    """
    # Imported here: scipy.interpolate takes a third of a second to import, and a run
    # that reads its learned movements from their files never learns.
    from scipy.interpolate import CubicSpline
    spline = CubicSpline(t, y, axis=0)
    return spline(t, 1), spline(t, 2)


def normal_equations(phi: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    r"""The terms :math:`\Phi^T \Phi` (N, N) and :math:`\Phi^T f` (N, D) of one example."""
    return phi.T @ phi, phi.T @ f


def solve_weights(gram: np.ndarray, moment: np.ndarray,
                  regularization: float = REGULARIZATION) -> np.ndarray:
    r"""Weights (N, D) from (possibly summed, weighted) normal-equation terms."""
    ridge = regularization * max(float(np.trace(gram)) / gram.shape[0], np.finfo(float).tiny)
    return np.linalg.solve(gram + ridge * np.eye(gram.shape[0]), moment)
