"""Clusters are never blended (Ude section 5), and bad input is a clear ValueError."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.dmp import ExampleLibrary
from oacplan.reproduce._minimum_jerk import minimum_jerk

OBSTACLE = np.array([0.5, 0.0])


def detour(goal_y: float, side: float, n: int = 201):
    """A 1 s planar reach from the origin to (1, goal_y) passing the obstacle at (0.5, 0)
    on the side ``side`` (+1 above, -1 below)."""
    t = np.linspace(0.0, 1.0, n)
    p = minimum_jerk(np.zeros(2), np.array([1.0, goal_y]), 1.0, t)[0]
    p[:, 1] += side * 0.3 * np.sin(np.pi * t) ** 2
    return t, p


def clearance(y: np.ndarray) -> float:
    return float(np.linalg.norm(y - OBSTACLE, axis=1).min())


@pytest.fixture()
def sides():
    """Examples passing above (goals 0.05, 0.15, 0.25) and below (-0.05, -0.15, -0.25)."""
    labelled, unlabelled = ExampleLibrary(n_basis=30), ExampleLibrary(n_basis=30,
                                                                        model="constant")
    for g in (0.05, 0.15, 0.25):
        for side, label in ((1.0, "above"), (-1.0, "below")):
            t, y = detour(side * g, side)
            labelled.add([side * g], t, y, cluster=label)
            unlabelled.add([side * g], t, y)
    return labelled, unlabelled


def test_a_query_between_clusters_stays_on_one_side(sides):
    labelled, unlabelled = sides
    for example_clearance in (clearance(detour(0.05, 1.0)[1]), clearance(detour(-0.05, -1.0)[1])):
        assert example_clearance > 0.2
    # Without labels the blend of the two sides runs into the obstacle ...
    blended = unlabelled.generalize([0.0]).rollout(0.005)
    assert clearance(blended.y) < 0.1
    # ... with labels the query blends within the nearest cluster only.
    for query, side in ((0.02, 1.0), (-0.02, -1.0)):
        y = labelled.generalize([query]).rollout(0.005).y
        assert clearance(y) > 0.2
        assert np.sign(y[len(y) // 2, 1]) == side
    y = labelled.generalize([0.02], cluster="below").rollout(0.005).y
    assert y[len(y) // 2, 1] < -0.2


def library_of_two(**options) -> ExampleLibrary:
    library = ExampleLibrary(n_basis=20, kernel_width=0.2, **options)
    for g in (0.1, 0.3):
        library.add([g, 0.0], *detour(g, 1.0))
    return library


def test_bad_queries_name_the_problem():
    library = library_of_two()
    with pytest.raises(ValueError, match=r"query: expected a vector of length 2, got "
                                         r"shape \(3,\)"):
        library.generalize([0.1, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"query: expected a vector of length 2, got "
                                         r"shape \(1, 2\)"):
        library.generalize([[0.1, 0.0]])
    with pytest.raises(ValueError, match=r"query: expected finite values"):
        library.generalize([np.nan, 0.0])
    with pytest.raises(ValueError, match=r"outside the kernel support \(width 0.2\) of every "
                                         r"example; nearest examples: #1 at \[0.3, 0.0\] "
                                         r"\(distance 0.7\), #0 at \[0.1, 0.0\]"):
        library.generalize([1.0, 0.0])
    with pytest.raises(ValueError, match=r"cluster: no example has the label 'left'"):
        library.generalize([0.2, 0.0], cluster="left")


def test_bad_examples_and_options_name_the_argument():
    library = library_of_two()
    t, y = detour(0.2, 1.0)
    with pytest.raises(ValueError, match=r"y: expected 2 degrees of freedom like the "
                                         r"library's examples, got 3"):
        library.add([0.2, 0.0], t, np.c_[y, y[:, :1]])
    with pytest.raises(ValueError, match=r"query: expected a vector of length 2"):
        library.add([0.2], t, y)
    with pytest.raises(ValueError, match=r"^t: expected strictly increasing"):
        library.add([0.2, 0.0], t[::-1], y)
    with pytest.raises(ValueError, match=r"^y: expected an array of shape \(201, D\)"):
        library.add([0.2, 0.0], t, y[:-1])
    assert len(library) == 2                      # nothing half-added
    for options, message in (({"model": "cubic"}, r"model: expected one of"),
                             ({"kernel_width": -1.0}, r"kernel_width: expected a finite pos"),
                             ({"formulation": "x"}, r"formulation: expected one of"),
                             ({"metric": [1.0, 0.0]}, r"metric: expected positive weights")):
        with pytest.raises(ValueError, match=message):
            ExampleLibrary(**options)
    with pytest.raises(ValueError, match=r"the library has no examples"):
        ExampleLibrary().generalize([0.0])
    lonely = ExampleLibrary()
    lonely.add([0.1], t, y)
    with pytest.raises(ValueError, match=r"kernel_width: cannot cross-validate"):
        lonely.generalize([0.1])


def test_metric_weights_stretch_the_distance():
    # With a_2 = 10 the second coordinate counts ten times: an example 0.05 away in it
    # is outside a 0.2 kernel.
    library = ExampleLibrary(n_basis=20, kernel_width=0.2, metric=[1.0, 10.0])
    library.add([0.1, 0.0], *detour(0.1, 1.0))
    library.add([0.1, 0.05], *detour(0.15, 1.0))
    with pytest.raises(ValueError, match=r"#0 at \[0.1, 0.0\] \(distance 0.3\)"):
        library.generalize([0.1, -0.03])
    assert library.generalize([0.1, 0.0]).goal[1] == pytest.approx(0.1)
