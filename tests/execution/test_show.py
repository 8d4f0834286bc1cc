"""``oacplan show`` on the check's predictions: each blocked step says why, with the
approach it was bound with (a place, where the grasp that takes its object again
would be blocked); a log with a malformed approach is refused by line."""

from __future__ import annotations

import json

import pytest

from oacplan.errors import InputError
from oacplan.execution.approaches import TAUGHT, Approach
from oacplan.execution.logfile import read_log
from oacplan.execution.show import table

FEASIBILITY = {
    "record": "feasibility", "time": 0.25, "wall": 0.1, "margin": 0.005,
    "approaches": {"0": {"turn": 40.0}, "1": {"coupled": False}},
    "steps": [
        {"step": 0, "obstacle": "cup2", "part": "link6", "clearance": 0.02, "margin": 0.012,
         "lag": 0.01, "lag_angle": 3.0, "touch": -0.011, "touched_by": "leftfinger",
         "touch_margin": 0.005},
        {"step": 1, "obstacle": "box1", "part": "hand", "clearance": 0.015, "margin": 0.005,
         "lag": 0.01, "lag_angle": 0.1, "arrival": 0.028, "tolerance": 0.02},
        {"step": 2, "obstacle": "bottle", "part": "cup1", "clearance": -0.03,
         "margin": 0.005, "lag": 0.01, "lag_angle": 0.1},
        {"step": 3, "obstacle": "bottle", "part": "hand", "clearance": 0.04, "margin": 0.005,
         "lag": 0.01, "lag_angle": 0.1, "touch": -0.004, "touched_by": "hand",
         "touch_margin": 0.005},
        {"step": 4, "obstacle": "cup3", "part": "bottle", "clearance": 0.03, "margin": 0.005,
         "lag": 0.01, "lag_angle": 0.1,
         "spoils": {"step": 6, "obstacle": "cup3", "part": "hand", "clearance": 0.015,
                    "margin": 0.012, "lag": 0.01, "lag_angle": 0.1, "arrival": 0.05,
                    "tolerance": 0.015}, "spoiled_for": "cup3"},
        {"step": 5, "obstacle": None, "part": None, "clearance": None, "margin": 0.005,
         "lag": 0.0, "lag_angle": 0.0,
         "spoils": {"step": 8, "obstacle": "cup1", "part": "hand", "clearance": 0.04,
                    "margin": 0.012, "lag": 0.031, "lag_angle": 12.0}, "spoiled_for": "cup1"},
        {"step": 6, "obstacle": "cup", "part": "bottle", "clearance": 0.063, "margin": 0.005,
         "lag": 0.098, "lag_angle": 13.3, "lag_limit": 0.06},
        {"step": 7, "obstacle": "cup", "part": "hand", "clearance": 0.06, "margin": 0.005,
         "lag": 0.047, "lag_angle": 7.3, "lag_limit": 0.06},
        {"step": 8, "obstacle": "cup", "part": "hand", "clearance": 0.06, "margin": 0.005,
         "lag": 0.01, "lag_angle": 0.1, "table": -0.011, "table_part": "link6",
         "table_margin": 0.005},
        {"step": 9, "obstacle": "cup", "part": "hand", "clearance": 0.06, "margin": 0.005,
         "lag": 0.01, "lag_angle": 0.1, "table": 0.007, "table_part": "link7",
         "table_margin": 0.005},
    ]}


def test_the_blocked_steps_say_why_with_their_approach():
    lines = table([FEASIBILITY]).splitlines()
    notes = [line.split("  ", 2)[-1].strip() for line in lines if "predicted:" in line]
    assert notes == [
        "predicted: step 1 turned +40 deg would run its leftfinger 11 mm into the object it "
        "grasps before the fingers close",
        "predicted: step 2 uncoupled would pass 15 mm from box1 (its hand), steered 28 mm "
        "off its goal",
        "predicted: step 3 would pass -30 mm from bottle (its cup1)",   # step 4: within margin
        "predicted: step 5 would set its object down where step 7 would pass 15 mm from "
        "cup3 (its hand), steered 50 mm off its goal",
        "predicted: step 6 would set its object down where step 9 would have the arm trail "
        "it by 31 mm and 12 degrees",
        "predicted: step 7 would have the arm trail it by 98 mm and 13 degrees",   # step 8: within
        "predicted: step 9 would run its link6 11 mm into the table"]   # step 10: over it


def test_an_approach_is_logged_as_what_differs_from_the_taught_movement():
    assert TAUGHT.to_json() == {} and TAUGHT.describe() == ""
    both = Approach(turn=-20.0, coupled=False)
    assert both.to_json() == {"turn": -20.0, "coupled": False}
    assert both.describe() == "turned -20 deg, uncoupled"
    aside = Approach(shift=(0.0, -0.02))
    assert aside.to_json() == {"shift": [0.0, -0.02]}
    assert aside.describe() == "set down 20 mm aside"


@pytest.mark.parametrize("approach", [{"turn": "40"}, {"lift": 0.1}, {"coupled": True},
                                      {"shift": [0.02]}, {"shift": "0.02, 0"}])
def test_a_log_with_a_malformed_approach_is_refused_by_line(tmp_path, approach):
    log = tmp_path / "run.jsonl"
    records = [{"record": "start", "time": 0.0, "wall": 0.0, "task": "t.yaml", "seed": 0},
               {**FEASIBILITY, "approaches": {"0": approach}}]
    log.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")
    with pytest.raises(InputError) as error:
        read_log(log)
    assert ":2:" in str(error.value) and "approaches" in str(error.value)


@pytest.mark.parametrize("field, value", [("lag", "far"), ("touch", None),
                                          ("touched_by", 3), ("correction", True)])
def test_a_log_with_a_malformed_prediction_is_refused_by_line(tmp_path, field, value):
    log = tmp_path / "run.jsonl"
    steps = [{**FEASIBILITY["steps"][0], field: value}, *FEASIBILITY["steps"][1:]]
    records = [{"record": "start", "time": 0.0, "wall": 0.0, "task": "t.yaml", "seed": 0},
               {**FEASIBILITY, "steps": steps}]
    log.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")
    with pytest.raises(InputError) as error:
        read_log(log)
    assert ":2:" in str(error.value) and "steps" in str(error.value)


def test_a_grasp_brought_back_onto_its_grasp_point_says_by_how_much():
    end = {"record": "step_end", "time": 4.2, "step": 0, "action": "grasp_cup",
           "arguments": ["cup1", "spot_a"], "outcome": "ok",
           "tracking_error": {"rms": 0.001, "max": 0.002}, "min_clearance": 0.016,
           "nearest_obstacle": "ball", "tau": 3.5, "duration": 4.8, "path": [],
           "clearance": [], "goal_error": {"position_mm": 0.1, "angle_deg": 0.3}}
    assert "ok (brought back 7 mm)" in table([{**end, "correction": 0.0068}])
    assert "brought back" not in table([end])
