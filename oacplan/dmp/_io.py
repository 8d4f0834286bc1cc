"""Saving and loading DMPs as NPZ files (weights and parameters, nothing pickled).

Each file holds the arrays and numbers of the DMP's ``parameters()`` plus ``kind``, the
class name, so that a file is read back into the class that wrote it.  The same DMP
writes the same bytes: ``np.savez`` stamps each member with the current time, so the
archive is written here with a fixed one (a library refitted from its demonstrations is
then identical to the shipped one, file for file).
"""

from __future__ import annotations

import os
import zipfile

import numpy as np

_EPOCH = (1980, 1, 1, 0, 0, 0)      # the earliest time a ZIP member can carry


def save(dmp, path: str | os.PathLike) -> None:
    """Write ``dmp.parameters()`` and its class name to ``path`` (NPZ)."""
    arrays = {key: np.asarray(value) for key, value in dmp.parameters().items()
              if value is not None}
    members = {"kind": np.asarray(type(dmp).__name__), **arrays}
    with open(path, "wb") as stream, zipfile.ZipFile(stream, "w") as archive:
        for key, value in members.items():
            info = zipfile.ZipInfo(f"{key}.npy", date_time=_EPOCH)
            with archive.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, value, allow_pickle=False)


def load(path: str | os.PathLike, cls):
    """Read a DMP of class ``cls`` written by :func:`save`."""
    with np.load(path, allow_pickle=False) as data:
        kind = str(data["kind"]) if "kind" in data else None
        if kind != cls.__name__:
            raise ValueError(f"path: expected a saved {cls.__name__}, got {kind!r}")
        values = {key: data[key] for key in data.files if key != "kind"}
    parameters = {key: (value.item() if value.ndim == 0 else value)
                  for key, value in values.items()}
    return cls.from_parameters(parameters)
