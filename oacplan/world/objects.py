"""What an object is to the world: the spec it is built from.

A spec names an object, its kind (``sim/objects/KIND.yaml``, read by
:mod:`oacplan.oac.kinds`), where it stands and anything that differs from the kind's
defaults.  Object frames are at the centre of the object's bottom face (so a pose on the
table has z = 0), z up, rotated by ``yaw`` about z.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

SIM_DIR = Path(__file__).resolve().parents[2] / "sim"


@dataclass(frozen=True)
class ObjectSpec:
    """One object as a task file describes it.

    Parameters
    ----------
    name : str
        Unique name, e.g. ``"cup1"``.
    kind : str
        The asset: ``sim/objects/KIND.yaml``.
    position : (x, y) or str
        Centre of the object's bottom on the table (m, base frame), a location name of
        the scene, or the name of an object listed before it to stand on (a coaster).
    yaw : float
        Rotation about the vertical (rad).
    size, colour, mass : optional
        Override the kind's defaults (``size`` as the kind's shape expects; ``colour``
        RGBA in [0, 1]; ``mass`` in kg, 0 for a fixed object).
    particles : int, optional
        Number of water spheres inside (containers); the kind's default when it
        ``contains`` water and this is None.
    """

    name: str
    kind: str
    position: tuple[float, float] | str
    yaw: float = 0.0
    size: tuple[float, ...] | None = None
    colour: tuple[float, float, float, float] | None = None
    mass: float | None = None
    particles: int | None = None
