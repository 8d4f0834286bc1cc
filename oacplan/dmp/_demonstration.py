"""The least-squares terms of one demonstration (Ude eq. 9-10, Pastor eq. 8).

:func:`demonstration_terms` is the single place where a demonstration becomes target
forcing values, the basis matrix and the normal-equation terms.  :meth:`DMP.learn`
solves them directly; locally weighted regression over many examples (Ude eq. 11)
sums the per-example normal-equation terms with kernel weights before solving.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ._basis import basis_centres, basis_matrix, basis_widths
from ._canonical import phase
from ._formulation import check_goal_scaling, forcing_targets
from ._learning import derivatives, normal_equations
from ._validation import as_samples, as_times


@dataclass(frozen=True)
class DemonstrationTerms:
    """One demonstration, ready for least squares.

    Attributes
    ----------
    tau : float
        Duration ``t[-1] - t[0]``, the demonstration's temporal scaling.
    start, goal : (D,)
        First and last sample (:math:`y_0`, :math:`g`).
    phase : (T,)
        :math:`x(t_j - t_0)` (Ude eq. 6).
    phi : (T, N)
        Basis matrix :math:`\\Phi` (Ude eq. 10's :math:`\\mathbf{X}`).
    f_target : (T, D)
        Target forcing values (Ude eq. 9 / Pastor eq. 5 / Pastor eq. 8).
    gram, moment : (N, N), (N, D)
        :math:`\\Phi^T \\Phi` and :math:`\\Phi^T f_\\mathrm{target}`.
    """

    tau: float
    start: np.ndarray
    goal: np.ndarray
    phase: np.ndarray
    phi: np.ndarray
    f_target: np.ndarray
    gram: np.ndarray
    moment: np.ndarray


def demonstration_terms(t: ArrayLike, y: ArrayLike, yd: ArrayLike | None = None,
                        ydd: ArrayLike | None = None, *, n_basis: int, formulation: str,
                        stiffness: float, damping: float, alpha_x: float
                        ) -> DemonstrationTerms:
    """Least-squares terms of one demonstration ``y`` (T, D) at times ``t`` (T,).

    Velocities and accelerations not given are computed from the positions by a cubic
    spline, which allows non-uniform timestamps (:func:`._learning.derivatives`).
    """
    t = as_times(t, "t")
    y = as_samples(y, t.shape[0], "y")
    n_dims = y.shape[1]
    yd_est, ydd_est = derivatives(t, y)
    yd = yd_est if yd is None else as_samples(yd, t.shape[0], "yd", n_dims)
    if ydd is None:
        ydd = ydd_est if yd is yd_est else derivatives(t, yd)[0]
    else:
        ydd = as_samples(ydd, t.shape[0], "ydd", n_dims)
    tau = float(t[-1] - t[0])
    start, goal = y[0].copy(), y[-1].copy()
    check_goal_scaling(formulation, goal - start, "y")
    x = phase(t - t[0], tau, alpha_x)
    centres = basis_centres(n_basis, alpha_x)
    phi = basis_matrix(x, centres, basis_widths(centres))
    f_target = forcing_targets(formulation, goal - y, goal - start, yd, ydd, x[:, None],
                               tau, stiffness, damping)
    gram, moment = normal_equations(phi, f_target)
    return DemonstrationTerms(tau, start, goal, x, phi, f_target, gram, moment)
