r"""A library of example movements generalized to new queries (Ude et al., section 3).

Each example is a demonstrated movement with a query point :math:`\mathbf{q}_k` (e.g. the
goal of the action in task space).  For a new query the library builds a DMP:

- forcing weights by locally weighted regression over the examples (eq. 11), with the
  tricube kernel (eq. 16) of a weighted Euclidean distance (eq. 17);
- time constant, goal (and default start) by least-squares B-splines over the query
  points (eq. 12-14).

What a query costs: each example's normal-equation terms
:math:`\mathbf{X}_k^T\mathbf{X}_k`, :math:`\mathbf{X}_k^T\mathbf{f}_k` are computed once
when it is added, so a query is a k-d tree search for the examples inside the kernel's
support, a weighted sum of their terms and one :math:`N \times N` solve shared by all
DOFs; the raw samples are never read again.

Examples carry an optional cluster label: a query blends only examples of one cluster
(Ude, section 5: movements that pass an obstacle on different sides must not be averaged).
"""

from __future__ import annotations

import copy
from collections.abc import Hashable, Sequence

import numpy as np
from numpy.typing import ArrayLike

from ._basis import basis_centres
from ._bspline import TensorBSpline
from ._canonical import DEFAULT_ALPHA_X
from ._demonstration import demonstration_terms
from ._dmp import DMP
from ._formulation import DEFAULT_STIFFNESS, FORMULATIONS, critical_damping
from ._generalize_kernel import KernelSupport
from ._generalize_lwr import ORDERS, blend, equivalent_kernel, pack, residual
from ._validation import as_vector, choice, positive

#: Kernel widths tried by leave-one-out cross-validation, as multiples of the smallest
#: width at which every example has a neighbour in its cluster.
WIDTH_FACTORS = np.geomspace(1.0, 4.0, 13)


