"""The geometry of a step, predicted before it runs: a grasp whose path runs through a
standing cup is predicted to collide (and does, in the simulator), one that runs into
its own object likewise, one that brings the hand down onto the table likewise, a place
whose object cannot be taken again from where it lands, or lands in the way of the next
grasp, is predicted so, a pour the arm cannot follow is predicted (and times out), and a
task whose direct step is blocked is solved by moving the blocker first."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pybullet
import pytest

from execution_tasks import (
    executed_first_chain,
    first_chain,
    looked_ahead,
    predicted_first_step,
    predicted_steps,
    side_grasps_only,
    write_task,
)
from oacplan.execution import RunOptions, run_task
from oacplan.execution.approaches import Approach
from oacplan.execution.parameters import ExecutionParameters
from oacplan.planning.planner import Step

pytestmark = pytest.mark.sim

# cup2 stands 9 cm behind cup1 on the grasp's approach (the hand comes in along -y):
# the two cups are 3.5 cm apart, less than the open hand is wide
BLOCKED = ("  coaster: {type: coaster, at: spot_b}\n  cup1: {type: cup, at: spot_f}\n"
           "  cup2: {type: cup, position: [0.65, 0.04]}\n")
GOAL = "  - (at cup1 coaster)\n  - hand_empty\n"
PARAMETERS = ExecutionParameters()
# the approaches turned at most 90 degrees: from the robot's side round to the far side
WITHIN_90 = replace(PARAMETERS, feasibility=replace(
    PARAMETERS.feasibility,
    turns=tuple(t for t in PARAMETERS.feasibility.turns if abs(t) <= 90.0)))


def test_a_grasp_through_a_standing_cup_is_predicted_and_collides(tmp_path):
    task = write_task(tmp_path, "blocked", BLOCKED, GOAL)
    steps, first = predicted_first_step(task)
    assert str(steps[0]) == "(grasp_cup cup1 spot_f)"
    assert first.obstacle == "cup2" and first.clearance < 0.0
    # the simulator agrees: run without the check and without avoidance, the hand runs
    # into cup2 (held apart by the contact, a fraction of a millimetre), the fingers
    # close 4 cm off the grasp point and hold nothing
    result = run_task(task, RunOptions(seed=0, feasibility=False, avoid=False,
                                       max_replans=0))
    grasp = next(r for r in result.records if r["record"] == "step_end")
    assert not result.success
    assert grasp["nearest_obstacle"] == "cup2" and grasp["min_clearance"] < 0.002
    assert grasp["outcome"] == "off target" and grasp["goal_error"]["position_mm"] > 20.0
    assert "expected (holding cup1)" in result.reason


def test_a_blocked_step_is_solved_by_moving_the_blocker_first(tmp_path):
    # with the side grasps only (the grasp from above is another way round cup2)
    task = write_task(tmp_path, "blocked", BLOCKED, GOAL, library=side_grasps_only(tmp_path))
    # turned more than 90 degrees the grasp comes in from the side away from cup2 and
    # gets through; within 90 degrees every approach is blocked
    result = run_task(task, RunOptions(seed=0, parameters=WITHIN_90))
    assert result.success, result.reason
    replans = [r for r in result.records if r["record"] == "replan"]
    assert replans[0]["excluded"][0] == {
        "action": "grasp_cup", "arguments": ["cup1", "spot_f"],
        "reason": replans[0]["reason"], "while": "(at cup2 cup2_stands)"}
    # the step predicted to collide never ran while cup2 stood there: the cup1 grasp that
    # ran came after cup2 had been taken away
    starts = [(r["action"], r["arguments"]) for r in result.records
              if r["record"] == "step_start"]
    first_cup1 = starts.index(("grasp_cup", ["cup1", "spot_f"]))
    assert ("grasp_cup", ["cup2", "cup2_stands"]) in starts[:first_cup1]
    assert not any(r["record"] == "collision" for r in result.records)


def test_a_grasp_that_runs_into_its_own_object_is_predicted_and_knocks_it(tmp_path):
    # the bottle's grasp turned 90 degrees: the twin follows it, but its left finger
    # comes down into the bottle before the fingers close; taught, it clears the bottle
    task = write_task(tmp_path, "into", "  bottle: {type: bottle, position: [0.489, -0.209]}\n",
                      "  - (at bottle spot_b)\n  - hand_empty\n")
    turned = {0: Approach(turn=90.0)}
    _, grasp = predicted_first_step(task, turned)
    assert grasp.runs_into and grasp.touch < -0.03 and grasp.blocker is None
    assert grasp.lag < 0.02                 # what the twin's lag alone let through
    _, taught = predicted_first_step(task)
    assert not taught.blocked and taught.touch > 0.0
    # the simulator agrees: run unchecked, the arm is held up by the bottle it pushes
    # (brought back onto its grasp point, the hand closes on it turned 24 degrees off)
    end = executed_first_chain(task, turned)[0]
    assert end["tracking_error"]["max"] > 0.05 and end["goal_error"]["angle_deg"] > 10.0


def test_a_grasp_that_comes_down_onto_the_table_is_predicted_and_presses_on_it(tmp_path):
    # tuning seed 2's layout: the cup grasp at spot_a turned -150 degrees comes in from
    # the far side, round cup2, with the hand and wrist lower than the table top
    objects = ("  coaster1: {type: coaster, position: [0.572, 0.215]}\n"
               "  bottle: {type: bottle, position: [0.32, -0.118]}\n"
               "  cup1: {type: cup, at: spot_a}\n  cup2: {type: cup, position: [0.527, 0.112]}\n"
               "  box1: {type: thing, kind: box, at: spot_f}\n")
    task = write_task(tmp_path, "table", objects, "  - (at cup1 coaster1)\n  - hand_empty\n")
    turned = {0: Approach(turn=-150.0)}
    with first_chain(task, turned) as (run, steps, chain):
        assert str(steps[0]) == "(grasp_cup cup1 spot_a)"
        grasp = run.feasibility.predict(chain).steps[0]
        assert grasp.rests and grasp.table < -0.02 and grasp.blocker is None   # 45 mm
        assert grasp.clearance > grasp.margin        # no object in its way
        # the simulator agrees: run unchecked, the arm presses on the table and does
        # not follow its movement
        world, pressed = run.world, []
        step = world.step

        def stepped(n=1):
            step(n)
            pressed.append(bool(pybullet.getContactPoints(
                bodyA=world.arm.body, bodyB=world.table, physicsClientId=world.client)))
        world.step = stepped
        end = run.executor.run(chain[:1], steps[:1]).records[0].summary()
    assert sum(pressed) > 100 and end["tracking_error"]["max"] > 0.05
    _, taught = predicted_first_step(task)
    assert not taught.rests and taught.table > 0.015   # taught, the wrist clears it: 24 mm


def test_a_place_looks_ahead_to_the_grasp_that_takes_its_object_again(tmp_path):
    # serve_far's layout at seed 1000, cup3 a centimetre nearer: the bottle is to go
    # from home to spot_b, and be grasped again from there with cup3 13 cm beyond it.
    # Turned +40 degrees the place itself clears cup3; the grasp from where it leaves
    # the bottle runs into it, by every approach within 90 degrees (from beyond, the
    # hand comes in from the side away from cup3).
    task = write_task(tmp_path, "retake", "  bottle: {type: bottle, at: home}\n"
                      "  cup1: {type: cup, at: spot_f}\n"
                      "  cup3: {type: cup, position: [0.455, 0.280]}\n",
                      "  - (at bottle spot_b)\n  - hand_empty\n")
    turned = {0: Approach(turn=40.0), 1: Approach(turn=40.0)}
    retake = Step("grasp_bottle", ("bottle", "spot_b"), (), (), (), ())
    prediction, outcomes, poses, then = looked_ahead(task, turned, retake, WITHIN_90)
    place = prediction.steps[1]
    assert place.clearance > place.margin and place.spoils is not None
    assert prediction.infeasible is place and place.blocker == "cup3"
    # the simulator agrees: the place sets the bottle down upright within a few mm of
    # where the sweep left it ...
    assert outcomes == ["ok", "ok", "ok"]
    landed = poses["bottle"].position
    assert np.linalg.norm(prediction.left["bottle"].position[:2] - landed[:2]) < 0.008
    assert abs(prediction.left["bottle"].position[2] - landed[2]) < 0.003
    # ... and the grasp bound from there runs into cup3 as the look-ahead predicted,
    # with the same link (the nearest-taught approach; how deep depends on the landing)
    assert then.blocked and then.obstacle == place.spoils.obstacle == "cup3"
    assert then.part == place.spoils.part and then.clearance < 0.0 > place.spoils.clearance


def test_a_place_that_sets_its_cup_down_in_the_way_of_the_next_grasp_is_blocked(tmp_path):
    # cup1 carried to spot_b, 9 cm beyond cup2 on the side cup2's grasp comes from:
    # the place itself clears cup2, the grasp of cup2 after it would run through cup1
    # by every approach within 90 degrees
    task = write_task(tmp_path, "spoil", "  cup1: {type: cup, at: spot_f}\n"
                      "  cup2: {type: cup, position: [0.50, 0.06]}\n",
                      "  - (at cup1 spot_b)\n  - hand_empty\n")
    grasp = Step("grasp_cup", ("cup2", "cup2_stands"), (), (), (), ())
    prediction, outcomes, poses, then = looked_ahead(task, {}, grasp, WITHIN_90)
    place = prediction.steps[1]
    assert place.clearance > place.margin and place.spoils is not None
    assert place.spoils.obstacle == "cup1" and place.spoils.clearance < 0.0
    assert place.blocker == "cup2"         # ruled out while cup2 stands where it does
    # the simulator agrees: cup1 lands where the sweep left it, and the grasp bound
    # from there runs into it as predicted
    assert outcomes == ["ok", "ok", "ok"]
    landed = poses["cup1"].position
    assert np.linalg.norm(prediction.left["cup1"].position[:2] - landed[:2]) < 0.008
    assert then.obstacle == "cup1" and abs(then.clearance - place.spoils.clearance) < 0.005


def test_a_pour_the_arm_cannot_follow_is_predicted_and_the_bottle_moved_first(tmp_path):
    # the bottle at the robot's right front, the cup at home: the taught pour from there
    # asks for poses the arm does not reach, and the twin trails it by 10 cm
    task = write_task(tmp_path, "far",
                      "  bottle: {type: bottle, position: [0.343, -0.243], contains: water}\n"
                      "  cup: {type: cup, at: home}\n", "  - (filled cup)\n  - hand_empty\n")
    steps, geometry = predicted_steps(task)
    assert str(steps[1]) == "(pour bottle cup bottle_stands home)"
    grasp, pour = geometry[:2]
    limit = PARAMETERS.feasibility.follow_lag
    assert not grasp.blocked and grasp.lag < limit
    assert pour.trails and pour.lag > 1.5 * limit and pour.blocker is None
    assert pour.clearance > pour.margin             # nothing stands in its way
    # the simulator agrees: run unchecked, the arm does not follow the pour
    ends = executed_first_chain(task, {})
    assert [e["outcome"] for e in ends] == ["ok", "timeout"]
    # checked, the pour is ruled out wherever the cup stands, and the run sets the
    # bottle down elsewhere first and pours from there
    result = run_task(task, RunOptions(seed=0))
    assert result.success, result.reason
    replan = next(r for r in result.records if r["record"] == "replan")
    assert replan["excluded"][0]["action"] == "pour" and replan["excluded"][0]["while"] is None
    pours = [r["arguments"] for r in result.records
             if r["record"] == "step_start" and r["action"] == "pour"]
    assert len(pours) == 1 and pours[0][2] != "bottle_stands"
