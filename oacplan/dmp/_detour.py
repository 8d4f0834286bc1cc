r"""A detour: a DMP's movement displaced in its middle, its start and goal kept.

Adding :math:`\Delta(t) = d\, b(t / \tau)` to a trajectory of the transformation system

.. math:: \tau^2 \ddot{y} = K (g - y) - D \tau \dot{y} + s(x)

asks for the extra drive :math:`\Delta s = \tau^2 \ddot\Delta + D \tau \dot\Delta + K \Delta
= d\, (b'' + D b' + K b)(u)`, :math:`u = t / \tau`: :math:`\tau` cancels, so the detour
scales with the movement's duration and follows its phase (a stopped phase holds it).
With the bump :math:`b(u) = 64\, u^3 (1 - u)^3` -- 1 at :math:`u = 1/2`, zero with its
first two derivatives at both ends -- the movement leaves its start and arrives at its
goal as before, with the same velocity and acceleration.  The extra forcing
:math:`\Delta f = \Delta s / K` (``"pastor"``, eq. 6) or :math:`\Delta s` (``"ude"``) is
fitted in the basis as learning fits its targets (Ude eq. 9-10) at the phases
:math:`x = e^{-\alpha_x u}`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._basis import basis_matrix
from ._dmp import DMP
from ._learning import solve_weights

#: samples of u in [0, 1] the extra forcing is fitted at (20 per basis function at N = 50)
SAMPLES = 1000


def bump(u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:math:`b(u) = 64 u^3 (1 - u)^3` and its first two derivatives, zero outside [0, 1]."""
    u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    v = 1.0 - u
    return (64.0 * u ** 3 * v ** 3,
            192.0 * u ** 2 * v ** 2 * (v - u),
            384.0 * u * v * (v * v - 3.0 * u * v + u * u))


def detour_weights(dmp: DMP, displacement: ArrayLike) -> np.ndarray:
    """The forcing weights (N, D) of ``dmp`` detoured by ``displacement`` (D,) at its
    middle (see the module's text)."""
    d = np.asarray(displacement, dtype=float).reshape(-1)
    if d.shape != (dmp.n_dims,) or not np.all(np.isfinite(d)):
        raise ValueError(f"displacement: expected {dmp.n_dims} finite numbers, got {d.shape}")
    if dmp.formulation not in ("pastor", "ude"):
        raise ValueError(f"a detour needs the 'pastor' or 'ude' formulation (the "
                         f"'{dmp.formulation}' drive scales with g - y0)")
    u = np.linspace(0.0, 1.0, SAMPLES)
    b, b1, b2 = bump(u)
    extra = b2 + dmp.damping * b1 + dmp.stiffness * b
    if dmp.formulation == "pastor":
        extra = extra / dmp.stiffness
    phi = basis_matrix(np.exp(-dmp.alpha_x * u), dmp.centres, dmp.widths)
    shape = solve_weights(phi.T @ phi, phi.T @ extra[:, None])
    return dmp.weights + shape @ d[None, :]


def detoured(dmp: DMP, displacement: ArrayLike) -> DMP:
    """A copy of ``dmp`` whose movement passes ``displacement`` (D,) off its own at its
    middle, and leaves and reaches its start and goal as it did."""
    p = dmp.parameters()
    p["weights"] = detour_weights(dmp, displacement)
    return DMP.from_parameters(p)
