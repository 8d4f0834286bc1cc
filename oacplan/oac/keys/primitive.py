"""The keys of a primitive file (``library/primitives/*.yaml``): the object-action complex,
its variants and its movement."""

from __future__ import annotations

from oacplan.oac.keys.registry import Format, Key, Rule, Section
from oacplan.oac.keys.values import (
    Binding,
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

# The points of an object a goal can bind to (oacplan.world.grasp computes them from the
# perceived pose and the object's geometry).
POSE_ATTRIBUTES = ("position", "grasp_point", "grasp_point_from_above", "top", "pour_point",
                   "orientation")
POINTS = POSE_ATTRIBUTES[:-1]
KEYWORDS = {"position": ("relative",),
            "orientation": ("approach", "demo", "start"),
            "gripper": ("open", "closed", "start")}
# What a run can execute a step as (oacplan.execution.behaviours.BEHAVIOURS).
BEHAVIOURS = ("move", "grasp", "place", "release", "pour")

_TYPED = NamedMapping("parameter name (no ?)", Name("a type or role of the library"))

PRIMITIVE = Section("primitive", "A primitive: an object-action complex (typed parameters, "
                    "pre-conditions, effects) and its movement, possibly in variants per "
                    "object type. Each variant is one action for the planner, named "
                    "PRIMITIVE_VARIANT (grasp_cup).", (
    Key("name", Name(), "The primitive's name: the planner's action (without variants) or "
        "the first part of its actions' names.", "name: show", required=True),
    Key("description", Text(), "One line on what it does.",
        "description: Hold a cup up to show it."),
    Key("parameters", Either((Nothing(), _TYPED)),
        "Its parameters, name: type or role; each is used in a condition, an effect or "
        "the movement.", "parameters: {obj: graspable, from: support}", required=True),
    Key("pre", Either((Nothing(), ListOf(Fact(negation=True, equality=True,
                                              variables=True)))),
        "Pre-conditions over the parameters, of declared predicates.",
        'pre: [hand_empty, "(at ?obj ?from)", "(not (pouring ?obj))", "(!= ?obj ?from)"]',
        required=True),
    Key("add", Either((Nothing(), ListOf(Fact(variables=True)))), "Facts it makes true.",
        'add: ["(holding ?obj)"]', required=True),
    Key("delete", Either((Nothing(), ListOf(Fact(variables=True)))),
        "Facts it makes false.", 'delete: [hand_empty, "(at ?obj ?from)"]',
        default_text="none"),
    Key("cost", Integer(minimum=0), "Its cost for the planner.", "cost: 2", default=1),
    Key("behaviour", Name("how a run executes it (checked before a run against the "
                          "movement)", BEHAVIOURS),
        "move: follow the movement, carrying what the hand holds; grasp: close the fingers "
        "on the object (goal gripper: width(?x)); place: set the held object down upright "
        "(position: pose(?to).top); release: open the fingers (gripper: open); pour: hold "
        "the pourer at full tilt until its share has left it (position: "
        "pose(?cup).pour_point). The planner ignores it.", "behaviour: grasp",
        default="move"),
    Key("movement", Mapping("primitive.movement"), "The movement of every variant that "
        "brings none of its own.", "movement: {demo: ../demos/show.csv, goal: {position: "
        "relative}, duration: 2.0}", default_text="none"),
    Key("variants", NamedMapping("variant name", Mapping("primitive.variants.NAME"),
                                 min_items=1),
        "Variants per object type (a can is grasped differently from a pen): same "
        "conditions and effects, narrower parameter types, their own movement.",
        "variants: {cup: {parameters: {obj: cup}}}", default_text="none"),
), (
    Rule("a `movement`, or `variants` each with a `movement`",
         {"anyOf": [{"required": ["movement"]},
                    {"required": ["variants"], "properties": {"variants": {
                        "additionalProperties": {"required": ["movement"]}}}}]}),
))

VARIANT = Section("primitive.variants.NAME", "A variant of the primitive.", (
    Key("parameters", NamedMapping("parameter of the primitive", Name(
            "a type or role within the primitive's type of that parameter")),
        "The parameters it narrows.", "parameters: {obj: cup}",
        default_text="the primitive's"),
    Key("movement", Mapping("primitive.movement"), "Its movement.",
        'movement: {dmp: ../dmps/grasp_cup.npz, goal: {position: "pose(?obj).grasp_point"}, '
        'duration: 2.0}', default_text="the primitive's movement"),
))

MOVEMENT = Section(
    "primitive.movement",
    "Which DMP, how its goal binds to the world, how long it takes. The planner ignores "
    "it; execution reads it; its files are checked when a run starts.", (
        Key("demo", Path("demonstration CSV (t,x,y,z,qw,qx,qy,qz,gripper)"),
            "One demonstration, generalized to new starts and goals (Pastor section II); "
            "with `dmp`: what the DMP was learned from.", "demo: ../demos/show.csv"),
        Key("demos", ListOf(Mapping("primitive.movement.demos.item"), min_items=1),
            "Examples with query points, generalized by locally weighted regression at "
            "the `query` (Ude section 3).",
            "demos: [{file: ../demos/grasp_cup_0.csv, query: [0.33, -0.31]}]"),
        Key("query", Binding((), "pose", POINTS),
            "The point of the world the examples are queried at.",
            "query: pose(?obj).position"),
        Key("dmp", Path("DMP file (.npz) written by oacplan learn"),
            "The learned DMP (with `demo`), or the examples learned into a file (with "
            "`demos`: `oacplan learn --all`), read instead of learning.",
            "dmp: ../dmps/show.npz"),
        Key("goal", Mapping("primitive.movement.goal"), "Where the movement ends, bound "
            "from the perceived objects every tick.", "goal: {position: relative}",
            required=True),
        Key("duration", Number(exclusive_minimum=0.0), "tau: how long it takes; a run "
            "takes longer where the taught speeds would exceed what the arm follows.",
            "duration: 2.0", unit="s", required=True),
    ), (
        Rule("one of `demo`, `demos` and `dmp`, or `dmp` with the `demo` or `demos` it was "
             "learned from", {"anyOf": [{"required": [key]} for key in ("demo", "demos",
                                                                          "dmp")],
                              "not": {"required": ["demo", "demos"]}}),
        Rule("`query` goes with `demos`", {"dependencies": {"query": ["demos"],
                                                            "demos": ["query"]}}),
        Rule("every example's query has as many numbers as the first's",
             {"properties": {"demos": {"anyOf": [
                 {"items": {"properties": {"query": {"minItems": n, "maxItems": n}}}}
                 for n in (1, 2, 3)]}}}),
    ))

EXAMPLE = Section("primitive.movement.demos.item", "One example movement.", (
    Key("file", Path("demonstration CSV"), "The recording.",
        "file: ../demos/grasp_cup_0.csv", required=True),
    Key("query", Numbers((1, 2, 3)), "Its query point: the leading coordinates of the "
        "movement's `query` (the (x, y) of an object on the table).",
        "query: [0.33, -0.31]", required=True),
))

GOAL = Section("primitive.movement.goal", "The goal of the movement: where the hand ends, "
               "its orientation and the fingers' opening.", (
    Key("position", Binding(KEYWORDS["position"], "pose", POINTS, Numbers((3,))),
        "relative: the start plus the demonstrated displacement (turned with the hand); "
        "pose(?x).position: the object's base, .grasp_point: where the fingers close on "
        "it, .grasp_point_from_above: where they close on it from above, .top: where a "
        "held object is set down on it, .pour_point: where a pourer pours into it; or "
        "[x, y, z].", "position: pose(?obj).grasp_point", unit="m",
        required=True),
    Key("orientation", Binding(KEYWORDS["orientation"], "pose", POSE_ATTRIBUTES[-1:],
                               Numbers((4,))),
        "approach: from the approach direction at the end of the movement (Pastor IV-B); "
        "demo: the demonstrated final orientation; start: kept as it is; "
        "pose(?x).orientation; or a unit quaternion [w, x, y, z].", "orientation: approach",
        default_text="demo"),
    Key("gripper", Binding(KEYWORDS["gripper"], "width", (), Number(minimum=0.0)),
        "width(?x): closed on the object; open; closed; start: kept as it is; or an "
        "opening.", "gripper: width(?obj)", unit="m", default_text="start"),
))

FORMAT = Format("primitive", "primitive file", "library/primitives/*.yaml",
                "One action the planner can choose and the robot can execute.",
                (PRIMITIVE, VARIANT, MOVEMENT, EXAMPLE, GOAL))
