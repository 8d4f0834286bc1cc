"""What a recorder of a run is given: one :class:`TickSample` after every physics step.

The control loop (:class:`~oacplan.execution.executor.Executor`) calls
``recorder.tick(sample)`` after every physics step it takes, inside a movement and
between movements (backing off, holding still); ``recorder.close()`` writes what was
recorded.  A recorder reads the world itself for what the sample does not carry (a
video renders it); the sample is what only the control loop knows.  Several recorders
run side by side through :class:`Recorders`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from oacplan.world.perception import Pose

if TYPE_CHECKING:       # a recorder module need not load FCL
    from oacplan.world.arm_geometry import Clearance


@dataclass(frozen=True)
class TickSample:
    """One control tick, as the control loop saw it.

    Attributes
    ----------
    time : float
        Simulated seconds after the physics step.
    step : int or None
        The active plan step (0-based, as in the log's ``step``); None outside a
        movement (backing off, holding still).
    commanded : Pose or None
        The hand (TCP) pose sent to the controller this tick.
    measured : Pose
        The TCP pose after the physics step.
    clearance : Clearance or None
        The nearest pair between the arm (or what it holds) and the active step's
        obstacles; None when none is within reach of the check or outside a movement.
    taught : array (T, 3) or None
        The active step's taught (demonstration) TCP path, in the frame it was taught in.
    """

    time: float
    step: int | None
    commanded: Pose | None
    measured: Pose
    clearance: Clearance | None = None
    taught: np.ndarray | None = None


class Recorder(Protocol):
    """What the control loop calls."""

    def tick(self, sample: TickSample) -> None: ...

    def close(self) -> None: ...


class Recorders:
    """Several recorders as one: each gets every tick, each is closed."""

    def __init__(self, recorders: Sequence[Recorder]):
        self.recorders = list(recorders)

    def tick(self, sample: TickSample) -> None:
        for recorder in self.recorders:
            recorder.tick(sample)

    def close(self) -> None:
        for recorder in self.recorders:
            recorder.close()
