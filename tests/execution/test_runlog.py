"""The run log: JSON Lines with the required records; deterministic; a `done` on Ctrl-C."""

from __future__ import annotations

import json

import pytest

from oacplan.execution import RunOptions, run_task
from oacplan.execution.logfile import read_log
from oacplan.execution.runlog import without_wall_clock

pytestmark = pytest.mark.sim


def test_every_line_is_json_with_the_required_records(grasp_task, tmp_path):
    log = tmp_path / "run.jsonl"
    result = run_task(grasp_task, RunOptions(seed=0, log=log))
    lines = log.read_text(encoding="utf-8").splitlines()
    records = [json.loads(line) for line in lines]          # every line is JSON
    kinds = [r["record"] for r in records]
    assert kinds[0] == "start" and kinds[-1] == "done"
    for kind in ("plan", "step_start", "step_end", "check"):
        assert kind in kinds
    start = next(r for r in records if r["record"] == "step_start")
    assert start["primitive"] == "grasp" and start["arguments"] == ["cup", "spot_a"]
    assert len(start["start"]["position"]) == 3 and len(start["goal"]["quaternion"]) == 4
    assert start["tau"] > 0
    end = next(r for r in records if r["record"] == "step_end")
    for field in ("tracking_error", "min_clearance", "duration", "outcome"):
        assert field in end
    done = records[-1]
    # the goal's value is read in the simulator: the fingers touch the cup
    assert done["success"] is True and done["goal"] == {"(holding cup)": True}
    assert result.success and not done["interrupted"]


def test_same_task_and_seed_give_the_same_log(grasp_task, tmp_path):
    runs = [run_task(grasp_task, RunOptions(seed=3)).records for _ in range(2)]
    assert without_wall_clock(runs[0]) == without_wall_clock(runs[1])


def test_interrupted_run_ends_with_done(grasp_task, tmp_path):
    log = tmp_path / "run.jsonl"

    def interrupt(step, action, t):
        if t > 0.5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_task(grasp_task, RunOptions(seed=0, log=log, progress=interrupt))
    records = read_log(log)
    assert records[-1]["record"] == "done"
    assert records[-1]["interrupted"] is True and records[-1]["success"] is False
