"""The shipped schemas are valid draft-07, every shipped file validates against its
format's schema and names it in its ``yaml-language-server`` line, and ``oacplan schema``
prints what the package ships."""

from __future__ import annotations

import json

import pytest

import oacplan.cli
from authoring_helpers import ROOT, SHIPPED, schema_errors

jsonschema = pytest.importorskip("jsonschema")

SHIPPED_FILES = [(fmt, file) for fmt, files in SHIPPED.items() for file in files]


@pytest.mark.parametrize("fmt", sorted(SHIPPED))
def test_the_schemas_are_valid_draft_07(fmt):
    schema = json.loads((ROOT / "oacplan" / "schemas" / f"{fmt}.schema.json").read_text())
    assert schema["$schema"] == "http://json-schema.org/draft-07/schema#"
    jsonschema.Draft7Validator.check_schema(schema)


@pytest.mark.parametrize(("fmt", "file"), SHIPPED_FILES)
def test_every_shipped_file_validates_and_names_its_schema(fmt, file):
    path = ROOT / file
    text = path.read_text()
    assert schema_errors(fmt, text) == []
    first = text.splitlines()[0]
    prefix = "# yaml-language-server: $schema="
    assert first.startswith(prefix), first
    named = (path.parent / first[len(prefix):]).resolve()
    assert named == ROOT / "oacplan" / "schemas" / f"{fmt}.schema.json"


def test_every_shipped_yaml_file_is_checked():
    found = {str(p.relative_to(ROOT)) for folder in ("domains", "library", "sim")
             for p in (ROOT / folder).rglob("*.yaml")}
    assert found == {file for _, file in SHIPPED_FILES}


def test_the_schema_rejects_the_mistakes_the_loader_reports():
    # the examples, and what the loader says of them
    assert schema_errors("task", "scene: s.yaml\nlibrary: l\ngoal: [hand_empty]\n"
                                 "objects: {box1: {type: thing, kind: box, at: spot_a, "
                                 "yaw: 45}}\n") == []
    assert any("'45deg' is not of type 'number'" in e for e in schema_errors(
        "task", "scene: s.yaml\nlibrary: l\ngoal: [hand_empty]\n"
                "objects: {box1: {type: thing, kind: box, at: spot_a, yaw: 45deg}}\n"))
    assert any("Additional properties are not allowed ('colour_'" in e for e in schema_errors(
        "task", "scene: s.yaml\nlibrary: l\ngoal: [hand_empty]\n"
                "objects: {cup1: {type: cup, at: spot_a, colour_: [1, 0, 0]}}\n"))
    assert any("is valid under each of" in e for e in schema_errors(
        "task", "scene: s.yaml\nlibrary: l\ngoal: [hand_empty]\n"
                "objects: {cup1: {type: cup, at: spot_a, position: [0.5, 0.0]}}\n"))


def test_schema_prints_the_shipped_file(capsys):
    for fmt in SHIPPED:
        assert oacplan.cli.main(["schema", fmt]) == 0
        assert capsys.readouterr().out == \
            (ROOT / "oacplan" / "schemas" / f"{fmt}.schema.json").read_text()
    assert oacplan.cli.main(["schema", "task", "--path"]) == 0
    assert capsys.readouterr().out.strip() == str(ROOT / "oacplan" / "schemas" /
                                                  "task.schema.json")


def test_schema_of_an_unknown_format_is_a_usage_error(capsys):
    assert oacplan.cli.main(["schema", "scenes"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "expected one of task, scene, kind, library, " \
                                    "primitive, got 'scenes'" in err
