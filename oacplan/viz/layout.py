"""Where things are in a recording: its timeline, entity paths and colours.

One place for every name, so that the recorder of a run, the recording built from a log
and the tests that read a recording back agree on them.
"""

from __future__ import annotations

TIMELINE = "sim_time"           # simulated seconds since the world was built (the log's time)

TABLE = "world/table"
PLACES = "world/places"
ARM = "world/arm"               # ARM/<link>: a link's collision mesh, moved by its pose
OBJECTS = "world/objects"       # OBJECTS/<name>: an object's shape in its frame
WATER = "world/water"
TCP_MEASURED = "world/tcp/measured"
TCP_COMMANDED = "world/tcp/commanded"
NEAREST = "world/nearest"       # the nearest arm-obstacle pair, as a segment
PATHS = "world/paths"           # PATHS/<kind>/<n>: the n-th step's taught, commanded, executed
GOALS = "world/goals"           # GOALS/<n>: the n-th step's DMP goal while it runs
COLLISIONS = "world/collisions"  # COLLISIONS/<i>: the i-th collision's contact point

CLEARANCE = "plots/clearance"           # m, nearest obstacle, every control tick
TRACKING = "plots/tracking_error"       # m, commanded - measured TCP position
ACTIVE_STEP = "plots/step"              # the active plan step + 1; 0 between steps
REPLANS = "plots/replans"               # the replan count, at each replan

STEPS = "steps"                 # STEPS/<n>: the n-th step run (a span: start and end)
RECORDS = "log"                 # RECORDS/<kind>: every record of the run log, as written

PATH_KINDS = ("taught", "commanded", "executed")

# RGBA, 0-255
ARM_COLOUR = (235, 235, 240, 255)
TABLE_COLOUR = (153, 115, 77, 255)
PATH_COLOURS = {"taught": (120, 120, 255, 255), "commanded": (255, 170, 0, 255),
                "executed": (0, 200, 90, 255)}
NEAREST_COLOUR = (255, 0, 200, 255)
COLLISION_COLOUR = (255, 0, 0, 255)
GOAL_COLOUR = (255, 255, 0, 255)


def step_entity(n: int) -> str:
    """The span of the ``n``-th step run (0-based, counted over the whole run: a
    replanned run's plan steps begin at 0 again, its spans do not)."""
    return f"{STEPS}/{n}"


def path_entity(kind: str, n: int) -> str:
    return f"{PATHS}/{kind}/{n}"


def record_entity(kind: str) -> str:
    return f"{RECORDS}/{_part(kind)}"


def object_entity(name: str) -> str:
    return f"{OBJECTS}/{_part(name)}"


def link_entity(name: str) -> str:
    return f"{ARM}/{_part(name)}"


def _part(name: str) -> str:
    """A name as one entity-path part (Rerun's escaping: ``/`` and spaces are special)."""
    import rerun

    return str(rerun.escape_entity_path_part(name))


EYE, LOOK_AT = (1.15, -0.8, 0.75), (0.38, 0.0, 0.2)     # m: the table from the front right


def blueprint(rr):
    """How the viewer lays a recording out: the world in 3-D from the front right, the
    clearance, tracking error and active step over time, the run log's lines."""
    import rerun.blueprint as rrb

    world = rrb.Spatial3DView(
        origin="world", name="world",
        eye_controls=rrb.EyeControls3D(position=EYE, look_target=LOOK_AT,
                                       eye_up=(0.0, 0.0, 1.0)))
    series = [rrb.TimeSeriesView(origin=entity, name=name) for entity, name in (
        (CLEARANCE, "clearance to the nearest obstacle (m)"),
        (TRACKING, "tracking error (m)"), (ACTIVE_STEP, "active step"))]
    return rrb.Blueprint(
        rrb.Horizontal(world, rrb.Vertical(*series, rrb.TextLogView(origin=RECORDS,
                                                                    name="run log")),
                       column_shares=[3, 2]),
        rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed", timeline=TIMELINE))
