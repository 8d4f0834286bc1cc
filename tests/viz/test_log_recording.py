"""``oacplan show LOG --rerun run.rrd``: a recording from a run log alone, read back with
the Rerun SDK, holds the log's records, spans, series and obstacles (no simulator)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from oacplan.cli import main
from recordings import by_time, logged_records, read_recording, stores, time_range

pytest.importorskip("rerun")

GOAL = {"position": [0.5, 0.0, 0.08], "quaternion": [0.0, 1.0, 0.0, 0.0], "gripper": 0.0}
START = {"position": [0.31, 0.0, 0.49], "quaternion": [0.0, 1.0, 0.0, 0.0], "gripper": 0.08}
BALL = {"position": [0.4, 0.05, 0.0], "radius": 0.025, "height": 0.05}


def _step(step: int, t0: float, t1: float, outcome: str, action: str) -> list[dict]:
    """A step_start and step_end pair with a straight sampled path and clearance."""
    times = np.round(np.linspace(t0, t1, 9), 4)
    path = [[float(t), round(0.31 + 0.02 * k, 4), 0.0, round(0.49 - 0.04 * k, 4)]
            for k, t in enumerate(times)]
    clearance = [[float(t), round(0.2 - 0.02 * k, 5)] for k, t in enumerate(times)]
    arguments = ["cup", "spot_a"]
    return [
        {"record": "step_start", "time": t0, "wall": 0.1, "step": step, "primitive": "grasp",
         "action": action, "arguments": arguments, "start": START, "goal": GOAL, "tau": 2.0,
         "obstacles": ["ball"], "obstacle_poses": {"ball": BALL}},
        {"record": "step_end", "time": t1, "wall": 0.2, "primitive": "grasp", "action": action,
         "arguments": arguments, "tau": 2.0, "step": step, "outcome": outcome,
         "tracking_error": {"rms": 0.0004, "max": 0.001}, "min_clearance": clearance[-1][1],
         "nearest_obstacle": "ball", "duration": t1 - t0, "path": path,
         "clearance": clearance, "goal_error": {"position_mm": 1.5, "angle_deg": 0.4}}]


def _records() -> list[dict]:
    """A run that collides, replans and then succeeds."""
    return [
        {"record": "start", "time": 0.25, "wall": 0.0, "task": "t.yaml", "seed": 0,
         "planner": "gbfs-ff", "perturb": None, "randomize": False},
        {"record": "plan", "time": 0.25, "wall": 0.5, "steps": ["(grasp_cup cup spot_a)"],
         "cost": 1, "planner": "gbfs-ff", "optimal": False, "expanded": 2, "generated": 3,
         "time_s": 0.01},
        *_step(0, 0.25, 1.5, "collision", "grasp_cup")[:1],
        {"record": "collision", "time": 1.5, "wall": 0.3, "step": 0, "obstacle": "ball",
         "part": "hand", "penetration": 0.001, "point": [0.41, 0.05, 0.04]},
        *_step(0, 0.25, 1.5, "collision", "grasp_cup")[1:],
        {"record": "replan", "time": 3.5, "wall": 0.6, "count": 1,
         "reason": "step 1 (grasp_cup cup spot_a): the hand hit ball", "init": [],
         "excluded": []},
        {"record": "plan", "time": 3.5, "wall": 0.7, "steps": ["(grasp_cup cup spot_a)"],
         "cost": 1, "planner": "gbfs-ff", "optimal": False, "expanded": 2, "generated": 3,
         "time_s": 0.01},
        *_step(0, 3.5, 6.0, "ok", "grasp_cup"),
        {"record": "check", "time": 6.2, "wall": 0.8, "step": 0, "ok": True,
         "facts": [{"fact": "(holding cup)", "expected": True, "observed": True}]},
        {"record": "done", "time": 6.5, "wall": 0.9, "success": True, "reason": "",
         "goal": {"(holding cup)": True}, "replans": 1, "interrupted": False},
    ]


@pytest.fixture
def log(tmp_path):
    path = tmp_path / "run.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in _records()), encoding="utf-8")
    return path


def _show(log, out, capsys) -> dict:
    assert main(["show", str(log), "--rerun", str(out)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    return read_recording(out)


def test_the_recording_holds_every_record_and_the_logs_time_range(log, tmp_path, capsys):
    entities = _show(log, tmp_path / "run.rrd", capsys)
    records = _records()
    assert [r for _, r in logged_records(entities)] == by_time(records)
    assert time_range(entities) == pytest.approx((0.25, 6.5), abs=1e-9)


def test_steps_are_spans_and_the_replan_is_marked(log, tmp_path, capsys):
    entities = _show(log, tmp_path / "run.rrd", capsys)
    first, second = entities["steps/0"], entities["steps/1"]
    assert first.times == pytest.approx([0.25, 1.5]) and second.times == pytest.approx([3.5, 6.0])
    assert first.column("outcome") == [["running"], ["collision"]]
    assert second.column("outcome") == [["running"], ["ok"]]
    assert entities["plots/replans"].timed("scalars") == [(pytest.approx(3.5), [1.0])]
    assert entities["world/collisions/0"].column("positions") == [
        [pytest.approx([0.41, 0.05, 0.04])]]
    assert entities["log/collision"].column("level") == [["ERROR"]]


def test_the_tcp_and_clearance_are_the_logs_samples(log, tmp_path, capsys):
    entities = _show(log, tmp_path / "run.rrd", capsys)
    ends = [r for r in _records() if r["record"] == "step_end"]
    path = [row for r in ends for row in r["path"]]
    tcp = entities["world/tcp/measured"].timed("positions")
    assert [t for t, _ in tcp] == pytest.approx([row[0] for row in path], abs=1e-9)
    assert np.allclose([p[0] for _, p in tcp], [row[1:] for row in path], atol=1e-6)
    clearance = entities["plots/clearance"].timed("scalars")
    assert np.allclose([(t, v[0]) for t, v in clearance],
                       [row for r in ends for row in r["clearance"]], atol=1e-9, rtol=0)
    # the obstacle stands where each step saw it, from the step's start on
    ball = entities["world/objects/ball"]
    assert [t for t, _ in ball.timed("translation")] == pytest.approx([0.25, 3.5])
    assert ball.timed("translation")[0][1] == [pytest.approx(BALL["position"])]
    assert ball.column("radii") == [[pytest.approx(BALL["radius"])]]


def test_the_same_log_gives_the_same_recording(log, tmp_path, capsys):
    first = _show(log, tmp_path / "a.rrd", capsys)
    second = _show(log, tmp_path / "b.rrd", capsys)
    # the recording's id is the run's; the layout (blueprint) store's is Rerun's draw
    a, b = stores(tmp_path / "a.rrd"), stores(tmp_path / "b.rrd")
    assert [kind for kind, _, _ in a] == [kind for kind, _, _ in b] == ["recording", "blueprint"]
    assert a[0] == b[0]
    assert first.keys() == second.keys()
    for entity in first:
        assert first[entity].times == second[entity].times, entity
        assert dict(first[entity].columns) == dict(second[entity].columns), entity


def test_a_log_cut_in_its_last_line_is_recorded_up_to_it(log, tmp_path, capsys):
    text = log.read_text(encoding="utf-8")
    log.write_text(text[:-40], encoding="utf-8")            # the done record cut
    out = tmp_path / "cut.rrd"
    assert main(["show", str(log), "--rerun", str(out)]) == 0
    assert "the last line is cut" in capsys.readouterr().err
    records = [r for _, r in logged_records(read_recording(out))]
    assert records == by_time(_records()[:-1])
