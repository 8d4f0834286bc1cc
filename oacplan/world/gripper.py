"""The Panda's gripper as movements use it: how far it opens, when a demonstration's
fingers close, and the command that makes them press.

A demonstrated gripper channel is the *measured* finger opening, which ends at the
object's width; commanded as is, the fingers would touch without force.  So a target
narrower than the open hand is commanded :data:`PRELOAD` narrower still and the finger
position controller presses with its force limit (:func:`grip_command`).
"""

from __future__ import annotations

import numpy as np

MAX_OPENING = 0.08    # m, both fingers fully open (Franka Hand: 80 mm stroke)
PRELOAD = 0.015       # m narrower than a closing target, so the fingers press
CLOSING = 0.002       # m below the initial opening at which the fingers count as closing


def grip_command(opening: float, open_width: float) -> float:
    """The finger command for a target ``opening`` (see the module docstring)."""
    return opening - PRELOAD if opening < open_width - CLOSING else opening


def reach_end(gripper: np.ndarray) -> int:
    """Index of the first sample at which the fingers start to close."""
    closing = np.nonzero(gripper < gripper[0] - CLOSING)[0]
    return int(closing[0]) if len(closing) else len(gripper)
