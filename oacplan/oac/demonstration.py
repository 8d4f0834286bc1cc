"""A demonstration file: the CSV a teacher recorded, read with the position of every error.

Format (``library/demos/*.csv``, written by :mod:`oacplan.world.teacher`)::

    t,x,y,z,qw,qx,qy,qz,gripper
    0.000000,0.307000,0.000000,0.486900,0.000000,1.000000,0.000000,0.000000,0.080000
    ...

Time in s, strictly increasing; TCP position in m in the robot base frame; orientation a
unit quaternion ``(w, x, y, z)`` (any sign: ``q`` and ``-q`` are one rotation, the DMP
makes them continuous); finger opening in m.  A bad cell is an :class:`InputError` at its
line and column, so a hand-edited recording is fixed where it is wrong.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from oacplan.errors import InputError

COLUMNS = ("t", "x", "y", "z", "qw", "qx", "qy", "qz", "gripper")
MIN_SAMPLES = 3           # the DMP learner's minimum


@dataclass(frozen=True)
class Demonstration:
    """One recorded movement: ``t`` (T,), ``position`` (T, 3), ``orientation`` (T, 4),
    ``gripper`` (T,); ``file`` is None for one rolled out from a DMP."""

    file: Path | None
    t: np.ndarray
    position: np.ndarray
    orientation: np.ndarray
    gripper: np.ndarray


def read_demonstration(path: str | Path) -> Demonstration:
    """Read and check a demonstration CSV.

    Raises
    ------
    InputError
        At the file (missing, not UTF-8), the header, or the first bad cell (line and
        column), saying what was expected.
    """
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8")
    except FileNotFoundError:
        raise InputError("demonstration: not found", file=str(path)) from None
    except UnicodeDecodeError as error:
        raise InputError(f"expected UTF-8 text (byte {error.start})", file=str(path)) from None
    except OSError as error:
        raise InputError(f"demonstration: {(error.strerror or 'unreadable').lower()}",
                         file=str(path)) from None
    lines = text.splitlines()
    header = [cell.strip() for cell in lines[0].split(",")] if lines else []
    if tuple(header) != COLUMNS:
        got = f"got {lines[0][:60]!r}" if lines else "the file is empty"
        raise InputError(f"expected the header {','.join(COLUMNS)}, {got}", file=str(path),
                         line=1, column=1)
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        rows.append(_row(line, path, number))
    if len(rows) < MIN_SAMPLES:
        raise InputError(f"expected at least {MIN_SAMPLES} samples, got {len(rows)}",
                         file=str(path), line=len(lines) + 1 if lines else 1)
    data = np.array([values for values, _ in rows])
    for (values, where), previous in zip(rows[1:], data[:-1, 0]):
        if values[0] <= previous:
            raise InputError(f"expected t > {previous:g} (strictly increasing times), got "
                             f"{values[0]:g}", file=str(path), line=where[0][0],
                             column=where[0][1], field="t")
    for values, where in rows:
        if math.sqrt(sum(v * v for v in values[4:8])) < 1e-6:
            raise InputError("expected a unit quaternion (w, x, y, z), got a zero one",
                             file=str(path), line=where[4][0], column=where[4][1], field="qw")
    return Demonstration(path, data[:, 0], data[:, 1:4], data[:, 4:8], data[:, 8])


def _row(line: str, path: Path, number: int) -> tuple[list[float], list[tuple[int, int]]]:
    """The numbers of one CSV line and the (line, column) of each cell."""
    cells, starts, start = line.split(","), [], 0
    for cell in cells:
        starts.append(start + 1 + (len(cell) - len(cell.lstrip())))
        start += len(cell) + 1
    if len(cells) != len(COLUMNS):
        raise InputError(f"expected {len(COLUMNS)} comma-separated numbers "
                         f"({','.join(COLUMNS)}), got {len(cells)}", file=str(path),
                         line=number, column=1)
    values = []
    for cell, column, name in zip(cells, starts, COLUMNS):
        try:
            value = float(cell)
        except ValueError:
            value = None
        if value is None or not math.isfinite(value):
            raise InputError(f"expected a finite number, got {cell.strip()[:30]!r}",
                             file=str(path), line=number, column=column, field=name)
        values.append(value)
    return values, [(number, c) for c in starts]
