"""Building worlds: objects where the spec says, water in its bottle, determinism, bad input."""

import numpy as np
import pybullet
import pytest

from oacplan.errors import InputError
from oacplan.world import ObjectSpec, World, load_layout, scene
from oacplan.world.facts import at, hand_empty, observe
from oacplan.world.particles import count_inside
from oacplan.world.perception import Perception

pytestmark = pytest.mark.sim


def test_objects_stand_where_the_spec_says():
    specs = [ObjectSpec("bottle", "bottle", "home"),
             ObjectSpec("cup1", "cup", (0.45, 0.05), yaw=0.3),
             ObjectSpec("coaster", "coaster", "spot_d"), ObjectSpec("ball", "ball", "spot_c"),
             ObjectSpec("box", "box", "spot_f")]
    with World(specs) as world:
        world.step(240)
        seen = Perception(world)
        layout = world.layout
        for spec in specs:
            pose = seen.pose(spec.name)
            xy = layout.locations[spec.position].position[:2] if isinstance(spec.position, str) \
                else spec.position
            np.testing.assert_allclose(pose.position[:2], xy, atol=1e-3)
            assert abs(pose.position[2]) < 2e-3, spec.name      # standing on the table top
        # all water is inside the bottle and at rest
        assert len(world.particles) == 40           # the bottle kind's default
        assert count_inside(world.client, world.bodies["bottle"], world.particles) == 40
        assert at(world, "bottle", "home") and hand_empty(world)
        facts = observe(world)
        assert ("at", "coaster", "spot_d") in facts and ("filled", "bottle") in facts
        assert not any(f[0] == "holding" for f in facts)


def run_and_read(specs):
    with World(specs) as world:
        for _ in range(240):
            world.controller.tick([0.45, 0.1, 0.3], [0, 1, 0, 0], 0.02)
            world.step()
        return world.arm.joint_state()[0], [
            pybullet.getBasePositionAndOrientation(i, physicsClientId=world.client)[0]
            for i in world.particles]


def test_same_inputs_same_world():
    specs = [ObjectSpec("bottle", "bottle", "home", particles=12)]
    q1, p1 = run_and_read(specs)
    q2, p2 = run_and_read(specs)
    assert np.array_equal(q1, q2) and np.array_equal(p1, p2)


@pytest.fixture
def no_simulator(monkeypatch):
    """Fail if the world would start the simulator: bad input must stop it before."""
    def connect(*args, **kwargs):
        raise AssertionError("simulator started despite bad input")
    monkeypatch.setattr(scene.pybullet, "connect", connect)


@pytest.mark.parametrize("spec, field, words", [
    (ObjectSpec("t", "teapot", "home"), "objects.t.kind", "no asset for kind 'teapot'"),
    (ObjectSpec("c", "cup", (1.5, 0.0)), "objects.c.position", "off the table"),
    (ObjectSpec("c", "cup", (0.1, 0.05)), "objects.c.position", "would stand in the robot"),
    (ObjectSpec("c", "cup", "spot_z"), "objects.c.position", "unknown location 'spot_z'"),
    (ObjectSpec("c", "cup", "home", size=(0.09, 0.1)), "objects.c.size",
     "does not fit the gripper"),
    (ObjectSpec("b", "box", "home", size=(0.1, 0.09, 0.05)), "objects.b.size", "does not fit"),
    (ObjectSpec("c", "cup", "home", size=(0.05,)), "objects.c.size", "list of 2 numbers"),
    (ObjectSpec("c", "cup", "home", mass=-1.0), "objects.c.mass", "mass >= 0"),
    (ObjectSpec("b", "bottle", "home", particles=2000), "objects.b.particles", "do not fit"),
    (ObjectSpec("c", "coaster", "home", particles=3), "objects.c.particles", "in a container"),
])
def test_bad_input_is_an_input_error_before_the_simulation(no_simulator, spec, field, words):
    with pytest.raises(InputError) as caught:
        World([spec])
    assert caught.value.field == field
    assert words in str(caught.value)


def test_objects_standing_inside_each_other_are_refused(no_simulator):
    # a cup 5 cm from a bottle (radii 27.5 and 32.5 mm): they would overlap; a cup on a
    # coaster stands inside the coaster's footprint on purpose
    with pytest.raises(InputError, match="from b: the two would stand inside each other") \
            as caught:
        World([ObjectSpec("b", "bottle", "spot_a"), ObjectSpec("c", "cup", (0.5, 0.05))])
    assert caught.value.field == "objects.c.position"
    with pytest.raises(AssertionError, match="simulator started"):
        World([ObjectSpec("d", "coaster", "spot_a"), ObjectSpec("c", "cup", "d")])


def test_reach_is_the_planners_not_the_worlds(no_simulator):
    # 0.9 m from the base, beyond the arm's reach but on the table: a world can hold it
    with pytest.raises(AssertionError, match="simulator started"):
        World([ObjectSpec("c", "cup", (0.85, 0.3))])


def test_wide_coaster_is_fine_it_is_not_grasped(no_simulator):
    # the coaster (0.09 m) is wider than the gripper opens, but it is not graspable:
    # placing it must pass the checks (and then reach the simulator)
    with pytest.raises(AssertionError, match="simulator started"):
        World([ObjectSpec("c", "coaster", "home")])


def test_duplicate_names_and_missing_scene(no_simulator, tmp_path):
    with pytest.raises(InputError, match="unique: cup"):
        World([ObjectSpec("cup", "cup", "home"), ObjectSpec("cup", "cup", "spot_a")])
    with pytest.raises(InputError, match="scene file: not found"):
        World([], scene=tmp_path / "none.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("table: {size: [1, 1], center: [0, 0]}\nlocations: {}\n")
    with pytest.raises(InputError) as caught:
        load_layout(bad)
    assert caught.value.field == "table.size" and caught.value.file == str(bad)
    assert (caught.value.line, caught.value.column) == (1, bad.read_text().index("[1, 1]") + 1)


def test_malformed_asset_names_its_file(no_simulator, tmp_path):
    (tmp_path / "blob.yaml").write_text("shape: blob\nsize: [0.1]\nmass: 1\n")
    with pytest.raises(InputError) as caught:
        World([ObjectSpec("x", "blob", "home")], objects_dir=tmp_path)
    assert caught.value.file.endswith("blob.yaml") and caught.value.field == "shape"
    assert (caught.value.line, caught.value.column) == (1, 8)


def test_object_kinds_are_found_relative_to_the_scene_file(tmp_path):
    # An installed oacplan has no sim/ beside its package: the scene file says where the
    # kinds are.  A copy of the scene elsewhere, with a wider cup kind in its own folder.
    shipped = load_layout()
    (tmp_path / "scenes").mkdir()
    (tmp_path / "kinds").mkdir()
    text = open(shipped.file, encoding="utf-8").read().replace("objects: ../objects",
                                                               "objects: ../kinds")
    (tmp_path / "scenes" / "table.yaml").write_text(text)
    cup = (shipped.objects_dir / "cup.yaml").read_text()
    (tmp_path / "kinds" / "cup.yaml").write_text(cup)
    copied = load_layout(tmp_path / "scenes" / "table.yaml")
    assert copied.objects_dir == (tmp_path / "kinds").resolve()
    with World([ObjectSpec("cup", "cup", "spot_a")], scene=copied.file) as world:
        assert world.bodies["cup"].kind == "cup"
    with pytest.raises(InputError, match="ball"):
        World([ObjectSpec("ball", "ball", "spot_a")], scene=copied.file)
