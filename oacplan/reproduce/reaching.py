"""Ude et al., section 4.1 and Tables 1-2: generalizing reaching movements.

A planar two-link arm (limb lengths 0.655 m + 0.655 m = 1.31 m, the paper's sum) makes
minimum-jerk Cartesian reaches from one start to the 45 points of a 0.1 m grid over
(0.2, -0.5)-(0.6, 0.3) m, converted to joint space by analytic inverse kinematics on one
elbow branch, lasting longer the farther they go.  The reach targets are the query points.
The library generalizes them to held-out targets (the centres of a 0.05 m grid offset by
0.025 m: none is a grid point) and the rollouts are compared with the ideal minimum-jerk
movement there: joint error across the trajectory (eq. 18, 19) in degrees and final
Cartesian error in centimetres, over the full area and the reduced one (at least one grid
step from the border).  Table 2's baseline is one DMP (the example at the centre of the
grid) whose goal and duration follow the same B-spline maps, without regression.

Why 0.655 m + 0.655 m: the nearest target is 0.2 m from the shoulder, so the forearm and
upper arm may differ by less than 0.2 m; of all splits with that sum the equal one has
no unreachable inner disc and the largest manipulability :math:`l_1 l_2 \\sin\\theta_2`
at the nearest target, i.e. the best-conditioned inverse kinematics over the area.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np

from oacplan.dmp import DMP, ExampleLibrary

from ._minimum_jerk import minimum_jerk
from ._planar_arm import PlanarArm
from ._report import Report, Row, Table

LIMBS = (0.655, 0.655)
#: Start of every reach (m), chosen so that no straight reach passes closer than the
#: nearest target to the shoulder: the inverse kinematics stays well conditioned.
START = np.array([0.6, 0.6])
CORNERS = (np.array([0.2, -0.5]), np.array([0.6, 0.3]))
SPACING = 0.1
DT = 0.002
N_BASIS = 50
INTEGRATOR = "rk4"

#: Ude Tables 1 and 2: [joint full, joint reduced, Cartesian full, Cartesian reduced].
PAPER_LWR = {"average": [0.24, 0.19, 0.12, 0.09], "max": [0.97, 0.46, 0.47, 0.30]}
PAPER_SINGLE = {"average": [8.85, 5.62, 0.43, 0.32], "max": [22.47, 13.88, 0.97, 0.77]}
COLUMNS = ["joint full (deg)", "joint reduced (deg)", "final full (cm)", "final reduced (cm)"]


def duration(goal: np.ndarray) -> float:
    """Duration (s) of the reach to ``goal``: 0.5 s plus 1 s per metre."""
    return 0.5 + float(np.linalg.norm(np.asarray(goal) - START))


def example(arm: PlanarArm, goal: np.ndarray, dt: float = DT
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The ideal reach to ``goal``: times (T,), joint angles, velocities, accelerations
    (T, 2), all analytic."""
    total = duration(goal)
    t = np.arange(int(np.floor(total / dt + 1e-9)) + 1) * dt
    if total - t[-1] > 1e-9:
        t = np.append(t, total)
    return (t,) + arm.joint_motion(*minimum_jerk(START, goal, total, t))


def grid(corners: tuple[np.ndarray, np.ndarray], spacing: float,
         offset: float = 0.0) -> np.ndarray:
    """Points (P, 2) of a grid with ``spacing`` over the rectangle, shifted by ``offset``
    inwards."""
    axes = [np.arange(lo + offset, hi - offset + 1e-9, spacing)
            for lo, hi in zip(*corners, strict=True)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 2)


def build_library(arm: PlanarArm, points: np.ndarray, model: str = "quadratic",
                  kernel_width: float | None = None) -> ExampleLibrary:
    """The library of reaches to ``points``, their targets as query points."""
    library = ExampleLibrary(n_basis=N_BASIS, formulation="ude", kernel_width=kernel_width,
                             model=model)
    for goal in points:
        t, y, yd, ydd = example(arm, goal)
        library.add(goal, t, y, yd, ydd)
    return library


def learn(arm: PlanarArm, goal: np.ndarray) -> DMP:
    """One DMP learned from the reach to ``goal`` alone."""
    t, y, yd, ydd = example(arm, goal)
    return DMP.learn(t, y, n_basis=N_BASIS, formulation="ude", yd=yd, ydd=ydd)


def trajectory_errors(arm: PlanarArm, queries: np.ndarray,
                      rollout: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
                      ) -> np.ndarray:
    """Per query: average (eq. 18) and maximum (eq. 19) joint error (deg) along the
    trajectory and the final Cartesian error (cm), shape (P, 3).

    ``rollout(q)`` returns the generated times and joint angles; the time is not allowed
    to flow beyond the generated movement's tau (as in the paper), and the ideal
    movement is evaluated at the same times.
    """
    errors = np.empty((len(queries), 3))
    for i, q in enumerate(queries):
        t, y = rollout(q)
        ideal = arm.inverse(minimum_jerk(START, q, duration(q), t)[0])
        joint = np.degrees(np.linalg.norm(y - ideal, axis=1))
        final = 100.0 * np.linalg.norm(arm.forward(y[-1])[0] - q)
        errors[i] = joint.mean(), joint.max(), final
    return errors


