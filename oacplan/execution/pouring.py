"""A partial pour: the duration that lets a share of the water run out of the pourer.

The taught pour (:data:`oacplan.world.teacher.POUR_TILT`) tilts the bottle just past
level and back.  The water -- a layer of particles on the bottle's bottom, far below its
rim -- never lies above the lip line at any tilt below level, and past level all of it
lies above; so how much runs out is set by *how long* the bottle stays past level,
not by how far it tilts.  Past level the particles first roll down the wall to the lip
(the roll time :math:`t_d`), then leave at a rate proportional to those still inside
(time constant :math:`\\tau_f`): of :math:`n` particles, after :math:`T` seconds past
level,

.. math:: k(T) = n \\left(1 - e^{-(T - t_d)/\\tau_f}\\right), \\quad T > t_d

run out.  A DMP run with temporal scaling :math:`\\tau` goes through every part of the
movement :math:`\\tau` times as slowly (Pastor eq. 1-3: the phase and the transformation
system are both scaled by :math:`\\tau`), so :math:`T = \\varphi\\,\\tau` with
:math:`\\varphi` the share of the demonstration spent past level.  To pour :math:`k` of
:math:`n`:

.. math:: \\tau = \\frac{t_d + \\tau_f \\ln\\!\\big(n / (n - k)\\big)}{\\varphi}

A target that would take longer than :data:`SLOWEST` times the taught pour pours what
that longest pour does.  The constants are measured in the executor with the shipped bottle, 30 particles and
the taught pour (see :data:`ROLL_TIME`).  The count :math:`n` is perceived -- the
particles inside the bottle, :func:`oacplan.world.particles.count_inside` -- or, for a
later pour of the same bound chain, predicted as what the pours before it left.
"""

from __future__ import annotations

import math

import numpy as np

# Measured: water_serving's pours, n and k per pour against the time past level.
ROLL_TIME = 0.64        # s, t_d: from the bottom to the lip at 94 degrees
OUTFLOW_TIME = 0.39     # s, tau_f
# Aim at this many times the share: what lands beside the cup, and the model's error.
MARGIN = 1.4
# Pour what is left when the target is (nearly) all of it: this many tau_f past t_d.
EMPTYING = 3.0
# At most this many times the taught duration: slower, the arm lost track of the pour
# (measured: tau = 12.9 s for a 5.3 s demonstration knocked the bottle over).
SLOWEST = 1.6


def is_pour(movement) -> bool:
    """Whether ``movement`` (:class:`oacplan.oac.movement.Movement`) pours: its goal is
    bound to a receptacle's pour point."""
    return movement.goal["position"].attribute == "pour_point"


def past_level(quaternions: np.ndarray) -> float:
    """Share of the samples (T, 4) turned more than 90 degrees from the first one."""
    q = np.asarray(quaternions, dtype=float)
    cosine = np.abs(q @ q[0]) / (np.linalg.norm(q, axis=1) * np.linalg.norm(q[0]))
    angle = 2.0 * np.arccos(np.clip(cosine, 0.0, 1.0))
    return float(np.mean(angle > np.pi / 2.0))


def pour_target(share: float, total: int, remaining: int) -> int:
    """How many particles to pour: :data:`MARGIN` times the share, at most what is left."""
    return min(remaining, math.ceil(MARGIN * share * total))


def pour_duration(remaining: int, target: int, share_past_level: float,
                  taught: float) -> float:
    """The DMP's tau (s) that pours ``target`` of ``remaining`` particles (module maths),
    at most :data:`SLOWEST` times the ``taught`` duration (s).

    Raises
    ------
    ValueError
        If the demonstration never tilts past level, or ``target`` is not in
        ``[0, remaining]``.
    """
    if share_past_level <= 0.0:
        raise ValueError("share_past_level: the pour never tilts past level")
    if not 0 <= target <= remaining:
        raise ValueError(f"target: expected 0 <= target <= remaining ({remaining}), "
                         f"got {target}")
    if remaining - target < 1:
        past = ROLL_TIME + EMPTYING * OUTFLOW_TIME
    else:
        past = ROLL_TIME + OUTFLOW_TIME * math.log(remaining / (remaining - target))
    return min(past / share_past_level, SLOWEST * taught)
