"""``oacplan evaluate`` from the command line: bad arguments, the seeds' range, a tiny
evaluation whose task files rerun as their records say, SIGTERM stopping its workers."""

from __future__ import annotations

import importlib.util
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from oacplan.cli import main
from oacplan.evaluation import seed_range


def _bad(capsys, argv: list[str], field: str) -> str:
    assert main(["evaluate", *argv]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and field in err, err
    assert "Traceback" not in err
    return err


@pytest.mark.parametrize(("argv", "field"), [
    ([], "--seeds"),
    (["--seeds", "5"], "--seeds"),
    (["--seeds", "9:3"], "--seeds"),
    (["--seeds", "-1:3"], "--seeds"),
    (["--seeds", "0:3", "--first", "0", "--count", "3"], "--seeds"),
    (["--first", "3"], "--count"),
    (["--count", "3"], "--first"),
    (["--first", "3", "--count", "0"], "--count"),
    (["--seeds", "0:3", "--workers", "0"], "--workers"),
    (["--seeds", "0:3", "--perturb", "shove"], "--perturb"),
])
def test_bad_arguments_write_nothing(tmp_path, capsys, argv, field):
    out = tmp_path / "ev"
    _bad(capsys, [*argv, "--out", str(out)], field)
    assert not out.exists()


def test_bad_output_folders(tmp_path, capsys):
    taken = tmp_path / "taken"
    taken.mkdir()
    (taken / "results.jsonl").write_text("{}\n")
    a_file = tmp_path / "file"
    a_file.write_text("")
    for out in (taken, a_file, tmp_path / "no" / "such" / "folder"):
        _bad(capsys, ["--seeds", "0:2", "--out", str(out)], "--out")
    assert (taken / "results.jsonl").read_text() == "{}\n"
    _bad(capsys, ["--seeds", "0:2"], "--out")


def test_ray_without_ray_says_how_to_get_it(tmp_path, capsys, monkeypatch):
    find_spec = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "ray" else find_spec(name, *a))
    err = _bad(capsys, ["--seeds", "0:2", "--ray", "--out", str(tmp_path / "ev")], "--ray")
    assert "oacplan[ray]" in err and not (tmp_path / "ev").exists()


def test_the_seeds_range_is_named():
    assert "held-out" in seed_range([10000, 10099], shipped=False)
    assert "tuning" in seed_range([0, 19], shipped=False)
    assert "MIXED" in seed_range([9990, 10009], shipped=False)
    assert "held-out" in seed_range([1000, 1019], shipped=True)
    assert "tuning" in seed_range([0, 19], shipped=True)


@pytest.mark.sim
def test_a_tiny_evaluation_and_its_reruns(tmp_path, capsys, monkeypatch):
    out = tmp_path / "ev"
    assert main(["evaluate", "--first", "24", "--count", "2", "--workers", "2",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "seeds 24-25: tuning" in printed and "all" in printed
    records = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert sorted(r["seed"] for r in records) == [24, 25]
    assert (out / "report.txt").read_text().strip() in printed
    # each task file reruns from the output folder as its record says
    monkeypatch.chdir(out)
    for record in records:
        command = record["rerun"].split()
        assert command[:2] == ["oacplan", "run"]
        code = main([*command[1:], "--quiet"])
        capsys.readouterr()
        assert code == (0 if record["success"] else 2 if record["failure"] == "rejected"
                        else 1), record


def _session(sid: int) -> list[int]:
    """The processes of session ``sid`` (Linux's /proc)."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:             # gone meanwhile
            continue
        if int(fields[3]) == sid and fields[0] != "Z":      # session; not a zombie
            pids.append(int(stat.parent.name))
    return pids


@pytest.mark.sim
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux's /proc")
def test_sigterm_stops_the_workers_too(tmp_path):
    # a job stopped with SIGTERM (timeout, CI): the evaluation stops as with Ctrl-C,
    # and no worker goes on running (and burning a core) without it
    command = [sys.executable, "-m", "oacplan", "evaluate", "--first", "24", "--count",
               "2", "--workers", "2", "--out", str(tmp_path / "ev")]
    process = subprocess.Popen(command, start_new_session=True, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    try:
        # the parent, its fork server and two workers
        deadline = time.monotonic() + 60.0
        while len(_session(process.pid)) < 4 and time.monotonic() < deadline:
            time.sleep(0.2)
        assert len(_session(process.pid)) >= 4
        process.send_signal(signal.SIGTERM)
        _, err = process.communicate(timeout=30)
        assert process.returncode == 128 + signal.SIGTERM and "interrupted" in err
        assert "Traceback" not in err
        deadline = time.monotonic() + 10.0
        while _session(process.pid) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert _session(process.pid) == []
    finally:
        for pid in _session(process.pid):       # failed: leave nothing running
            os.kill(pid, signal.SIGKILL)
