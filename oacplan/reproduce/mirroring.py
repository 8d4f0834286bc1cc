"""Pastor et al. Fig. 2: old versus new DMP formulation when the goal changes.

One 2-D demonstration, one transformation system per dimension (Y1, Y2): Y1 goes
0 -> 1 m by minimum jerk, Y2 rises 0.5 m and comes down to 0.1 m, so its
:math:`g - y_0` is small (Pastor's placing movement, start and goal at about the same
height).  Both formulations learn it; then the goal is changed before movement onset
(Fig. 2 top) and at 0.3 tau during the movement (Fig. 2 bottom, through the goal
filter of :meth:`oacplan.dmp.DMP.step`).

The paper's claims (section II-B), measured:

- old (Pastor eq. 1, forcing scaled by :math:`g - y_0`): when :math:`g - y_0` of Y2
  changes sign the bump is mirrored (it goes down); when it grows, the bump grows with
  it, and so do the accelerations, by the ratio of the new to the demonstrated
  :math:`g - y_0`;
- new (eq. 6): the bump keeps its side and size, whatever the goal.

Columns: the signed bump (largest deviation from the straight line start -> goal,
positive on the demonstration's side), the peak acceleration, and the final distance
to the goal.  The paper gives no numbers (figure only).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from oacplan.dmp import DMP

from ._minimum_jerk import minimum_jerk
from ._report import Report, Row, Table

TAU = 1.0
DT = 0.002
DEMO_GOAL = np.array([1.0, 0.1])
#: New goals: Y2's g - y0 four times larger, of the other sign; Y1 shorter.
GOALS = {"demo goal (1, 0.1)": DEMO_GOAL,
         "higher (1, 0.4)": np.array([1.0, 0.4]),
         "across the start (1, -0.1)": np.array([1.0, -0.1]),
         "nearer (0.5, 0.1)": np.array([0.5, 0.1])}
FORMULATIONS = {"schaal": "old, eq. 1", "pastor": "new, eq. 6"}
#: When the goal changes in the bottom row, in tau.
CHANGE_AT = 0.3
#: Rollout length, in tau (long enough to settle).
DURATION = 2.0


def demonstration() -> tuple[np.ndarray, np.ndarray]:
    """Times (T,) and positions (T, 2) of the demonstration."""
    t = np.arange(0.0, TAU + 1e-9, DT)
    y = minimum_jerk(np.zeros(2), DEMO_GOAL, TAU, t)[0]
    s = minimum_jerk(np.zeros(1), np.ones(1), TAU, t)[0][:, 0]
    y[:, 1] += 0.5 * np.sin(np.pi * s)
    return t, y


def rollout(dmp: DMP, goal: np.ndarray, during: bool) -> tuple[np.ndarray, np.ndarray]:
    """Positions and accelerations (T, 2): the goal set before onset, or changed from
    the demonstrated one at CHANGE_AT tau (goal-filtered, as the core does online)."""
    if not during:
        out = dmp.rollout(DT, goal=goal, duration=DURATION * TAU)
        return out.y, out.ydd
    state = dmp.initial_state()
    y, ydd = [state.y], [state.ydd]
    for i in range(round(DURATION * TAU / DT)):
        state = dmp.step(state, DT, goal=goal if i >= round(CHANGE_AT * TAU / DT) else None)
        y.append(state.y)
        ydd.append(state.ydd)
    return np.array(y), np.array(ydd)


def signed_bump(y: np.ndarray, goal: np.ndarray) -> float:
    """Largest deviation from the straight line start -> goal, positive on the side of
    +Y2 (the demonstration's bump)."""
    chord = (goal - y[0]) / np.linalg.norm(goal - y[0])
    normal = np.array([-chord[1], chord[0]])
    normal = normal if normal[1] > 0 else -normal
    deviation = (y - y[0]) @ normal
    return float(deviation[np.argmax(np.abs(deviation))])


def measure() -> dict:
    """Trajectories and figures per formulation, goal and when the goal changes."""
    t, y = demonstration()
    results = {}
    for formulation in FORMULATIONS:
        dmp = DMP.learn(t, y, n_basis=50, formulation=formulation)
        for name, goal in GOALS.items():
            for during in (False, True):
                positions, accelerations = rollout(dmp, goal, during)
                results[formulation, name, during] = {
                    "bump": signed_bump(positions, goal),
                    "peak_acceleration": float(np.linalg.norm(accelerations, axis=1).max()),
                    "final_error": float(np.linalg.norm(positions[-1] - goal)),
                    "y": positions}
    return results


def run(plot_dir: Path | None = None) -> Report:
    """Pastor Fig. 2 measured: mirroring and acceleration of old and new formulation."""
    results = measure()
    keys = ["bump", "peak_acceleration", "final_error"]
    tables = []
    for during, when in ((False, "goal set before onset (Fig. 2 top)"),
                         (True, f"goal changed at {CHANGE_AT} tau (Fig. 2 bottom)")):
        rows = [Row(f"{FORMULATIONS[f]}: {name}", [results[f, name, during][k] for k in keys])
                for f in FORMULATIONS for name in GOALS]
        tables.append(Table(f"Pastor Fig. 2, {when}",
                            ["signed bump (m)", "peak |acc| (m/s^2)", "final error (m)"],
                            rows))
    notes = ["demonstration: Y1 0 -> 1 m minimum jerk, Y2 up 0.5 m and down to 0.1 m, 1 s; "
             "50 basis functions, dt = 2 ms, RK4, rolled out for 2 s",
             "old = Pastor eq. 1 ('schaal'), new = Pastor eq. 6 ('pastor'); bump > 0: on "
             "the demonstration's side, < 0: mirrored; the paper gives no numbers"]
    report = Report("mirroring", tables, notes)
    if plot_dir is not None:
        from ._plots import plot_mirroring
        report.figures = plot_mirroring(results, Path(plot_dir))
    return report
