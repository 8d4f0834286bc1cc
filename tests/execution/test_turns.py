"""Other approaches: a grasp whose taught approach is blocked is bound turned about the
vertical through its goal, and the turned movement still closes on the grasp point (one
turned down onto the table is ruled out, and the cup taken from above); what
the coupling does to a grasp or a place is predicted, and a grasp it steers off its
grasp point is brought back onto it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from execution_tasks import (
    ROOT,
    executed_first_chain,
    predicted_first_step,
    predicted_steps,
    write_task,
)
from oacplan.execution import RunOptions, run_task
from oacplan.execution.approaches import TAUGHT, Approach
from oacplan.execution.chains import bind_plan
from oacplan.execution.parameters import ExecutionParameters
from oacplan.execution.runlog import RunLog
from oacplan.execution.runner import _Run, prepare
from oacplan.planning.planner import plan
from oacplan.world import World
from oacplan.world.frames import to_matrix
from oacplan.world.gripper import reach_end

pytestmark = pytest.mark.sim

# cup2 stands 18 cm beside cup1 on the side the taught grasp comes in from (+y): the
# taught approach runs the hand through it; turned 40 degrees it passes 3 cm clear
BESIDE = ("  coaster: {type: coaster, at: spot_e}\n  cup1: {type: cup, at: spot_a}\n"
          "  cup2: {type: cup, position: [0.56, 0.18]}\n")
GOAL = "  - (at cup1 coaster)\n  - hand_empty\n"
PARAMETERS = ExecutionParameters()


def _heading(quaternion) -> float:
    """The horizontal direction (degrees) of the hand's approach axis (its z)."""
    z = to_matrix(quaternion)[:, 2]
    return float(np.degrees(np.arctan2(z[1], z[0])))


def test_a_turned_grasp_comes_in_turned_and_closes_on_the_grasp_point():
    prepared = prepare(ROOT / "domains/pick_and_place.yaml", RunOptions(seed=0))
    with World(prepared.objects, scene=prepared.task.scene) as world:
        run = _Run(prepared, world, RunLog(None))
        steps = plan(prepared.task.domain, prepared.task.problem).steps
        grasps = {turn: bind_plan(run.binder, world, steps, run.monitor.expected, 0,
                                  {0: Approach(turn=turn)})[0] for turn in (0.0, 30.0, -30.0)}
        run.close()
    taught = grasps[0.0]
    assert taught.approach == TAUGHT and str(steps[0]).startswith("(grasp_cup")
    for turn, bound in grasps.items():
        # Pastor IV-B: the approach is the propagated movement's.  Its forcing terms
        # turn by the whole angle, its start does not (the hand is where it is): eq. 6's
        # start term, not faded at the end of the reach, keeps a quarter of the way in
        turned = (_heading(bound.goal.quaternion) - _heading(taught.goal.quaternion)
                  + 180.0) % 360.0 - 180.0
        assert 0.6 * abs(turn) <= turned * np.sign(turn) <= abs(turn) + 0.5
        # the fingers start to close at the grasp point (eq. 6's linearity, arrival.py)
        rollout = bound.dmp.rollout(dt=0.002, start_position=bound.start.position,
                                    start_quaternion=bound.start.quaternion,
                                    start_gripper=[bound.start.gripper],
                                    goal_position=bound.goal.position, tau=bound.tau)
        demo = bound.demo
        closing = (demo.t[reach_end(demo.gripper) - 1] - demo.t[0]) / (demo.t[-1] - demo.t[0])
        k = int(round(closing * bound.tau / 0.002))
        point = bound.goal.position - bound.offset
        assert np.linalg.norm(rollout.position[k] - point) < 0.001
        # and then lifts the cup as taught (15 cm)
        assert rollout.position[-1][2] - point[2] == pytest.approx(
            taught.offset[2], abs=0.005)


def test_a_blocked_grasp_runs_turned_and_the_simulator_agrees(tmp_path):
    task = write_task(tmp_path, "beside", BESIDE, GOAL)
    result = run_task(task, RunOptions(seed=0))
    assert result.success and result.replans == 0, result.reason
    start = next(r for r in result.records if r["record"] == "step_start")
    end = next(r for r in result.records if r["record"] == "step_end")
    assert start["action"] == "grasp_cup" and start["approach"]["turn"] != 0.0
    assert end["outcome"] == "ok" and end["goal_error"]["position_mm"] < 2.0
    assert end["min_clearance"] > 0.012          # the grasp's margin, in the simulator
    # the taught approach, run without the check and the coupling: the hand runs into cup2
    blind = run_task(task, RunOptions(seed=0, feasibility=False, avoid=False, max_replans=0))
    assert any(r["record"] == "collision" and r["obstacle"] == "cup2" and r["step"] == 0
               for r in blind.records)


# a ball 15 cm beside cup1 on the taught approach's side: within 90 degrees of it every
# approach passes through the ball or asks the wrist more than it can give; beyond, the
# hand comes in from the far side with the wrist below the table top
BALL_BESIDE = ("  coaster: {type: coaster, at: spot_f}\n  cup1: {type: cup, at: spot_a}\n"
               "  ball: {type: ball, at: spot_b}\n")


