"""Objects written at a position: a place of their own where no named place covers them,
and an unsolvable goal that says which object is out of reach."""

from __future__ import annotations

import math

from oacplan.cli import main
from oacplan.oac import load_task

TASK = """\
scene: scene.yaml
library: library
objects:
  bottle: {{type: bottle, at: home, contains: water}}
  cup1: {{type: cup, position: {position}}}
goal:
  - {goal}
"""


def facts(task, predicate):
    return {a.args for a in task.problem.init if a.predicate == predicate}


def test_a_cup_at_no_named_place_gets_its_own(workspace):
    # (0.62, -0.13): 0.09 m from spot_f, 0.13 from home -- beyond every location's 4 cm
    task = load_task(workspace.write("task.yaml", TASK.format(position="[0.62, -0.13]",
                                                              goal="(filled cup1)")))
    place = task.scene.locations["cup1_stands"]
    assert place.position[:2] == (0.62, -0.13)
    assert place.radius == min(loc.radius for loc in task.scene.locations.values())
    assert ("cup1", "cup1_stands") in facts(task, "at")
    # the scene's rules apply to it like to any location: in reach, in pour reach of home
    assert ("cup1_stands",) in facts(task, "reachable")
    assert math.dist((0.55, -0.30), (0.62, -0.13)) <= task.library.geometry.pour_reach
    assert ("home", "cup1_stands") in facts(task, "pour_reach")


def test_a_cup_within_a_named_place_stands_at_it(workspace):
    task = load_task(workspace.write("task.yaml", TASK.format(position="[0.51, 0.01]",
                                                              goal="(filled cup1)")))
    assert ("cup1", "spot_a") in facts(task, "at") and "cup1_stands" not in task.scene.locations


def test_an_unsolvable_goal_names_the_object_out_of_reach(workspace, capsys):
    path = workspace.write("task.yaml", TASK.format(position="[0.85, 0.3]",
                                                    goal="(at cup1 spot_a)"))
    assert main(["plan", str(path)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("oacplan: no plan: unsolvable")
    # 0.90 m: hypot(0.85, 0.3)
    assert err[0].endswith("cup1 stands 0.90 m from the robot's base, beyond the arm's "
                           "reach (0.30-0.75 m)")


def test_parking_places_are_free_reachable_and_on_the_table(workspace):
    task = load_task(workspace.write("task.yaml", TASK.format(position="[0.62, -0.13]",
                                                              goal="(filled cup1)")))
    parking = {n: loc for n, loc in task.scene.locations.items() if n.startswith("park_")}
    named = [loc for n, loc in task.scene.locations.items() if n not in parking]
    low, high = task.library.geometry.arm_reach
    assert sorted(parking) == ["park_1", "park_2", "park_3"]
    assert task.name == "task"          # the file's name, whatever the places are called
    for place in parking.values():
        xy = place.position[:2]
        assert task.scene.table.holds(*xy) and low <= math.hypot(*xy) <= high
        for other in [*named, *(p for p in parking.values() if p is not place)]:
            assert math.dist(xy, other.position[:2]) >= 0.12
        for obj in task.objects.values():
            assert math.dist(xy, obj.position) >= 0.12
        assert (place.name,) in facts(task, "clear") and (place.name,) in facts(task, "reachable")
    again = load_task(workspace.write("again.yaml", TASK.format(position="[0.62, -0.13]",
                                                                goal="(filled cup1)")))
    assert {n: loc.position for n, loc in again.scene.locations.items() if n in parking} == \
        {n: loc.position for n, loc in parking.items()}
    none = load_task(workspace.write("none.yaml", "parking: 0\n" + TASK.format(
        position="[0.62, -0.13]", goal="(filled cup1)")))
    assert not any(n.startswith("park_") for n in none.scene.locations)
