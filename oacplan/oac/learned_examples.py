"""A movement's examples learned once, and the file that keeps them (``oacplan learn``).

A movement generalized from examples (``demos:``, Ude section 3) needs, before any query,
every example's normal-equation terms (Ude eq. 11: :class:`~oacplan.dmp.ExampleLibrary`)
and every example's own Cartesian DMP (its orientation part serves the generalized DMP,
and the whole of it stands in outside the kernel's support).  Learning them means
reading every recording and fitting it; the result depends only on the recordings, the
query points and the learning settings, so ``oacplan learn --all`` writes it to the
movement's ``dmp:`` file (``library/dmps/NAME_VARIANT.npz``) with a digest of those
inputs, and a run that finds the digest unchanged reads it instead of learning.

The file (:func:`save`, :func:`load`) is an NPZ of kind ``CartesianExamples``:
``digest`` and ``file_digests`` (SHA-256, hex), the library's
:meth:`~oacplan.dmp.ExampleLibrary.parameters` prefixed ``library.``, and the examples'
:meth:`~oacplan.dmp.CartesianDMP.parameters` stacked over the examples, prefixed
``example.``.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from oacplan.dmp import CartesianDMP, ExampleLibrary
from oacplan.dmp._io import read_npz, write_npz
from oacplan.oac.demonstration import Demonstration
from oacplan.oac.movement import Movement

KIND = "CartesianExamples"
#: Changes whenever what is learned from the same inputs changes (the reader, the fit).
FORMAT = 1
#: The transformation system of both parts (Pastor eq. 6: no mirroring, start == goal works).
FORMULATION = "pastor"
_LIBRARY, _EXAMPLE = "library.", "example."


@dataclass(frozen=True)
class LearnedExamples:
    """What a movement's examples give.

    Attributes
    ----------
    library : ExampleLibrary
        Position and gripper (4 DOFs) of every example, with its query point.
    examples : list of CartesianDMP
        Each example fitted whole, in the movement's order.
    digest : str
        :func:`digest` of the inputs they were learned from.
    file_digests : tuple of str
        SHA-256 of each example's file, in order.
    """

    library: ExampleLibrary
    examples: list[CartesianDMP]
    digest: str
    file_digests: tuple[str, ...]

    @property
    def n_basis(self) -> int:
        return self.library.n_basis


def file_digest(data: bytes) -> str:
    """SHA-256 (hex) of a file's bytes."""
    return hashlib.sha256(data).hexdigest()


def digest(movement: Movement, file_digests: Sequence[str], n_basis: int) -> str:
    """SHA-256 (hex) of everything the learned examples depend on: the format, the
    learning settings, and each example's query point and file contents."""
    settings = ExampleLibrary(n_basis=n_basis, formulation=FORMULATION, kernel_width=1.0)
    text = [f"{KIND} {FORMAT}"] + [f"{key}={getattr(settings, key)!r}" for key in
                                   ("n_basis", "formulation", "model", "alpha_x",
                                    "stiffness", "spline_degree")]
    text += [f"{[float(v) for v in e.query]!r} {d}"
             for e, d in zip(movement.examples, file_digests, strict=True)]
    return hashlib.sha256("\n".join(text).encode()).hexdigest()


def learn(movement: Movement, demos: Sequence[Demonstration], file_digests: Sequence[str],
          n_basis: int) -> LearnedExamples:
    """Learn the examples of ``movement`` from their recordings ``demos`` (in order).

    Raises
    ------
    ValueError
        When an example cannot be learned (the DMP layer's message).
    """
    library = ExampleLibrary(n_basis=n_basis, formulation=FORMULATION)
    # (its gains and canonical system are the Cartesian DMP's defaults)
    examples = []
    for example, demo in zip(movement.examples, demos, strict=True):
        library.add(example.query, demo.t, np.column_stack([demo.position, demo.gripper]))
        examples.append(fit(demo, n_basis))
    return LearnedExamples(library, examples, digest(movement, file_digests, n_basis),
                           tuple(file_digests))


def fit(demo: Demonstration, n_basis: int) -> CartesianDMP:
    """The Cartesian DMP of one recording (position, orientation, gripper)."""
    return CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None],
                              n_basis=n_basis, formulation=FORMULATION)


def save(learned: LearnedExamples, path: str | os.PathLike) -> None:
    """Write ``learned`` to ``path`` (NPZ, the same bytes for the same contents)."""
    members: dict[str, Any] = {"digest": learned.digest,
                               "file_digests": np.array(learned.file_digests)}
    members.update({_LIBRARY + key: value for key, value in learned.library.parameters().items()
                    if value is not None})
    parameters = [dmp.parameters() for dmp in learned.examples]
    members.update({_EXAMPLE + key: np.array([p[key] for p in parameters])
                    for key in parameters[0]})
    write_npz(path, KIND, members)


def load(path: str | os.PathLike) -> LearnedExamples:
    """Read a file written by :func:`save`.

    Raises
    ------
    OSError
        The file is missing or unreadable.
    ValueError
        The file is not such a file, or its contents are inconsistent.
    """
    members = read_npz(path, KIND)
    library = ExampleLibrary.from_parameters(
        {key[len(_LIBRARY):]: value for key, value in members.items()
         if key.startswith(_LIBRARY)})
    stacked = {key[len(_EXAMPLE):]: value for key, value in members.items()
               if key.startswith(_EXAMPLE)}
    file_digests = members.get("file_digests")
    count = len(library)
    if any(np.ndim(value) < 1 or len(value) != count for value in stacked.values()) or \
            file_digests is None or np.shape(file_digests) != (count,):
        raise ValueError(f"example.*, file_digests: expected {count} examples like the "
                         "library")
    examples = []
    for k in range(count):
        parameters = {key: value[k].item() if value.ndim == 1 else value[k]
                      for key, value in stacked.items()}
        try:
            dmp = CartesianDMP.from_parameters(parameters)
        except (KeyError, TypeError) as error:
            raise ValueError(f"example.*: expected the parameters of a CartesianDMP "
                             f"({error!r})") from None
        # The constructor normalizes the (checked, unit) quaternions again, which can move
        # them by a rounding step: the learned values are those in the file.
        dmp.start_quaternion = parameters["start_quaternion"].copy()
        dmp.goal_quaternion = parameters["goal_quaternion"].copy()
        examples.append(dmp)
    return LearnedExamples(library, examples, str(members.get("digest", "")),
                           tuple(str(d) for d in file_digests))
