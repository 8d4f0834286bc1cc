"""Ude et al., section 4.2 and Tables 3-4: generalizing ball throws.

Baskets on a 0.5 m grid over (1.2, 0.1)-(5.2, 2.1) m on the floor are the query points;
each example throw (see :mod:`._throw`) releases the ball with the position and velocity
that eq. 20 needs to land in its basket.  The library generalizes them to held-out
baskets (the centres of a 0.25 m grid offset by 0.125 m); the generated movement
releases the ball at the same fraction of its duration as the examples (so the duration
map of eq. 12 is also the release-timing map the paper fits), and the landing point
follows from eq. 20.  Errors are distances from the basket in centimetres, over the full
area and the reduced one (at least one grid step from the border).

Table 4 integrates the DMPs with Adams-Bashforth-Moulton and with Euler at the control
rate :data:`DT`; Table 3 represents the same examples by B-splines (positions only, or
positions and velocities) blended with the same kernel.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.interpolate import BPoly

from oacplan.dmp import ExampleLibrary

from ._report import Report, Row, Table
from ._spline_library import SplineLibrary
from ._throw import RELEASE_FRACTION, Thrower
from .reaching import grid

CORNERS = (np.array([1.2, 0.1]), np.array([5.2, 2.1]))
SPACING = 0.5
#: Control period (s) of the generated throws: 100 Hz.
DT = 0.01
#: Sampling of the example throws (s).
EXAMPLE_DT = 0.002
N_BASIS = 50

#: Ude Table 3 [positions full, reduced, positions and velocities full, reduced] and
#: Table 4 [ABM full, reduced, Euler full, reduced], centimetres.
PAPER_SPLINE = {"average": [2.41, 1.54, 2.72, 1.75], "max": [13.35, 6.17, 12.57, 7.08]}
PAPER_DMP = {"average": [2.76, 2.16, 5.16, 4.89], "max": [16.03, 14.76, 15.61, 11.95]}


def release(trajectory, release_time: float) -> tuple[np.ndarray, np.ndarray]:
    """Joint position and velocity at ``release_time`` from a sampled rollout: the
    quintic through position, velocity and acceleration of the two samples around it
    (the hand opens between control ticks)."""
    t = trajectory.t
    i = min(max(int(np.searchsorted(t, release_time)) - 1, 0), len(t) - 2)
    ends = [np.stack([trajectory.y[j], trajectory.yd[j], trajectory.ydd[j]], axis=1)
            for j in (i, i + 1)]
    states = []
    for d in range(trajectory.y.shape[1]):
        piece = BPoly.from_derivatives(t[i:i + 2], [ends[0][d], ends[1][d]])
        states.append([piece(release_time), piece.derivative()(release_time)])
    joint = np.array(states)
    return joint[:, 0], joint[:, 1]


def summarize(errors: np.ndarray, inner: np.ndarray) -> dict[str, list[float]]:
    """Rows of a table from landing errors (P, C), columns full/reduced per method."""
    average, largest = [], []
    for c in range(errors.shape[1]):
        average += [errors[:, c].mean(), errors[inner, c].mean()]
        largest += [errors[:, c].max(), errors[inner, c].max()]
    return {"average": average, "max": largest}


def measure(spacing: float = SPACING, test_spacing: float = 0.25,
            models: tuple[str, ...] = ("constant", "linear", "quadratic"),
            dt: float = DT) -> dict:
    """Landing errors (cm) per held-out basket and their table rows, per model."""
    thrower = Thrower()
    points = grid(CORNERS, spacing)
    baskets = grid(CORNERS, test_spacing, offset=test_spacing / 2)
    inner = np.all((baskets > CORNERS[0] + spacing - 1e-9)
                   & (baskets < CORNERS[1] - spacing + 1e-9), axis=1)
    examples = [thrower.example(p, EXAMPLE_DT) for p in points]
    dmp_rows, spline_rows, widths, raw = {}, {}, {}, {}
    for model in models:
        library = ExampleLibrary(n_basis=N_BASIS, formulation="ude", model=model)
        splines = [SplineLibrary(N_BASIS, velocities, None, model)
                   for velocities in (False, True)]
        for p, (t, y, yd, ydd, _) in zip(points, examples, strict=True):
            library.add(p, t, y, yd, ydd)
        widths[model] = library.kernel_width
        for spline in splines:
            spline.kernel_width = widths[model]
            for p, (t, y, yd, _, _) in zip(points, examples, strict=True):
                spline.add(p, t, y, yd)
        errors = np.empty((len(baskets), 4))
        for i, basket in enumerate(baskets):
            dmp = library.generalize(basket)
            release_time = RELEASE_FRACTION * dmp.tau
            for c, integrator in enumerate(("abm", "euler")):
                trajectory = dmp.rollout(dt, integrator=integrator,
                                         duration=release_time + 2 * dt)
                landing = thrower.landing(*release(trajectory, release_time))
                errors[i, c] = 100.0 * np.linalg.norm(landing - basket)
            for c, spline in enumerate(splines, start=2):
                coefficients, total = spline.generalize(basket)
                state = spline.state(coefficients, total, RELEASE_FRACTION * total)
                errors[i, c] = 100.0 * np.linalg.norm(thrower.landing(*state) - basket)
        raw[model] = errors
        dmp_rows[model] = summarize(errors[:, :2], inner)
        spline_rows[model] = summarize(errors[:, 2:], inner)
    return dict(dmp=dmp_rows, spline=spline_rows, widths=widths, errors=raw,
                baskets=baskets, points=points, inner=inner, examples=examples)


def run(plot_dir: Path | None = None) -> Report:
    """Ude Tables 3 and 4 with the paper's figures beside the measured ones."""
    data = measure()
    names = {"constant": "paper's constant model", "linear": "local linear",
             "quadratic": "local quadratic (default)"}
    table3 = Table("Ude Table 3: throws represented by B-splines, landing error",
                   ["positions full", "positions reduced", "pos.+vel. full",
                    "pos.+vel. reduced"],
                   [Row(f"{stat}, {names[m]}", data["spline"][m][stat], PAPER_SPLINE[stat])
                    for m in data["spline"] for stat in ("average", "max")], unit="cm")
    table4 = Table("Ude Table 4: throws represented by DMPs, landing error",
                   ["ABM full", "ABM reduced", "Euler full", "Euler reduced"],
                   [Row(f"{stat}, {names[m]}", data["dmp"][m][stat], PAPER_DMP[stat])
                    for m in data["dmp"] for stat in ("average", "max")], unit="cm")
    notes = [f"45 example throws on the 0.5 m grid; {len(data['baskets'])} held-out baskets "
             f"({int(data['inner'].sum())} in the reduced area); DMPs with {N_BASIS} basis "
             f"functions, formulation 'ude', rolled out at dt = {DT} s; splines with "
             f"{N_BASIS} cubic coefficients per joint",
             "kernel widths by leave-one-out cross-validation: " +
             ", ".join(f"{m} {v:.3f} m" for m, v in data["widths"].items()),
             f"release at {RELEASE_FRACTION:.0%} of the generated duration, state "
             "interpolated between control ticks"]
    report = Report("throwing", [table3, table4], notes)
    if plot_dir is not None:
        from ._plots import plot_throwing
        report.figures = plot_throwing(data, Path(plot_dir))
    return report
