"""The run log: JSON Lines, one record per line, flushed as it is written.

Records (``"record"`` names the kind; every record has ``"time"``, the simulated
seconds since the run started, and ``"wall"``, seconds of wall time):

``start``       task file, seed, planner, options
``plan``        the grounded plan (``steps``), cost, the planner's figures
``step_start``  ``step`` (0-based), primitive, action, arguments, DMP ``start`` and
                ``goal`` (position, quaternion, gripper), ``tau``
``step_end``    ``step``, ``outcome`` (``ok``, ``collision``, ``failed``), the RMS and
                maximum ``tracking_error`` (m), ``min_clearance`` (m) to the obstacles,
                ``duration`` (simulated s), the end-effector ``path`` (sampled)
``collision``   ``step``, obstacle, arm part, penetration
``check``       ``step``, each fact with ``expected`` and ``observed``, ``ok``
``replan``      ``reason``, the new initial facts, ``count``
``done``        ``success``, ``reason``, the goal facts' values, ``interrupted``

Wall-clock fields (``wall``, the planner's ``time_s``, ``done``'s ``timing``) are the only ones that differ
between two runs of the same task and seed.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

WALL_FIELDS = ("wall", "time_s", "timing")


def _plain(value):
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, (np.floating, float)):
        return round(float(value), 6)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


class RunLog:
    """Writes records to ``path`` (or nowhere with ``None``) and keeps them in memory.

    Parameters
    ----------
    path : path or None
    clock : callable
        Simulated time now (s).
    """

    def __init__(self, path=None, clock=lambda: 0.0):
        self.path = None if path is None else Path(path)
        self.clock = clock
        self.records: list[dict] = []
        self._start = time.perf_counter()
        self._file = None if self.path is None else open(self.path, "w", encoding="utf-8")

    def write(self, record: str, **fields) -> dict:
        """Append one record and flush it to disk."""
        entry = {"record": record, "time": round(float(self.clock()), 6),
                 "wall": round(time.perf_counter() - self._start, 3), **_plain(fields)}
        self.records.append(entry)
        if self._file is not None:
            self._file.write(json.dumps(entry, sort_keys=False) + "\n")
            self._file.flush()
        return entry

    def of(self, record: str) -> list[dict]:
        return [r for r in self.records if r["record"] == record]

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None


def read_log(path) -> list[dict]:
    """Every record of a log file; ``ValueError`` naming the line if one is not JSON."""
    records = []
    with open(path, encoding="utf-8") as handle:
        for number, line in enumerate(handle, 1):
            if not line.strip():
                continue
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError as error:
                raise ValueError(f"{path}:{number}: not a JSON record ({error.msg})") from None
    return records


def without_wall_clock(records: list[dict]) -> list[dict]:
    """The records with the wall-clock fields removed (for comparing runs)."""
    def strip(value):
        if isinstance(value, dict):
            return {k: strip(v) for k, v in value.items() if k not in WALL_FIELDS}
        if isinstance(value, list):
            return [strip(v) for v in value]
        return value
    return [strip(r) for r in records]
