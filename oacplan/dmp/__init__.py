"""Dynamic movement primitives: learning, integration, coupling (arrays in, arrays out).

The papers' equations are cited by number: Ude, Gams, Asfour, "Generalization of example
movements with dynamic systems"; Pastor, Hoffmann, Asfour, Schaal, ICRA 2009.
"""

from ._cartesian import CartesianDMP, CartesianState
from ._coupling import CouplingTerm, ObstacleAvoidance
from ._dmp import DMP
from ._example_library import ExampleLibrary
from ._sequencer import Sequencer, SequenceRollout, SequenceState
from ._state import DMPState
from ._trajectory import CartesianTrajectory, Trajectory

__all__ = [
    "CartesianDMP",
    "CartesianState",
    "CartesianTrajectory",
    "CouplingTerm",
    "DMP",
    "DMPState",
    "ExampleLibrary",
    "ObstacleAvoidance",
    "SequenceRollout",
    "SequenceState",
    "Sequencer",
    "Trajectory",
]
