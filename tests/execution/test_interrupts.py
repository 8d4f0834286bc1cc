"""A stopped run: SIGINT at any moment and SIGTERM mid-run leave a valid log ending in
one ``done`` (or no log at all), one line on stderr, and exit 128 + the signal; a signal
after the run's ``done`` record, as the run closes, leaves its log as it was."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest

from oacplan.execution.logfile import read_log

pytestmark = pytest.mark.sim


def start_run(task, log):
    environment = dict(os.environ, PYTHONUNBUFFERED="1")
    return subprocess.Popen([sys.executable, "-m", "oacplan", "run", str(task), "--log",
                             str(log), "--quiet"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=environment)


def wait_for(predicate, limit: float = 120.0) -> None:
    deadline = time.monotonic() + limit
    while not predicate():
        assert time.monotonic() < deadline, "the run did not get there"
        time.sleep(0.005)


def assert_stopped_cleanly(run, log, signum: int) -> list[dict] | None:
    _, err = run.communicate(timeout=120)
    if run.returncode != 0:
        assert run.returncode == 128 + signum, err
        assert err.strip().splitlines() == ["oacplan: interrupted"]
        if not log.exists():
            return None              # stopped before the log was opened: nothing written
    records = read_log(log)          # valid JSON Lines, every line complete
    assert records[0]["record"] == "start"
    done = [r for r in records if r["record"] == "done"]
    assert done == records[-1:]      # one done record, the last
    if done[0]["interrupted"]:
        assert run.returncode == 128 + signum
        assert done[0]["signal"] == signal.Signals(signum).name
    else:
        # it ended before the signal (0), or the signal came as it closed, after its
        # done record (128 + the signal): the whole run's log, its one step done
        assert done[0]["success"] is True
        assert [r["outcome"] for r in records if r["record"] == "step_end"] == ["ok"]
    return records


def test_sigterm_mid_movement_ends_the_log_with_done(grasp_task, tmp_path):
    log = tmp_path / "run.jsonl"
    run = start_run(grasp_task, log)
    wait_for(lambda: log.exists() and "step_start" in log.read_text())
    run.send_signal(signal.SIGTERM)
    records = assert_stopped_cleanly(run, log, signal.SIGTERM)
    assert records is not None and any(r["record"] == "step_start" for r in records)


def test_sigint_just_after_the_log_opens_and_later(grasp_task, tmp_path):
    # the moment the log file appears (the race that once left a 0-byte log), then later
    for delay in (0.0, 0.05, 0.4):
        log = tmp_path / f"run_{delay}.jsonl"
        run = start_run(grasp_task, log)
        wait_for(log.exists)
        time.sleep(delay)
        run.send_signal(signal.SIGINT)
        assert_stopped_cleanly(run, log, signal.SIGINT)


def test_sigint_while_preparing_stops_cleanly(grasp_task, tmp_path):
    # land in oacplan's own start (imports done, the task and library being read): as
    # long after the start as the interpreter takes to import them on this machine now
    started = time.monotonic()
    subprocess.run([sys.executable, "-c", "import oacplan.cli, oacplan.execution.runner"],
                   check=True)
    delay = time.monotonic() - started
    log = tmp_path / "run.jsonl"
    run = start_run(grasp_task, log)
    time.sleep(delay + 0.1)
    run.send_signal(signal.SIGINT)
    records = assert_stopped_cleanly(run, log, signal.SIGINT)
    assert records is None or records[-1]["interrupted"] is True


def test_an_interrupt_after_the_runs_done_record_leaves_the_log_as_it_is(grasp_task,
                                                                          tmp_path,
                                                                          monkeypatch):
    # as when a signal arrives while the done record is written (held back until it is
    # on disk) or as the run closes: the log is the whole run's, with one done record
    from oacplan.execution import RunOptions, run_task, runner

    finished = runner._plan_and_execute

    def then_interrupted(run):
        finished(run)
        raise KeyboardInterrupt

    monkeypatch.setattr(runner, "_plan_and_execute", then_interrupted)
    log = tmp_path / "run.jsonl"
    with pytest.raises(KeyboardInterrupt):
        run_task(grasp_task, RunOptions(seed=0, log=log))
    records = read_log(log)
    assert [r["record"] for r in records].count("done") == 1
    assert records[-1]["record"] == "done" and records[-1]["success"] is True
    assert records[-1]["interrupted"] is False
