"""Every kind of bad input gives one line: file:line:col: field: what was expected.

The expected positions are found in the written text itself (``where``), or for
malformed YAML from PyYAML's own parser, so they do not come from the loader.
"""

from __future__ import annotations

import pytest
import yaml

from oacplan.errors import InputError
from oacplan.oac import load_library, load_task

from oac_helpers import BASE_TASK, where


def failure(path, loader=load_task) -> InputError:
    with pytest.raises(InputError) as info:
        loader(path)
    return info.value


def expect(error: InputError, path, line: int, column: int, field: str | None,
           *fragments: str) -> None:
    text = str(error)
    prefix = f"{path}:{line}:{column}: " + (f"{field}: " if field else "")
    assert text.startswith(prefix), f"{text!r} does not start with {prefix!r}"
    assert "\n" not in text
    for fragment in fragments:
        assert fragment in text, f"{fragment!r} not in {text!r}"


def task(workspace, old: str | None = None, new: str = "") -> tuple:
    text = BASE_TASK if old is None else BASE_TASK.replace(old, new)
    assert old is None or text != BASE_TASK
    return workspace.write("task.yaml", text), text


def test_base_task_loads(workspace):
    path, _ = task(workspace)
    loaded = load_task(path)
    assert loaded.objects["cup2"].at == "spot_f"       # 1 cm from spot_f's centre


def test_malformed_yaml_uses_yamls_mark(workspace):
    path, text = task(workspace, "cup1: {type: cup, at: spot_a}", "cup1: {type: cup, at: spot_a")
    with pytest.raises(yaml.MarkedYAMLError) as reference:
        yaml.safe_load(text)
    mark = reference.value.problem_mark
    expect(failure(path), path, mark.line + 1, mark.column + 1, None, "malformed YAML")


def test_unquoted_variable_in_flow_list_explains_the_fix(workspace):
    path, text = workspace.edit("library/primitives/release.yaml",
                                "pre:\n  - (holding ?obj)\n  - (at ?obj ?place)\n",
                                "pre: [(holding ?obj), (at ?obj ?place)]\n")
    error = failure(path.parent.parent, load_library)
    line, column = where(text, "?obj)")
    expect(error, path, line, column, None, "must be quoted", "- (at ?obj ?place)")


def test_duplicate_yaml_key_is_caught_at_the_second(workspace):
    path, text = task(workspace, "  cup2:", "  cup1: {type: cup, at: spot_b}\n  cup2:")
    line, column = where(text, "cup1:", 1)
    expect(failure(path), path, line, column, "objects.cup1", "duplicate key 'cup1'",
           f"first at line {line - 1}")


def test_unknown_key_names_the_allowed_ones(workspace):
    path, text = task(workspace, "cup1: {type: cup,", "cup1: {type: cup, color: red,")
    line, column = where(text, "color")
    expect(failure(path), path, line, column, "objects.cup1.color", "unknown key 'color'",
           "allowed: type, kind, at, position")


def test_unknown_predicate_points_into_the_fact(workspace):
    path, text = task(workspace, "(filled cup1)", "(fileld cup1)")
    line, column = where(text, "fileld")
    expect(failure(path), path, line, column, "goal[0]", "unknown predicate 'fileld'",
           "declared: hand_empty, holding, at")


def test_wrong_arity(workspace):
    path, text = task(workspace, "(at bottle home)", "(at bottle)")
    line, column = where(text, "at bottle")
    expect(failure(path), path, line, column, "goal[1]", "1 argument(s)", "takes 2")


def test_undeclared_object_in_goal(workspace):
    path, text = task(workspace, "(filled cup1)", "(filled cup9)")
    line, column = where(text, "cup9")
    expect(failure(path), path, line, column, "goal[0]", "'cup9' is not a declared object")


def test_object_of_the_wrong_type_in_goal(workspace):
    path, text = task(workspace, "(at bottle home)", "(at bottle cup1)")
    line, column = where(text, "cup1)", 1)
    expect(failure(path), path, line, column, "goal[1]", "'cup1' is a cup",
           "expects a support")


