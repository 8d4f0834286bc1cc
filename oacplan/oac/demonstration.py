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

import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from oacplan.errors import InputError

COLUMNS = ("t", "x", "y", "z", "qw", "qx", "qy", "qz", "gripper")
MIN_SAMPLES = 3           # the DMP learner's minimum
# The largest magnitude of each column: an hour and more of demonstration, 10 m from the
# robot's base, a quaternion component, a gripper wider than a metre are not a
# demonstration of an arm on a table (and 1e300 m would learn a DMP with goal 5e299).
LIMITS = (1e4, 10.0, 10.0, 10.0, 2.0, 2.0, 2.0, 2.0, 1.0)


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
    return parse_demonstration(path, read_bytes(path))


def read_bytes(path: Path) -> bytes:
    """The bytes of a demonstration file (:class:`InputError` when it cannot be read)."""
    try:
        return path.read_bytes()
    except OSError as error:
        raise InputError(f"demonstration: {unreadable(error)}", file=str(path)) from None


def unreadable(error: OSError) -> str:
    """Why a file could not be read, in a few words ("not found")."""
    if isinstance(error, FileNotFoundError):
        return "not found"
    return (error.strerror or "unreadable").lower()


def parse_demonstration(path: Path, data: bytes) -> Demonstration:
    """The demonstration in ``data``, the bytes of the file ``path`` (see
    :func:`read_demonstration`).

    The numbers are parsed by one :func:`numpy.loadtxt` call and checked as arrays;
    only a file that fails a check is read again row by row, to say where it is wrong.
    """
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise InputError(f"expected UTF-8 text (byte {error.start})", file=str(path)) from None
    first = text.split("\n", 1)[0].rstrip("\r")
    if tuple(cell.strip() for cell in first.split(",")) != COLUMNS:
        got = f"got {first[:60]!r}" if text else "the file is empty"
        raise InputError(f"expected the header {','.join(COLUMNS)}, {got}", file=str(path),
                         line=1, column=1)
    try:
        values = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2,
                            comments=None)
    except ValueError:
        values = None
    if values is None or not _valid(values):
        values = _checked_rows(text, path)
    return Demonstration(path, values[:, 0], values[:, 1:4], values[:, 4:8], values[:, 8])


def _valid(values: np.ndarray) -> bool:
    """Whether parsed ``values`` pass every check of :func:`_checked_rows`."""
    if values.shape[1] != len(COLUMNS) or len(values) < MIN_SAMPLES:
        return False
    if not (np.isfinite(values).all() and (np.abs(values) <= LIMITS).all()):
        return False
    quaternion = values[:, 4:8]
    return bool((values[1:, 0] > values[:-1, 0]).all()
                and (np.sqrt((quaternion * quaternion).sum(axis=1)) >= 1e-6).all())


def _checked_rows(text: str, path: Path) -> np.ndarray:
    """The samples (T, 9) of a file read row by row, or the :class:`InputError` of its
    first bad row or cell."""
    lines = text.splitlines()
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        rows.append(_row(line, path, number))
    if len(rows) < MIN_SAMPLES:
        raise InputError(f"expected at least {MIN_SAMPLES} samples, got {len(rows)}",
                         file=str(path), line=len(lines) + 1 if lines else 1)
    data = np.array([values for values, _ in rows])
    for (values, where), previous in zip(rows[1:], data[:-1, 0], strict=True):
        if values[0] <= previous:
            raise InputError(f"expected t > {previous:g} (strictly increasing times), got "
                             f"{values[0]:g}", file=str(path), line=where[0][0],
                             column=where[0][1], field="t")
    for values, where in rows:
        if math.sqrt(sum(v * v for v in values[4:8])) < 1e-6:
            raise InputError("expected a unit quaternion (w, x, y, z), got a zero one",
                             file=str(path), line=where[4][0], column=where[4][1], field="qw")
    return data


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
    for cell, column, name, limit in zip(cells, starts, COLUMNS, LIMITS, strict=True):
        try:
            value = float(cell)
        except ValueError:
            value = None
        if value is None or not math.isfinite(value):
            raise InputError(f"expected a finite number, got {cell.strip()[:30]!r}",
                             file=str(path), line=number, column=column, field=name)
        if abs(value) > limit:
            raise InputError(f"expected a number within +-{limit:g}, got {value:g}",
                             file=str(path), line=number, column=column, field=name)
        values.append(value)
    return values, [(number, c) for c in starts]
