"""A scene file (``sim/scenes/*.yaml``): the table, the robot's base, the named spots and
where the object kinds are -- read once, with the position of every value, for the
planner and the simulator alike.

Format::

    objects: ../objects            # folder of the object kinds (KIND.yaml), relative
    table:
      size: [1.2, 1.4, 0.05]       # x, y, thickness (m)
      center: [0.35, 0.0]          # x, y of the table top's centre (m, base frame)
    robot:
      base_radius: 0.12            # m: nothing stands closer to the base's axis
    locations:
      home: {position: [0.55, -0.30, 0.0], radius: 0.04}

``locations`` is the contract between the world and the planner: each named spot is a
place an object can stand on the table; ``position`` is its centre on the table surface
and ``radius`` how far an object's centre may be from it and still be at it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from oacplan.oac.keys.scene import LOCATION, ROBOT, SCENE, TABLE
from oacplan.oac.source import YNode, read_yaml, resolve
from oacplan.planning.schema import NOWHERE, Mark

KEYS = SCENE.names
DEFAULT_OBJECTS = SCENE.default("objects")
DEFAULT_BASE_RADIUS = ROBOT.default("base_radius")    # m: the Panda's base and cable outlet


@dataclass(frozen=True)
class Location:
    """A spot on the table: centre on the table surface (m, base frame) and how far an
    object's centre may be from it and still be at it."""

    name: str
    position: tuple[float, float, float]
    radius: float
    mark: Mark = Mark()


@dataclass(frozen=True)
class Table:
    """The table top: its size (x, y, thickness) and the (x, y) of its centre (m)."""

    size: tuple[float, float, float]
    center: tuple[float, float]

    def holds(self, x: float, y: float) -> bool:
        """Whether the point (x, y) lies on the table top."""
        return (abs(x - self.center[0]) <= self.size[0] / 2.0
                and abs(y - self.center[1]) <= self.size[1] / 2.0)


@dataclass(frozen=True)
class Scene:
    """A loaded scene file."""

    file: Path
    locations: dict[str, Location]
    table: Table = Table((1.2, 1.4, 0.05), (0.35, 0.0))
    objects_dir: Path = Path()
    base_radius: float = DEFAULT_BASE_RADIUS


def read_scene(path: Path, named_by: YNode | None = None) -> Scene:
    """Read and check a scene file (:class:`InputError` at the first problem)."""
    path = Path(path).resolve()
    root = read_yaml(path, named_by, "scene file")
    entries = root.mapping(KEYS, required=SCENE.required)
    table_fields = entries["table"].mapping(TABLE.names, required=TABLE.required)
    size = table_fields["size"].numbers((3,), "sizes [x, y, thickness] (m)")
    if min(size) <= 0:
        raise table_fields["size"].error(f"expected positive sizes, got {list(size)}")
    center = table_fields["center"].numbers((2,), "coordinates [x, y] (m)")
    table = Table((size[0], size[1], size[2]), (center[0], center[1]))
    base_radius = DEFAULT_BASE_RADIUS
    if "robot" in entries:
        robot = entries["robot"].mapping(ROBOT.names)
        if "base_radius" in robot:
            base_radius = robot["base_radius"].number(minimum=0.0)
    if "objects" in entries:
        objects_dir = resolve(entries["objects"], "object kinds folder")
    else:
        objects_dir = (path.parent / DEFAULT_OBJECTS).resolve()
    locations = {}
    for name, spec in entries["locations"].mapping().items():
        spec.key.name("a location name")
        fields = spec.mapping(LOCATION.names, required=LOCATION.required)
        position = fields["position"].numbers((2, 3), "coordinates (m)")
        radius = fields["radius"].number(positive=True)
        if not table.holds(position[0], position[1]):
            raise fields["position"].error(f"({position[0]}, {position[1]}) is off the "
                                           "table")
        height = position[2] if len(position) > 2 else 0.0
        locations[name] = Location(name, (position[0], position[1], height), radius,
                                   spec.key.mark)
    if not locations:
        raise entries["locations"].error("expected at least one location")
    return Scene(path, dict(sorted(locations.items())), table, objects_dir, base_radius)


STANDS = "_stands"      # suffix of the place where an object stands at no named one


def own_place(name: str, x: float, y: float, scene: Scene, mark: Mark = NOWHERE) -> Location:
    """The place of object ``name`` standing at (x, y), where no named place is: a
    location ``NAME_stands`` there, as large as the scene's smallest, so the planner can
    take the object from where it stands (Pastor's cups stood wherever a person put them)."""
    radius = min(loc.radius for loc in scene.locations.values())
    return Location(name + STANDS, (float(x), float(y), 0.0), radius, mark)
