"""The reference lists every key the loaders accept, with the loaders' defaults, and the
generated files are the registry's.

The loaders are asked, not read: a key no loader knows is refused with the list of the
keys it allows ("unknown key 'X' (allowed: a, b, c)"), and that list must be the one the
reference's table of that mapping gives.  A default is checked by loading a file without
the key and with the key written as the reference's default.
"""

from __future__ import annotations

import copy
import re
from operator import attrgetter
from pathlib import Path

import pytest
import yaml

from authoring_helpers import ROOT, copy_tree, load
from oacplan.errors import InputError
from oacplan.oac.keys import FORMATS, NO_DEFAULT, SECTIONS
from oacplan.oac.keys.generate import generated

# section id -> (format, shipped file, path to one such mapping in it)
PROBES = {
    "task": ("task", "domains/pick_and_place.yaml", ()),
    "task.objects.NAME": ("task", "domains/pick_and_place.yaml", ("objects", "red_cup")),
    "task.simulation": ("task", "domains/pick_and_place.yaml", ("simulation",)),
    "task.simulation.motions.item": ("task", "domains/pick_and_place.yaml",
                                     ("simulation", "motions", 0)),
    "scene": ("scene", "sim/scenes/table.yaml", ()),
    "scene.table": ("scene", "sim/scenes/table.yaml", ("table",)),
    "scene.robot": ("scene", "sim/scenes/table.yaml", ("robot",)),
    "scene.locations.NAME": ("scene", "sim/scenes/table.yaml", ("locations", "home")),
    "kind": ("kind", "sim/objects/cup.yaml", ()),
    "library": ("library", "library/library.yaml", ()),
    "library.geometry": ("library", "library/library.yaml", ("geometry",)),
    "primitive": ("primitive", "library/primitives/grasp.yaml", ()),
    "primitive.variants.NAME": ("primitive", "library/primitives/grasp.yaml",
                                ("variants", "cup")),
    "primitive.movement": ("primitive", "library/primitives/grasp.yaml",
                           ("variants", "cup", "movement")),
    "primitive.movement.demos.item": ("primitive", "library/primitives/grasp.yaml",
                                      ("variants", "cup", "movement", "demos", 0)),
    "primitive.movement.goal": ("primitive", "library/primitives/grasp.yaml",
                                ("variants", "cup", "movement", "goal")),
}
# (section, key) with a default -> what of the loaded file the key sets
DEFAULTS = {
    ("task", "derive"): lambda t: sorted((a.predicate, a.args) for a in t.problem.init),
    ("task", "parking"): lambda t: sorted(n for n in t.scene.locations if n.startswith("park_")),
    ("task.objects.NAME", "yaw"): lambda t: t.objects["red_cup"].yaw,
    ("task.simulation", "fill_share"): lambda t: _simulation(t).fill_share,
    ("task.simulation.motions.item", "after"): lambda t: _simulation(t).motions[0].after,
    ("scene", "objects"): lambda s: s.objects_dir,
    ("scene.robot", "base_radius"): lambda s: s.base_radius,
    **{("kind", key): attrgetter(key)
       for key in ("friction", "colour", "graspable", "wall", "segments", "particles")},
    ("primitive", "cost"): lambda p: p.cost,
    ("primitive", "behaviour"): lambda p: [v.behaviour for v in p.variants],
}


def _simulation(task):
    from oacplan.execution.simulation import read_simulation
    return read_simulation(task)


@pytest.fixture(scope="module")
def shipped_copy(tmp_path_factory) -> Path:
    return copy_tree(tmp_path_factory.mktemp("reference"))


@pytest.fixture
def tree(shipped_copy):
    """The copy, with the probed files put back after each test."""
    yield shipped_copy
    for _, file, _ in PROBES.values():
        (shipped_copy / file).write_text((ROOT / file).read_text())


def _edited(tree: Path, section: str, change) -> tuple[str, Path]:
    """The probe file of ``section`` with ``change(mapping)`` applied, written in ``tree``."""
    fmt, file, path = PROBES[section]
    data = yaml.safe_load((ROOT / file).read_text())
    mapping = data
    for step in path:
        mapping = mapping[step]
    change(mapping)
    target = tree / file
    target.write_text(yaml.safe_dump(data, sort_keys=False))
    return fmt, target


