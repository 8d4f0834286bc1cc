"""Reading a run log back: every record checked for the fields its readers use.

A log is read for ``oacplan show`` and by users' scripts; a file that is not a run log
(another JSON file, a log of another version, a binary file) is bad input at its line
and column, never a traceback in the table or the plots.  A log cut in its last line (a
run killed while writing, or a log copied while it was written) is read up to that line:
:class:`Log` says that it was cut.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from oacplan.errors import InputError


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and \
        math.isfinite(value)


def _whole(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _text(value) -> bool:
    return isinstance(value, str)


def _texts(value) -> bool:
    return isinstance(value, list) and all(isinstance(v, str) for v in value)


def _point(value) -> bool:
    return isinstance(value, list) and len(value) == 3 and all(_number(v) for v in value)


def _rows(width: int):
    def check(value) -> bool:
        return isinstance(value, list) and all(
            isinstance(row, list) and len(row) == width and all(_number(v) for v in row)
            for row in value)
    return check


def _optional(check):
    return lambda value: value is None or check(value)


def _facts(value) -> bool:
    return isinstance(value, list) and all(
        isinstance(f, dict) and _text(f.get("fact")) and isinstance(f.get("expected"), bool)
        and isinstance(f.get("observed"), bool) for f in value)


def _goal(value) -> bool:
    return isinstance(value, dict) and all(isinstance(v, bool) for v in value.values())


def _errors(value) -> bool:
    return isinstance(value, dict) and _number(value.get("rms")) and _number(value.get("max"))


def _goal_error(value) -> bool:
    return isinstance(value, dict) and _number(value.get("position_mm")) and \
        _number(value.get("angle_deg"))


def _start(value) -> bool:
    return isinstance(value, dict) and _point(value.get("position"))


def _seen(value) -> bool:
    return isinstance(value, dict) and all(
        isinstance(o, dict) and _point(o.get("position")) and _number(o.get("radius"))
        and _number(o.get("height")) for o in value.values())


def _approach(value) -> bool:
    if not isinstance(value, dict) or not set(value) <= {"turn", "coupled", "shift"}:
        return False
    shift = value.get("shift", [0.0, 0.0])
    return _number(value.get("turn", 0.0)) and value.get("coupled", False) is False and \
        isinstance(shift, list) and len(shift) == 2 and all(map(_number, shift))


_APPROACH = "{turn: degrees, coupled: false, shift: [x, y] m}"


# a step's predicted geometry (oacplan.execution.prediction.StepGeometry.to_json): its
# distances, angles and names, each checked where present (a distance may be infinite:
# a tolerance or margin that does not bound)
_GEOMETRY_NUMBERS = ("margin", "lag", "lag_angle", "lag_limit", "goal_distance", "table",
                     "table_margin", "arrival", "tolerance", "touch", "touch_margin",
                     "correction")
_GEOMETRY_NAMES = ("obstacle", "part", "table_part", "touched_by", "spoiled_for")


def _geometry(g) -> bool:
    """A step's predicted geometry: ``{step, clearance, ...}``, and the next step's it
    spoils (``spoils``), likewise."""
    return isinstance(g, dict) and _whole(g.get("step")) and \
        (g.get("clearance") is None or _number(g.get("clearance"))) and \
        all(_number(g[k]) or g[k] == math.inf for k in _GEOMETRY_NUMBERS if k in g) and \
        all(g[k] is None or _text(g[k]) for k in _GEOMETRY_NAMES if k in g) and \
        ("spoils" not in g or _geometry(g["spoils"]))


# record kind -> field -> (check, what is expected); the fields ``show`` reads (``?``:
# checked where present).
FIELDS = {
    "plan": {"steps": (_texts, "a list of steps"), "planner": (_text, "a planner name"),
             "cost": (_number, "a number"), "expanded": (_whole, "a whole number")},
    "step_start": {"start": (_start, "{position: [x, y, z], ...}"),
                   "obstacles": (_texts, "a list of object names"),
                   "step?": (_whole, "a whole number"), "action?": (_text, "a schema name"),
                   "behaviour?": (_text, "a behaviour (grasp, place, pour, release, move)"),
                   "arguments?": (_texts, "a list of object names"),
                   "goal?": (_start, "{position: [x, y, z], ...}"),
                   "obstacle_poses?": (_seen, "a mapping name -> {position, radius, height}"),
                   "approach?": (_approach, _APPROACH)},
    "step_end": {"step": (_whole, "a whole number"), "action": (_text, "a schema name"),
                 "arguments": (_texts, "a list of object names"),
                 "outcome": (_text, "an outcome"),
                 "tracking_error": (_errors, "{rms: m, max: m}"),
                 "min_clearance": (_optional(_number), "a number or null"),
                 "tau": (_number, "a number (s)"), "duration": (_number, "a number (s)"),
                 "path": (_rows(4), "a list of [t, x, y, z]"),
                 "clearance": (_rows(2), "a list of [t, distance]"),
                 "goal_error?": (_goal_error, "{position_mm, angle_deg}"),
                 "correction?": (_number, "a distance (m)")},
    "check": {"ok": (lambda v: isinstance(v, bool), "true or false"),
              "facts": (_facts, "a list of {fact, expected, observed}")},
    "collision": {"part": (_text, "an arm part"), "obstacle": (_text, "an object name"),
                  "point": (_point, "[x, y, z]")},
    "replan": {"count": (_whole, "a whole number"), "reason": (_text, "a text")},
    "perturb": {"fault": (_text, "a fault kind")},
    "feasibility": {"margin": (_number, "a distance (m)"),
                    "steps": (lambda v: isinstance(v, list) and all(_geometry(g) for g in v),
                              "a list of {step, clearance, obstacle, part}"),
                    "approaches?": (lambda v: isinstance(v, dict) and all(
                        _approach(a) for a in v.values()),
                        f"a mapping step -> {_APPROACH}")},
    "done": {"success": (lambda v: isinstance(v, bool), "true or false"),
             "reason": (_text, "a text"), "goal": (_goal, "a mapping fact -> true/false"),
             "replans": (_whole, "a whole number")},
}


@dataclass
class Log:
    """The records of a log file, and whether its last line was cut (``cut_at``: that
    line's number, or None)."""

    records: list[dict]
    cut_at: int | None = None


def read_log(path) -> list[dict]:
    """Every record of a complete log file (:class:`InputError` at a bad line)."""
    log = read_log_file(path)
    if log.cut_at is not None:
        raise InputError("the last line is cut: expected a complete JSON record",
                         file=str(path), line=log.cut_at, column=1)
    return log.records


def read_log_file(path) -> Log:
    """The records of a log file, checked; a cut last line is left out and noted."""
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise InputError(f"cannot read the log: {error.strerror or error}",
                         file=str(path)) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        at = data.count(b"\n", 0, error.start) + 1
        raise InputError("expected a run log (JSON Lines, UTF-8 text), got binary data",
                         file=str(path), line=at) from None
    lines = text.split("\n")
    records: list[dict] = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except (json.JSONDecodeError, RecursionError) as error:
            if number == len(lines) and not text.endswith("\n"):
                return Log(records, number)      # cut while it was written
            column = getattr(error, "colno", 1)
            message = getattr(error, "msg", "nested too deeply")
            raise InputError(f"expected a JSON record ({message})", file=str(path),
                             line=number, column=column) from None
        _check(record, str(path), number)
        records.append(record)
    if not records:
        raise InputError("expected records of oacplan run --log, got none", file=str(path))
    return Log(records)


def _check(record, file: str, line: int) -> None:
    def fail(field: str | None, expected: str) -> InputError:
        return InputError(f"expected {expected}", file=file, line=line, column=1,
                          field=field)

    if not isinstance(record, dict):
        raise fail(None, f"a run record (a JSON object), got {json.dumps(record)[:40]}")
    kind = record.get("record")
    if not isinstance(kind, str):
        raise fail("record", "the record's kind (plan, step_start, step_end, ..., done)")
    if not _number(record.get("time")):
        raise fail(f"{kind}.time", "the simulated time (s)")
    for name, (check, expected) in FIELDS.get(kind, {}).items():
        optional = name.endswith("?")       # a field older logs do not have
        name = name.rstrip("?")
        if (name not in record and not optional) or \
                (name in record and not check(record[name])):
            raise fail(f"{kind}.{name}", expected)
