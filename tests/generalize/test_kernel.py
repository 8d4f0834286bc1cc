"""Tricube kernel (Ude eq. 16), weighted metric (eq. 17), support search and the
equivalent kernel of local polynomial regression."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from oacplan.dmp._generalize_kernel import KernelSupport, tricube, weighted_distance
from oacplan.dmp._generalize_lwr import equivalent_kernel


def test_tricube_values_support_and_smoothness():
    assert tricube(0.0) == 1.0
    np.testing.assert_allclose(tricube([0.5, -0.5]), (1 - 0.125) ** 3)
    np.testing.assert_array_equal(tricube([1.0, -1.0, 1.5, 10.0]), 0.0)
    d = np.linspace(0.0, 1.0, 1001)
    assert np.all(np.diff(tricube(d)) < 0.0)                    # strictly decreasing
    # First and second derivatives vanish at the border of the support (eq. 16: "a
    # continuous first and second derivative"): K ~ (3 (1 - d))^3 near d = 1.
    h = 1e-3
    assert tricube(1.0 - h) == pytest.approx((1 - (1 - h) ** 3) ** 3)
    assert tricube(1.0 - h) / h ** 2 < 0.03


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(-10, 10), min_size=9, max_size=9),
       st.lists(st.floats(0.1, 10), min_size=3, max_size=3))
def test_weighted_distance_is_a_metric(values, scale):
    a, b, c = np.array(values).reshape(3, 3)
    scale = np.array(scale)
    assert weighted_distance(a, a, scale) == 0.0
    assert weighted_distance(a, b, scale) == pytest.approx(weighted_distance(b, a, scale))
    assert (weighted_distance(a, c, scale)
            <= weighted_distance(a, b, scale) + weighted_distance(b, c, scale) + 1e-9)
    # D = diag(a_i): scaling a coordinate's weight is scaling that coordinate.
    assert weighted_distance(a, b, scale) == pytest.approx(
        np.linalg.norm((a - b) * scale))


def test_support_finds_exactly_the_examples_inside_the_kernel():
    rng = np.random.default_rng(4)
    points = rng.uniform(-1, 1, (500, 3))
    scale = np.array([1.0, 2.0, 0.5])
    support = KernelSupport(points, scale, width=0.3)
    for query in rng.uniform(-1, 1, (20, 3)):
        index, kernel = support.weights(query)
        d = weighted_distance(query, points, scale) / 0.3
        expected = np.flatnonzero(d < 1.0)
        np.testing.assert_array_equal(np.sort(index), expected)
        np.testing.assert_allclose(kernel, tricube(d[index]), rtol=1e-12)
        near, dist = support.nearest(query, 3)
        np.testing.assert_array_equal(near, np.argsort(d)[:3])
        np.testing.assert_allclose(dist, np.sort(d)[:3] * 0.3)
    index, _ = support.weights(points[7], exclude=7)
    assert 7 not in index


def test_support_is_the_k_d_trees_to_the_bit():
    # truth: scipy.spatial.cKDTree, which found the support before; examples put within
    # a few rounding steps of the support's border included
    from scipy.spatial import cKDTree
    rng = np.random.default_rng(5)
    for trial in range(300):
        n, count = int(rng.integers(1, 4)), int(rng.integers(2, 40))
        points = rng.uniform(-1, 1, (count, n))
        query = rng.uniform(-1, 1, n)
        if trial % 2:
            k = rng.integers(count)
            offset = points[k] - query
            points[k] = query + offset / np.sqrt(np.sum(offset * offset)) * (
                1.0 + rng.integers(-3, 4) * 2.2e-16)
        support, tree = KernelSupport(points, np.ones(n), 1.0), cKDTree(points)
        index, _ = support.weights(query)
        inside = tree.query_ball_point(query, 1.0, return_sorted=True)
        assert set(index) <= set(inside)          # those inside with a non-zero weight
        assert all(tricube(np.linalg.norm(points[i] - query)) == 0.0 or i in index
                   for i in inside)
        near, distance = support.nearest(query, min(3, count))
        tree_distance, tree_near = tree.query(query, k=min(3, count))
        np.testing.assert_array_equal(distance, tree_distance)
        np.testing.assert_array_equal(near, tree_near)
        other, gap = support.nearest_other(points)
        np.testing.assert_array_equal(gap, tree.query(points, k=2)[0][:, 1])


def test_large_libraries_search_a_tree_with_the_same_results(monkeypatch):
    import oacplan.dmp._generalize_kernel as kernel
    rng = np.random.default_rng(6)
    points = rng.uniform(-1, 1, (kernel.TREE_SIZE + 50, 2))
    with_tree = KernelSupport(points, np.array([1.0, 2.0]), 0.2)
    monkeypatch.setattr(kernel, "TREE_SIZE", len(points))
    scanned = KernelSupport(points, np.array([1.0, 2.0]), 0.2)
    assert with_tree._tree is not None and scanned._tree is None
    for query in rng.uniform(-1, 1, (50, 2)):
        for a, b in zip(with_tree.weights(query, exclude=3), scanned.weights(query, exclude=3),
                        strict=True):
            np.testing.assert_array_equal(a, b)
        for a, b in zip(with_tree.nearest(query), scanned.nearest(query), strict=True):
            np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(with_tree.nearest_other(points[:20])[1],
                                  scanned.nearest_other(points[:20])[1])


@pytest.mark.parametrize("order", [1, 2])
def test_equivalent_kernel_reproduces_polynomials_of_its_order(order):
    # sum_k l_k p(q_k) = p(q) for every polynomial of the model's order (up to the small
    # slope ridge): what removes the constant model's bias.
    rng = np.random.default_rng(5)
    offsets = rng.uniform(-0.7, 0.7, (30, 2))
    kernel = tricube(np.linalg.norm(offsets, axis=1))
    weights = equivalent_kernel(kernel, offsets, order) / kernel.sum()
    assert weights.sum() == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(weights @ offsets, 0.0, atol=2e-3)
    if order == 2:
        np.testing.assert_allclose(weights @ (offsets[:, 0] * offsets[:, 1]), 0.0, atol=2e-3)
        np.testing.assert_allclose(weights @ offsets ** 2, 0.0, atol=2e-3)
    constant = kernel / kernel.sum()
    assert np.abs(constant @ offsets).max() > 1e-2        # the constant model is biased
    np.testing.assert_array_equal(equivalent_kernel(kernel, offsets, 0), kernel)


def test_best_width_takes_the_middle_of_exact_ties():
    from oacplan.dmp._example_library import best_width
    widths = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    assert best_width(widths, np.array([3.0, 2.0, 2.0, 2.0, 4.0])) == 3.0
    assert best_width(widths, np.array([3.0, 2.0, 2.5, 2.0 * (1 + 1e-6), 4.0])) == 2.0


def test_blend_and_residual_from_packed_terms_match_the_raw_least_squares():
    from oacplan.dmp._generalize_lwr import blend, pack, residual
    rng = np.random.default_rng(6)
    design = rng.standard_normal((3, 80, 12))
    targets = rng.standard_normal((3, 80, 2))
    gram = pack(np.einsum("sti,stj->sij", design, design))
    moment = np.einsum("sti,std->sid", design, targets)
    kernel = np.array([0.2, 1.0, 0.5])
    stacked = np.concatenate(np.sqrt(kernel)[:, None, None] * design)
    direct = np.linalg.lstsq(stacked, np.concatenate(np.sqrt(kernel)[:, None, None] * targets),
                             rcond=None)[0]
    weights = blend(kernel, gram, moment)
    np.testing.assert_allclose(weights, direct, rtol=1e-8, atol=1e-10)
    for k in range(3):
        truth = np.sum((design[k] @ weights - targets[k]) ** 2)
        assert residual(weights, gram[k], moment[k], (targets[k] ** 2).sum(axis=0)) == \
            pytest.approx(truth, rel=1e-9)
    # Negative equivalent-kernel weights can make the blend indefinite: reported as None.
    assert blend(np.array([1.0, -2.0, 0.1]), gram, moment) is None
