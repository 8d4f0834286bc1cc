"""A primitive's movement as a DMP to execute, whichever way the library gives it.

The ``movement`` section (:mod:`oacplan.oac.movement`) names one of three sources; each
becomes one :class:`~oacplan.dmp.CartesianDMP` and a *reference* movement (what the
executor reads off a recording: where the fingers start to close, the displacement):

- ``demo``: the DMP learned from the demonstration (Pastor section II, weights by least
  squares, Pastor eq. 8); the reference is the recording;
- ``dmp`` (with or without its ``demo``): the saved DMP (``oacplan learn``); the
  reference is its ``demo`` when given, else its own rollout;
- ``demos`` + ``query`` (and the ``dmp`` file ``oacplan learn --all`` learned them into,
  :mod:`oacplan.oac.learned_examples`): the examples generalized at the perceived query
  point (Ude section 3): position and gripper by locally weighted regression (Ude
  eq. 11, 16-17) with duration and goal from the B-spline maps (Ude eq. 12-14); the
  orientation part is that of the example nearest the query (the examples of one
  movement share their orientation path up to the teacher's variation).  Both parts
  use the same basis, gains and transformation system, so they are one Cartesian DMP;
  the reference is its rollout, a demonstration as it would have been recorded at the
  query.  When the examples' files or query points differ from those the ``dmp`` file
  was learned from, they are learned again in memory, with a one-line note on stderr
  (a run never writes into the library).

Every file is read when the :class:`LearnedMovement` is made, so a missing or malformed
one is an :class:`InputError` then, not in the middle of a run.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from oacplan.dmp import CartesianDMP
from oacplan.oac import learned_examples
from oacplan.oac.demonstration import (
    Demonstration,
    parse_demonstration,
    read_demonstration,
    unreadable,
)
from oacplan.oac.learned_examples import LearnedExamples
from oacplan.oac.movement import Movement

REFERENCE_RATE = 480.0      # Hz of a reference rolled out from a DMP, as the recordings


class LearnedMovement:
    """The executable DMP of a :class:`Movement`.

    Parameters
    ----------
    movement : Movement
        A loaded movement section (its paths are absolute).
    n_basis : int
        Basis functions of DMPs learned here (a saved file keeps its own).

    Raises
    ------
    InputError
        When a file of the movement is missing or malformed (a demonstration at its line
        and column, a saved file at the primitive's ``dmp:``).
    """

    def __init__(self, movement: Movement, n_basis: int = 50):
        self.movement = movement
        self.n_basis = int(n_basis)
        self._sources = [_read(movement, e.file) for e in movement.examples]
        self._recordings: dict[int, Demonstration] = {}
        self._points = [np.array(e.query) for e in movement.examples]
        self._examples = self._learned_examples() if movement.examples else None
        self._single = None if movement.examples else self._single_source()

    @property
    def query_size(self) -> int | None:
        """Coordinates of the query point (the leading ones of the world point), or None
        for a movement that needs no query."""
        examples = self.movement.examples
        return len(examples[0].query) if examples else None

    def dmp(self, query: ArrayLike | None = None) -> CartesianDMP:
        """The DMP; ``query`` (the perceived point of ``movement.query``, e.g. an object's
        position) is needed for a movement generalized from examples and ignored
        otherwise.  A longer point is cut to :attr:`query_size` coordinates."""
        if self._single is not None:
            return self._single[0]
        q = self._query(query)
        examples = self._learned()
        orientation = examples.examples[self._nearest_index(q)]
        return CartesianDMP(examples.library.generalize(q),
                            orientation.orientation_weights, orientation.start_quaternion,
                            orientation.goal_quaternion)

    def covers(self, query: ArrayLike) -> bool:
        """Whether the examples generalize to ``query`` (some example's kernel support
        holds it); outside, :meth:`nearest` stands in."""
        return self._learned().library.covers(self._query(query))

    def nearest(self, query: ArrayLike) -> tuple[CartesianDMP, Demonstration]:
        """The example nearest ``query``: its DMP (fitted whole) and its recording -- what
        stands in where the query lies outside every example's kernel support."""
        index = self._nearest_index(self._query(query))
        return self._learned().examples[index], self._recording(index)

    def reference(self, query: ArrayLike | None = None) -> Demonstration:
        """The movement as recorded (or as it would be recorded at ``query``)."""
        if self._single is not None:
            return self._single[1]
        return _rolled_out(self.dmp(query))

    # -- internals -----------------------------------------------------------------------

    def _learned(self) -> LearnedExamples:
        if self._examples is None:
            raise ValueError("query: this movement is not generalized from examples")
        return self._examples

    def _query(self, query: ArrayLike | None) -> np.ndarray:
        size = self.query_size
        if size is None:
            raise ValueError("query: this movement is not generalized from examples")
        if query is None:
            raise ValueError("query: this movement is generalized from examples; give the "
                             "perceived point of its query binding")
        q = np.asarray(query, dtype=float).ravel()
        if q.size < size or not np.all(np.isfinite(q)):
            raise ValueError(f"query: expected at least {size} finite coordinates, "
                             f"got {np.asarray(query).tolist()}")
        return q[:size]

    def _nearest_index(self, q: np.ndarray) -> int:
        return int(np.argmin([np.linalg.norm(point - q) for point in self._points]))

    def _recording(self, index: int) -> Demonstration:
        """An example's recording, parsed from the bytes read at construction on first
        use (the file's digest matched those the examples were learned from, so it
        parses)."""
        if index not in self._recordings:
            self._recordings[index] = parse_demonstration(self.movement.examples[index].file,
                                                          self._sources[index])
        return self._recordings[index]

    def _single_source(self) -> tuple[CartesianDMP, Demonstration]:
        m = self.movement
        demo = read_demonstration(m.demo) if m.demo is not None else None
        if m.dmp is not None:
            try:
                dmp = CartesianDMP.load(m.dmp)
            except (OSError, ValueError) as error:
                raise m.file_marks[m.dmp].error(f"DMP file {m.dmp}: cannot be read "
                                                f"({error})", "movement") from None
        elif demo is not None:
            dmp = learned_examples.fit(demo, self.n_basis)
        else:
            raise m.mark.error("expected demo, demos or dmp", "movement")
        return dmp, demo if demo is not None else _rolled_out(dmp)

    def _learned_examples(self) -> LearnedExamples:
        """The examples from the movement's ``dmp`` file when it was learned from the
        files read now, else learned here."""
        m = self.movement
        digests = [learned_examples.file_digest(data) for data in self._sources]
        saved = None
        if m.dmp is not None:
            try:
                saved = learned_examples.load(m.dmp)
            except (OSError, ValueError) as error:
                raise m.file_marks[m.dmp].error(f"DMP file {m.dmp}: cannot be read "
                                                f"({error})", "movement") from None
            if saved.digest == learned_examples.digest(m, digests, saved.n_basis):
                return saved
            note = m.file_marks[m.dmp].error(
                f"{_changes(m, saved, digests)}: learning the examples again in memory "
                f"(`oacplan learn --all` updates the file)", "movement")
            print(f"oacplan: note: {note}", file=sys.stderr)
        for index, example in enumerate(m.examples):
            self._recordings[index] = parse_demonstration(example.file, self._sources[index])
        try:
            return learned_examples.learn(m, [self._recordings[k] for k in range(len(digests))],
                                          digests, self.n_basis if saved is None
                                          else saved.n_basis)
        except ValueError as error:
            raise m.mark.error(f"cannot learn the examples: {error}", "movement") from None


def _read(movement: Movement, path: Path) -> bytes:
    """A file of the movement, or the :class:`InputError` where the primitive names it."""
    try:
        return path.read_bytes()
    except OSError as error:
        raise movement.file_marks[path].error(f"movement file {path}: {unreadable(error)}",
                                              "movement") from None


def _changes(movement: Movement, saved: LearnedExamples, digests: list[str]) -> str:
    """What differs between the examples and those ``movement.dmp`` was learned from."""
    name = movement.dmp.name if movement.dmp is not None else "the file"
    if len(saved.file_digests) != len(digests):
        return (f"{name} was learned from {len(saved.file_digests)} examples, the movement "
                f"has {len(digests)}")
    for example, old, new in zip(movement.examples, saved.file_digests, digests, strict=True):
        if old != new:
            return f"{example.file.name} changed since {name} was learned"
    return f"the query points or the learning settings changed since {name} was learned"


def _rolled_out(dmp: CartesianDMP) -> Demonstration:
    r = dmp.rollout(dt=1.0 / REFERENCE_RATE)
    return Demonstration(None, r.t, r.position, r.quaternion, r.gripper[:, 0])
