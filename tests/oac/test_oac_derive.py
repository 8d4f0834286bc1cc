"""Initial facts derived from a geometry built here, against facts worked out by hand."""

from __future__ import annotations

import textwrap

from oacplan.oac import load_task

# Distances (m), worked out by hand: base -> near 0.20 (< 0.30: too close), a 0.50,
# b 0.583, c 0.640, far 0.90 (> 0.75: out of reach).  near-a 0.30, a-b 0.30, b-c 0.10
# are within pour reach (0.32); near-b 0.424, a-c 0.40, a-far 0.40, b-far 0.50 are not.
TABLE = """\
objects: objects
table: {size: [1.2, 1.4, 0.05], center: [0.35, 0.0]}
"""
SCENE = TABLE + """\
locations:
  near: {position: [0.20, 0.00, 0.0], radius: 0.05}
  a:    {position: [0.50, 0.00, 0.0], radius: 0.05}
  b:    {position: [0.50, 0.30, 0.0], radius: 0.05}
  c:    {position: [0.50, 0.40, 0.0], radius: 0.05}
  far:  {position: [0.90, 0.00, 0.0], radius: 0.05}
"""

TASK = """\
scene: scene_geometry.yaml
library: library
parking: 0
objects:
  bottle:  {type: bottle, position: [0.51, 0.01], contains: water}   # 0.014 from a
  cup1:    {type: cup, position: [0.50, 0.39]}      # 0.01 from c, 0.09 from b: at c
  cup2:    {type: cup, position: [0.50, 0.33]}      # 0.03 from b, 0.07 from c: at b
  coaster: {type: coaster, at: far}
  cup3:    {type: cup, at: coaster}
  ball:    {type: ball, position: [0.70, 0.20]}     # 0.28 from a: at no place
  cup4:    {type: cup, position: [0.70, 0.10]}      # 0.22 from a: at a place of its own
goal: [(filled cup1)]
"""

PLACES = ["a", "b", "c", "coaster", "far", "near", "cup4_stands"]
POSITIONS = {"near": (0.2, 0.0), "a": (0.5, 0.0), "b": (0.5, 0.3), "c": (0.5, 0.4),
             "far": (0.9, 0.0), "coaster": (0.9, 0.0)}


def facts(task, predicate):
    return {a.args for a in task.problem.init if a.predicate == predicate}


def test_geometry_rules(workspace):
    workspace.write("scene_geometry.yaml", SCENE)
    task = load_task(workspace.write("task.yaml", TASK))
    assert facts(task, "at") == {("bottle", "a"), ("cup1", "c"), ("cup2", "b"),
                                 ("coaster", "far"), ("cup3", "coaster"),
                                 ("cup4", "cup4_stands")}
    assert facts(task, "clear") == {("near",)}
    # cup4's own place (0.70, 0.10): 0.707 m from the base (in reach); 0.224 from a and
    # far and the coaster, 0.283 from b, 0.361 from c, 0.510 from near (in pour reach of
    # the first four only); a ball is taken by no primitive: it gets no place
    assert facts(task, "reachable") == {("a",), ("b",), ("c",), ("cup4_stands",)}
    within = {("near", "a"), ("a", "b"), ("b", "c"), ("far", "coaster"),
              *(("cup4_stands", p) for p in ("a", "b", "far", "coaster"))}
    expected = {(p, p) for p in PLACES} | within | {(q, p) for p, q in within}
    assert facts(task, "pour_reach") == expected
    assert facts(task, "filled") == {("bottle",)}
    assert facts(task, "hand_empty") == {()}
    assert facts(task, "support") == {(p,) for p in PLACES}
    assert facts(task, "pourer") == {("bottle",)}
    assert facts(task, "receptacle") == {("cup1",), ("cup2",), ("cup3",), ("cup4",)}
    assert task.objects["cup3"].position == POSITIONS["coaster"]
    assert task.objects["ball"].at is None and task.objects["cup4"].at == "cup4_stands"
    # every fact is derived by one of the rules: nothing else
    assert {a.predicate for a in task.problem.init} == {
        "at", "clear", "reachable", "pour_reach", "filled", "hand_empty", "support",
        "pourer", "receptacle"}


def test_overlapping_radii_pick_the_nearest_location(workspace):
    workspace.write("scene_geometry.yaml", TABLE + textwrap.dedent("""\
        locations:
          left:  {position: [0.50, 0.00], radius: 0.10}
          right: {position: [0.50, 0.12], radius: 0.10}
        """))
    task = load_task(workspace.write("task.yaml", textwrap.dedent("""\
        scene: scene_geometry.yaml
        library: library
        parking: 0
        objects:
          cup1: {type: cup, position: [0.50, 0.07]}     # 0.07 from left, 0.05 from right
        goal: [(filled cup1)]
        """)))
    assert facts(task, "at") == {("cup1", "right")}
    assert facts(task, "clear") == {("left",)}


def test_without_derivation_the_initial_facts_are_the_written_ones(workspace):
    workspace.write("scene_geometry.yaml", SCENE)
    text = TASK.replace("goal:", "derive: false\ninit:\n  - (at cup1 c)\n  - hand_empty\ngoal:")
    task = load_task(workspace.write("task.yaml", text))
    roles = {a for a in task.problem.init if a.predicate in ("support", "pourer", "receptacle")}
    assert {str(a) for a in task.problem.init - roles} == {"(at cup1 c)", "(hand_empty)"}
    assert len(roles) == len(PLACES) + 1 + 4
