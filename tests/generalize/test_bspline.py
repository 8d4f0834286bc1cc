"""The B-spline maps of Ude eq. 12-14 against independent truth: SciPy's basis, exact
reproduction of polynomials the spline space contains, and the error on a smooth function."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from oacplan.dmp._bspline import TensorBSpline, bspline_basis, clamped_knots


@pytest.mark.parametrize("degree", [0, 1, 2, 3, 5])
def test_basis_matches_scipy_inside_and_outside_the_knots(degree):
    knots = clamped_knots(np.linspace(-1.0, 2.0, 11), 9 if degree < 5 else 10, degree)
    x = np.linspace(-1.5, 2.5, 57)
    inside = (x >= -1.0) & (x < 2.0)
    ours = bspline_basis(x, knots, degree)
    theirs = BSpline.design_matrix(x, knots, degree, extrapolate=True).toarray()
    np.testing.assert_allclose(ours[inside], theirs[inside], atol=1e-13)
    # Outside the knot range both continue the end polynomial pieces.
    np.testing.assert_allclose(ours, theirs, atol=1e-10)
    np.testing.assert_allclose(ours.sum(axis=1), 1.0, atol=1e-12)


@pytest.mark.parametrize("n_dims", [1, 2, 3])
def test_cubic_tensor_spline_reproduces_a_cubic_exactly(n_dims):
    # A polynomial of degree <= 3 in each coordinate lies in the spline space, so the
    # least-squares fit (eq. 14) must return it everywhere, not only at the data.
    axes = [np.linspace(0.0, 1.0, 6)] * n_dims
    points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, n_dims)

    def f(p):
        return np.stack([np.prod(1.0 + p + 0.5 * p ** 3, axis=1), p[:, 0] ** 2], axis=1)

    spline = TensorBSpline.fit(points, f(points))
    probe = np.random.default_rng(1).uniform(-0.1, 1.1, (40, n_dims))
    np.testing.assert_allclose(spline(probe), f(probe), atol=1e-10)
    np.testing.assert_allclose(spline(probe), spline.design_matrix(probe) @ spline.coefficients,
                               atol=1e-12)


def test_smooth_function_error_is_fourth_order_on_the_grid():
    # Cubic splines approximate a smooth function with error O(h^4): halving the grid
    # spacing divides the error by about 16.
    def f(p):
        return (np.sin(3.0 * p[:, 0]) * np.cos(2.0 * p[:, 1]))[:, None]

    probe = np.random.default_rng(2).uniform([0.2, -0.5], [0.6, 0.3], (300, 2))
    errors = []
    for n in (5, 9, 17):
        x, y = np.meshgrid(np.linspace(0.2, 0.6, n), np.linspace(-0.5, 0.3, 2 * n - 1),
                           indexing="ij")
        points = np.stack([x.ravel(), y.ravel()], axis=1)
        errors.append(np.abs(TensorBSpline.fit(points, f(points))(probe) - f(probe)).max())
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(rates > 3.5), (errors, rates)


def test_one_site_gives_a_constant_and_scattered_points_a_least_squares_fit():
    constant = TensorBSpline.fit(np.array([[0.3, 0.4]]), np.array([[2.0, -1.0]]))
    np.testing.assert_allclose(constant(np.array([[5.0, -3.0]])), [[2.0, -1.0]])
    rng = np.random.default_rng(3)
    points = rng.uniform(0, 1, (200, 2))
    values = (1.0 + points[:, :1] - 2.0 * points[:, 1:]) + 1e-3 * rng.standard_normal((200, 1))
    fit = TensorBSpline.fit(points, values)
    assert fit.coefficients.shape[0] < len(points)          # a fit, not an interpolation
    probe = rng.uniform(0.1, 0.9, (50, 2))
    np.testing.assert_allclose(fit(probe)[:, 0], 1.0 + probe[:, 0] - 2.0 * probe[:, 1],
                               atol=2e-3)
