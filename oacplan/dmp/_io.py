"""Saving and loading DMPs as NPZ files (weights and parameters, nothing pickled).

Each file holds the arrays and numbers of the DMP's ``parameters()`` plus ``kind``, the
class name, so that a file is read back into the class that wrote it.  The same DMP
writes the same bytes: ``np.savez`` stamps each member with the current time, so the
archive is written here with a fixed one (a library refitted from its demonstrations is
then identical to the shipped one, file for file).

Reading trusts nothing in the file: every member's ``.npy`` header is read first
(:mod:`numpy.lib.format`) and its shape and type checked against the bytes the archive
really holds, so a header that claims a huge array is refused before anything is
allocated; only numbers and text are accepted (no objects), and floats must be finite.
"""

from __future__ import annotations

import math
import os
import struct
import zipfile
import zlib
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

_EPOCH = (1980, 1, 1, 0, 0, 0)      # the earliest time a ZIP member can carry
#: The largest member read (bytes): far above any DMP or example library, far below
#: what would exhaust memory.
MAX_MEMBER_BYTES = 1 << 28
_MAX_HEADER_BYTES = 10_000
_KINDS = "fiubU"                     # float, int, unsigned, bool, text: never objects


def write_npz(path: str | os.PathLike, kind: str, members: Mapping[str, ArrayLike]) -> None:
    """Write ``members`` and ``kind`` (what the file holds) as an uncompressed NPZ."""
    arrays = {"kind": np.asarray(kind), **{key: np.asarray(value)
                                           for key, value in members.items()}}
    with open(path, "wb") as stream, zipfile.ZipFile(stream, "w") as archive:
        for key, value in arrays.items():
            info = zipfile.ZipInfo(f"{key}.npy", date_time=_EPOCH)
            with archive.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, value, allow_pickle=False)


# What zipfile, zlib and numpy's header reader raise on a damaged archive: an unknown
# compression, an "encrypted" flag, a bad stream, a header that is not a dict literal.
_DAMAGED = (zipfile.BadZipFile, zipfile.LargeZipFile, EOFError, NotImplementedError,
            RuntimeError, zlib.error, SyntaxError, struct.error, KeyError, OSError)


def read_npz(path: str | os.PathLike, kind: str) -> dict[str, Any]:
    """The members of an NPZ written by :func:`write_npz` for ``kind``.

    0-d arrays come back as Python scalars, the others as arrays.

    Raises
    ------
    OSError
        The file is missing or unreadable.
    ValueError
        Anything else: not a ZIP archive, truncated, a member that is not a plain
        ``.npy`` array, a shape that disagrees with the stored bytes or exceeds
        :data:`MAX_MEMBER_BYTES`, non-finite floats, or another ``kind``.
    """
    arrays = {}
    with open(path, "rb") as handle:            # OSError: missing or unreadable
        try:
            with zipfile.ZipFile(handle) as archive:
                for info in archive.infolist():
                    if not info.filename.endswith(".npy"):
                        raise ValueError(f"{info.filename}: expected only .npy members")
                    arrays[info.filename[:-len(".npy")]] = _read_member(archive, info)
        except _DAMAGED as error:
            raise ValueError(f"not a readable NPZ archive ({type(error).__name__}: "
                             f"{error})") from None
    found = arrays.pop("kind", None)
    if found is None or found.ndim != 0 or found.dtype.kind != "U" or str(found) != kind:
        raise ValueError(f"path: expected a saved {kind}, got "
                         f"{None if found is None else str(found)!r}")
    return {key: value.item() if value.ndim == 0 else value for key, value in arrays.items()}


def _read_member(archive: zipfile.ZipFile, info: zipfile.ZipInfo) -> np.ndarray:
    """One ``.npy`` member, its header checked before its data is read."""
    name = info.filename
    with archive.open(info) as stream:
        version = np.lib.format.read_magic(stream)
        if version == (1, 0):
            header = np.lib.format.read_array_header_1_0(stream, _MAX_HEADER_BYTES)
        elif version == (2, 0):
            header = np.lib.format.read_array_header_2_0(stream, _MAX_HEADER_BYTES)
        else:
            raise ValueError(f"{name}: unsupported .npy version {version}")
        shape, fortran, dtype = header
        if dtype.kind not in _KINDS or dtype.hasobject or dtype.fields is not None:
            raise ValueError(f"{name}: expected numbers or text, got dtype {dtype}")
        size = math.prod(shape) * dtype.itemsize
        stored = info.file_size - stream.tell()
        if size > MAX_MEMBER_BYTES or size != stored:
            raise ValueError(f"{name}: the header claims shape {shape} ({size} bytes), the "
                             f"archive holds {stored} bytes"
                             + (f" (at most {MAX_MEMBER_BYTES} are read)"
                                if size > MAX_MEMBER_BYTES else ""))
        data = stream.read(size)
    if len(data) != size:
        raise ValueError(f"{name}: truncated ({len(data)} of {size} bytes)")
    array = np.frombuffer(data, dtype=dtype).reshape(shape, order="F" if fortran else "C")
    if dtype.kind == "f" and not np.isfinite(array).all():
        raise ValueError(f"{name}: expected finite numbers, got NaN or infinity")
    return array.copy(order="K")          # the stored memory order, as numpy.load gives it


def save(dmp, path: str | os.PathLike) -> None:
    """Write ``dmp.parameters()`` and its class name to ``path`` (NPZ)."""
    write_npz(path, type(dmp).__name__, {key: value for key, value in dmp.parameters().items()
                                         if value is not None})


def load(path: str | os.PathLike, cls):
    """Read a DMP of class ``cls`` written by :func:`save` (errors as :func:`read_npz`)."""
    parameters = read_npz(path, cls.__name__)
    try:
        return cls.from_parameters(parameters)
    except (KeyError, TypeError) as error:
        raise ValueError(f"expected the parameters of a {cls.__name__} ({error!r})") from None
