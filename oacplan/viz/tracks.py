"""Samples of one entity over time, kept until they are sent to the recording as columns.

Logging a sample at a time costs the Rerun SDK about 0.1 ms per call; a run samples tens
of thousands of rows, so the rows are buffered and sent as one batch of columns per
entity (``send_columns``) when the recorder flushes.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from oacplan.viz.recording import Recording

Columns = Callable[[Any, list], Any]        # (rerun module, rows) -> a ComponentColumnList


class Track:
    """The rows of ``entity`` at their times, until :meth:`flush` sends them.

    Parameters
    ----------
    entity : str
    columns : callable
        ``columns(rr, rows)``: the rows as an archetype's columns (see :func:`scalars`,
        :func:`transforms`, :func:`points`, :func:`segments`).
    """

    def __init__(self, entity: str, columns: Columns):
        self.entity = entity
        self.build = columns
        self.times: list[float] = []
        self.rows: list = []

    def add(self, time: float, row) -> None:
        self.times.append(time)
        self.rows.append(row)

    def flush(self, recording: Recording) -> None:
        if self.times:
            recording.columns(self.entity, self.times, self.build(recording.rr, self.rows))
        self.times, self.rows = [], []


def scalars(rr, rows: list):
    """One number a row."""
    return rr.Scalars.columns(scalars=np.asarray(rows, dtype=float))


def transforms(rr, rows: list):
    """A pose a row: (position (3,), quaternion (w, x, y, z))."""
    position = np.array([r[0] for r in rows], dtype=float)
    wxyz = np.array([r[1] for r in rows], dtype=float)
    return rr.Transform3D.columns(translation=position, quaternion=wxyz[:, [1, 2, 3, 0]])


def points(rr, rows: list):
    """Points a row: an array (n, 3), n may differ from row to row."""
    arrays = [np.asarray(r, dtype=float).reshape(-1, 3) for r in rows]
    return rr.Points3D.columns(positions=np.concatenate(arrays)).partition(
        [len(a) for a in arrays])


def segments(rr, rows: list):
    """A segment a row ((2, 3): from, to), or None for none: nothing is drawn then."""
    present = [r for r in rows if r is not None]
    # one (k, 2, 3) array: the SDK converts it a hundred times faster than k arrays
    strips = np.array(present, dtype=float).reshape(-1, 2, 3)
    return rr.LineStrips3D.columns(strips=strips).partition(
        [0 if r is None else 1 for r in rows])
