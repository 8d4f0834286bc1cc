"""A primitive's movement as a DMP to execute, whichever way the library gives it.

The ``movement`` section (:mod:`oacplan.oac.movement`) names one of three sources; each
becomes one :class:`~oacplan.dmp.CartesianDMP` and a *reference* movement (what the
executor reads off a recording: where the fingers start to close, the displacement):

- ``demo``: the DMP learned from the demonstration (Pastor section II, weights by least
  squares, Pastor eq. 8); the reference is the recording;
- ``dmp`` (with or without its ``demo``): the saved DMP (``oacplan learn``); the
  reference is its ``demo`` when given, else its own rollout;
- ``demos`` + ``query``: the examples generalized at the perceived query point (Ude
  section 3): position and gripper by locally weighted regression (Ude eq. 11, 16-17)
  with duration and goal from the B-spline maps (Ude eq. 12-14); the orientation part is
  that of the example nearest the query (the examples of one movement share their
  orientation path up to the teacher's variation).  Both parts use the same basis,
  gains and transformation system, so they are one Cartesian DMP; the reference is its
  rollout, a demonstration as it would have been recorded at the query.

Everything is learned once per :class:`LearnedMovement` and cached.
"""

from __future__ import annotations

import zipfile

import numpy as np
from numpy.typing import ArrayLike

from oacplan.dmp import CartesianDMP, ExampleLibrary
from oacplan.oac.demonstration import Demonstration, read_demonstration
from oacplan.oac.movement import Movement

REFERENCE_RATE = 480.0      # Hz of a reference rolled out from a DMP, as the recordings


class LearnedMovement:
    """The executable DMP of a :class:`Movement`.

    Parameters
    ----------
    movement : Movement
        A loaded movement section (its paths are absolute).
    n_basis : int
        Basis functions of DMPs learned here (a saved DMP keeps its own).

    Raises
    ------
    InputError
        When a demonstration file is missing or malformed (at its line and column).
    """

    def __init__(self, movement: Movement, n_basis: int = 50):
        self.movement = movement
        self.n_basis = int(n_basis)
        self._single: tuple[CartesianDMP, Demonstration] | None = None
        self._examples: list[tuple[np.ndarray, Demonstration]] = []
        self._orientations: dict[int, CartesianDMP] = {}
        self._library: ExampleLibrary | None = None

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
        if self.query_size is None:
            return self._single_source()[0]
        q = self._query(query)
        library = self._library_of_examples()
        orientation = self._orientation(self._nearest_index(q))
        return CartesianDMP(library.generalize(q), orientation.orientation_weights,
                            orientation.start_quaternion, orientation.goal_quaternion)

    def nearest(self, query: ArrayLike) -> tuple[CartesianDMP, Demonstration]:
        """The example nearest ``query``: its DMP (fitted whole) and its recording -- what
        stands in where the query lies outside every example's kernel support."""
        index = self._nearest_index(self._query(query))
        return self._orientation(index), self._examples[index][1]

    def reference(self, query: ArrayLike | None = None) -> Demonstration:
        """The movement as recorded (or as it would be recorded at ``query``)."""
        if self.query_size is None:
            return self._single_source()[1]
        return _rolled_out(self.dmp(query))

    # -- internals -----------------------------------------------------------------------

    def _query(self, query: ArrayLike | None) -> np.ndarray:
        if query is None:
            raise ValueError("query: this movement is generalized from examples; give the "
                             "perceived point of its query binding")
        q = np.asarray(query, dtype=float).ravel()
        if q.size < self.query_size or not np.all(np.isfinite(q)):
            raise ValueError(f"query: expected at least {self.query_size} finite coordinates, "
                             f"got {np.asarray(query).tolist()}")
        return q[:self.query_size]

    def _nearest_index(self, q: np.ndarray) -> int:
        self._library_of_examples()
        return int(np.argmin([np.linalg.norm(point - q) for point, _ in self._examples]))

    def _single_source(self) -> tuple[CartesianDMP, Demonstration]:
        if self._single is None:
            m = self.movement
            demo = read_demonstration(m.demo) if m.demo is not None else None
            if m.dmp is not None:
                try:
                    dmp = CartesianDMP.load(m.dmp)
                except (OSError, ValueError, KeyError, zipfile.BadZipFile) as error:
                    raise m.file_marks[m.dmp].error(f"DMP file {m.dmp}: cannot be read "
                                                    f"({error})", "movement") from None
            else:
                dmp = _fit(demo, self.n_basis)
            self._single = (dmp, demo if demo is not None else _rolled_out(dmp))
        return self._single

    def _library_of_examples(self) -> ExampleLibrary:
        if self._library is None:
            library = ExampleLibrary(n_basis=self.n_basis, formulation=_FORMULATION)
            # (its gains and canonical system are the Cartesian DMP's defaults)
            for example in self.movement.examples:
                demo = read_demonstration(example.file)
                library.add(example.query, demo.t, np.column_stack([demo.position,
                                                                    demo.gripper]))
                self._examples.append((np.array(example.query), demo))
            self._library = library
        return self._library

    def _orientation(self, index: int) -> CartesianDMP:
        if index not in self._orientations:
            self._orientations[index] = _fit(self._examples[index][1], self.n_basis)
        return self._orientations[index]


# The transformation system of both parts (Pastor eq. 6: no mirroring, start == goal works).
_FORMULATION = "pastor"


def _fit(demo: Demonstration, n_basis: int) -> CartesianDMP:
    return CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None],
                              n_basis=n_basis, formulation=_FORMULATION)


def _rolled_out(dmp: CartesianDMP) -> Demonstration:
    r = dmp.rollout(dt=1.0 / REFERENCE_RATE)
    return Demonstration(None, r.t, r.position, r.quaternion, r.gripper[:, 0])
