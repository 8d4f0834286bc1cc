"""ExampleLibrary (Ude section 3) against independent truth: eq. 11 solved directly
from the raw samples, movement families the local models must reproduce exactly, the
ideal minimum-jerk reach, and the baselines the paper compares with."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.dmp import DMP, ExampleLibrary
from oacplan.dmp._basis import basis_centres, basis_matrix, basis_widths
from oacplan.dmp._canonical import phase
from oacplan.dmp._formulation import DEFAULT_STIFFNESS, critical_damping, forcing_targets
from oacplan.dmp._generalize_kernel import tricube
from oacplan.reproduce import reaching
from oacplan.reproduce._minimum_jerk import minimum_jerk
from oacplan.reproduce._planar_arm import PlanarArm

ARM = PlanarArm(reaching.LIMBS)
DT = reaching.DT


@pytest.fixture(scope="module")
def reach_library():
    return reaching.build_library(ARM, reaching.grid(reaching.CORNERS, 0.1))


def joint_error(trajectory, goal) -> float:
    """Average joint error (deg, eq. 18) against the ideal reach to ``goal``."""
    ideal = ARM.inverse(minimum_jerk(reaching.START, goal, reaching.duration(goal),
                                     trajectory.t)[0])
    return float(np.degrees(np.linalg.norm(trajectory.y - ideal, axis=1)).mean())


def point_path(goal: np.ndarray, total: float, t: np.ndarray) -> np.ndarray:
    """A curved reach of a point in len(goal) dimensions: minimum jerk plus a bump whose
    size is not proportional to the goal (so no formulation generalizes it exactly)."""
    p = minimum_jerk(np.zeros(len(goal)), goal, total, t)[0]
    bump = np.sin(np.pi * np.clip(t / total, 0.0, 1.0)) ** 3
    return p + 0.2 * bump[:, None] * (0.5 + np.roll(goal, 1) ** 2)


def point_reach(goal: np.ndarray, total: float, dt: float = 0.005):
    """Times (ending exactly at ``total``) and positions of :func:`point_path`."""
    t = np.linspace(0.0, total, int(round(total / dt)) + 1)
    return t, point_path(goal, total, t)


@pytest.mark.parametrize("formulation", ["ude", "pastor", "schaal"])
def test_weights_equal_eq11_solved_from_the_raw_samples(formulation):
    library = ExampleLibrary(n_basis=20, formulation=formulation, kernel_width=0.25,
                             model="constant")
    goals = reaching.grid((np.array([0.3, -0.2]), np.array([0.5, 0.0])), 0.1)
    demos = [reaching.example(ARM, g) for g in goals]
    for g, demo in zip(goals, demos, strict=True):
        library.add(g, *demo)
    query = np.array([0.43, -0.08])
    # Ude eq. 11 directly: stack sqrt(K_k) X_k and sqrt(K_k) f_k over the examples.
    centres = basis_centres(20, library.alpha_x)
    rows, targets = [], []
    for g, (t, y, yd, ydd) in zip(goals, demos, strict=True):
        kernel = tricube(np.linalg.norm(g - query) / 0.25)
        tau = t[-1]
        x = phase(t, tau, library.alpha_x)
        rows.append(np.sqrt(kernel) * basis_matrix(x, centres, basis_widths(centres)))
        targets.append(np.sqrt(kernel) * forcing_targets(
            formulation, y[-1] - y, y[-1] - y[0], yd, ydd, x[:, None], tau, DEFAULT_STIFFNESS,
            critical_damping(DEFAULT_STIFFNESS)))
    direct = np.linalg.lstsq(np.concatenate(rows), np.concatenate(targets), rcond=None)[0]
    np.testing.assert_allclose(library.generalize(query).weights, direct, rtol=1e-6,
                               atol=1e-6 * np.abs(direct).max())


@pytest.mark.parametrize("model, power", [("linear", 1), ("quadratic", 2)])
def test_local_model_reproduces_a_family_of_its_order_exactly(model, power):
    # Equal durations share X_k, and the targets of Ude eq. 9 are linear in the
    # trajectory: a family y_q = (1 + c q^p) y_ref has weights polynomial of order p in
    # q, which the local model of that order reproduces at any query, the paper's
    # constant model only approximately.
    t, reference = point_reach(np.array([0.4, -0.3]), 1.0)

    def family(q):
        return (1.0 + 0.8 * q ** power) * reference

    libraries = {m: ExampleLibrary(n_basis=30, kernel_width=0.5, model=m)
                 for m in ("constant", model)}
    for q in np.linspace(0.0, 1.0, 6):
        for library in libraries.values():
            library.add([q], t, family(q))
    for q in (0.13, 0.37, 0.91):
        truth = DMP.learn(t, family(q), n_basis=30, formulation="ude").rollout(0.005).y
        errors = {m: np.abs(lib.generalize([q]).rollout(0.005).y - truth).max()
                  for m, lib in libraries.items()}
        # Exact up to the slope ridge (a relative 1e-3 shrinkage of the slopes).
        assert errors[model] < 1e-2 * errors["constant"], errors


def test_an_example_is_reproduced_at_its_own_query_point(reach_library):
    for goal in (np.array([0.2, -0.5]), np.array([0.4, -0.1]), np.array([0.6, 0.3])):
        t, y, _, _ = reaching.example(ARM, goal)
        trajectory = reach_library.generalize(goal).rollout(DT)
        n = len(trajectory.t)
        np.testing.assert_allclose(trajectory.t, t[:n])
        assert len(t) - n <= 1                    # tau(q_k) = tau_k to a fraction of dt
        error = np.degrees(np.linalg.norm(trajectory.y - y[:n], axis=1))
        assert error.mean() < 0.05 and error.max() < 0.2, (error.mean(), error.max())


def test_interpolation_beats_the_nearest_example_and_one_dmp(reach_library):
    centre = reaching.learn(ARM, np.array([0.4, -0.1]))
    for query in (np.array([0.25, 0.05]), np.array([0.45, -0.35]), np.array([0.53, 0.17])):
        generalized = reach_library.generalize(query)
        ours = joint_error(generalized.rollout(DT), query)
        nearest = reaching.learn(ARM, np.round(query, 1))
        alone = joint_error(nearest.rollout(DT, goal=generalized.goal, tau=generalized.tau),
                            query)
        single = joint_error(centre.rollout(DT, goal=generalized.goal, tau=generalized.tau),
                             query)
        assert ours < 0.25 * alone < single, (ours, alone, single)
        assert ours < 0.24                         # the paper's average LWR error


def test_cross_validated_width_is_sensible(reach_library):
    widths, scores = reach_library.cross_validate()
    chosen = reach_library.kernel_width
    assert scores[widths == chosen][0] == scores.min()
    assert 0.1 <= widths[0] < chosen < widths[-1]   # not at the border of the range
    queries = reaching.grid(reaching.CORNERS, 0.2, offset=0.05)
    errors = []
    for width in widths:
        library = reaching.build_library(ARM, reaching.grid(reaching.CORNERS, 0.1),
                                         kernel_width=width)
        errors.append(np.mean([joint_error(library.generalize(q).rollout(DT), q)
                               for q in queries]))
    errors = np.array(errors)
    assert errors[widths == chosen][0] <= 1.6 * errors.min(), np.c_[widths, errors]
    assert errors[widths == chosen][0] < 0.2 * errors.max()


@pytest.mark.parametrize("n_dims, formulation", [(1, "ude"), (1, "pastor"), (3, "ude")])
def test_query_spaces_of_one_and_three_dimensions(n_dims, formulation):
    rng = np.random.default_rng(n_dims)
    if n_dims == 1:
        goals = rng.uniform(0.2, 1.0, (8, 1))
    else:
        axis = np.linspace(0.2, 1.0, 5)
        goals = np.stack(np.meshgrid(axis, axis, axis), axis=-1).reshape(-1, 3)
    library = ExampleLibrary(n_basis=30, formulation=formulation)
    for goal in goals:
        library.add(goal, *point_reach(goal, 0.5 + 0.5 * np.linalg.norm(goal)))
    for query in rng.uniform(0.35, 0.85, (5, n_dims)):
        total = 0.5 + 0.5 * np.linalg.norm(query)
        dmp = library.generalize(query)
        assert dmp.tau == pytest.approx(total, rel=2e-3)
        trajectory = dmp.rollout(0.005)
        truth = point_path(query, total, trajectory.t)
        nearest = goals[np.argmin(np.linalg.norm(goals - query, axis=1))]
        alone = DMP.learn(*point_reach(nearest, 0.5 + 0.5 * np.linalg.norm(nearest)),
                          n_basis=30, formulation=formulation).rollout(0.005, goal=dmp.goal,
                                                                       tau=dmp.tau)
        assert np.abs(trajectory.y - truth).max() < 0.5 * np.abs(alone.y - truth).max()


def test_generalized_dmp_is_the_dmp_its_constructor_makes(reach_library):
    # generalize() copies a template DMP for speed; it must equal a DMP built by the
    # validating constructor from the same parameters, attribute by attribute.
    query = np.array([0.31, -0.22])
    dmp = reach_library.generalize(query)
    built = DMP(**dmp.parameters())
    assert vars(dmp).keys() == vars(built).keys()
    for name, value in vars(built).items():
        np.testing.assert_array_equal(getattr(dmp, name), value, err_msg=name)
    other = reach_library.generalize(np.array([0.5, 0.1]))
    assert not np.shares_memory(other.weights, dmp.weights)
    assert not np.array_equal(other.goal, dmp.goal)


def test_a_saved_library_answers_queries_as_the_one_it_was_saved_from(reach_library,
                                                                      tmp_path):
    # truth: the library that learned the examples; the one read back from its
    # parameters (and an NPZ file) never sees a demonstration and must give the same DMPs
    from oacplan.dmp._io import read_npz, write_npz
    parameters = reach_library.parameters()
    write_npz(tmp_path / "library.npz", "ExampleLibrary",
              {k: v for k, v in parameters.items() if v is not None})
    loaded = ExampleLibrary.from_parameters(read_npz(tmp_path / "library.npz",
                                                     "ExampleLibrary"))
    assert len(loaded) == len(reach_library)
    assert loaded.kernel_width == reach_library.kernel_width       # not cross-validated
    for query in ([0.31, -0.22], [0.5, 0.1]):
        a, b = reach_library.generalize(query), loaded.generalize(query)
        for key, value in a.parameters().items():
            np.testing.assert_array_equal(getattr(b, key), value, err_msg=key)
    with pytest.raises(ValueError, match=r"^moment: expected shape \(\d+, 50, 2\)"):
        ExampleLibrary.from_parameters({**parameters, "moment": parameters["moment"][:, :3]})
    with pytest.raises(ValueError, match=r"^tau: expected positive durations"):
        ExampleLibrary.from_parameters({**parameters, "tau": -parameters["tau"]})
    with pytest.raises(ValueError, match=r"^weights: not a parameter of an ExampleLibrary"):
        ExampleLibrary.from_parameters({**parameters, "weights": 1.0})
