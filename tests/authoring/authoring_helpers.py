"""Helpers of the authoring tests: the shipped files by format, a scratch copy of them,
each format's loader, and a file's verdict by its JSON Schema.

The schema's side reads a file as an editor's language server does: YAML into JSON data
(keys are strings, numbers finite, no dates, sets or binary), then validates it against
the format's draft-07 schema.  The YAML of the project is stricter than YAML itself in two
documented ways (``docs/reference.md``): aliases and duplicate keys are refused, so the
reader refuses them too.
"""

from __future__ import annotations

import math
import shutil
from functools import cache
from pathlib import Path

import yaml

from oacplan.errors import InputError

ROOT = Path(__file__).resolve().parents[2]

#: format -> the shipped files of it (relative to the checkout).
SHIPPED = {"task": sorted(f"domains/{p.name}" for p in (ROOT / "domains").glob("*.yaml")),
           "scene": sorted(f"sim/scenes/{p.name}" for p in (ROOT / "sim/scenes").glob("*.yaml")),
           "kind": sorted(f"sim/objects/{p.name}" for p in (ROOT / "sim/objects").glob("*.yaml")),
           "library": ["library/library.yaml"],
           "primitive": sorted(f"library/primitives/{p.name}"
                               for p in (ROOT / "library/primitives").glob("*.yaml"))}


def copy_tree(root: Path) -> Path:
    """The shipped tasks, scene, kinds, library file and primitives under ``root`` (the
    demonstrations and DMPs stay out: nothing loaded here reads them)."""
    for folder in ("domains", "sim/scenes", "sim/objects", "library/primitives"):
        shutil.copytree(ROOT / folder, root / folder)
    shutil.copy(ROOT / "library/library.yaml", root / "library/library.yaml")
    return root


@cache
def shipped_vocabulary():
    from oacplan.oac import load_library
    return load_library(ROOT / "library").vocabulary


def load(fmt: str, path: Path) -> None:
    """Read ``path`` with the loader of format ``fmt`` (:class:`InputError` if bad); a task
    as a run reads it, its ``simulation`` section included."""
    if fmt == "task":
        from oacplan.execution.simulation import read_simulation
        from oacplan.oac import load_task
        read_simulation(load_task(path))
    elif fmt == "scene":
        from oacplan.oac.scene import read_scene
        read_scene(path)
    elif fmt == "kind":
        from oacplan.oac.kinds import read_kind
        read_kind(path.stem, path.parent)
    elif fmt == "library":
        from oacplan.oac import load_library
        load_library(path)
    else:
        from oacplan.oac.primitive import read_primitive
        read_primitive(path, shipped_vocabulary())


def loader_error(fmt: str, path: Path) -> InputError | None:
    """The loader's error for ``path``, or None when it accepts the file."""
    try:
        load(fmt, path)
    except InputError as error:
        return error
    return None


class NotJson(Exception):
    """A YAML text that is no JSON document (or breaks the project's YAML rules)."""


class _StrictLoader(yaml.SafeLoader):
    """PyYAML's safe loader refusing aliases and duplicate keys."""

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            raise NotJson("an alias")
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):
        keys = [self.construct_object(k, deep=True) for k, _ in node.value]
        if any(not isinstance(k, str) for k in keys) or len(set(keys)) != len(keys):
            raise NotJson("a key that is not a string, or a duplicate key")
        return super().construct_mapping(node, deep=deep)


def json_instance(text: str):
    """The JSON data of a YAML text (:class:`NotJson` when there is none)."""
    try:
        data = yaml.load(text, Loader=_StrictLoader)
    except yaml.YAMLError as error:
        raise NotJson(str(error)) from None
    _check_json(data)
    return data


def _check_json(value) -> None:
    if isinstance(value, dict):
        for item in value.values():
            _check_json(item)
    elif isinstance(value, list):
        for item in value:
            _check_json(item)
    elif isinstance(value, float):
        if not math.isfinite(value):
            raise NotJson("a number JSON has not")
    elif not (value is None or isinstance(value, (str, int, bool))):
        raise NotJson(f"a {type(value).__name__}")


@cache
def validator(fmt: str):
    import json

    import jsonschema
    schema = json.loads((ROOT / "oacplan" / "schemas" / f"{fmt}.schema.json").read_text())
    return jsonschema.Draft7Validator(schema)


def schema_errors(fmt: str, text: str) -> list[str]:
    """Why the schema of ``fmt`` rejects a YAML text ([] when it accepts it)."""
    try:
        data = json_instance(text)
    except NotJson as error:
        return [f"not JSON data: {error}"]
    if data is None:
        return ["an empty document"]
    return [f"{'/'.join(map(str, e.absolute_path))}: {e.message}"
            for e in validator(fmt).iter_errors(data)]
