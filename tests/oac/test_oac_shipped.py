"""The shipped library and every shipped task load, compile as documented, deterministically."""

from __future__ import annotations

import shutil

import pytest

from oac_helpers import DOMAINS, LIBRARY, SCENE, where
from oacplan.errors import InputError
from oacplan.oac import load_library, load_task
from oacplan.planning.pddl import domain_text, problem_text
from oacplan.planning.schema import Atom, validate
from oacplan.world.teacher import BOTTLE_GRID, BOTTLE_OUTER, CUP_OUTER, GRID

TASKS = sorted(DOMAINS.glob("*.yaml"))


def test_library_has_the_nine_primitives_and_their_variants():
    library = load_library(LIBRARY)
    assert list(library.primitives) == ["grasp", "grasp_from_above", "grasp_from_right",
                                        "place", "place_from_above", "place_from_right",
                                        "pour", "release", "retreat"]
    mapping = {name: (v.primitive, v.name) for name, v in library.variants.items()}
    assert mapping == {"grasp_bottle": ("grasp", "bottle"), "grasp_cup": ("grasp", "cup"),
                       "grasp_from_above_cup": ("grasp_from_above", "cup"),
                       "grasp_from_right_bottle": ("grasp_from_right", "bottle"),
                       "place_bottle": ("place", "bottle"), "place_cup": ("place", "cup"),
                       "place_from_above_cup": ("place_from_above", "cup"),
                       "place_from_right_bottle": ("place_from_right", "bottle"),
                       "pour": ("pour", None), "release": ("release", None),
                       "retreat": ("retreat", None)}
    # the folder and the file name the same library
    assert load_library(LIBRARY / "library.yaml").variants.keys() == library.variants.keys()


def test_roles_compile_to_common_ancestor_and_static_precondition():
    library = load_library(LIBRARY)
    pour = library.variants["pour"].schema
    assert [(p.name, p.type) for p in pour.parameters] == [
        ("?src", "bottle"), ("?cup", "cup"), ("?from", "object"), ("?to", "object")]
    assert pour.precondition[:4] == (Atom("pourer", ("?src",)), Atom("receptacle", ("?cup",)),
                                     Atom("support", ("?from",)), Atom("support", ("?to",)))
    assert pour.negative_precondition == (Atom("filled", ("?cup",)),)
    assert pour.inequalities == (("?src", "?cup"),)
    # the variant narrows the type, keeps the conditions
    grasp_cup = library.variants["grasp_cup"].schema
    grasp_bottle = library.variants["grasp_bottle"].schema
    assert grasp_cup.parameters[0].type == "cup" and grasp_bottle.parameters[0].type == "bottle"
    assert grasp_cup.precondition == grasp_bottle.precondition
    assert grasp_cup.add == grasp_bottle.add and grasp_cup.delete == grasp_bottle.delete


def test_movements_are_parsed_and_resolved_against_the_primitive_file():
    library = load_library(LIBRARY)
    grasp_cup = library.variants["grasp_cup"].movement
    # the cup grasp: LWR over the demonstrations of the workspace grid (and the outer
    # examples) at the cup's position
    cups = GRID + CUP_OUTER
    assert [e.file for e in grasp_cup.examples] == \
        [(LIBRARY / "demos" / f"grasp_cup_{i}.csv").resolve() for i in range(len(cups))]
    assert [e.query for e in grasp_cup.examples] == [tuple(q) for q in cups]
    assert (grasp_cup.query.variable, grasp_cup.query.attribute) == ("?obj", "position")
    # ... read from the file oacplan learn --all learned the examples into
    assert grasp_cup.demo is None
    assert grasp_cup.dmp == (LIBRARY / "dmps" / "grasp_cup.npz").resolve()
    # the bottle grasp likewise, over the spots a bottle may stand at
    grasp_bottle = library.variants["grasp_bottle"].movement
    assert [e.query for e in grasp_bottle.examples] == \
        [tuple(q) for q in BOTTLE_GRID + BOTTLE_OUTER]
    # the pour: one demonstration and the DMP learned from it (oacplan learn)
    pour = library.variants["pour"].movement
    assert pour.demo == (LIBRARY / "demos" / "pour.csv").resolve()
    assert pour.dmp == (LIBRARY / "dmps" / "pour.npz").resolve()
    assert grasp_cup.duration == 2.0
    position = grasp_cup.goal["position"]
    assert (position.kind, position.variable, position.attribute) == \
        ("pose", "?obj", "grasp_point")
    assert grasp_cup.goal["gripper"].kind == "width"
    assert library.variants["release"].movement.goal["gripper"].value == "open"
    assert library.variants["grasp_bottle"].movement != grasp_cup


