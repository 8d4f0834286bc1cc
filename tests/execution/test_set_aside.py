"""A place blocked at its goal sets its object down aside: within its place, away from
what blocks it, when no turned or uncoupled movement gets through; the object stands at
its place in the simulator and the obstacle where it stood."""

from __future__ import annotations

import numpy as np
import pytest

from execution_tasks import first_chain, write_task
from oacplan.execution import RunOptions, run_task
from oacplan.execution.approaches import Approach
from oacplan.execution.parameters import ExecutionParameters

pytestmark = pytest.mark.sim

HOME = np.array([0.55, -0.30])          # the scene's place "home", radius 4 cm
CUP = np.array([0.55, -0.16])           # 14 cm behind it, on the side the hand comes down
# the taught place's hand passes the cup 4.2 mm off near its goal (the margin is 5 mm),
# every turned or uncoupled place of the bottle there is blocked too, and set down 20 mm
# aside it passes 8 mm off
OBJECTS = ("  bottle: {type: bottle, at: spot_f, contains: water}\n"
           f"  cup3: {{type: cup, position: [{CUP[0]}, {CUP[1]}]}}\n")
GOAL = "  - (at bottle home)\n  - hand_empty\n"
PARAMETERS = ExecutionParameters()


def test_a_place_blocked_at_its_goal_sets_its_object_down_aside(tmp_path):
    task = write_task(tmp_path, "set_aside", OBJECTS, GOAL)
    result = run_task(task, RunOptions(seed=0))
    # the goal as the world sees it: the bottle standing within home's radius
    assert result.success and result.replans == 0, result.reason
    starts = [r for r in result.records if r["record"] == "step_start"]
    assert [r["action"] for r in starts] == ["grasp_bottle", "place_bottle", "release"]
    shift = np.array(starts[1]["approach"]["shift"])
    assert set(starts[1]["approach"]) == {"shift"}
    # half the place's radius, heading away from the cup (the first one tried)
    assert np.linalg.norm(shift) == pytest.approx(
        PARAMETERS.feasibility.place_shift * 0.04, abs=1e-4)
    away = (HOME - CUP) / np.linalg.norm(HOME - CUP)
    assert shift @ away > 0.99 * np.linalg.norm(shift)
    assert all(r["outcome"] == "ok" for r in result.records if r["record"] == "step_end")
    assert not any(r["record"] == "collision" for r in result.records)


def test_the_object_set_down_aside_stands_there_and_the_obstacle_where_it_stood(tmp_path):
    task = write_task(tmp_path, "set_aside", OBJECTS, GOAL)
    shift = (0.0, -0.02)
    with first_chain(task, {1: Approach(shift=shift)}) as (run, steps, chain):
        assert [str(s) for s in steps][1] == "(place_bottle bottle spot_f home)"
        predicted = run.feasibility.predict(chain).steps[1]
        outcomes = run.executor.run(chain, steps).records
        bottle = run.perception.pose("bottle").position[:2]
        cup = run.perception.pose("cup3").position[:2]
    assert [r.summary()["outcome"] for r in outcomes] == ["ok", "ok", "ok"]
    assert not predicted.blocked       # set down aside, the hand passes the cup clear
    off = bottle - HOME
    # within its place (4 cm), and moved the way it was set down: at least half the shift
    assert np.linalg.norm(off) < 0.04
    assert off @ np.array(shift) > 0.5 * np.dot(shift, shift)
    assert np.linalg.norm(cup - CUP) < 0.002
