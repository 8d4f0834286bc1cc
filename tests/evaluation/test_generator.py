"""The task generator: deterministic, non-overlapping, in reach, solvable, every rule.

The truth each test checks against is read independently of the generator: the kinds'
sizes from ``sim/objects/*.yaml``, the reach from ``library/library.yaml``, the spots
from ``sim/scenes/table.yaml``, the task from its YAML text (``yaml.safe_load``), the
plan from Fast Downward and the contacts from PyBullet.
"""

from __future__ import annotations

import functools
import itertools
import math
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
import yaml

from oacplan.evaluation import TaskGenerator
from oacplan.evaluation.generator import SHIPPED_LIBRARY, SHIPPED_SCENE
from oacplan.evaluation.goals import RULES
from oacplan.evaluation.layout import CLEARANCE

ROOT = Path(__file__).resolve().parents[2]
SEEDS = [*range(100), *range(10000, 10100)]    # tuning and held-out
SCENE = yaml.safe_load((ROOT / "sim/scenes/table.yaml").read_text())["locations"]
REACH = yaml.safe_load((ROOT / "library/library.yaml").read_text())["geometry"]["arm_reach"]


@functools.cache
def _kind_radius(kind: str) -> float:
    spec = yaml.safe_load((ROOT / f"sim/objects/{kind}.yaml").read_text())
    size = spec["size"]
    return math.hypot(size[0], size[1]) / 2 if spec["shape"] == "box" else size[0] / 2


@pytest.fixture(scope="module")
def generated():
    generator = TaskGenerator()
    return {seed: generator.generate(seed) for seed in SEEDS}


@pytest.fixture(scope="module")
def written(generated):
    """Each task's objects as its file's YAML reads them."""
    return {seed: _objects(task) for seed, task in generated.items()}


def _objects(task) -> dict[str, dict]:
    """The task file's objects as YAML reads them, with each one's (x, y)."""
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    objects = yaml.load(task.text("scene.yaml", "library"), Loader=loader)["objects"]
    for spec in objects.values():     # coasters are listed before what stands on them
        if "position" not in spec:
            place = spec["at"]
            spec["xy"] = objects[place]["xy"] if place in objects else \
                SCENE[place]["position"][:2]
        else:
            spec["xy"] = spec["position"]
    return objects


def test_same_seed_same_text_in_another_process(generated):
    text = generated[10003].text("s.yaml", "lib")
    assert TaskGenerator().generate(10003).text("s.yaml", "lib") == text
    # another interpreter, another string-hash seed: nothing depends on set order
    code = ("from oacplan.evaluation import TaskGenerator; import sys; "
            "sys.stdout.write(TaskGenerator().generate(10003).text('s.yaml', 'lib'))")
    other = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env={"PYTHONHASHSEED": "12345", "PATH": ""}, check=True,
                           cwd=ROOT).stdout
    assert other.endswith(text)         # PyBullet's banner may come first
    assert len({t.text("s", "l") for t in generated.values()}) == len(SEEDS)


def test_objects_never_overlap(written):
    for seed, objects in written.items():
        standing = {n: o for n, o in objects.items() if o.get("at") not in objects}
        for (a, oa), (b, ob) in itertools.combinations(standing.items(), 2):
            gap = math.dist(oa["xy"], ob["xy"]) - _kind_radius(oa.get("kind", oa["type"])) \
                - _kind_radius(ob.get("kind", ob["type"]))
            assert gap >= CLEARANCE - 1e-9, (seed, a, b, gap)


def test_objects_stand_in_reach_and_free_ones_at_no_spot(written):
    free = 0
    for seed, objects in written.items():
        for name, spec in objects.items():
            assert REACH[0] <= math.hypot(*spec["xy"]) <= REACH[1], (seed, name)
            assert abs(math.atan2(spec["xy"][1], spec["xy"][0])) <= math.radians(45), seed
            if "position" in spec:
                free += 1
                assert all(math.dist(spec["xy"], loc["position"][:2]) > loc["radius"]
                           for loc in SCENE.values()), (seed, name)
    assert free > len(SEEDS)            # free positions are common, not an exception


