"""``oacplan describe``: the places, reach and pour reach it prints are the geometry of the
files (computed here from the raw YAML), and ``--plot`` draws the objects where they stand.
"""

from __future__ import annotations

import math
import shutil
import textwrap

import pytest
import yaml

import oacplan.cli
from authoring_helpers import ROOT
from oacplan.oac import load_task

TASK = textwrap.dedent("""\
    name: describe_probe
    scene: scene.yaml
    library: library
    objects:
      bottle:  {type: bottle, at: far, contains: water}
      coaster: {type: coaster, at: spot_b}
      cup1:    {type: cup, at: coaster}
      cup2:    {type: cup, position: [0.60, 0.25]}     # at no location: cup2_stands
      ball:    {type: ball, position: [0.40, -0.30], size: [0.06]}
    goal: [(filled cup1)]
    """)


@pytest.fixture
def task_file(tmp_path):
    shutil.copytree(ROOT / "library" / "primitives", tmp_path / "library" / "primitives")
    shutil.copy(ROOT / "library" / "library.yaml", tmp_path / "library" / "library.yaml")
    shutil.copytree(ROOT / "sim" / "objects", tmp_path / "objects")
    scene = yaml.safe_load((ROOT / "sim" / "scenes" / "table.yaml").read_text())
    scene["objects"] = "objects"
    scene["locations"]["far"] = {"position": [0.90, 0.10], "radius": 0.04}
    (tmp_path / "scene.yaml").write_text(yaml.safe_dump(scene))
    path = tmp_path / "task.yaml"
    path.write_text(TASK)
    return path


def _section(text: str, title: str) -> list[list[str]]:
    """The rows (cells split on white space) of the table under ``title``."""
    block = text.split(f"\n{title}")[1].split("\n\n")[0]
    return [line.split() for line in block.splitlines()[2:]]


def test_places_reach_and_pour_reach_are_the_geometry_of_the_files(task_file, capsys):
    assert oacplan.cli.main(["describe", str(task_file)]) == 0
    out = capsys.readouterr().out
    scene = yaml.safe_load((task_file.parent / "scene.yaml").read_text())
    library = yaml.safe_load((ROOT / "library" / "library.yaml").read_text())
    low, high = library["geometry"]["arm_reach"]
    xy = {name: spec["position"][:2] for name, spec in scene["locations"].items()}
    xy["cup2_stands"] = [0.60, 0.25]
    xy["coaster"] = xy["spot_b"]
    # parking places: where the loader put them, checked against their rule (in reach,
    # 12 cm clear of every object and named place)
    taken = list(xy.values()) + [[0.60, 0.25]]
    parked = {name: loc.position[:2] for name, loc in load_task(task_file).scene.locations.items()
              if name.startswith("park_")}
    assert sorted(parked) == ["park_1", "park_2", "park_3"]
    for x, y in parked.values():
        assert low <= math.hypot(x, y) <= high
        assert all(math.dist((x, y), p) >= 0.12 - 1e-9 for p in taken)
    xy.update(parked)

    rows = {row[0]: row for row in _section(out, "places (")}
    assert set(rows) == set(xy)
    for name, (x, y) in xy.items():
        distance = math.hypot(x, y)
        assert float(rows[name][-3]) == pytest.approx(distance, abs=5e-4)
        assert rows[name][-2] == ("yes" if low <= distance <= high else "no"), name
    assert rows["far"][-2] == "no" and rows["far"][-1] == "bottle"
    assert rows["cup2_stands"][1:3] == ["own", "place"] and rows["cup2_stands"][-1] == "cup2"
    assert rows["coaster"][1] == "object" and rows["coaster"][-1] == "cup1"
    assert rows["spot_b"][-1] == "coaster"

    reach = library["geometry"]["pour_reach"]
    pours = {row[0]: set(row[1:]) for row in _section(out, "in pour reach")}
    assert pours == {a: {b for b in xy if math.dist(xy[a], xy[b]) <= reach} for a in xy}
    # the arm cannot reach the bottle's place: said, before anything runs
    assert "bottle stands 0.91 m from the robot's base, beyond the arm's reach" in out


def test_the_facts_printed_are_the_planners_initial_state(task_file, capsys):
    assert oacplan.cli.main(["describe", str(task_file)]) == 0
    out = capsys.readouterr().out
    facts = out.split("\ninitial facts (")[1].split("\n\ngoal")[0]
    count, _, listed = facts.partition(")\n")
    printed = set()
    for line in listed.splitlines():
        printed |= set(re_facts(line))
    task = load_task(task_file)
    expected = {"(" + " ".join((a.predicate, *a.args)) + ")" for a in task.problem.init}
    assert printed == expected and int(count) == len(expected)
    assert "(at cup2 cup2_stands)" in printed and "(clear cup2_stands)" not in printed


def re_facts(line: str) -> list[str]:
    import re
    return re.findall(r"\([^()]*\)", line)


def test_plot_draws_each_object_at_its_place(task_file, tmp_path, capsys):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from oacplan.oac.top_view import draw

    task = load_task(task_file)
    figure, axes = plt.subplots()
    patches = draw(task, axes)
    plt.close(figure)
    kinds = {name: yaml.safe_load((task_file.parent / "objects" / f"{name}.yaml").read_text())
             for name in ("bottle", "coaster", "cup", "ball")}
    expected = {"bottle": ((0.90, 0.10), kinds["bottle"]["size"][0] / 2),
                "coaster": ((0.50, 0.15), kinds["coaster"]["size"][0] / 2),
                "cup1": ((0.50, 0.15), kinds["cup"]["size"][0] / 2),
                "cup2": ((0.60, 0.25), kinds["cup"]["size"][0] / 2),
                "ball": ((0.40, -0.30), 0.03)}
    for name, (centre, radius) in expected.items():
        assert patches[name].center == pytest.approx(centre), name
        assert patches[name].radius == pytest.approx(radius), name
    assert patches["far"].get_edgecolor()[:3] == pytest.approx(
        matplotlib.colors.to_rgb("tab:red"))
    assert patches["spot_a"].get_edgecolor()[:3] == pytest.approx(
        matplotlib.colors.to_rgb("tab:green"))

    out = tmp_path / "plots"
    assert oacplan.cli.main(["describe", str(task_file), "--plot", str(out)]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == f"wrote {out / 'top_view.png'}"
    assert (out / "top_view.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in out.iterdir()) == ["top_view.png"]


def test_bad_input_exits_2_with_one_line_and_writes_nothing(task_file, tmp_path, capsys):
    task_file.write_text(TASK.replace("type: bottle", "type: bottel"))
    out = tmp_path / "plots"
    assert oacplan.cli.main(["describe", str(task_file), "--plot", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert err.startswith(f"oacplan: error: {task_file}:5:19: objects.bottle.type: type "
                          "'bottel' is not declared")
    assert not out.exists()
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert oacplan.cli.main(["describe", str(task_file), "--plot", str(blocker)]) == 2
    assert "--plot: " in capsys.readouterr().err and blocker.read_text() == "x"
