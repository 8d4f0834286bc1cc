"""Step behaviours: what the hand does beyond following a step's movement.

A primitive declares its behaviour in its file (``behaviour: grasp``); the run checks the
declaration against the movement before it starts (:meth:`Behaviour.check`) and binds
each step with an instance (:attr:`oacplan.execution.binding.BoundStep.behaviour`),
which the control loop (:mod:`oacplan.execution.executor`) asks, every tick, for what differs from a
plain movement:

=========  ==============================================================================
``move``   follows its movement, carrying what the hand holds (the default)
``grasp``  closes the fingers on its object where they were taught to close: the phase
           waits for a lagging hand (Pastor eq. 2), the obstacle coupling acts only very
           near, a hand it steered off the grasp point is brought back onto it first
           (:mod:`oacplan.execution.correction`), and the goal is where the fingers
           close, not where the lift ends
``place``  sets the carried object down upright as it sits in the hand now
           (:class:`~oacplan.execution.held.HeldPose`)
``release``opens the fingers
``pour``   holds the pourer at full tilt until its share of water has left it
           (:class:`~oacplan.execution.pouring.PourFeedback`); its receptacle is an
           obstacle; it comes to rest upright at its end
=========  ==============================================================================

Grasp and release change the gripper: the movement before them comes to rest first.
A behaviour a user adds is a subclass registered in :data:`BEHAVIOURS`.
"""

from __future__ import annotations

from oacplan.execution.behaviours._base import Behaviour, Move, fingers_closing
from oacplan.execution.behaviours._grasp import Grasp
from oacplan.execution.behaviours._place import Place, Release
from oacplan.execution.behaviours._pour import Pour

__all__ = ["BEHAVIOURS", "Behaviour", "Grasp", "Move", "Place", "Pour", "Release",
           "fingers_closing"]

#: behaviour name (a primitive's ``behaviour:``) -> class.
BEHAVIOURS: dict[str, type[Behaviour]] = {
    cls.name: cls for cls in (Move, Grasp, Release, Place, Pour)}
