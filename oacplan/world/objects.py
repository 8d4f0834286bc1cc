"""What an object is: the spec a task file gives, and the kind's asset it is built from.

A kind (``cup``, ``bottle``, ``coaster``, ``ball``, ``box``, ...) is a file
``sim/objects/KIND.yaml`` naming its shape and defaults; a spec names an object, its
kind, where it stands and anything that differs from the kind's defaults.  Object frames
are at the centre of the object's bottom face (so a pose on the table has z = 0), z up,
rotated by ``yaw`` about z.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from oacplan.errors import InputError

SIM_DIR = Path(__file__).resolve().parents[2] / "sim"
OBJECTS_DIR = SIM_DIR / "objects"

# Shape -> number of size values and what they mean.
SIZES = {"container": ("outer diameter", "height"),
         "cylinder": ("diameter", "height"),
         "sphere": ("diameter",),
         "box": ("x", "y", "z")}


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


@dataclass(frozen=True)
class Kind:
    """A kind's asset, read from its YAML file."""

    name: str
    shape: str
    size: tuple[float, ...]
    mass: float
    friction: float
    colour: tuple[float, float, float, float]
    wall: float = 0.004
    bottom: float = 0.004
    segments: int = 12
    particles: int = 0
    graspable: bool = False
    file: str = ""


def load_kind(kind: str, directory: Path = OBJECTS_DIR) -> Kind:
    """Read ``directory/KIND.yaml``; :class:`InputError` if it is missing or malformed."""
    path = Path(directory) / f"{kind}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in Path(directory).glob("*.yaml"))
        raise InputError(f"no asset for kind {kind!r}: {path} does not exist "
                         f"(expected one of {', '.join(known) or 'none'})", field="kind")
    with open(path, encoding="utf-8") as handle:
        data = yaml.safe_load(handle)
    if not isinstance(data, dict):
        raise InputError("expected a mapping of asset fields", file=str(path))
    shape = data.get("shape")
    if shape not in SIZES:
        raise InputError(f"expected one of {', '.join(SIZES)}, got {shape!r}", file=str(path),
                         field="shape")
    fields = dict(shape=shape, size=_numbers(data.get("size"), len(SIZES[shape]), path, "size"),
                  mass=_number(data.get("mass"), path, "mass", minimum=0.0),
                  friction=_number(data.get("friction", 1.0), path, "friction", minimum=0.0),
                  colour=_numbers(data.get("colour", [0.7, 0.7, 0.7, 1.0]), 4, path, "colour"))
    if shape == "container":
        fields["wall"] = _number(data.get("wall", 0.004), path, "wall", minimum=1e-4)
        fields["bottom"] = _number(data.get("bottom", fields["wall"]), path, "bottom",
                                   minimum=1e-4)
        fields["segments"] = int(_number(data.get("segments", 12), path, "segments", minimum=3))
        if fields["segments"] > 15:
            raise InputError("at most 15 wall segments (PyBullet crashes on more than 16 "
                             "visual shapes in one body)", file=str(path), field="segments")
    graspable = data.get("graspable", False)
    if not isinstance(graspable, bool):
        raise InputError(f"expected true or false, got {graspable!r}", file=str(path),
                         field="graspable")
    fields["graspable"] = graspable
    fields["particles"] = int(_number(data.get("particles", 0), path, "particles", minimum=0))
    return Kind(name=kind, file=str(path), **fields)


def _number(value, path: Path, field: str, minimum: float | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"expected a number, got {value!r}", file=str(path), field=field)
    if minimum is not None and value < minimum:
        raise InputError(f"expected a number >= {minimum}, got {value}", file=str(path),
                         field=field)
    return float(value)


def _numbers(value, count: int, path: Path, field: str) -> tuple[float, ...]:
    if not isinstance(value, (list, tuple)) or len(value) != count:
        raise InputError(f"expected a list of {count} numbers, got {value!r}", file=str(path),
                         field=field)
    return tuple(_number(v, path, field, minimum=0.0) for v in value)
