"""Run-log records into a recording: the same records, whether the run is recorded as it
runs or rebuilt from its log afterwards.

Every record goes to ``log/<kind>`` at its simulated time, whole (its JSON, as the log
has it, under ``record``) and as one line of text for the viewer's log panel (a
collision or a failed check as an error, a replan or a fault as a warning).  Some also
draw:

``step_start``  opens the step's span (``steps/<n>``: step, primitive, action,
                arguments, outcome ``running``), the DMP goal
``step_end``    closes the span with its outcome, the goal error and tracking; the
                executed TCP path the log sampled (``world/paths/executed/<n>``)
``collision``   the contact point on the obstacle
``replan``      a point on the replan series
"""

from __future__ import annotations

import json

from oacplan.viz import layout
from oacplan.viz.recording import Recording


def describe(record: dict) -> tuple[str, str]:
    """One line of text for a record and its level (``INFO``, ``WARN``, ``ERROR``)."""
    kind = record["record"]
    if kind in ("step_start", "step_end"):
        step = f"step {record.get('step', -1) + 1} (" + \
            " ".join((record.get("action", "?"), *record.get("arguments", []))) + ")"
        if kind == "step_start":
            return f"{step} starts", "INFO"
        clearance = record.get("min_clearance")
        near = "" if clearance is None else \
            f", clearance {1e3 * clearance:.1f} mm to {record.get('nearest_obstacle')}"
        level = "INFO" if record["outcome"] == "ok" else "ERROR"
        return f"{step}: {record['outcome']}{near}", level
    if kind == "plan":
        return f"plan ({record['planner']}, cost {record['cost']}): " + \
            " ".join(record["steps"]), "INFO"
    if kind == "check":
        bad = [("" if f["expected"] else "not ") + f["fact"] for f in record["facts"]
               if f["expected"] != f["observed"]]
        return (f"check of step {record.get('step', 0) + 1}: " +
                ("ok" if record["ok"] else "expected " + ", ".join(bad)),
                "INFO" if record["ok"] else "ERROR")
    if kind == "collision":
        return f"collision: {record['part']} with {record['obstacle']}", "ERROR"
    if kind == "replan":
        return f"replan {record['count']}: {record['reason']}", "WARN"
    if kind == "perturb":
        return f"perturb: {record['fault']}", "WARN"
    if kind == "done":
        status = "interrupted" if record.get("interrupted") else \
            ("success" if record["success"] else "FAILED")
        return status + (f": {record['reason']}" if record.get("reason") else ""), \
            "INFO" if record["success"] else "ERROR"
    return kind, "INFO"


class RecordWriter:
    """Writes run-log records into a recording, one call per record, in log order.

    Attributes
    ----------
    steps : int
        Steps started so far; the running step is ``steps - 1``.
    """

    def __init__(self, recording: Recording):
        self.recording = recording
        self.steps = 0
        self.collisions = 0
        self._draw = {"step_start": self._step_start, "step_end": self._step_end,
                      "collision": self._collision, "replan": self._replan}

    def __call__(self, record: dict) -> None:
        rr, t, kind = self.recording.rr, float(record["time"]), record["record"]
        text, level = describe(record)
        self.recording.log(t, layout.record_entity(kind), rr.TextLog(text, level=level),
                           rr.AnyValues(record=json.dumps(record)))
        draw = self._draw.get(kind)
        if draw is not None:
            draw(rr, t, record)

    def _step_start(self, rr, t: float, record: dict) -> None:
        n = self.steps
        self.steps += 1
        self.recording.log(t, layout.step_entity(n), self._span(rr, record, "running"))
        goal = record.get("goal", {}).get("position")
        if goal is not None:
            self.recording.log(t, f"{layout.GOALS}/{n}", rr.Points3D(
                [goal], radii=0.008, colors=[layout.GOAL_COLOUR],
                labels=[f"{record.get('step', -1) + 1} {record.get('action', '')}"]))

    def _step_end(self, rr, t: float, record: dict) -> None:
        self.steps = max(self.steps, 1)     # a log whose first lines are missing
        n = self.steps - 1
        extra = {"goal_error_mm": record["goal_error"]["position_mm"]} \
            if "goal_error" in record else {}
        self.recording.log(t, layout.step_entity(n), self._span(
            rr, record, record["outcome"], tracking_rms=record["tracking_error"]["rms"],
            duration=record["duration"], **extra))
        self.recording.log(t, f"{layout.GOALS}/{n}", rr.Clear(recursive=False))
        path = [row[1:] for row in record["path"]]
        if path:
            self.recording.log(t, layout.path_entity("executed", n), rr.LineStrips3D(
                [path], colors=[layout.PATH_COLOURS["executed"]], radii=0.002))

    @staticmethod
    def _span(rr, record: dict, outcome: str, **more):
        return rr.AnyValues(step=record.get("step", -1), primitive=record.get("primitive", ""),
                            action=record.get("action", ""),
                            arguments=" ".join(record.get("arguments", [])),
                            outcome=outcome, **more)

    def _collision(self, rr, t: float, record: dict) -> None:
        self.recording.log(t, f"{layout.COLLISIONS}/{self.collisions}", rr.Points3D(
            [record["point"]], radii=0.01, colors=[layout.COLLISION_COLOUR],
            labels=[f"{record['part']} hit {record['obstacle']}"]))
        self.collisions += 1

    def _replan(self, rr, t: float, record: dict) -> None:
        self.recording.log(t, layout.REPLANS, rr.Scalars([record["count"]]))
