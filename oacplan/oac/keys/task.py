"""The keys of a task file (``domains/*.yaml``): the task, its objects and its
``simulation`` section."""

from __future__ import annotations

from oacplan.oac.keys.registry import Format, Key, Rule, Section
from oacplan.oac.keys.values import (
    Boolean,
    Either,
    Fact,
    Integer,
    ListOf,
    Mapping,
    Name,
    NamedMapping,
    Nothing,
    Number,
    Numbers,
    Path,
    Text,
)
from oacplan.oac.parking import COUNT as PARKING_COUNT

TASK = Section("task", "A task: the scene, the library, the objects, the initial facts and "
               "the goal.", (
    Key("name", Name(), "The task's name, as plans and logs show it.", "name: my_table",
        default_text="the file's name (other characters than letters, digits, _ and - "
                     "as _)"),
    Key("description", Text(), "One line on what the task is.",
        "description: Put the cup on the coaster."),
    Key("scene", Path("scene file (sim/scenes/*.yaml)"),
        "The scene: the table, the robot and the named places (its `locations`).",
        "scene: ../sim/scenes/table.yaml", required=True),
    Key("library", Path("library folder holding library.yaml, or that file"),
        "The motion library: types, predicates, primitives.", "library: ../library",
        required=True),
    Key("objects", NamedMapping("object name", Mapping("task.objects.NAME"), min_items=1),
        "The objects on the table, by name; an object name may not be a location's.",
        "objects: {cup1: {type: cup, at: spot_a}}", required=True),
    Key("derive", Boolean(),
        "Whether the initial facts follow from the scene (hand_empty, at, clear, filled, "
        "reachable, pour_reach; see *Derived facts*). With false the initial facts are "
        "`init` and the role facts.", "derive: false", default=True),
    Key("parking", Integer(minimum=0),
        "How many parking places the task gets: free spots `park_1`, `park_2`, ... in the "
        "arm's reach, 12 cm clear of every object and named place, nearest the middle of "
        "the named places, where the planner may set an object aside (an object in the "
        "way of a grasp or a pour). An object may not be named like one.", "parking: 0",
        default=PARKING_COUNT),
    Key("init", Either((Nothing(), ListOf(Fact()))),
        "More initial facts, added to the derived ones.", "init: [(filled cup3)]",
        default_text="none"),
    Key("goal", ListOf(Fact(negation=True), min_items=1, unique=True),
        "The facts that must hold at the end; a fact and its negation may not both be "
        "asked. A cup on a coaster is `(at cup coaster)`: the library has no `on`.",
        "goal: [(at red_cup green_coaster), hand_empty]", required=True),
    Key("simulation", Mapping("task.simulation"),
        "Settings of the run and scripted object motion (read by `oacplan run`).",
        "simulation: {fill_share: 0.15}", default_text="the defaults of its keys"),
))

OBJECT = Section(
    "task.objects.NAME",
    "An object of the task. It stands `at` a named place or at a `position`: an object "
    "whose position lies within a location's radius is at that location (the nearest, if "
    "radii overlap); otherwise an object a primitive can take from where it stands (a "
    "cup) is at a place of its own, `NAME_stands`, derived like any location (in reach, "
    "in pour reach), and any other (a ball) at no named place. One object stands at a "
    "place.", (
        Key("type", Name("a type of the library, not a role (`cup`, `bottle`, `coaster`, "
                         "`ball`, `thing` ...)"),
            "The planning type: which primitives can act on it. A box is "
            "`type: thing, kind: box` (an obstacle) or `type: graspable, kind: box`.",
            "type: cup", required=True),
        Key("kind", Name("an object kind: KIND.yaml in the scene's objects folder"),
            "The simulation asset (shape, size, mass, colour).", "kind: box",
            default_text="the type"),
        Key("at", Name("a location of the scene, or an object that plays the place role "
                       "(a coaster)"),
            "Where it stands: the place's centre (on top of a coaster).", "at: spot_a"),
        Key("position", Numbers((2,)), "[x, y] of the centre of its bottom on the table, "
            "in the robot's base frame.", "position: [0.65, -0.04]", unit="m"),
        Key("yaw", Number(), "Its rotation about the vertical.", "yaw: 1.5708", unit="rad",
            default=0.0),
        Key("size", Numbers((1, 2, 3), exclusive_minimum=0.0),
            "Its size as its kind's shape takes it: container and cylinder [diameter, "
            "height], sphere [diameter], box [x, y, z]; a graspable one at most 0.075 m "
            "wide (the open gripper).", "size: [0.07]", unit="m",
            default_text="the kind's size"),
        Key("colour", Numbers((3, 4), minimum=0.0, maximum=1.0), "RGB or RGBA.",
            "colour: [0.85, 0.15, 0.15, 1.0]", default_text="the kind's colour"),
        Key("mass", Number(minimum=0.0), "Its mass; 0 fixes it in place.", "mass: 0.0",
            unit="kg", default_text="the kind's mass"),
        Key("contains", Name("what it holds: water"),
            "It holds water (a container): `(filled NAME)` is true at the start.",
            "contains: water", default_text="nothing"),
        Key("particles", Integer(minimum=0),
            "How many water spheres it holds when it `contains` water.", "particles: 30",
            default_text="the kind's particles"),
    ),
    (Rule("exactly one of `at` and `position`",
          {"oneOf": [{"required": ["at"]}, {"required": ["position"]}]}),))

SIMULATION = Section("task.simulation", "Settings of the run and scripted object motion; "
                     "every key is optional.", (
    Key("fill_share", Number(exclusive_minimum=0.0, maximum=1.0),
        "The share of all the water a container needs to count as filled.",
        "fill_share: 0.15", default=0.25),
    Key("motions", Either((Nothing(), ListOf(Mapping("task.simulation.motions.item")))),
        "Objects that move by themselves after the first movement starts (kinematic: "
        "carried along the path each tick, whatever the physics would do).",
        "motions: [{object: green_coaster, after: 2.5, move: [0.0, 0.03], duration: 1.5}]",
        default_text="none"),
))

MOTION = Section("task.simulation.motions.item", "One scripted motion of an object.", (
    Key("object", Name("an object of the task"), "The object that moves.",
        "object: green_coaster", required=True),
    Key("after", Number(minimum=0.0), "When it starts, after the onset of the first "
        "movement.", "after: 2.5", unit="s", default=0.0),
    Key("move", Numbers((2,)), "Its displacement [dx, dy] on the table.",
        "move: [0.0, 0.03]", unit="m", required=True),
    Key("duration", Number(exclusive_minimum=0.0), "How long it moves, along a "
        "minimum-jerk profile.", "duration: 1.5", unit="s", required=True),
))

FORMAT = Format("task", "task file", "domains/*.yaml",
                "What to do: which objects stand where on which scene, and the goal.",
                (TASK, OBJECT, SIMULATION, MOTION))
