"""The run log: JSON Lines, one record per line, flushed as it is written.

Records (``"record"`` names the kind; every record has ``"time"``, the simulated
seconds since the run started, and ``"wall"``, seconds of wall time):

``start``       task file, seed, planner, options
``plan``        the grounded plan (``steps``), cost, the planner's figures
``step_start``  ``step`` (0-based), primitive, its ``behaviour`` (grasp, place, ...),
                action, arguments, DMP ``start`` and
                ``goal`` (position, quaternion, gripper), ``tau``; ``approach`` (``turn``, degrees;
                ``coupled``) for a movement made another way than taught
``feasibility`` the predicted ``steps`` (clearance, obstacle, arm part, the twin's
                ``lag``) against their ``margin``; ``approaches`` (step -> approach) for
                a chain bound with other approaches
``step_end``    ``step``, ``outcome`` (``ok``, ``collision``, ``failed``), the RMS and
                maximum ``tracking_error`` (m), ``min_clearance`` (m) to the obstacles,
                ``duration`` (simulated s), the end-effector ``path`` (sampled)
``collision``   ``step``, obstacle, arm part, penetration
``check``       ``step``, each fact with ``expected`` and ``observed``, ``ok``
``replan``      ``reason``, the new initial facts, ``count``
``done``        ``success``, ``reason``, the goal facts' values, ``interrupted``

Wall-clock fields (``wall``, the planner's ``time_s``, ``done``'s ``timing``) are the only
ones that differ between two runs of the same task and seed on one machine; on another
machine the simulated figures agree within the rounding of its floating-point arithmetic.

Each record is written whole (:func:`oacplan.execution.interrupts.deferred`): a stopped
run's log is valid JSON Lines to its last line.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from oacplan.execution.interrupts import deferred
from oacplan.outputs import OutputError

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

    def __init__(self, path: str | os.PathLike[str] | None = None,
                 clock: Callable[[], float] = lambda: 0.0) -> None:
        self.path = None if path is None else Path(path)
        self.clock = clock
        self.records: list[dict] = []
        self.listeners: list[Callable[[dict], None]] = []
        self._start = time.perf_counter()
        self._fd: int | None = None     # unbuffered: a record is on disk when written
        self._size = 0                  # bytes of complete records on disk
        if self.path is not None:
            try:
                self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
            except OSError as error:
                raise OutputError(self.path, error) from None

    def write(self, record: str, **fields) -> dict:
        """Append one record to the file, whole: a record the disk refuses
        (:class:`OutputError`) is cut off again, so the file ends with a complete line."""
        entry = {"record": record, "time": round(float(self.clock()), 6),
                 "wall": round(time.perf_counter() - self._start, 3), **_plain(fields)}
        self.records.append(entry)
        fd = self._fd
        if fd is not None:
            line = memoryview((json.dumps(entry, sort_keys=False) + "\n").encode("utf-8"))
            with deferred():
                try:
                    while line:
                        line = line[os.write(fd, line):]
                except OSError as error:
                    self._abandon(fd)
                    raise OutputError(self.path, error) from None
                self._size = os.lseek(fd, 0, os.SEEK_CUR)
        for listener in self.listeners:
            listener(entry)
        return entry

    def listen(self, listener: Callable[[dict], None]) -> None:
        """Call ``listener(record)`` with every record written so far and every one
        written from now on, each as it is written (a recorder of the run)."""
        for entry in self.records:
            listener(entry)
        self.listeners.append(listener)

    def _abandon(self, fd: int) -> None:
        """Cut a half-written record off the file ``fd`` and stop writing (what is
        written stays)."""
        self._fd = None
        try:
            os.ftruncate(fd, self._size)
        except OSError:
            pass        # nothing more can be done: the records before it are on disk
        os.close(fd)

    @property
    def ended(self) -> bool:
        """Whether the log has its ``done`` record (nothing follows it)."""
        return bool(self.records) and self.records[-1]["record"] == "done"

    def of(self, record: str) -> list[dict]:
        return [r for r in self.records if r["record"] == record]

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


def without_wall_clock(records: list[dict]) -> list[dict]:
    """The records with the wall-clock fields removed (for comparing runs)."""
    def strip(value):
        if isinstance(value, dict):
            return {k: strip(v) for k, v in value.items() if k not in WALL_FIELDS}
        if isinstance(value, list):
            return [strip(v) for v in value]
        return value
    return [strip(r) for r in records]