def _loaded(fmt: str, path: Path):
    """The loaded object of a file (what :data:`DEFAULTS` reads)."""
    from authoring_helpers import shipped_vocabulary
    from oacplan.oac import load_library, load_task
    from oacplan.oac.kinds import read_kind
    from oacplan.oac.primitive import read_primitive
    from oacplan.oac.scene import read_scene
    readers = {"task": load_task, "scene": read_scene, "library": load_library,
               "kind": lambda p: read_kind(p.stem, p.parent),
               "primitive": lambda p: read_primitive(p, shipped_vocabulary())}
    return readers[fmt](path)


def _reference_keys() -> dict[str, list[str]]:
    """Section id -> the keys of its table in docs/reference.md."""
    text = (ROOT / "docs" / "reference.md").read_text()
    tables = {}
    for block in text.split("\n### ")[1:]:
        heading, _, body = block.split("\n## ")[0].partition("\n")
        tables[heading.strip()] = re.findall(r"^\| `([^`]+)` \|", body, re.MULTILINE)
    return tables


def test_every_section_is_probed():
    assert set(PROBES) == set(SECTIONS)


def test_generated_files_are_current():
    stale = [str(path) for path, text in generated().items()
             if not (ROOT / path).is_file() or (ROOT / path).read_text() != text]
    assert not stale, f"run `python -m oacplan.oac.keys.generate`: {stale} are stale"


@pytest.mark.parametrize("section", sorted(PROBES))
def test_the_loader_accepts_exactly_the_keys_the_reference_lists(tree, section):
    fmt, path = _edited(tree, section, lambda mapping: mapping.update(zz_probe=1))
    with pytest.raises(InputError) as caught:
        load(fmt, path)
    match = re.fullmatch(r"unknown key 'zz_probe' \(allowed: (.*)\)", caught.value.message)
    assert match, caught.value.message
    allowed = match[1].split(", ")
    assert allowed == _reference_keys()[section]
    assert tuple(allowed) == SECTIONS[section].names


@pytest.mark.parametrize("section", sorted(PROBES))
def test_the_keys_the_reference_calls_required_are_required(tree, section):
    for key in SECTIONS[section].required:
        fmt, path = _edited(tree, section, lambda mapping, key=key: mapping.pop(key))
        with pytest.raises(InputError, match=rf"missing key '{key}'"):
            load(fmt, path)
        assert _reference_keys()[section].count(key) == 1


def test_the_loaders_read_their_mappings_through_the_registry():
    """A loader that lists a mapping's keys itself would accept keys the registry lacks."""
    files = [*(ROOT / "oacplan" / "oac").glob("*.py"),
             ROOT / "oacplan" / "execution" / "simulation.py"]
    literal = [f"{f.name}:{text[:m.start()].count(chr(10)) + 1}" for f in files
               for text in [f.read_text()]
               for m in re.finditer(r"\.mapping\(\s*[(\[\"']", text)]
    assert not literal


def test_every_default_with_one_value_is_checked():
    literal = {(s.id, k.name) for s in SECTIONS.values() for k in s.keys
               if k.default is not NO_DEFAULT}
    assert literal == set(DEFAULTS)


@pytest.mark.parametrize(("section", "key"), sorted(DEFAULTS))
def test_an_absent_key_means_its_documented_default(tree, section, key):
    default = SECTIONS[section].key(key).default
    written = list(default) if isinstance(default, tuple) else default
    fmt, path = _edited(tree, section, lambda mapping: mapping.update({key: written}))
    with_default = DEFAULTS[section, key](_loaded(fmt, path))
    fmt, path = _edited(tree, section, lambda mapping: mapping.pop(key, None))
    assert DEFAULTS[section, key](_loaded(fmt, path)) == with_default


@pytest.mark.parametrize("fmt", sorted(FORMATS))
def test_every_example_is_valid(fmt):
    jsonschema = pytest.importorskip("jsonschema")
    definitions = FORMATS[fmt].schema()["definitions"]
    for section in FORMATS[fmt].sections:
        for key in section.keys:
            example = yaml.safe_load(key.example)
            assert list(example) == [key.name], key.example
            schema = {"definitions": copy.deepcopy(definitions), **key.schema()}
            errors = [e.message for e in
                      jsonschema.Draft7Validator(schema).iter_errors(example[key.name])]
            assert not errors, f"{section.id}.{key.name}: {key.example}: {errors}"


def test_the_suggested_behaviours_are_the_ones_a_run_knows():
    from oacplan.execution.behaviours import BEHAVIOURS
    from oacplan.oac.keys.primitive import BEHAVIOURS as SUGGESTED

    assert sorted(SUGGESTED) == sorted(BEHAVIOURS)
    assert SECTIONS["primitive"].default("behaviour") in BEHAVIOURS
