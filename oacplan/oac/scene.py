"""The named spots of a scene file (``sim/scenes/*.yaml``), as the planner needs them.

The scene file belongs to the simulation; of it, the OAC layer reads only ``locations``
(the contract between world and planner): ``NAME: {position: [x, y, z], radius: r}``.
The other sections are the simulation's and are not checked here.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from oacplan.oac.source import YNode, read_yaml
from oacplan.planning.schema import Mark


@dataclass(frozen=True)
class Location:
    """A spot on the table: centre on the table surface (m, base frame) and how far an
    object's centre may be from it and still be at it."""

    name: str
    position: tuple[float, float, float]
    radius: float
    mark: Mark = Mark()


@dataclass(frozen=True)
class Scene:
    file: Path
    locations: dict[str, Location]


def read_scene(path: Path, named_by: YNode | None = None) -> Scene:
    root = read_yaml(path, named_by, "scene file")
    entries = root.mapping()
    if "locations" not in entries:
        raise root.error("missing key 'locations' (the named spots objects stand at)")
    locations = {}
    for name, spec in entries["locations"].mapping().items():
        spec.key.name("a location name")
        fields = spec.mapping(("position", "radius"), required=("position", "radius"))
        position = fields["position"].numbers((2, 3), "coordinates (m)")
        radius = fields["radius"].number(positive=True)
        locations[name] = Location(name, (*position[:2], position[2] if len(position) > 2
                                          else 0.0), radius, spec.key.mark)
    if not locations:
        raise entries["locations"].error("expected at least one location")
    return Scene(path, dict(sorted(locations.items())))