def test_empty_goal(workspace):
    path, text = task(workspace, "goal:\n  - (filled cup1)\n  - (at bottle home)\n",
                      "goal: []\n")
    line, column = where(text, "[]")
    expect(failure(path), path, line, column, "goal", "at least one goal fact")


def test_undeclared_type(workspace):
    path, text = task(workspace, "cup1: {type: cup,", "cup1: {type: mug,")
    line, column = where(text, "mug")
    expect(failure(path), path, line, column, "objects.cup1.type", "type 'mug' is not declared")


def test_role_is_not_an_object_type(workspace):
    path, text = task(workspace, "bottle: {type: bottle,", "bottle: {type: pourer,")
    line, column = where(text, "pourer")
    expect(failure(path), path, line, column, "objects.bottle.type", "'pourer' is not declared")


def test_object_named_like_a_location(workspace):
    path, text = task(workspace, "  cup2:", "  spot_b:")
    line, column = where(text, "spot_b:")
    expect(failure(path), path, line, column, "objects.spot_b", "taken by a location")


def test_two_objects_at_one_place(workspace):
    path, text = task(workspace, "cup1: {type: cup, at: spot_a}", "cup1: {type: cup, at: home}")
    line, column = where(text, "home}")
    expect(failure(path), path, line, column, "objects.cup1.at",
           "'home' is already taken by 'bottle'")


def test_unknown_place(workspace):
    path, text = task(workspace, "at: spot_a", "at: spot_z")
    line, column = where(text, "spot_z")
    expect(failure(path), path, line, column, "objects.cup1.at", "not a place")


def test_wrong_field_types(workspace):
    path, text = task(workspace, "position: [0.65, -0.04]", "position: [0.65, north]")
    line, column = where(text, "north")
    expect(failure(path), path, line, column, "objects.cup2.position[1]", "expected a number")
    path, text = task(workspace, "position: [0.65, -0.04]", "position: 0.65")
    line, column = where(text, "0.65")
    expect(failure(path), path, line, column, "objects.cup2.position",
           "expected a list of 2 coordinates")
    path, text = task(workspace, "contains: water", "contains: [water]")
    line, column = where(text, "[water]")
    expect(failure(path), path, line, column, "objects.bottle.contains", "got a list")


def test_contains_on_a_thing_that_cannot_hold_water(workspace):
    path, text = task(workspace, "  cup2:", "  ball: {type: ball, position: [0.4, 0.0], "
                                            "contains: water}\n  cup2:")
    line, column = where(text, "water}", 1)
    expect(failure(path), path, line, column, "objects.ball.contains", "'ball' is a ball")


def test_missing_files_resolve_relative_to_the_naming_file(workspace):
    path, text = task(workspace, "scene: scene.yaml", "scene: ../scenes/none.yaml")
    line, column = where(text, "../scenes/none.yaml")
    expected = (workspace.root / "../scenes/none.yaml").resolve()
    expect(failure(path), path, line, column, "scene", f"scene file {expected}: not found")
    path, text = task(workspace, "library: library", "library: lib")
    line, column = where(text, "lib\n")
    expect(failure(path), path, line, column, "library", "library file", "not found")


def test_missing_task_file(tmp_path):
    path = tmp_path / "none.yaml"
    assert str(failure(path)) == f"{path}: task file: not found"


def test_alias_is_rejected(workspace):
    path, text = task(workspace, "cup1: {type: cup, at: spot_a}",
                      "cup1: &c {type: cup, at: spot_a}\n  cup3: *c")
    line, column = where(text, "*c")
    expect(failure(path), path, line, column, None, "aliases (*name) are not supported")


def test_unbound_parameter_in_a_primitive(workspace):
    path, text = workspace.edit("library/primitives/release.yaml", "(at ?obj ?place)",
                                "(at ?obj ?spot)")
    line, column = where(text, "?spot")
    expect(failure(workspace.root / "library", load_library), path, line, column, "pre[1]",
           "?spot is not bound", "parameters: ?obj, ?place")