def reduced(points: np.ndarray, corners=CORNERS, spacing: float = SPACING) -> np.ndarray:
    """Mask of the points at least one grid step inside the border (the reduced area)."""
    lo, hi = corners[0] + spacing, corners[1] - spacing
    return np.all((points > lo - 1e-9) & (points < hi + 1e-9), axis=1)


def summarize(errors: np.ndarray, inner: np.ndarray) -> dict[str, list[float]]:
    """Table rows: averages of eq. 18 and maxima of eq. 19, full and reduced area."""
    return {"average": [errors[:, 0].mean(), errors[inner, 0].mean(),
                        errors[:, 2].mean(), errors[inner, 2].mean()],
            "max": [errors[:, 1].max(), errors[inner, 1].max(),
                    errors[:, 2].max(), errors[inner, 2].max()]}


def measure(spacing: float = SPACING, test_spacing: float = 0.05,
            models: tuple[str, ...] = ("constant", "linear", "quadratic")) -> dict:
    """All figures: per model of the library, the single DMP and the nearest example.

    Returns a dict name -> {"average": [...], "max": [...]} (columns as :data:`COLUMNS`),
    plus "width" -> the cross-validated kernel width per model, and the raw per-query
    errors under "errors" for plots.
    """
    arm = PlanarArm(LIMBS)
    points = grid(CORNERS, spacing)
    queries = grid(CORNERS, test_spacing, offset=test_spacing / 2)
    inner = reduced(queries, spacing=spacing)
    results, widths, raw = {}, {}, {}
    for model in models:
        library = build_library(arm, points, model)
        widths[model] = library.kernel_width

        def generalized(q, library=library):
            trajectory = library.generalize(q).rollout(DT, integrator=INTEGRATOR)
            return trajectory.t, trajectory.y
        raw[model] = trajectory_errors(arm, queries, generalized)
        results[model] = summarize(raw[model], inner)
    maps = library

    def one_dmp(dmp: DMP) -> Callable:
        def rollout(q):
            reference = maps.generalize(q)     # goal and tau from the B-spline maps
            trajectory = dmp.rollout(DT, goal=reference.goal, tau=reference.tau,
                                     integrator=INTEGRATOR)
            return trajectory.t, trajectory.y
        return rollout

    centre = points[np.argmin(np.linalg.norm(points - points.mean(axis=0), axis=1))]
    single = learn(arm, centre)
    raw["single"] = trajectory_errors(arm, queries, one_dmp(single))
    results["single"] = summarize(raw["single"], inner)
    learned = [learn(arm, p) for p in points]

    def nearest(q):
        dmp = learned[int(np.argmin(np.linalg.norm(points - q, axis=1)))]
        return one_dmp(dmp)(q)
    raw["nearest"] = trajectory_errors(arm, queries, nearest)
    results["nearest"] = summarize(raw["nearest"], inner)
    return dict(results=results, widths=widths, errors=raw, queries=queries,
                points=points, inner=inner)


def run(plot_dir: Path | None = None) -> Report:
    """Ude Tables 1 and 2 with the paper's figures beside the measured ones."""
    data = measure()
    r, w = data["results"], data["widths"]
    table1 = Table("Ude Table 1: reaching by locally weighted regression (eq. 11), "
                   "held-out targets", COLUMNS, [
                       Row("average, paper's constant model", r["constant"]["average"],
                           PAPER_LWR["average"]),
                       Row("max, paper's constant model", r["constant"]["max"],
                           PAPER_LWR["max"]),
                       Row("average, local linear", r["linear"]["average"], PAPER_LWR["average"]),
                       Row("max, local linear", r["linear"]["max"], PAPER_LWR["max"]),
                       Row("average, local quadratic (default)", r["quadratic"]["average"],
                           PAPER_LWR["average"]),
                       Row("max, local quadratic (default)", r["quadratic"]["max"],
                           PAPER_LWR["max"])])
    table2 = Table("Ude Table 2: one DMP, no regression (goal and tau from the B-spline "
                   "maps)", COLUMNS, [
                       Row("average, centre example", r["single"]["average"],
                           PAPER_SINGLE["average"]),
                       Row("max, centre example", r["single"]["max"], PAPER_SINGLE["max"]),
                       Row("average, nearest example", r["nearest"]["average"]),
                       Row("max, nearest example", r["nearest"]["max"])])
    notes = [f"45 examples on the 0.1 m grid; {len(data['queries'])} held-out targets "
             f"({int(data['inner'].sum())} in the reduced area); {N_BASIS} basis functions, "
             f"dt = {DT} s, {INTEGRATOR} integration, formulation 'ude'",
             "kernel widths by leave-one-out cross-validation: " +
             ", ".join(f"{m} {v:.3f} m" for m, v in w.items()),
             f"arm {LIMBS[0]} m + {LIMBS[1]} m, start {START.tolist()} m, "
             "duration 0.5 s + 1 s/m of reach"]
    report = Report("reaching", [table1, table2], notes)
    if plot_dir is not None:
        from ._plots import plot_reaching
        report.figures = plot_reaching(data, Path(plot_dir))
    return report