def test_a_grasp_blocked_from_its_side_and_down_to_the_table_beyond_is_taken_from_above(
        tmp_path):
    task = write_task(tmp_path, "ball_beside", BALL_BESIDE, GOAL)
    for turn in (120.0, 150.0):
        _, turned = predicted_steps(task, {0: Approach(turn=turn), 1: Approach(turn=turn)})
        assert turned[0].rests and turned[0].blocker is None
    result = run_task(task, RunOptions(seed=0))
    assert result.success and result.replans == 1, result.reason
    starts = [r for r in result.records if r["record"] == "step_start"]
    ends = [r for r in result.records if r["record"] == "step_end"]
    assert starts[0]["action"] == "grasp_from_above_cup"
    assert ends[0]["outcome"] == "ok" and ends[0]["goal_error"]["position_mm"] < 5.0
    assert min(e["min_clearance"] for e in ends) > PARAMETERS.feasibility.margin


def test_a_grasp_the_coupling_steers_off_its_grasp_point_is_brought_back_onto_it(tmp_path):
    # cup2 15 cm behind and 13 cm beside cup1, by the way the taught grasp comes in: the
    # hand passes it 16-19 mm off (over the margin) but within the grasp's coupling,
    # which steers the movement 6-9 mm off the grasp point; held as the fingers start to
    # close, the hand is brought back onto it (correction.py), predicted and simulated
    task = write_task(tmp_path, "steered", "  coaster: {type: coaster, at: spot_e}\n"
                      "  cup1: {type: cup, at: spot_a}\n"
                      "  cup2: {type: cup, position: [0.35, 0.13]}\n", GOAL)
    never = replace(PARAMETERS, chain=replace(PARAMETERS.chain, grasp_tolerance=1.0))
    _, steered = predicted_first_step(task, parameters=never)
    assert steered.arrival > PARAMETERS.chain.grasp_tolerance      # would close off it
    _, grasp = predicted_first_step(task)
    assert grasp.clearance > grasp.margin and grasp.arrival < grasp.tolerance
    assert not grasp.blocked
    end = executed_first_chain(task, {})[0]
    assert end["correction"] > PARAMETERS.chain.grasp_tolerance
    # the measured hand as the fingers start to close, against the grasp point
    assert end["outcome"] == "ok" and end["goal_error"]["position_mm"] < 1.0
    # the same movement never brought back (any miss tolerated) closes beyond the
    # tolerance (6.5 mm off)
    missed = executed_first_chain(task, {}, never)[0]
    assert "correction" not in missed
    assert missed["goal_error"]["position_mm"] > 1e3 * PARAMETERS.chain.grasp_tolerance


def test_a_grasp_steered_into_its_object_follows_it_back_and_the_simulator_agrees(tmp_path):
    # cup3 12 mm from the hand of the bottle grasp at spot_b steers it 11 mm off, and a
    # finger 3 mm into the bottle (within the corrected grasp's 5 mm): brought back, the
    # hand goes to where the finger has pushed the bottle (a way back to the point as it
    # was bound closed 9 mm off it), and the chain sets the bottle down at spot_e
    task = write_task(tmp_path, "steered_into",
                      "  bottle: {type: bottle, at: spot_b, contains: water}\n"
                      "  cup3: {type: cup, position: [0.39, 0.07]}\n",
                      "  - (at bottle spot_e)\n  - hand_empty\n")
    _, grasp = predicted_first_step(task)
    assert grasp.clearance > grasp.margin and grasp.correction > grasp.tolerance
    assert -PARAMETERS.feasibility.corrected_touch_margin < grasp.touch < 0.0
    assert not grasp.blocked
    ends = executed_first_chain(task, {})
    assert ends[0]["correction"] > PARAMETERS.chain.grasp_tolerance
    # the measured hand as the fingers start to close, against the bottle's grasp point
    # where the bottle is then
    assert ends[0]["goal_error"]["position_mm"] < 1.0
    assert [end["outcome"] for end in ends] == ["ok"] * len(ends)


def test_where_the_coupling_steers_a_place_is_predicted_and_the_object_lands_there(tmp_path):
    # the bottle stands 11 cm from home on the side the hand holds the cup from: taught,
    # the hand would set the cup down through it; grasp and place turned -40 degrees
    # together pass it, and the coupling steers the place off home: the check predicts
    # by how much, and the simulator sets the cup down that far off
    task = write_task(tmp_path, "steered_place",
                      "  bottle: {type: bottle, position: [0.489, -0.209]}\n"
                      "  cup1: {type: cup, position: [0.387, 0.057]}\n",
                      "  - (at cup1 home)\n  - hand_empty\n")
    turned = {0: Approach(turn=-40.0), 1: Approach(turn=-40.0)}
    steps, (_, place, _) = predicted_steps(task, turned)
    assert str(steps[1]).startswith("(place_cup") and place.clearance > place.margin
    assert place.arrival > 0.02
    end = executed_first_chain(task, turned)[1]
    assert end["goal_error"]["position_mm"] == pytest.approx(1e3 * place.arrival, abs=8.0)
