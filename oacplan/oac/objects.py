"""The ``objects`` section of a task file: what each object is and where it stands.

Format::

    objects:
      bottle:  {type: bottle, at: home, contains: water}
      coaster: {type: coaster, at: spot_b, colour: [0.1, 0.7, 0.2, 1.0]}
      cup1:    {type: cup, at: coaster}              # on the coaster
      cup2:    {type: cup, position: [0.50, 0.01]}   # at spot_a: within its radius
      ball:    {type: ball, position: [0.45, 0.05], size: [0.07]}

``type`` is the planning type (a type of the library, not a role); ``kind`` the
simulation asset ``sim/objects/KIND.yaml`` (default: the type).  Where it stands is
either ``at`` (a location of the scene or an object playing the place role, e.g. a
coaster) or ``position`` ([x, y] of the centre of its bottom, m, base frame): an object
whose position lies within a location's radius is at that location (the nearest, if
radii overlap); otherwise an object a primitive can take from where it stands (a cup)
is at a place of its own, ``NAME_stands``, and any other (a ball) at no named place.
The rest (``yaw``, ``size``, ``colour``, ``mass``, ``contains``, ``particles``) is kept
for the simulation; ``contains`` also makes ``(filled OBJ)`` true.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from oacplan.errors import InputError
from oacplan.oac.keys.task import OBJECT
from oacplan.oac.scene import Location, Scene, own_place
from oacplan.oac.source import YNode
from oacplan.oac.vocabulary import Vocabulary
from oacplan.planning.schema import Mark

KEYS = OBJECT.names


@dataclass(frozen=True)
class TaskObject:
    """One object of a task.

    Attributes
    ----------
    at : str or None
        The named place it stands at (a location or a support object), or None.
    position : (x, y)
        Centre of its bottom on the table (m, base frame); for an object standing at a
        place named with ``at``, the place's centre.
    properties : dict
        ``size``, ``colour``, ``mass``, ``contains``, ``particles`` as written (tuples
        for lists); absent keys are absent.
    """

    name: str
    type: str
    kind: str
    at: str | None
    position: tuple[float, float]
    yaw: float = 0.0
    properties: dict[str, object] = field(default_factory=dict)
    mark: Mark = Mark()


def read_objects(node: YNode, scene: Scene, vocabulary: Vocabulary, place_role: str | None,
                 movable: Callable[[str], bool] = lambda type_: False
                 ) -> tuple[dict[str, TaskObject], dict[str, dict[str, YNode]],
                            dict[str, Location]]:
    """Read the objects and where they stand.

    ``place_role`` is the type or role of the places things stand at (the second
    parameter of ``at``), or None when the library has no ``at``; ``movable(type)`` says
    whether a primitive can take an object of that type from where it stands.  Returns
    the objects sorted by name, each object's fields (for errors found later), and the
    places made for movable objects written at a position no named place covers
    (:func:`oacplan.oac.scene.own_place`).
    """
    specs = node.mapping()
    if not specs:
        raise node.error("expected at least one object")
    fields_of: dict[str, dict[str, YNode]] = {}
    types: dict[str, str] = {}
    for name, spec in specs.items():
        spec.key.name("an object name")
        if name in scene.locations:
            raise spec.key.error(f"object name '{name}' is taken by a location of the scene "
                                 f"{scene.file}")
        fields = spec.mapping(KEYS, required=OBJECT.required)
        types[name] = vocabulary.check_type(fields["type"], roles=False)
        if ("at" in fields) == ("position" in fields):
            raise spec.error("expected exactly one of 'at' (a place name) or 'position' "
                             "([x, y] in m)")
        fields_of[name] = fields

    def is_place(name: str) -> bool:
        return name in scene.locations or (
            name in types and place_role is not None and vocabulary.fits(types[name], place_role))

    places = [*scene.locations, *(n for n in types if is_place(n))]
    standing: dict[str, tuple[str | None, tuple[float, float]]] = {}
    created: dict[str, Location] = {}

    def stand(name: str, chain: tuple[str, ...]) -> tuple[str | None, tuple[float, float]]:
        if name in standing:
            return standing[name]
        fields = fields_of[name]
        result: tuple[str | None, tuple[float, float]]
        if "at" in fields:
            place = fields["at"].name("a place name")
            if not is_place(place):
                raise fields["at"].error(f"'{place}' is not a place to stand at (places: "
                                         f"{', '.join(places)})")
            if place == name or place in chain:
                raise fields["at"].error("objects stand on each other in a cycle: "
                                         + " on ".join((*chain, name, place)))
            xy = scene.locations[place].position[:2] if place in scene.locations \
                else stand(place, (*chain, name))[1]
            result = (place, (float(xy[0]), float(xy[1])))
        else:
            x, y = fields["position"].numbers((2,), "coordinates [x, y] (m)")
            distances = sorted((math.hypot(x - loc.position[0], y - loc.position[1]), loc.name)
                               for loc in scene.locations.values())
            near = [n for d, n in distances if d <= scene.locations[n].radius]
            if near or not movable(types[name]):
                result = (near[0] if near else None, (x, y))
            else:
                own = own_place(name, x, y, scene, fields["position"].mark)
                if own.name in scene.locations or own.name in specs:
                    raise fields["position"].error(f"'{name}' stands at no named place, "
                                                   f"and its own place's name "
                                                   f"'{own.name}' is taken")
                created[own.name] = own
                result = (own.name, (x, y))
        standing[name] = result
        return result

    objects: dict[str, TaskObject] = {}
    taken: dict[str, str] = {}
    for name in specs:
        place, xy = stand(name, ())
        fields = fields_of[name]
        if place is not None:
            if place in taken:
                where = fields["at"] if "at" in fields else fields["position"]
                raise where.error(f"'{place}' is already taken by '{taken[place]}': one "
                                  "object stands at a place")
            taken[place] = name
        properties: dict[str, object] = {}
        for key in ("size", "colour", "mass", "contains", "particles"):
            if key in fields:
                properties[key] = _property(key, fields[key])
        kind = fields["kind"].name("a kind (sim/objects/KIND.yaml)") if "kind" in fields \
            else types[name]
        yaw = fields["yaw"].number() if "yaw" in fields else OBJECT.default("yaw")
        objects[name] = TaskObject(name, types[name], kind, place, xy, yaw, properties,
                                   specs[name].key.mark)
    return dict(sorted(objects.items())), fields_of, created


def _property(key: str, node: YNode):
    if key == "size":
        values = node.numbers((1, 2, 3), "sizes (m)")
        if min(values) <= 0:
            raise node.error(f"expected positive sizes, got {list(values)}")
        return values
    if key == "colour":
        values = node.numbers((3, 4), "values in [0, 1] (RGB or RGBA)")
        if not all(0 <= v <= 1 for v in values):
            raise node.error(f"expected values in [0, 1], got {list(values)}")
        return values
    if key == "mass":
        return node.number(minimum=0.0)
    if key == "particles":
        return node.integer(minimum=0)
    return node.name("what it contains, e.g. water")


def check_placements(objects: dict[str, TaskObject], fields: dict[str, dict[str, YNode]],
                     scene: Scene, node: YNode) -> None:
    """The objects as the world would build them (:mod:`oacplan.world.placement`: on the
    table, clear of the robot and of each other, graspable ones fitting the gripper,
    water fitting its container), each problem reported where the object says it."""
    from oacplan.world.placement import check_objects, object_specs

    try:
        check_objects(object_specs(objects, scene), scene)
    except InputError as error:
        parts = (error.field or "").split(".")
        name = parts[1] if len(parts) > 1 else None
        if name not in fields:
            raise node.error(error.message) from None
        key = parts[2] if len(parts) > 2 else None
        own = fields[name]
        where = (None if key is None else own.get(key)) or \
            (own.get("at") if key == "position" else None) or \
            (own.get("type") if key == "kind" else None)
        if where is None:
            where = own.get("at") or own.get("position") or own["type"]
        raise where.error(error.message) from None