def best_width(widths: np.ndarray, scores: np.ndarray) -> float:
    """The width with the lowest leave-one-out score; of equal scores the middle one.

    Scores tie exactly (to rounding) when neighbouring widths see the same neighbours
    with the same relative weights, typically on a grid of query points, where leaving
    one out doubles the spacing; the score cannot tell those widths apart, so the middle
    of the tied range is the choice least dependent on where the candidates happen to lie.
    """
    tied = np.flatnonzero(scores <= scores.min() * (1.0 + 1e-9))
    return float(widths[tied[len(tied) // 2]])


class _Cluster:
    """The examples of one cluster: their support search and B-spline maps."""

    def __init__(self, members: np.ndarray, points: np.ndarray, scale: np.ndarray,
                 width: float, values: np.ndarray, spline_degree: int):
        self.members = members
        self.support = KernelSupport(points, scale, width)
        # tau (eq. 12), goal (eq. 13) and start in one spline: the same basis, one evaluation.
        self.spline = TensorBSpline.fit(points, values, degree=spline_degree)


class ExampleLibrary:
    r"""Example movements with query points, generalized by locally weighted regression.

    Parameters
    ----------
    n_basis : int
        Number of basis functions :math:`N` of every DMP (Ude eq. 5).
    formulation : {"ude", "schaal", "pastor"}
        Transformation system of the examples and of the generalized DMPs.
    kernel_width : float, optional
        Radius :math:`h` of the kernel's support in metric units: an example at distance
        :math:`d` weighs :math:`K(d / h)`.  Chosen by leave-one-out cross-validation over
        the examples when not given (see :meth:`cross_validate`).
    metric : array_like, optional
        The weights :math:`a_i > 0` of the distance (Ude eq. 17), one per query
        dimension; all ones by default (query coordinates in the same units).
    model : {"quadratic", "linear", "constant"}
        Order of the local model in query space.  ``"constant"`` is the paper's
        criterion (eq. 11): one weight vector fits all the examples near the query.
        ``"linear"`` and ``"quadratic"`` are local polynomial models (Atkeson, Moore,
        Schaal 1997), solved through their equivalent kernel with the same N x N solve (see
        :mod:`._generalize_lwr`); they remove the constant model's bias between and at
        the border of the examples.  Quadratic is the default: on Ude's reaching and
        throwing experiments it has the smallest errors (``oacplan reproduce``).
    alpha_x : float
        Canonical system constant (Ude eq. 6).
    stiffness : float
        Spring constant :math:`K = \alpha_z \beta_z`; damping is critical, :math:`2\sqrt{K}`.
    spline_degree : int
        Degree of the B-splines for :math:`\tau(\mathbf{q})` and :math:`g(\mathbf{q})`.
    """

    def __init__(self, n_basis: int = 50, formulation: str = "ude",
                 kernel_width: float | None = None, *, metric: ArrayLike | None = None,
                 model: str = "quadratic", alpha_x: float = DEFAULT_ALPHA_X,
                 stiffness: float = DEFAULT_STIFFNESS, spline_degree: int = 3):
        self.formulation = choice(formulation, FORMULATIONS, "formulation")
        self.model = choice(model, tuple(ORDERS), "model")
        self.alpha_x = positive(alpha_x, "alpha_x")
        self.stiffness = positive(stiffness, "stiffness")
        self.damping = critical_damping(self.stiffness)
        self.n_basis = len(basis_centres(n_basis, self.alpha_x))   # validates n_basis
        self._kernel_width = None if kernel_width is None else positive(kernel_width,
                                                                        "kernel_width")
        self._metric = None if metric is None else np.asarray(metric, dtype=float)
        if self._metric is not None and (self._metric.ndim != 1 or np.any(self._metric <= 0)
                                         or not np.all(np.isfinite(self._metric))):
            raise ValueError(f"metric: expected positive weights, one per query dimension, "
                             f"got {metric!r}")
        if int(spline_degree) != spline_degree or spline_degree < 0:
            raise ValueError(f"spline_degree: expected an integer >= 0, got {spline_degree}")
        self.spline_degree = int(spline_degree)
        self._examples: list[dict] = []
        self._prepared: dict | None = None

    # -- building the library ------------------------------------------------------------

    def add(self, query: ArrayLike, t: ArrayLike, y: ArrayLike, yd: ArrayLike | None = None,
            ydd: ArrayLike | None = None, cluster: Hashable | None = None) -> int:
        r"""Add one example movement; return its index.

        Parameters
        ----------
        query : array_like, shape (n,)
            The example's query point :math:`\mathbf{q}_k`.
        t : array_like, shape (T,)
            Sample times, strictly increasing; :math:`\tau_k = t_{T-1} - t_0`.
        y : array_like, shape (T, D)
            Positions; the goal :math:`g_k` is the last sample.
        yd, ydd : array_like, shape (T, D), optional
            Velocities and accelerations; by default finite differences of ``y``.
        cluster : hashable, optional
            Label of the example's cluster; queries blend within one cluster only.
        """
        first = self._examples[0] if self._examples else None
        q = as_vector(query, len(first["query"]) if first else np.size(query), "query")
        if self._metric is not None and len(self._metric) != len(q):
            raise ValueError(f"query: expected {len(self._metric)} coordinates like the "
                             f"metric, got {len(q)}")
        if first is not None and np.ndim(y) == 2 and np.shape(y)[1] != first["goal"].size:
            raise ValueError(f"y: expected {first['goal'].size} degrees of freedom like the "
                             f"library's examples, got {np.shape(y)[1]}")
        terms = demonstration_terms(t, y, yd, ydd, n_basis=self.n_basis,
                                    formulation=self.formulation, stiffness=self.stiffness,
                                    damping=self.damping, alpha_x=self.alpha_x)
        if first is not None and terms.goal.size != first["goal"].size:
            raise ValueError(f"y: expected {first['goal'].size} degrees of freedom like the "
                             f"library's examples, got {terms.goal.size}")
        self._examples.append(dict(query=q, tau=terms.tau, start=terms.start,
                                   goal=terms.goal, gram=pack(terms.gram), moment=terms.moment,
                                   energy=(terms.f_target ** 2).sum(axis=0), cluster=cluster))
        self._prepared = None
        return len(self._examples) - 1

    def __len__(self) -> int:
        return len(self._examples)

    # -- saving --------------------------------------------------------------------------

    #: The settings and the per-example terms (stacked over the examples) of :meth:`parameters`.
    SETTINGS = ("n_basis", "formulation", "kernel_width", "metric", "model", "alpha_x",
                "stiffness", "spline_degree")
    TERMS = ("query", "tau", "start", "goal", "gram", "moment", "energy")

    def parameters(self) -> dict:
        """Everything that defines the library, as arrays and plain values: its settings
        and its examples' terms stacked (``gram`` packed, see :mod:`._generalize_lwr`), so
        that :meth:`from_parameters` answers queries without the demonstrations.

        ``kernel_width`` is the width in use: a cross-validated one is kept, so the
        library read back does not cross-validate again (nor after more examples are
        added to it).  Cluster labels are saved when they are text (``cluster``).
        """
        settings = {"n_basis": self.n_basis, "formulation": self.formulation,
                    "kernel_width": self.kernel_width, "metric": self._metric,
                    "model": self.model, "alpha_x": self.alpha_x,
                    "stiffness": self.stiffness, "spline_degree": self.spline_degree}
        labels = [e["cluster"] for e in self._examples]
        if any(label is not None for label in labels) and not all(
                isinstance(label, str) for label in labels):
            raise ValueError("cluster: only text labels (or none) can be saved")
        terms = {key: np.array([e[key] for e in self._examples]) for key in self.TERMS}
        return {**settings, **terms, "cluster": None if labels[0] is None else np.array(labels)}

    @classmethod
    def from_parameters(cls, parameters: dict) -> ExampleLibrary:
        """The inverse of :meth:`parameters` (``ValueError`` naming an inconsistent entry)."""
        p = dict(parameters)
        unknown = sorted(set(p) - set(cls.SETTINGS) - set(cls.TERMS) - {"cluster"})
        if unknown:
            raise ValueError(f"{unknown[0]}: not a parameter of an ExampleLibrary")
        library = cls(**{key: p[key] for key in cls.SETTINGS if key in p})
        terms = {key: np.asarray(p[key], dtype=float) for key in cls.TERMS}
        labels = p.get("cluster")
        n, n_basis = len(terms["tau"]), library.n_basis
        n_query, n_dofs = (np.shape(terms[key])[-1] if np.ndim(terms[key]) == 2 else -1
                           for key in ("query", "goal"))
        shapes = {"query": (n, n_query), "tau": (n,), "start": (n, n_dofs),
                  "goal": (n, n_dofs), "gram": (n, n_basis * (n_basis + 1) // 2),
                  "moment": (n, n_basis, n_dofs), "energy": (n, n_dofs)}
        for key, shape in shapes.items():
            if terms[key].shape != shape or min(shape) < 1:
                raise ValueError(f"{key}: expected shape {shape}, got {terms[key].shape}")
        if labels is not None and np.shape(labels) != (n,):
            raise ValueError(f"cluster: expected {n} labels, got shape {np.shape(labels)}")
        if not np.all(terms["tau"] > 0.0):
            raise ValueError("tau: expected positive durations")
        for k in range(n):
            example = {key: terms[key][k] for key in cls.TERMS}
            example.update(tau=float(example["tau"]),
                           cluster=None if labels is None else str(labels[k]))
            library._examples.append(example)
        return library

    @property
    def kernel_width(self) -> float:
        """The kernel width in use (the cross-validated one when none was given)."""
        return self._prepare()["width"]

    # -- queries -------------------------------------------------------------------------

    def generalize(self, query: ArrayLike, cluster: Hashable | None = None) -> DMP:
        r"""The DMP for a new query point.

        Parameters
        ----------
        query : array_like, shape (n,)
            The query :math:`\mathbf{q}`.
        cluster : hashable, optional
            Blend within this cluster; by default the cluster of the nearest example.

        Returns
        -------
        DMP
            Weights from locally weighted regression (eq. 11), ``tau`` and goal from the
            B-spline maps (eq. 12-13); its default start is the start map's value.
        """
        prepared = self._prepared or self._prepare()
        q = self._as_query(query, prepared)
        weights, group = self._weights(q, cluster, prepared)
        tau, goal, start = self._maps(q, group)
        # A copy of a DMP made by the validating constructor, with the query's values:
        # the constructor's checks and basis set-up cost more than the rest of a query,
        # and everything else (basis, gains, formulation) is the library's.
        dmp = copy.copy(prepared["template"])
        dmp.weights, dmp.start, dmp.goal, dmp.tau = weights, start, goal, tau
        return dmp

    def covers(self, query: ArrayLike, cluster: Hashable | None = None) -> bool:
        """Whether some example's kernel support holds ``query`` (:meth:`generalize`
        needs one; outside every support a caller stands in the nearest example)."""
        prepared = self._prepared or self._prepare()
        q = self._as_query(query, prepared)
        data = prepared["data"]
        if cluster is None and len(data["labels"]) > 1:
            nearest, _ = prepared["all"].nearest(q, 1)
            cluster = data["labels"][data["codes"][nearest[0]]]
        group = prepared["clusters"][data["labels"][0] if cluster is None else cluster]
        return len(group.support.weights(q)[0]) > 0

    def cross_validate(self, widths: Sequence[float] | None = None
                       ) -> tuple[np.ndarray, np.ndarray]:
        r"""Leave-one-out score of kernel widths.

        Each example :math:`k` is predicted from the others of its cluster and scored by
        its own eq. 11 term :math:`\|\mathbf{X}_k \mathbf{w}_{-k}(\mathbf{q}_k) -
        \mathbf{f}_k\|^2`, evaluated from its normal-equation terms (no rollout); the
        score of a width is the sum over examples divided by :math:`\sum_k
        \|\mathbf{f}_k\|^2`, the relative forcing error.

        Parameters
        ----------
        widths : sequence of float, optional
            Candidates; by default :data:`WIDTH_FACTORS` times the smallest width at
            which every example has a neighbour in its cluster (clusters of one example
            are not scored).

        Returns
        -------
        widths, scores : arrays
            A width is scored ``inf`` when some example has no neighbour within it.
        """
        return self._cross_validate(self._stacked(), widths)

    def _cross_validate(self, data: dict, widths: Sequence[float] | np.ndarray | None
                        ) -> tuple[np.ndarray, np.ndarray]:
        groups = [np.flatnonzero(data["codes"] == c) for c in range(len(data["labels"]))]
        scored = [g for g in groups if len(g) > 1]
        if not scored:
            raise ValueError("kernel_width: cannot cross-validate with fewer than two "
                             "examples per cluster; give kernel_width")
        if widths is None:
            # The smallest width at which every example has a neighbour in its cluster.
            reach = 0.0
            for g in scored:
                support = KernelSupport(data["query"][g], data["scale"], 1.0)
                _, d = support.nearest_other(data["query"][g])
                reach = max(reach, float(d.max()))
            widths = reach * 1.0001 * WIDTH_FACTORS
        widths = np.array([positive(w, "widths") for w in widths])
        scores = np.array([self._loo_score(w, scored, data) for w in widths])
        return widths, scores

    # -- internals -----------------------------------------------------------------------

    def _loo_score(self, width: float, groups: list[np.ndarray], data: dict) -> float:
        total = 0.0
        for g in groups:
            support = KernelSupport(data["query"][g], data["scale"], width)
            for i, k in enumerate(g):
                index, kernel = support.weights(data["query"][k], exclude=i)
                if len(index) == 0:
                    return np.inf
                w = self._solve(data["query"][k], g[index], kernel, support, data)
                total += residual(w, data["gram"][k], data["moment"][k], data["energy"][k])
        return total / float(data["energy"].sum())

    def _solve(self, q: np.ndarray, index: np.ndarray, kernel: np.ndarray,
               support: KernelSupport, data: dict) -> np.ndarray:
        """Forcing weights (N, D) from the examples ``index`` with kernel weights ``kernel``."""
        gram, moment = data["gram"][index], data["moment"][index]
        order = ORDERS[self.model]
        if order:
            offsets = support.offsets(q, data["query"][index])
            weights = blend(equivalent_kernel(kernel, offsets, order), gram, moment)
            if weights is not None:
                return weights
            # The equivalent kernel's negative weights made the system indefinite (very
            # unequal examples): the locally constant model is always well posed.
        weights = blend(kernel, gram, moment)
        assert weights is not None, "non-negative kernel weights give a definite system"
        return weights

    def _weights(self, q: np.ndarray, cluster: Hashable | None, prepared: dict
                 ) -> tuple[np.ndarray, _Cluster]:
        data = prepared["data"]
        if cluster is None and len(data["labels"]) == 1:
            label = data["labels"][0]
        elif cluster is None:
            nearest, _ = prepared["all"].nearest(q, 1)
            label = data["labels"][data["codes"][nearest[0]]]
        elif cluster in prepared["clusters"]:
            label = cluster
        else:
            raise ValueError(f"cluster: no example has the label {cluster!r}; labels are "
                             f"{sorted(map(repr, prepared['clusters']))}")
        group = prepared["clusters"][label]
        index, kernel = group.support.weights(q)
        if len(index) == 0:
            near, dist = group.support.nearest(q, 3)
            names = ", ".join(
                f"#{k} at {np.round(data['query'][k], 4).tolist()} (distance {d:.4g})"
                for k, d in zip(group.members[near], dist, strict=True))
            raise ValueError(f"query: {np.round(q, 4).tolist()} is outside the kernel support "
                             f"(width {prepared['width']:.4g}) of every example"
                             f"{'' if label is None else f' of cluster {label!r}'}; "
                             f"nearest examples: {names}")
        return self._solve(q, group.members[index], kernel, group.support, data), group

    def _maps(self, q: np.ndarray, group: _Cluster) -> tuple[float, np.ndarray, np.ndarray]:
        values = group.spline(q[np.newaxis])[0]
        n_dofs = (len(values) - 1) // 2
        tau = float(values[0])
        if tau <= 0.0:
            raise ValueError(f"query: {np.round(q, 4).tolist()} is so far outside the "
                             f"examples that the duration map gives tau = {tau:.4g} <= 0")
        return tau, values[1:1 + n_dofs], values[1 + n_dofs:]

    def _as_query(self, query: ArrayLike, prepared: dict) -> np.ndarray:
        return as_vector(query, prepared["data"]["query"].shape[1], "query")

    def _stacked(self) -> dict:
        if not self._examples:
            raise ValueError("the library has no examples: add() some first")
        ex = self._examples
        query = np.array([e["query"] for e in ex])
        labels = list(dict.fromkeys(e["cluster"] for e in ex))
        codes = np.array([labels.index(e["cluster"]) for e in ex])
        return dict(query=query, labels=labels, codes=codes,
                    scale=self._metric if self._metric is not None else np.ones(query.shape[1]),
                    gram=np.array([e["gram"] for e in ex]),
                    moment=np.array([e["moment"] for e in ex]),
                    energy=np.array([e["energy"] for e in ex]),
                    maps=np.array([np.concatenate([[e["tau"]], e["goal"], e["start"]])
                                   for e in ex]))

    def _prepare(self) -> dict:
        """Stack the examples and build the search structures, once per change."""
        if self._prepared is not None:
            return self._prepared
        data = self._stacked()
        width = self._kernel_width
        if width is None:
            width = best_width(*self._cross_validate(data, None))
        clusters = {}
        for code, label in enumerate(data["labels"]):
            members = np.flatnonzero(data["codes"] == code)
            clusters[label] = _Cluster(members, data["query"][members], data["scale"], width,
                                       data["maps"][members], self.spline_degree)
        n_dofs = data["moment"].shape[2]
        template = DMP(np.zeros((self.n_basis, n_dofs)), np.zeros(n_dofs), np.zeros(n_dofs),
                       1.0, formulation=self.formulation, alpha_x=self.alpha_x,
                       stiffness=self.stiffness, damping=self.damping)
        self._prepared = dict(data=data, width=width, clusters=clusters, template=template,
                              all=KernelSupport(data["query"], data["scale"], width))
        return self._prepared
