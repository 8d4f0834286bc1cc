r"""Ude's spline representation of the throws (Table 3): locally weighted regression of
B-spline coefficients.

Each example's joint trajectory is a cubic B-spline in normalized time :math:`u = t/T_k`
with uniform knots, fitted by least squares to the joint positions, or to positions and
velocities (:math:`\mathrm{d}y/\mathrm{d}u = T_k \dot{y}`).  A query blends the
coefficients with the same kernel and normal-equation machinery as the DMP library
(:mod:`oacplan.dmp._generalize_lwr`) and takes the duration from a B-spline map
(eq. 12); the movement is then evaluated in closed form: no differential equation to
integrate, which is why the paper finds splines slightly more precise for throwing.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import BSpline

from oacplan.dmp._bspline import TensorBSpline
from oacplan.dmp._generalize_kernel import KernelSupport
from oacplan.dmp._generalize_lwr import ORDERS, blend, equivalent_kernel, pack

DEGREE = 3


class SplineLibrary:
    """Example trajectories as B-splines in normalized time, blended at a query.

    Parameters
    ----------
    n_coefficients : int
        Coefficients per DOF (the counterpart of the DMP's basis functions).
    velocities : bool
        Fit positions and velocities instead of positions only.
    kernel_width : float or None
        Kernel width in query units (take the DMP library's, for a like comparison);
        None until it is set, before the first query.
    model : {"constant", "linear", "quadratic"}
        Local model in query space, as in :class:`oacplan.dmp.ExampleLibrary`.
    """

    def __init__(self, n_coefficients: int, velocities: bool, kernel_width: float | None,
                 model: str = "quadratic"):
        interior = np.linspace(0.0, 1.0, n_coefficients - DEGREE + 1)
        self.knots = np.concatenate([np.zeros(DEGREE), interior, np.ones(DEGREE)])
        self.velocities = velocities
        self.kernel_width = kernel_width
        self.order = ORDERS[model]
        self._basis = BSpline(self.knots, np.eye(n_coefficients), DEGREE)
        self._derivative = self._basis.derivative()
        self._queries: list[np.ndarray] = []
        self._durations: list[float] = []
        self._gram: list[np.ndarray] = []
        self._moment: list[np.ndarray] = []
        self._prepared: bool | None = None

    def add(self, query: np.ndarray, t: np.ndarray, y: np.ndarray, yd: np.ndarray) -> None:
        """One example: its query point and joint positions and velocities (T, D)."""
        total = float(t[-1] - t[0])
        u = (t - t[0]) / total
        design, target = self._basis(u), y
        if self.velocities:
            design = np.concatenate([design, self._derivative(u)])
            target = np.concatenate([y, total * yd])
        self._queries.append(np.asarray(query, dtype=float))
        self._durations.append(total)
        self._gram.append(pack(design.T @ design))
        self._moment.append(design.T @ target)
        self._prepared = None

    def _prepare(self) -> None:
        if self._prepared is None:
            assert self.kernel_width is not None, "kernel_width: set before the first query"
            queries = np.array(self._queries)
            self._support = KernelSupport(queries, np.ones(queries.shape[1]),
                                          self.kernel_width)
            self._duration_map = TensorBSpline.fit(queries, np.array(self._durations)[:, None])
            self._stack = (queries, np.array(self._gram), np.array(self._moment))
            self._prepared = True

    def generalize(self, query: np.ndarray) -> tuple[np.ndarray, float]:
        """Blended coefficients (n_coefficients, D) and duration at ``query``."""
        self._prepare()
        queries, gram, moment = self._stack
        index, kernel = self._support.weights(query)
        weights = equivalent_kernel(kernel, self._support.offsets(query, queries[index]),
                                    self.order)
        coefficients = blend(weights, gram[index], moment[index])
        if coefficients is None:
            coefficients = blend(kernel, gram[index], moment[index])
            assert coefficients is not None, "non-negative kernel weights: a definite system"
        return coefficients, float(self._duration_map(query[np.newaxis])[0, 0])

    def state(self, coefficients: np.ndarray, total: float, t: float
              ) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity (D,) at time ``t`` of a movement lasting ``total``."""
        u = np.array([t / total])
        return self._basis(u)[0] @ coefficients, self._derivative(u)[0] @ coefficients / total
