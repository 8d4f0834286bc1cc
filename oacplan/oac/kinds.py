"""An object kind file (``sim/objects/KIND.yaml``): the shape and defaults an object of
that kind is built with, read with the position of every value.

Format::

    shape: container        # container | cylinder | sphere | box
    size: [0.055, 0.09]     # per shape: container, cylinder [diameter, height];
                            #   sphere [diameter]; box [x, y, z] (m)
    mass: 0.15              # kg; 0 for an object fixed in place
    friction: 1.0           # lateral friction coefficient (default 1.0)
    colour: [0.85, 0.15, 0.15, 1.0]   # RGBA in [0, 1] (default grey)
    graspable: true         # the gripper must be able to take it (default false)
    # containers only:
    wall: 0.004             # wall thickness (m, default 0.004)
    bottom: 0.012           # bottom thickness (m, default: the wall's)
    segments: 12            # wall segments round the circumference (3-15, default 12)
    particles: 40           # water spheres it holds when it `contains` water (default 0)

Object frames are at the centre of the object's bottom face, z up.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from oacplan.errors import InputError
from oacplan.oac.keys.scene import CONTAINER_KEYS, KIND, MAX_SEGMENTS, SIZES
from oacplan.oac.source import YNode, read_yaml

KEYS = KIND.names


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


def kind_names(directory: Path) -> list[str]:
    """The kinds a folder holds."""
    return sorted(p.stem for p in Path(directory).glob("*.yaml"))


def read_kind(name: str, directory: Path, named_by: YNode | None = None) -> Kind:
    """Read ``directory/NAME.yaml``; :class:`InputError` where it is missing (at
    ``named_by``, the node that names the kind) or malformed (at its line)."""
    path = Path(directory) / f"{name}.yaml"
    if not path.is_file():
        message = (f"no asset for kind {name!r}: {path} does not exist (expected one of "
                   f"{', '.join(kind_names(directory)) or 'none'})")
        if named_by is not None:
            raise named_by.error(message)
        raise InputError(message, field="kind")
    entries = read_yaml(path, None, "object kind file").mapping(KEYS,
                                                                required=KIND.required)
    shape = entries["shape"].scalar()
    if shape not in SIZES:
        raise entries["shape"].error(f"expected one of {', '.join(SIZES)}, got "
                                     f"{entries['shape'].describe()}")
    if shape != "container":
        for key in CONTAINER_KEYS:
            if key in entries:
                raise entries[key].error(f"'{key}' is for containers; this kind is a {shape}")
    size = entries["size"].numbers((len(SIZES[shape]),), f"sizes ({', '.join(SIZES[shape])}, m)")
    if min(size) <= 0:
        raise entries["size"].error(f"expected positive sizes, got {list(size)}")
    fields: dict = dict(shape=shape, size=size,
                        mass=entries["mass"].number(minimum=0.0),
                        friction=entries["friction"].number(minimum=0.0)
                        if "friction" in entries else KIND.default("friction"),
                        colour=_colour(entries["colour"]) if "colour" in entries
                        else KIND.default("colour"),
                        graspable=entries["graspable"].boolean() if "graspable" in entries
                        else KIND.default("graspable"),
                        particles=entries["particles"].integer(minimum=0)
                        if "particles" in entries else KIND.default("particles"))
    if shape == "container":
        fields["wall"] = entries["wall"].number(minimum=1e-4) if "wall" in entries \
            else KIND.default("wall")
        fields["bottom"] = entries["bottom"].number(minimum=1e-4) if "bottom" in entries \
            else fields["wall"]
        if "segments" in entries:
            segments = entries["segments"].integer(minimum=3)
            if segments > MAX_SEGMENTS:
                raise entries["segments"].error(f"at most {MAX_SEGMENTS} wall segments "
                                                "(PyBullet's limit of visual shapes)")
            fields["segments"] = segments
        if 2 * fields["wall"] >= size[0] or fields["bottom"] >= size[1]:
            raise entries["size"].error("the walls and bottom leave no room inside")
    elif fields["particles"]:
        raise entries["particles"].error("only a container holds particles")
    return Kind(name=name, file=str(path), **fields)


def _colour(node: YNode) -> tuple[float, float, float, float]:
    values = node.numbers((3, 4), "values in [0, 1] (RGB or RGBA)")
    if not all(0 <= v <= 1 for v in values):
        raise node.error(f"expected values in [0, 1], got {list(values)}")
    return (values[0], values[1], values[2], values[3] if len(values) == 4 else 1.0)
