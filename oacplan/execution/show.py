"""Inspecting a run log: the plan and each step's outcome as a table, and plots.

``table(records)`` is what ``oacplan show LOG`` prints; ``plot(records, directory)``
draws the end-effector path (top view and side view) with the obstacles (as perceived
when each step started) and the switching points between steps, and the clearance to the
nearest obstacle over time (``path.png``, ``clearance.png``).
"""

from __future__ import annotations

from pathlib import Path

from oacplan.execution.approaches import describe
from oacplan.execution.prediction import StepGeometry
from oacplan.outputs import make_folder, write_whole


def table(records: list[dict]) -> str:
    """The plans, the steps with their outcome, checks, replans and the result."""
    lines = []
    rows: list[tuple[str, ...]] = [("#", "t (s)", "step", "outcome", "goal err (mm/deg)",
                                    "track rms/max (mm)", "clearance (mm)", "tau", "dur (s)")]
    other: dict[int, str] = {}      # step -> its approach, if not the taught one
    for r in records:
        kind = r["record"]
        if kind == "step_start" and "step" in r:
            other[r["step"]] = describe(r.get("approach", {}))
        elif kind == "plan":
            lines.append(f"plan ({r['planner']}, cost {r['cost']}, {r['expanded']} "
                         f"expanded): " + " ".join(r["steps"]))
        elif kind == "step_end":
            e = r["tracking_error"]
            c = r["min_clearance"]
            goal = r.get("goal_error")
            rows.append((str(r["step"] + 1), f"{r['time']:.2f}",
                         "(" + " ".join((r["action"], *r["arguments"])) + ")"
                         + (f" {other[r['step']]}" if other.get(r["step"]) else ""),
                         r["outcome"] + ("" if r.get("correction") is None else
                                         f" (brought back {1e3 * r['correction']:.0f} mm)"),
                         "-" if goal is None else
                         f"{goal['position_mm']:.1f}/{goal['angle_deg']:.1f}",
                         f"{1e3 * e['rms']:.1f}/{1e3 * e['max']:.1f}",
                         "-" if c is None else f"{1e3 * c:.1f} {r.get('nearest_obstacle')}",
                         f"{r['tau']:.2f}", f"{r['duration']:.2f}"))
        elif kind == "check" and not r["ok"]:
            bad = [("" if f["expected"] else "not ") + f["fact"] for f in r["facts"]
                   if f["expected"] != f["observed"]]
            rows.append(_note(r, "check failed: " + ", ".join(bad), len(rows[0])))
        elif kind == "collision":
            rows.append(_note(r, f"collision: {r['part']} with {r['obstacle']}", len(rows[0])))
        elif kind == "replan":
            rows.append(_note(r, f"replan {r['count']}: {r['reason']}", len(rows[0])))
        elif kind == "perturb":
            rows.append(_note(r, f"perturb: {r['fault']}", len(rows[0])))
        elif kind == "feasibility":
            rows += _blocked(r, len(rows[0]))
    widths = [max(len(row[k]) for row in rows) for k in range(len(rows[0]))]
    lines += ["  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip()
              for row in rows]
    done = [r for r in records if r["record"] == "done"]
    if done:
        d = done[-1]
        goal = " ".join(("" if v else "NOT ") + k for k, v in d["goal"].items())
        status = "interrupted" if d.get("interrupted") else \
            ("success" if d["success"] else "FAILED")
        lines.append(f"{status} at t = {d['time']:.2f} s, {d['replans']} replans"
                     + (f": {d['reason']}" if d["reason"] else "") + (f"; goal: {goal}"
                                                                      if goal else ""))
    else:
        lines.append("no done record: the run did not finish")
    return "\n".join(lines)


def _blocked(record: dict, width: int) -> list[tuple[str, ...]]:
    """Notes for the steps a ``feasibility`` record predicts blocked (with the other
    approach it tried, if any)."""
    approaches = record.get("approaches", {})
    notes = []
    for g in (StepGeometry.from_json(step, record["margin"]) for step in record["steps"]):
        if g.blocked:
            approach = describe(approaches.get(str(g.step), {}))
            notes.append(_note(record, f"predicted: step {g.step + 1}"
                                       + (f" {approach}" if approach else "")
                                       + f" would {g.prediction()}", width))
    return notes


def _note(record: dict, text: str, width: int) -> tuple[str, ...]:
    """A table row for an event between steps: its time and what happened."""
    return ("", f"{record['time']:.2f}", text, *([""] * (width - 3)))


def plot(records: list[dict], directory) -> list[Path]:
    """Write ``path.png`` and ``clearance.png`` into ``directory``; returns the files."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    directory = make_folder(directory)
    files = [directory / "path.png", directory / "clearance.png"]
    steps = [r for r in records if r["record"] == "step_end" and r["path"]]
    starts = [r for r in records if r["record"] == "step_start"]
    figure, (top, side) = plt.subplots(1, 2, figsize=(11, 5))
    for r in steps:
        p = np.array(r["path"])
        label = "(" + " ".join((r["action"], *r["arguments"])) + ")"
        top.plot(p[:, 1], p[:, 2], label=label)
        side.plot(p[:, 1], p[:, 3])
    for s in starts[1:]:
        x, y, z = s["start"]["position"]
        top.plot(x, y, "k|", markersize=12)
        side.plot(x, z, "k|", markersize=12)
    for c in (r for r in records if r["record"] == "collision"):
        top.plot(c["point"][0], c["point"][1], "rx", markersize=10)
        side.plot(c["point"][0], c["point"][2], "rx", markersize=10)
    obstacles = {o for s in starts for o in s["obstacles"]}
    drawn = {}
    for s in starts:
        drawn.update(s.get("obstacle_poses", {}))
    for name, o in drawn.items():           # as perceived when a step started
        x, y, z = o["position"]
        top.add_patch(plt.Circle((x, y), o["radius"], color="0.6", alpha=0.5))
        top.annotate(name, (x, y), fontsize=7, ha="center")
        side.add_patch(plt.Rectangle((x - o["radius"], z), 2 * o["radius"], o["height"],
                                     color="0.6", alpha=0.5))
    top.set(xlabel="x (m)", ylabel="y (m)", title="end-effector path (top), | = switch",
            aspect="equal")
    side.set(xlabel="x (m)", ylabel="z (m)", title="side view")
    top.legend(fontsize=7)
    figure.tight_layout()
    _save(figure, files[0])
    figure, axis = plt.subplots(figsize=(8, 4))
    for r in steps:
        curve = np.array(r["clearance"]) if r["clearance"] else np.zeros((0, 2))
        if len(curve):
            axis.plot(curve[:, 0], 1e3 * curve[:, 1], label=r["action"])
    axis.axhline(0.0, color="r", linewidth=0.8)
    axis.set(xlabel="t (s)", ylabel="clearance (mm)",
             title="nearest obstacle (" + ", ".join(sorted(obstacles)) + ")")
    if axis.get_legend_handles_labels()[0]:       # a run without obstacles has no curves
        axis.legend(fontsize=7)
    figure.tight_layout()
    _save(figure, files[1])
    return files


def _save(figure, path: Path) -> None:
    """Write a figure whole (:func:`oacplan.outputs.write_whole`) and close it."""
    import matplotlib.pyplot as plt

    try:
        write_whole(path, lambda temporary: figure.savefig(temporary, format="png", dpi=100))
    finally:
        plt.close(figure)
