"""Argument checks shared by the DMP classes: every failure is a ``ValueError`` that
names the argument and says what was expected."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from . import _quaternion as quat


def as_times(t: ArrayLike, name: str = "t", min_samples: int = 3) -> np.ndarray:
    """Sample times as a float array (T,), finite and strictly increasing."""
    t = np.asarray(t, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"{name}: expected a 1-D array of times (T,), got shape {t.shape}")
    if t.shape[0] < min_samples:
        raise ValueError(f"{name}: expected at least {min_samples} samples, got {t.shape[0]}")
    if not np.all(np.isfinite(t)):
        raise ValueError(f"{name}: expected finite times, got NaN or infinity")
    if np.any(np.diff(t) <= 0.0):
        raise ValueError(f"{name}: expected strictly increasing times")
    return t


def as_samples(y: ArrayLike, n_samples: int, name: str, n_dims: int | None = None) -> np.ndarray:
    """Samples as a float array (T, D); a 1-D array of length T is one DOF."""
    y = np.asarray(y, dtype=float)
    if y.ndim == 1 and n_dims in (None, 1):
        y = y[:, None]
    if y.ndim != 2 or y.shape[0] != n_samples or (n_dims is not None and y.shape[1] != n_dims):
        want = f"({n_samples}, {n_dims if n_dims is not None else 'D'})"
        raise ValueError(f"{name}: expected an array of shape {want}, got shape {y.shape}")
    if y.shape[1] == 0:
        raise ValueError(f"{name}: expected at least one degree of freedom")
    if not np.all(np.isfinite(y)):
        raise ValueError(f"{name}: expected finite values, got NaN or infinity")
    return y


def as_vector(v: ArrayLike, n_dims: int, name: str) -> np.ndarray:
    """One finite vector of length ``n_dims`` (a copy).

    Called on every control tick for goals and measured positions, so it is kept to
    the few NumPy calls the checks need.
    """
    v = np.array(v, dtype=float)
    if v.ndim == 0:
        v = v.reshape(1)
    if v.shape != (n_dims,):
        raise ValueError(f"{name}: expected a vector of length {n_dims}, got shape {v.shape}")
    if not np.isfinite(v).all():
        raise ValueError(f"{name}: expected finite values, got NaN or infinity")
    return v


def positive(value: float, name: str) -> float:
    """A finite, strictly positive float."""
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name}: expected a finite positive number, got {value}")
    return value


def choice(value: str, options: tuple[str, ...], name: str) -> str:
    """One of ``options``."""
    if value not in options:
        raise ValueError(f"{name}: expected one of {', '.join(map(repr, options))}, got {value!r}")
    return value


def as_quaternion(q: ArrayLike, name: str) -> np.ndarray:
    """One quaternion (4,), normalized; zero length or non-finite is a ValueError."""
    q = as_vector(q, 4, name)
    norm = float(np.linalg.norm(q))
    if norm < 1e-9:
        raise ValueError(f"{name}: expected a non-zero quaternion (w, x, y, z), got {q}")
    return q / norm


def as_quaternions(q: ArrayLike, n_samples: int, name: str) -> np.ndarray:
    """Quaternions (T, 4), normalized and made sign-continuous (q and -q are one rotation)."""
    q = as_samples(q, n_samples, name, 4)
    norms = np.linalg.norm(q, axis=1)
    if np.any(norms < 1e-9):
        raise ValueError(f"{name}: expected non-zero quaternions (w, x, y, z), sample "
                         f"{int(np.argmin(norms))} has length {norms.min():.3g}")
    return quat.make_continuous(q / norms[:, None])