def test_movement_file_check(workspace):
    shutil.rmtree(workspace.root / "library" / "demos", ignore_errors=True)
    library = load_library(workspace.root / "library")
    movement = library.variants["release"].movement
    text = (workspace.root / "library/primitives/release.yaml").read_text()
    line, column = where(text, "../demos/release.csv")
    with pytest.raises(InputError, match=rf"release\.yaml:{line}:{column}: movement: "
                                         "movement file .*release.csv: not found"):
        movement.check_files()
    workspace.write("library/demos/release.csv", "t,x\n0,0\n")
    movement.check_files()


def test_every_shipped_movement_has_its_files():
    for variant in load_library(LIBRARY).variants.values():
        variant.movement.check_files()


@pytest.mark.parametrize("path", TASKS, ids=lambda p: p.stem)
def test_every_shipped_task_loads_and_validates(path):
    task = load_task(path)
    validate(task.domain, task.problem)
    assert task.scene.file == SCENE.resolve()
    assert task.problem.goal
    assert list(task.problem.objects) == sorted(task.problem.objects)
    for obj in task.objects.values():
        assert obj.type in task.domain.types


@pytest.mark.parametrize("path", TASKS, ids=lambda p: p.stem)
def test_loading_is_deterministic(path):
    first, second = load_task(path), load_task(path)
    assert domain_text(first.domain) == domain_text(second.domain)
    assert problem_text(first.problem, first.domain) == problem_text(second.problem, second.domain)


def test_water_serving_initial_state():
    task = load_task(DOMAINS / "water_serving.yaml")
    init = {str(a) for a in task.problem.init}
    assert {"(at bottle home)", "(at cup1 spot_a)", "(at cup2 spot_f)", "(at cup3 spot_g)",
            "(filled bottle)", "(hand_empty)", "(pourer bottle)"} <= init
    assert {a for a in init if a.startswith("(clear")} == \
        {"(clear spot_b)", "(clear spot_c)", "(clear spot_d)", "(clear spot_e)",
         "(clear park_1)", "(clear park_2)", "(clear park_3)"}
    # the three cups are within pour reach of home (0.304, 0.269, 0.180 m <= 0.32 m)
    assert {"(pour_reach home spot_a)", "(pour_reach home spot_f)",
            "(pour_reach home spot_g)"} <= init
    assert "(filled cup1)" not in init
    assert task.objects["cup1"].position == (0.50, 0.00)
    assert task.objects["bottle"].properties == {"contains": "water"}


def test_cup_on_a_coaster_stands_where_the_coaster_stands():
    task = load_task(DOMAINS / "clear_coaster.yaml")
    init = {str(a) for a in task.problem.init}
    assert {"(at blue_cup green_coaster)", "(at green_coaster spot_b)"} <= init
    assert "(clear green_coaster)" not in init and "(clear spot_b)" not in init
    assert task.objects["blue_cup"].position == task.objects["green_coaster"].position \
        == (0.50, 0.15)
    # the ball between the cups stands at no named place
    assert task.objects["blue_ball"].at is None
    assert not any(a.predicate == "at" and a.args[0] == "blue_ball" for a in task.problem.init)


def test_task_variant_maps_a_plan_step_back_to_its_primitive():
    task = load_task(DOMAINS / "pick_and_place.yaml")
    variant = task.variant("grasp_cup")
    assert (variant.primitive, variant.name) == ("grasp", "cup")
    assert variant.movement.goal["orientation"].value == "approach"


def test_movement_from_examples_with_query_points(workspace):
    workspace.edit("library/primitives/release.yaml",
                   "  demo: ../demos/release.csv\n  dmp: ../dmps/release.npz\n",
                   "  demos:\n"
                   "    - {file: ../demos/release_1.csv, query: [0.5, 0.0]}\n"
                   "    - {file: ../demos/release_2.csv, query: [0.5, 0.2]}\n"
                   "  query: pose(?place).position\n")
    movement = load_library(workspace.root / "library").variants["release"].movement
    assert [e.query for e in movement.examples] == [(0.5, 0.0), (0.5, 0.2)]
    assert movement.examples[1].file == (workspace.root / "library/demos/release_2.csv")
    assert (movement.query.kind, movement.query.variable) == ("pose", "?place")
    assert movement.demo is None


def test_query_points_of_one_dimension(workspace):
    path, text = workspace.edit(
        "library/primitives/release.yaml",
        "  demo: ../demos/release.csv\n  dmp: ../dmps/release.npz\n",
        "  demos:\n"
        "    - {file: a.csv, query: [0.5, 0.0]}\n"
        "    - {file: b.csv, query: [0.5]}\n"
        "  query: pose(?place).position\n")
    with pytest.raises(InputError) as info:
        load_library(workspace.root / "library")
    line, column = where(text, "[0.5]")
    assert str(info.value).startswith(f"{path}:{line}:{column}: movement.demos[1].query: "
                                      "expected 2 numbers like the first example")
