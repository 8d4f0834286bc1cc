"""A primitive's movement as one executable Cartesian DMP: demo, saved dmp, or examples."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.dmp import CartesianDMP
from oacplan.errors import InputError
from oacplan.oac import load_library
from oacplan.oac.demonstration import read_demonstration
from oacplan.oac.learn import learn_movement
from oacplan.oac.learned import LearnedMovement

from oac_helpers import LIBRARY, where

GRASP_HEIGHT = 0.045      # m: the teacher grasps a cup at half its 9 cm height


@pytest.fixture(scope="module")
def grasp_cup():
    return LearnedMovement(load_library(LIBRARY).variants["grasp_cup"].movement)


def closing_point(demo):
    """Where the hand is when the fingers start to close."""
    closing = np.flatnonzero(demo.gripper < demo.gripper[0] - 0.002)[0]
    return demo.position[closing - 1]


def test_examples_reproduce_themselves_at_their_query_points(grasp_cup):
    assert grasp_cup.query_size == 2
    for example in grasp_cup.movement.examples[::2]:
        recorded = read_demonstration(example.file)
        # a perceived position has a z: the leading coordinates are the query
        generalized = grasp_cup.reference([*example.query, 0.0])
        # LWR is a regression: with a kernel wider than the examples' spacing it blends
        # the neighbours' paths (their via points vary by 5 mm, their tempo by 10 %), but
        # where the fingers close and where the movement ends are the example's
        assert abs(generalized.t[-1] / recorded.t[-1] - 1.0) < 0.05   # tau, eq. 12
        np.testing.assert_allclose(generalized.position[-1], recorded.position[-1], atol=5e-4)
        np.testing.assert_allclose(closing_point(generalized), closing_point(recorded),
                                   atol=2e-3)
        assert abs(generalized.orientation[-1] @ recorded.orientation[-1]) > 1 - 1e-6

@pytest.mark.parametrize("xy", [(0.46, 0.04), (0.55, -0.05), (0.44, -0.06)])
def test_examples_generalize_to_the_grasp_point_between_them(grasp_cup, xy):
    dmp = grasp_cup.dmp(xy)
    assert isinstance(dmp, CartesianDMP)
    np.testing.assert_allclose(closing_point(grasp_cup.reference(xy)), [*xy, GRASP_HEIGHT],
                               atol=2e-3)


def test_a_single_demonstration_or_its_saved_dmp(workspace):
    library = workspace.root / "library"
    movement = load_library(library).variants["pour"].movement
    demo = read_demonstration(movement.demo)
    learned = LearnedMovement(movement)
    direct = CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None])
    # the shipped DMP was fitted on another machine: equal to the fit here up to the
    # rounding of a least-squares solve (1e-12 relative seen between BLAS kernels)
    weights = direct.linear.weights
    np.testing.assert_allclose(learned.dmp().linear.weights, weights, rtol=0.0,
                               atol=1e-9 * np.abs(weights).max())
    np.testing.assert_array_equal(learned.reference().position, demo.position)
    assert learned.query_size is None and learned.dmp([1.0, 2.0]) is learned.dmp()
    # the saved DMP is used, with its own basis
    learn_movement(movement.demo, library, "pour", n_basis=20)
    movement = load_library(library).variants["pour"].movement
    assert LearnedMovement(movement).dmp().linear.n_basis == 20


def test_bad_queries_and_dmp_files(grasp_cup, workspace):
    with pytest.raises(ValueError, match="query: this movement is generalized from examples"):
        grasp_cup.dmp()
    with pytest.raises(ValueError, match="query: expected at least 2 finite coordinates"):
        grasp_cup.dmp([0.5])
    path = workspace.root / "library" / "dmps" / "pour.npz"
    path.write_bytes(b"PK\x03\x04 a truncated archive")
    movement = load_library(workspace.root / "library").variants["pour"].movement
    text = (workspace.root / "library" / "primitives" / "pour.yaml").read_text()
    line, column = where(text, "../dmps/pour.npz")
    with pytest.raises(InputError, match=rf"pour.yaml:{line}:{column}: movement: DMP file "
                                         r".*pour.npz: cannot be read"):
        LearnedMovement(movement).dmp()
