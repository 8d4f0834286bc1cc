"""Mutated shipped files are accepted or rejected alike by the JSON Schema and the loader.

Each example takes a shipped file (task, scene, object kind, library or primitive), reads
it as data, changes one thing as a user editing it might -- replaces a value (by one of a
pool of values of every kind, or by another value of the same file), deletes or adds a
key or list item, renames a key, empties or wraps a value -- writes it back as YAML and
asks both: the format's schema (as an editor would) and the format's loader (a task as a
run reads it, its ``simulation`` section included).

They must agree, except where the loader rejects the file for a reason no schema of one
file can know (:data:`BEYOND_SCHEMA`, the list ``docs/reference.md`` gives: a name that
refers to no declaration, a missing file, the geometry...) and the schema accepts it;
such examples do not count (``assume``), and 1,000 that do count are run.  Derandomized,
so every run checks the same files.
"""

from __future__ import annotations

import copy
import re
from functools import cache
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from authoring_helpers import ROOT, SHIPPED, copy_tree, loader_error, schema_errors
from oacplan.oac.keys import SECTIONS

pytest.importorskip("jsonschema")

KEY_NAMES = sorted({key.name for section in SECTIONS.values() for key in section.keys})
VALUES = [None, True, False, 0, 1, -1, 3, 0.5, -0.25, 1.5, 12.0, 0.0001, 250.0,
          float("nan"), float("inf"), "", " ", "x y", "abc", "3abc", "a.b", "?x", "(",
          "(at ?x ?y)", "(at a b)", "(not (at ?a ?b))", "(not (at a b))", "(= ?a ?b)",
          "(!= ?a ?b)", "(not (!= ?a ?b))", "(at?x ?y)", "(not hand_empty)", "hand_empty",
          "relative", "approach", "demo", "start", "open", "closed", "pose(?obj).top",
          "pose(?obj).orientation", "pose( ?obj ).position ", "pose(obj).top",
          "pose(?obj).nose", "width(?obj)", "width(?obj).top", "container", "sphere",
          "box", "move", "grasp", "water", "../objects", "primitives", [], [0.5],
          [0.5, 0.0], [0.5, 0.0, 0.1], [0.05, 0.05, 0.05], [0.5, 0.5, 0.5, 0.5],
          [1.0, 0.0, 0.0, 0.0], [1, 2, 3, 4], [-1.0, 2.0], [0.3, 0.2], [0.0, 1.5],
          ["(x"], [None], ["hand_empty"], [{}], {}, {"a": 1}, {"obj": "cup"},
          {"position": [0.5, 0.0], "radius": 0.04}, {"position": "relative"}]
KEYS = [*KEY_NAMES, "colour_", "types_", "Name", "", "?obj", "a b", 7, "extra"]

# Loader messages of checks beyond one file's schema (docs/reference.md, "What the schemas
# cannot check"), or the field they are reported at.
BEYOND_SCHEMA = re.compile("|".join([
    r"is not declared", r"parent types form a cycle", r"has the name of a (type|role)",
    r"is listed twice", r"is not a declared (predicate|object or location)",
    r"unknown predicate", r"argument\(s\)", r"expects an? \w+ there", r"is not bound",
    r"is not a parameter", r"is used in no condition", r"may only narrow",
    r"is taken by a location", r"is not a place to stand at", r"in a cycle",
    r"is already taken", r"its own place's name", r"no asset for kind", r"not found",
    r"is a directory",
    r"holds no \*\.yaml", r"off the table", r"stand in the robot",
    r"stand inside each other", r"does not fit the gripper", r"do not fit in",
    r"follows from this", r"particles in a container", r"expected a list of \d numbers, "
    r"got \(", r"the world cannot observe", r"is taken twice", r"duplicate primitive",
    r"unit quaternion", r"0 <= min < max", r"leave no room inside",
    r"and its negation", r"is not an object of the task"]))
VARIANT_PARAMETER = re.compile(r"^variants\.\w+\.parameters\.")


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    return copy_tree(tmp_path_factory.mktemp("schema_fuzz"))


@cache
def _shipped(file: str):
    return yaml.safe_load((ROOT / file).read_text())


def _nodes(data, path=()):
    """Every (path, value) below ``data``, collections and scalars."""
    items = data.items() if isinstance(data, dict) else \
        enumerate(data) if isinstance(data, list) else ()
    for key, value in items:
        yield (*path, key), value
        yield from _nodes(value, (*path, key))


def _parent(data, path):
    for key in path[:-1]:
        data = data[key]
    return data


@st.composite
def mutations(draw):
    fmt = draw(st.sampled_from(list(SHIPPED)))
    file = draw(st.sampled_from(SHIPPED[fmt]))
    data = copy.deepcopy(_shipped(file))
    nodes = list(_nodes(data))
    path, value = draw(st.sampled_from(nodes))
    parent = _parent(data, path)
    pool = st.one_of(st.sampled_from(VALUES),
                     st.sampled_from([v for _, v in nodes]).map(copy.deepcopy))
    kind = draw(st.sampled_from(["replace", "replace", "swap", "scale", "delete", "add_key",
                                 "rename", "append", "empty", "wrap"]))
    if kind == "replace":
        parent[path[-1]] = draw(pool)
    elif kind == "swap":            # another value of the same file
        parent[path[-1]] = copy.deepcopy(draw(st.sampled_from([v for _, v in nodes])))
    elif kind == "scale":           # a number, or the numbers of a list, scaled
        factor = draw(st.sampled_from([-1.0, 0.0, 0.5, 2.0, 10.0]))
        parent[path[-1]] = [v * factor if isinstance(v, (int, float)) else v
                            for v in value] if isinstance(value, list) else \
            value * factor if isinstance(value, (int, float)) else value
    elif kind == "delete":
        del parent[path[-1]]
    elif kind == "add_key":
        target = draw(st.sampled_from([data, *(v for _, v in nodes if isinstance(v, dict))]))
        target[draw(st.sampled_from(KEYS))] = draw(pool)
    elif kind == "rename" and isinstance(parent, dict):
        key = draw(st.one_of(st.sampled_from(KEYS), st.just(f"{path[-1]}s")))
        if key not in parent:
            parent[key] = parent.pop(path[-1])
    elif kind == "append":
        lists = [v for _, v in nodes if isinstance(v, list)] or [[]]
        target = draw(st.sampled_from(lists))
        target.append(draw(pool) if not target or draw(st.booleans())
                      else copy.deepcopy(draw(st.sampled_from(target))))
    elif kind == "empty":
        parent[path[-1]] = type(value)() if isinstance(value, (dict, list)) else None
    else:
        parent[path[-1]] = value[0] if isinstance(value, list) and len(value) == 1 \
            else [value]
    return fmt, file, yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


@settings(max_examples=1000, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture,
                                 HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(mutation=mutations())
def test_schema_and_loader_accept_and_reject_the_same_files(tree, mutation):
    fmt, file, text = mutation
    path = tree / file
    original = path.read_text()
    path.write_text(text)
    try:
        error = loader_error(fmt, path)
    finally:
        path.write_text(original)
    rejected_by_schema = schema_errors(fmt, text)
    if error is not None and not rejected_by_schema:
        beyond = BEYOND_SCHEMA.search(error.message) or \
            VARIANT_PARAMETER.match(error.field or "")
        assert beyond, f"the loader rejects, the schema accepts: {error}"
        assume(False)       # a check no schema of one file can make: not counted
    assert (error is None) == (not rejected_by_schema), \
        f"the loader accepts, the schema rejects: {rejected_by_schema}"
