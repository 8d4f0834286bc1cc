"""Saving and loading DMPs as NPZ files (weights and parameters, nothing pickled).

Each file holds the arrays and numbers of the DMP's ``parameters()`` plus ``kind``, the
class name, so that a file is read back into the class that wrote it.
"""

from __future__ import annotations

import os

import numpy as np


def save(dmp, path: str | os.PathLike) -> None:
    """Write ``dmp.parameters()`` and its class name to ``path`` (NPZ)."""
    arrays = {key: np.asarray(value) for key, value in dmp.parameters().items()
              if value is not None}
    with open(path, "wb") as stream:
        np.savez(stream, kind=np.asarray(type(dmp).__name__), **arrays)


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
