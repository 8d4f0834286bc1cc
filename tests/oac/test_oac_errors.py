"""Every kind of bad input gives one line: file:line:col: field: what was expected.

The expected positions are found in the written text itself (``where``), or for
malformed YAML from PyYAML's own parser, so they do not come from the loader.
"""

from __future__ import annotations

import pytest
import yaml

from oac_helpers import BASE_TASK, where
from oacplan.errors import InputError
from oacplan.oac import load_library, load_task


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


def test_effect_type_must_fit_the_predicate(workspace):
    path, text = workspace.edit("library/primitives/pour.yaml",
                                "add:\n  - (filled ?cup)", "add:\n  - (filled ?from)")
    line, column = where(text, "(filled ?from)")
    column += len("(filled ")
    expect(failure(workspace.root / "library", load_library), path, line, column, "add[0]",
           "?from is a object", "expects a graspable")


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


# Each case: one edit (old -> new), the text the error must point at (its nth occurrence),
# the field, and fragments of what the message must say.
TASK_EDITS = [
    pytest.param("cup1: {type: cup,", "cup1: {type: cup, color: red,", "color", 0,
                 "objects.cup1.color",
                 ("unknown key 'color'", "allowed: type, kind, at, position"),
                 id="unknown_key_names_the_allowed_ones"),
    pytest.param("(filled cup1)", "(fileld cup1)", "fileld", 0, "goal[0]",
                 ("unknown predicate 'fileld'", "declared: hand_empty, holding, at"),
                 id="unknown_predicate_points_into_the_fact"),
    pytest.param("(at bottle home)", "(at bottle)", "at bottle", 0, "goal[1]",
                 ("1 argument(s)", "takes 2"), id="wrong_arity"),
    pytest.param("(filled cup1)", "(filled cup9)", "cup9", 0, "goal[0]",
                 ("'cup9' is not a declared object",), id="undeclared_object_in_goal"),
    pytest.param("(at bottle home)", "(at bottle cup1)", "cup1)", 1, "goal[1]",
                 ("'cup1' is a cup", "expects a support"), id="object_of_the_wrong_type_in_goal"),
    pytest.param("goal:\n  - (filled cup1)\n  - (at bottle home)\n", "goal: []\n", "[]", 0, "goal",
                 ("at least one goal fact",), id="empty_goal"),
    pytest.param("cup1: {type: cup,", "cup1: {type: mug,", "mug", 0, "objects.cup1.type",
                 ("type 'mug' is not declared",), id="undeclared_type"),
    pytest.param("bottle: {type: bottle,", "bottle: {type: pourer,", "pourer", 0,
                 "objects.bottle.type", ("'pourer' is not declared",),
                 id="role_is_not_an_object_type"),
    pytest.param("  cup2:", "  spot_b:", "spot_b:", 0, "objects.spot_b", ("taken by a location",),
                 id="object_named_like_a_location"),
    pytest.param("cup1: {type: cup, at: spot_a}", "cup1: {type: cup, at: home}", "home}", 0,
                 "objects.cup1.at", ("'home' is already taken by 'bottle'",),
                 id="two_objects_at_one_place"),
    pytest.param("at: spot_a", "at: spot_z", "spot_z", 0, "objects.cup1.at", ("not a place",),
                 id="unknown_place"),
    pytest.param("  cup2:",
                 "  ball: {type: ball, position: [0.4, 0.0], contains: water}\n  cup2:",
                 "water}", 1, "objects.ball.contains", ("'ball' is a ball",),
                 id="contains_on_a_thing_that_cannot_hold_water"),
    pytest.param("cup1: {type: cup, at: spot_a}", "cup1: &c {type: cup, at: spot_a}\n  cup3: *c",
                 "*c", 0, None, ("aliases (*name) are not supported",), id="alias_is_rejected"),
    pytest.param("goal:", "init:\n  - (filled ?x)\ngoal:", "?x", 0, "init[0]",
                 ("got the variable ?x",), id="init_fact_must_be_ground"),
    pytest.param("- (filled cup1)", "- '(filled  cup7)'", "cup7", 0, "goal[0]",
                 ("'cup7' is not a declared object",), id="column_inside_a_quoted_fact"),
]


@pytest.mark.parametrize("old, new, anchor, nth, field, fragments", TASK_EDITS)
def test_task_error(workspace, old, new, anchor, nth, field, fragments):
    path, text = task(workspace, old, new)
    line, column = where(text, anchor, nth)
    expect(failure(path), path, line, column, field, *fragments)


# The same for one edit of a file of the shipped library.
LIBRARY_EDITS = [
    pytest.param("library/primitives/release.yaml", "(at ?obj ?place)", "(at ?obj ?spot)", "?spot",
                 0, "pre[1]", ("?spot is not bound", "parameters: ?obj, ?place"),
                 id="unbound_parameter_in_a_primitive"),
    pytest.param("library/primitives/release.yaml", "add:\n  - hand_empty",
                 "add:\n  - (not (holding ?obj))", "not (holding", 0, "add[0]",
                 ("(not ...) is not allowed in an add effect",), id="negation_is_not_an_effect"),
    pytest.param("library/primitives/retreat.yaml", "pose(?from).top", "pose(?to).top", "?to", 0,
                 "movement.goal.position", ("'?to' is not a parameter",),
                 id="movement_names_only_parameters"),
    pytest.param("library/primitives/release.yaml", "duration: 1.0", "duration: -1.0", "-1.0", 0,
                 "movement.duration", ("expected a number > 0",), id="movement_field_types"),
    pytest.param("library/primitives/grasp.yaml", "parameters: {obj: cup}",
                 "parameters: {obj: ball}", "ball}", 0, "variants.cup.parameters.obj",
                 ("'ball' is not a kind of 'graspable'",), id="variant_may_only_narrow"),
    pytest.param("library/primitives/release.yaml", "parameters: {obj: graspable, place: support}",
                 "parameters: {obj: graspable, place: support, other: cup}", "other", 0,
                 "parameters.other", ("?other is used in no condition",), id="unused_parameter"),
    pytest.param("library/library.yaml", "  clear: {place: support}", "  clear: {}", "clear: {}",
                 0, "predicates.clear", ("derived from the scene", "must take 1"),
                 id="derived_predicate_with_wrong_arity"),
]


@pytest.mark.parametrize("file, old, new, anchor, nth, field, fragments", LIBRARY_EDITS)
def test_library_error(workspace, file, old, new, anchor, nth, field, fragments):
    path, text = workspace.edit(file, old, new)
    line, column = where(text, anchor, nth)
    expect(failure(workspace.root / "library", load_library), path, line, column, field,
           *fragments)