def test_negation_is_not_an_effect(workspace):
    path, text = workspace.edit("library/primitives/release.yaml", "add:\n  - hand_empty",
                                "add:\n  - (not (holding ?obj))")
    line, column = where(text, "not (holding")
    expect(failure(workspace.root / "library", load_library), path, line, column, "add[0]",
           "(not ...) is not allowed in an add effect")


def test_effect_type_must_fit_the_predicate(workspace):
    path, text = workspace.edit("library/primitives/pour.yaml",
                                "add:\n  - (filled ?cup)", "add:\n  - (filled ?from)")
    line, column = where(text, "(filled ?from)")
    column += len("(filled ")
    expect(failure(workspace.root / "library", load_library), path, line, column, "add[0]",
           "?from is a object", "expects a graspable")


def test_movement_names_only_parameters(workspace):
    path, text = workspace.edit("library/primitives/retreat.yaml", "pose(?from).top",
                                "pose(?to).top")
    line, column = where(text, "?to")
    expect(failure(workspace.root / "library", load_library), path, line, column,
           "movement.goal.position", "'?to' is not a parameter")


def test_movement_field_types(workspace):
    path, text = workspace.edit("library/primitives/release.yaml", "duration: 1.0",
                                "duration: -1.0")
    line, column = where(text, "-1.0")
    expect(failure(workspace.root / "library", load_library), path, line, column,
           "movement.duration", "expected a number > 0")


def test_variant_may_only_narrow(workspace):
    path, text = workspace.edit("library/primitives/grasp.yaml",
                                "parameters: {obj: cup}", "parameters: {obj: ball}")
    line, column = where(text, "ball}")
    expect(failure(workspace.root / "library", load_library), path, line, column,
           "variants.cup.parameters.obj", "'ball' is not a kind of 'graspable'")


def test_unused_parameter(workspace):
    path, text = workspace.edit("library/primitives/release.yaml",
                                "parameters: {obj: graspable, place: support}",
                                "parameters: {obj: graspable, place: support, other: cup}")
    line, column = where(text, "other")
    expect(failure(workspace.root / "library", load_library), path, line, column,
           "parameters.other", "?other is used in no condition")


def test_undeclared_parent_type_and_cycle(workspace):
    path, text = workspace.edit("library/library.yaml", "coaster: thing", "coaster: disc")
    line, column = where(text, "disc")
    expect(failure(workspace.root / "library", load_library), path, line, column,
           "types.coaster", "parent type 'disc' is not declared")
    path, text = workspace.edit("library/library.yaml", "coaster: disc",
                                "coaster: ball\n  ball2: coaster")
    path, text = workspace.edit("library/library.yaml", "ball: thing", "ball: ball2")
    line, column = where(text, "coaster: ball")
    expect(failure(workspace.root / "library", load_library), path, line, column + 9,
           "types.coaster", "cycle: coaster > ball > ball2 > coaster")


def test_duplicate_primitive_name(workspace):
    path, text = workspace.edit("library/primitives/retreat.yaml", "name: retreat",
                                "name: release")
    line, column = where(text, "name: release")
    expect(failure(workspace.root / "library", load_library), path, line, column + 6, "name",
           "duplicate primitive name 'release'")


def test_derived_predicate_with_wrong_arity(workspace):
    path, text = workspace.edit("library/library.yaml",
                                "  clear: {place: support}", "  clear: {}")
    line, column = where(text, "clear: {}")
    expect(failure(workspace.root / "library", load_library), path, line, column,
           "predicates.clear", "derived from the scene", "must take 1")


def test_init_fact_must_be_ground(workspace):
    path, text = task(workspace, "goal:", "init:\n  - (filled ?x)\ngoal:")
    line, column = where(text, "?x")
    expect(failure(path), path, line, column, "init[0]", "got the variable ?x")


def test_column_inside_a_quoted_fact(workspace):
    path, text = task(workspace, "- (filled cup1)", "- '(filled  cup7)'")
    line, column = where(text, "cup7")
    expect(failure(path), path, line, column, "goal[0]", "'cup7' is not a declared object")
