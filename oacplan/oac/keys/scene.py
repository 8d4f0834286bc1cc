"""The keys of a scene file (``sim/scenes/*.yaml``) and of an object kind file
(``sim/objects/KIND.yaml``)."""

from __future__ import annotations

from oacplan.oac.keys.registry import Format, Key, Rule, Section
from oacplan.oac.keys.values import (
    Boolean,
    Choice,
    Integer,
    Mapping,
    NamedMapping,
    Number,
    Numbers,
    Path,
)

SCENE = Section("scene", "The table, the robot's base and the named places objects stand "
                "at: the contract between the world and the planner.", (
    Key("objects", Path("folder of object kinds (KIND.yaml)"),
        "Where the object kinds are.", "objects: ../objects", default="../objects"),
    Key("table", Mapping("scene.table"), "The table top, whose surface is z = 0.",
        "table: {size: [1.2, 1.4, 0.05], center: [0.35, 0.0]}", required=True),
    Key("robot", Mapping("scene.robot"), "The robot's base, at the origin.",
        "robot: {base_radius: 0.12}", default_text="the defaults of its keys"),
    Key("locations", NamedMapping("location name", Mapping("scene.locations.NAME"),
                                  min_items=1),
        "The named places an object can stand at on the table.",
        "locations: {home: {position: [0.55, -0.30], radius: 0.04}}", required=True),
))

TABLE = Section("scene.table", "The table top.", (
    Key("size", Numbers((3,), exclusive_minimum=0.0), "[x, y, thickness].",
        "size: [1.2, 1.4, 0.05]", unit="m", required=True),
    Key("center", Numbers((2,)), "[x, y] of the table top's centre, base frame.",
        "center: [0.35, 0.0]", unit="m", required=True),
))

ROBOT = Section("scene.robot", "The robot's base.", (
    Key("base_radius", Number(minimum=0.0),
        "Nothing stands closer than this (plus its own radius) to the base's axis.",
        "base_radius: 0.12", unit="m", default=0.12),
))

LOCATION = Section("scene.locations.NAME", "A named place on the table.", (
    Key("position", Numbers((2, 3)),
        "[x, y] or [x, y, z] of its centre on the table surface, base frame (z "
        "defaults to 0); on the table.", "position: [0.50, 0.00, 0.0]", unit="m",
        required=True),
    Key("radius", Number(exclusive_minimum=0.0),
        "How far an object's centre may be from it and still be at it.", "radius: 0.04",
        unit="m", required=True),
))

SCENE_FORMAT = Format("scene", "scene file", "sim/scenes/*.yaml",
                      "Where things can stand: the table and its named places.",
                      (SCENE, TABLE, ROBOT, LOCATION))

# Shape -> what its size values mean (their number is the length of the tuple).
SIZES = {"container": ("outer diameter", "height"),
         "cylinder": ("diameter", "height"),
         "sphere": ("diameter",),
         "box": ("x", "y", "z")}
CONTAINER_KEYS = ("wall", "bottom", "segments")
MAX_SEGMENTS = 15       # PyBullet crashes on more than 16 visual shapes in one body

_IS_CONTAINER = {"properties": {"shape": {"const": "container"}}, "required": ["shape"]}

KIND = Section("kind", "An object kind: the shape and defaults an object of that kind is "
               "built with. Its frame is at the centre of its bottom face, z up.", (
    Key("shape", Choice(tuple(SIZES)),
        "container: an open cylinder of wall segments and a bottom (cups, bottles); "
        "cylinder, sphere, box: solids.", "shape: container", required=True),
    Key("size", Numbers((1, 2, 3), exclusive_minimum=0.0),
        "As the shape takes it: " + "; ".join(f"{shape} [{', '.join(meaning)}]"
                                               for shape, meaning in SIZES.items()) + ".",
        "size: [0.055, 0.09]", unit="m", required=True),
    Key("mass", Number(minimum=0.0), "0 fixes it in place.", "mass: 0.15", unit="kg",
        required=True),
    Key("friction", Number(minimum=0.0), "Lateral friction coefficient.", "friction: 0.8",
        default=1.0),
    Key("colour", Numbers((3, 4), minimum=0.0, maximum=1.0), "RGB or RGBA.",
        "colour: [0.85, 0.15, 0.15, 1.0]", default=(0.7, 0.7, 0.7, 1.0)),
    Key("graspable", Boolean(), "Whether the gripper must be able to take it: then it is "
        "at most 0.075 m wide.", "graspable: true", default=False),
    Key("wall", Number(minimum=1e-4), "Containers: wall thickness.", "wall: 0.004",
        unit="m", default=0.004),
    Key("bottom", Number(minimum=1e-4), "Containers: bottom thickness; the walls and the "
        "bottom must leave room inside.", "bottom: 0.012", unit="m",
        default_text="the wall's thickness"),
    Key("segments", Integer(minimum=3, maximum=MAX_SEGMENTS),
        "Containers: wall segments round the circumference (PyBullet's limit of visual "
        "shapes).", "segments: 12", default=12),
    Key("particles", Integer(minimum=0),
        "Containers: water spheres it holds when an object of this kind `contains` water.",
        "particles: 40", default=0),
), (
    *(Rule(f"a {shape}'s size has {len(meaning)} value{'s' if len(meaning) > 1 else ''}",
           {"if": {"properties": {"shape": {"const": shape}}, "required": ["shape"]},
            "then": {"properties": {"size": {"minItems": len(meaning),
                                             "maxItems": len(meaning)}}}})
      for shape, meaning in SIZES.items()),
    Rule(f"{', '.join(CONTAINER_KEYS)} and particles other than 0 are for containers only",
         {"if": {"not": _IS_CONTAINER, "required": ["shape"]},
          "then": {"not": {"anyOf": [{"required": [key]} for key in CONTAINER_KEYS]},
                   "properties": {"particles": {"maximum": 0}}}}),
))

KIND_FORMAT = Format("kind", "object kind file", "sim/objects/KIND.yaml",
                     "What an object of a kind is built as in the simulator.", (KIND,))
