"""Pastor et al. Fig. 5: one minimum-jerk primitive chained to the corners of a square.

One DMP is learned from a 2-D minimum-jerk movement (0, 0) -> (1, 1) m in 1 s and
generalized to the four corners of the unit square, visited from the origin.  Segment
k + 1 starts ``u tau`` after segment k did, with the predecessor's position, velocity
and acceleration (:class:`oacplan.dmp.Sequencer`); u = 1 is the chain after each
movement's nominal duration, smaller u switch earlier.  The paper shows that the
movement does not stop at the corners and that earlier switching cuts them more; it
gives no numbers, so the table has measured figures only:

- corner distance: closest approach to each of the three intermediate corners (mean);
- speed at the corners (the lowest of the three) and the lowest speed between the first
  and the last corner passage: a stop would show as 0;
- the acceleration jump at the switches (the largest), measured as the sample at the
  switch minus the quadratic extrapolation of the three before it, for the sequencer
  and for the same chain handing over position and velocity only (Pastor's
  :math:`x_\\mathrm{pred} \\to x_\\mathrm{succ}`, :math:`v_\\mathrm{pred} \\to
  v_\\mathrm{succ}`) or restarting from rest.

Both the old formulation (Pastor eq. 1, forcing scaled by g - y0 per DOF) and the new
one (eq. 6) are run.  Only the old one turns the primitive into straight sides in every
direction: eq. 6 keeps the forcing term's shape in absolute units, so a primitive
learned along the diagonal bends when sent along a side (the price of not mirroring,
see ``oacplan reproduce mirroring``).  The sequencing behaves the same in both.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from oacplan.dmp import DMP, Sequencer

from ._minimum_jerk import minimum_jerk
from ._report import Report, Row, Table

TAU = 1.0
DT = 0.002
#: The square's corners in visiting order (m), starting from (0, 0).
CORNERS = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]])
#: Switching times as fractions of tau (lighter = earlier in the figure).
FRACTIONS = (1.0, 0.9, 0.8, 0.7, 0.6, 0.5)
FORMULATIONS = ("schaal", "pastor")
#: How long the last segment runs, in tau.
FINAL = 2.0


def primitive(formulation: str) -> DMP:
    """The minimum-jerk primitive, (0, 0) -> (1, 1) m in TAU."""
    t = np.arange(0.0, TAU + 1e-9, DT)
    y, yd, ydd = minimum_jerk(np.zeros(2), np.ones(2), TAU, t)
    return DMP.learn(t, y, n_basis=50, formulation=formulation, yd=yd, ydd=ydd)


def chain(dmp: DMP, fraction: float):
    """The sequenced square: trajectory and switch samples."""
    seq = Sequencer()
    for corner in CORNERS:
        seq.append(dmp, goal=corner, switch_time=fraction * TAU)
    out = seq.rollout(DT, start=np.zeros(2), duration=3 * fraction * TAU + FINAL * TAU)
    return out.trajectory, out.switches


def naive_chain(dmp: DMP, fraction: float, velocity: bool):
    """The same chain from the DMP's rollouts alone: position and velocity handed over
    (``velocity=True``) or a restart from rest; positions, velocities, accelerations
    (T, 2) and the switch samples."""
    n = round(fraction * TAU / DT)
    start, start_velocity = np.zeros(2), np.zeros(2)
    parts, switches, done = [], [], 0
    for k, corner in enumerate(CORNERS):
        last = k + 1 == len(CORNERS)
        piece = dmp.rollout(DT, start=start, goal=corner, start_velocity=start_velocity,
                            duration=FINAL * TAU if last else n * DT)
        keep = slice(None) if last else slice(0, n)
        parts.append((piece.y[keep], piece.yd[keep], piece.ydd[keep]))
        if not last:
            done += n
            switches.append(done)
            start = piece.y[n]
            start_velocity = piece.yd[n] if velocity else np.zeros(2)
    y, yd, ydd = (np.concatenate(p) for p in zip(*parts, strict=True))
    return y, yd, ydd, switches


def jump(a: np.ndarray, s: int) -> float:
    """``a[s]`` minus the quadratic extrapolation of ``a[s-3:s]`` (largest component):
    :math:`dt^3 |\\dddot{a}|` where ``a`` is smooth, plus any jump at ``s``."""
    return float(np.abs(a[s] - (3 * a[s - 1] - 3 * a[s - 2] + a[s - 3])).max())


def figures(y: np.ndarray, yd: np.ndarray, ydd: np.ndarray, switches) -> dict[str, float]:
    """Corner distances, speeds and jumps of one chain (see the module docstring)."""
    speed = np.linalg.norm(yd, axis=1)
    distance = np.linalg.norm(y[:, None, :] - CORNERS[None, :3], axis=2)
    closest = distance.argmin(axis=0)
    between = speed[closest.min():closest.max() + 1]
    return {"corner_distance": float(distance.min(axis=0).mean()),
            "corner_speed": float(speed[closest].min()),
            "min_speed": float(between.min()),
            "jump": max(jump(ydd, s) for s in switches),
            "final_error": float(np.linalg.norm(y[-1] - CORNERS[-1]))}


def measure() -> dict:
    """Every chain of the figure and its figures, per formulation and fraction."""
    results = {}
    for formulation in FORMULATIONS:
        dmp = primitive(formulation)
        for fraction in FRACTIONS:
            traj, switches = chain(dmp, fraction)
            ours = figures(traj.y, traj.yd, traj.ydd, switches)
            xv = naive_chain(dmp, fraction, velocity=True)
            rest = naive_chain(dmp, fraction, velocity=False)
            results[formulation, fraction] = {
                **ours, "jump_xv": figures(*xv)["jump"], "jump_rest": figures(*rest)["jump"],
                "trajectory": traj, "switches": switches, "naive": (xv, rest)}
    return results


def run(plot_dir: Path | None = None) -> Report:
    """Pastor Fig. 5 measured: corner cutting, no stop, no acceleration jump."""
    results = measure()
    columns = ["corner dist. (m)", "speed at corners (m/s)", "min speed (m/s)",
               "jump (mm/s^2)", "jump x,v only (m/s^2)", "jump restart (m/s^2)",
               "final error (m)"]
    keys = ["corner_distance", "corner_speed", "min_speed", "jump", "jump_xv", "jump_rest",
            "final_error"]
    tables = [Table(f"Pastor Fig. 5, formulation '{formulation}': square by sequencing",
                    columns,
                    [Row(f"switch at {fraction:.1f} tau",
                         [results[formulation, fraction][k] * (1e3 if k == "jump" else 1.0)
                          for k in keys])
                     for fraction in FRACTIONS])
              for formulation in FORMULATIONS]
    notes = ["one minimum-jerk DMP (0,0)->(1,1) m in 1 s, 50 basis functions, dt = 2 ms, "
             "generalized to the corners (1,0), (1,1), (0,1), (0,0); the paper gives no "
             "numbers (figure only)",
             "jump: sample at the switch minus the quadratic extrapolation of the 3 before "
             "(dt^3 |a'''| where smooth); 'x,v only' hands over position and velocity, "
             "'restart' position only",
             "'schaal' (Pastor eq. 1) keeps the sides straight; 'pastor' (eq. 6) bends them "
             "because its forcing term is not rescaled to the new direction"]
    report = Report("square", tables, notes)
    if plot_dir is not None:
        from ._plots import plot_square
        report.figures = plot_square(results, Path(plot_dir))
    return report