def test_the_grammar_and_the_counts_are_all_drawn(generated, written):
    rules = Counter(task.rule for task in generated.values())
    assert set(rules) == set(RULES), rules
    counts: dict[str, set] = {"cup": set(), "coaster": set(), "bottle": set(),
                              "obstacle": set()}
    where: set[tuple[str, str]] = set()
    for objects in written.values():
        kinds = Counter(o.get("kind", o["type"]) for o in objects.values())
        for kind in ("cup", "coaster", "bottle"):
            counts[kind].add(kinds[kind])
        counts["obstacle"].add(kinds["ball"] + kinds["box"])
        for spec in objects.values():
            kind = spec.get("kind", spec["type"])
            at = spec.get("at", "free")
            where.add((kind, "free" if at == "free" else "coaster" if at in objects
                       else "spot"))
    assert counts == {"cup": {1, 2, 3, 4}, "coaster": {0, 1, 2, 3}, "bottle": {0, 1},
                      "obstacle": {0, 1, 2}}
    assert {("cup", "coaster"), ("ball", "free"), ("box", "spot")} <= where
    assert {(k, w) for k in ("cup", "bottle", "coaster", "ball", "box")
            for w in ("free", "spot")} <= where


def test_the_file_loads_as_the_problem_the_generator_planned(generated, tmp_path):
    """``oacplan run`` reads the file as the problem the generator planned (the one
    loader, with the places of free cups and bottles and the parking places)."""
    from oacplan.oac import load_task

    generator = TaskGenerator()
    for seed in SEEDS[::25]:
        task = generated[seed]
        path = tmp_path / f"{task.name}.yaml"
        path.write_text(task.text(SHIPPED_SCENE, SHIPPED_LIBRARY))
        loaded = load_task(path).problem
        planned = generator.problem(task.name, list(task.placements), task.goal)
        assert loaded.goal == planned.goal and not set(loaded.goal) <= loaded.init
        assert loaded.init == planned.init and loaded.objects == planned.objects, seed


def test_fast_downward_solves_what_the_generator_keeps(generated, tmp_path):
    from benchmarks.planning_peers import fast_downward, fast_downward_driver
    from oacplan.planning.pddl import domain_text, problem_text

    if fast_downward_driver() is None:
        pytest.skip("up-fast-downward (test extra) is not installed")
    generator = TaskGenerator()
    (tmp_path / "d.pddl").write_text(domain_text(generator.domain))
    by_rule = {}
    for task in generated.values():
        by_rule.setdefault(task.rule, task)
    for rule, task in sorted(by_rule.items()):
        problem = generator.problem(task.name, list(task.placements), task.goal)
        (tmp_path / "p.pddl").write_text(problem_text(problem, generator.domain))
        length, _, _, status = fast_downward(str(tmp_path / "d.pddl"),
                                             str(tmp_path / "p.pddl"), "fd greedy FF", 60)
        assert status == "solved", (rule, task.seed)
        assert length is not None and length > 0


@pytest.mark.sim
def test_the_simulator_finds_no_two_objects_touching(generated, tmp_path):
    """PyBullet's contact query on the built world: no object touches another (but a
    cup the coaster it stands on)."""
    import pybullet

    from oacplan.oac import load_task
    from oacplan.world import World
    from oacplan.world.placement import object_specs

    built = 0
    for seed in SEEDS[::10]:
        task = generated[seed]
        path = tmp_path / f"{task.name}.yaml"
        path.write_text(task.text(SHIPPED_SCENE, SHIPPED_LIBRARY))
        loaded = load_task(path)
        with World(object_specs(loaded.objects, loaded.scene), scene=loaded.scene) as world:
            for a, b in itertools.combinations(world.bodies, 2):
                if {loaded.objects[a].at, loaded.objects[b].at} & {a, b}:
                    continue
                touching = pybullet.getClosestPoints(world.bodies[a].id, world.bodies[b].id,
                                                     0.0, physicsClientId=world.client)
                assert not touching, (seed, a, b)
        built += 1
    assert built >= 8
