"""Monitoring and replanning, collisions, scripted motion: short physical runs.

The collision and avoidance tests run the control loop without the geometric check
before each chain (``feasibility=False``): it would not let the colliding steps run."""

from __future__ import annotations

import numpy as np
import pytest

from execution_tasks import write_task
from oacplan.errors import InputError
from oacplan.execution import RunOptions, run_task
from oacplan.execution.parameters import AvoidanceParameters, ChainParameters
from oacplan.execution.perturb import Fault
from oacplan.execution.simulation import read_simulation
from oacplan.oac import load_task


@pytest.mark.sim
def test_moved_cup_is_detected_and_the_replan_recovers(move_task):
    # After the cup is released at spot_b, someone moves it to spot_d (0.13 m along x).
    fault = Fault("move", step=2, at=0.9, target="cup", offset=(0.13, 0.02))
    result = run_task(move_task, RunOptions(seed=0, faults=[fault]))
    kinds = [r["record"] for r in result.records]
    assert "perturb" in kinds and "replan" in kinds
    replan = next(r for r in result.records if r["record"] == "replan")
    # the world's state, not the plan's belief, is the new initial state
    assert "(at cup spot_d)" in replan["init"] and "(at cup spot_b)" not in replan["init"]
    plans = [r for r in result.records if r["record"] == "plan"]
    assert plans[1]["steps"][0] == "(grasp_cup cup spot_d)"
    assert result.success and result.goal == {"(at cup spot_b)": True, "(hand_empty)": True}


@pytest.mark.sim
def test_collision_is_logged_and_fails_the_step(tmp_path):
    # A fixed ball behind the cup on the side the hand comes from (+y), no avoidance.
    task = write_task(tmp_path, "blocked",
                      "  cup: {type: cup, at: spot_a}\n"
                      "  ball: {type: ball, position: [0.50, 0.075], size: [0.06], mass: 0.0}\n",
                      "  - (holding cup)\n")
    result = run_task(task, RunOptions(seed=0, max_replans=0, avoid=False, feasibility=False))
    collisions = [r for r in result.records if r["record"] == "collision"]
    assert collisions and collisions[0]["obstacle"] == "ball"
    # the reported contact point lies on the ball's surface (centre 0.03 m up, r 0.03)
    point = np.array(collisions[0]["point"])
    assert abs(np.linalg.norm(point - [0.50, 0.075, 0.03]) - 0.03) < 0.003
    end = next(r for r in result.records if r["record"] == "step_end")
    assert end["outcome"] == "collision" and end["min_clearance"] <= 0.0
    assert not result.success and "hit ball" in result.reason


def test_simulation_section_errors_point_at_the_line(tmp_path):
    task = write_task(tmp_path, "bad_motion", "  cup: {type: cup, at: spot_a}\n",
                      "  - (holding cup)\n",
                      "simulation:\n  motions:\n    - {object: saucer, move: [0.1, 0.0], "
                      "duration: 1.0}\n")
    with pytest.raises(InputError) as error:
        read_simulation(load_task(task))
    assert error.value.line == 10 and "saucer" in error.value.message
    assert str(error.value).startswith(f"{task}:10:")


@pytest.mark.sim
def test_avoidance_keeps_a_carried_cup_clear_of_a_ball_in_its_way(tmp_path):
    # A fixed ball 0.14 m across halfway along the carry from spot_a to spot_g: without
    # Pastor eq. 10 coupled in, the carried cup hits it; with it, the FCL clearance of
    # arm and cup stays positive all along.
    def run(avoid):
        task = write_task(tmp_path, "carry", "  cup: {type: cup, at: spot_a}\n"
                          "  ball: {type: ball, position: [0.60, -0.10], size: [0.14], "
                          "mass: 0.0}\n", "  - (at cup spot_g)\n")
        return run_task(task, RunOptions(seed=0, max_replans=0, avoid=avoid, feasibility=False))
    blind = run(False)
    assert [(r["part"], r["obstacle"]) for r in blind.records
            if r["record"] == "collision"] == [("cup", "ball")]
    avoided = run(True)
    assert not [r for r in avoided.records if r["record"] == "collision"]
    place = [r for r in avoided.records if r["record"] == "step_end"][1]
    assert place["action"] == "place_cup" and place["nearest_obstacle"] == "ball"
    assert all(c > 0.0 for _, c in place["clearance"])


@pytest.mark.sim
def test_a_grasp_turned_aside_by_its_coupling_still_closes_on_its_grasp_point(tmp_path):
    # A ball 0.14 m across 2.8 mm from the arm at the cup's grasp point: the grasp's
    # coupling (within the grasp's influence) turns the hand aside on its way in (12 mm
    # clear where the blind one passes 5 mm), and before the fingers close the hand is
    # brought back onto the grasp point (correction.py): the cup is held, closed on as
    # the blind grasp closes on it
    def grasp(avoid):
        task = write_task(tmp_path, "near", "  cup: {type: cup, at: spot_a}\n"
                          "  ball: {type: ball, position: [0.425, -0.075], size: [0.14], "
                          "mass: 0.0}\n", "  - (holding cup)\n")
        result = run_task(task, RunOptions(seed=0, max_replans=0, avoid=avoid, feasibility=False))
        return result, next(r for r in result.records if r["record"] == "step_end")
    _, blind = grasp(False)
    result, coupled = grasp(True)
    assert blind["min_clearance"] < AvoidanceParameters().grasp_influence
    assert "correction" not in blind
    assert coupled["correction"] > ChainParameters().grasp_tolerance
    assert coupled["goal_error"]["position_mm"] < 1e3 * ChainParameters().grasp_tolerance
    assert result.success
