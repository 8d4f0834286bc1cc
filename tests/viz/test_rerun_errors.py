"""``--rerun`` on ``run`` and ``show``: a path that cannot take a recording, a missing or
old SDK, no display to open the viewer on -- each one line, exit 2, nothing written,
before anything runs (these tests may not start the simulator)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from cli_checks import listing, one_error_line

from oacplan.cli import main
from recordings import write_task


@pytest.fixture
def task(tmp_path) -> Path:
    return write_task(tmp_path, "grasp_one", "  cup: {type: cup, at: spot_a}\n",
                      "  - (holding cup)\n")


@pytest.fixture
def log(tmp_path) -> Path:
    path = tmp_path / "run.jsonl"
    path.write_text('{"record": "start", "time": 0.0}\n', encoding="utf-8")
    return path


@pytest.fixture
def no_sdk(monkeypatch):
    """As if rerun-sdk were not installed: importing it fails."""
    monkeypatch.setitem(sys.modules, "rerun", None)


@pytest.mark.parametrize("command", ["run", "show"])
def test_a_missing_sdk_is_one_line_naming_the_extra(command, task, log, tmp_path, capsys,
                                                   no_sdk):
    before = listing(tmp_path)
    source = task if command == "run" else log
    extra = ["--log", str(tmp_path / "new.jsonl")] if command == "run" else []
    assert main([command, str(source), "--rerun", str(tmp_path / "run.rrd"), *extra]) == 2
    line = one_error_line(capsys)
    assert "--rerun" in line and "install oacplan[viz]" in line
    assert listing(tmp_path) == before          # no log, no recording


def test_an_old_sdk_is_refused(task, tmp_path, capsys, monkeypatch):
    rerun = pytest.importorskip("rerun")
    monkeypatch.setattr(rerun, "__version__", "0.22.1")
    assert main(["run", str(task), "--rerun", str(tmp_path / "run.rrd")]) == 2
    line = one_error_line(capsys)
    assert "rerun-sdk 0.22.1 is installed, 0.46 or newer expected" in line


@pytest.mark.parametrize("target, expected", [
    ("{dir}/run.txt", "expected a .rrd file"),
    ("{dir}", "expected a .rrd file"),
    ("{dir}/missing/run.rrd", "does not exist"),
    ("/proc/oacplan-run.rrd", "cannot write"),
    ("{dir}/folder.rrd", "expected a regular file"),
])
@pytest.mark.parametrize("command", ["run", "show"])
def test_a_path_that_cannot_take_a_recording_is_bad_input(command, target, expected, task,
                                                          log, tmp_path, capsys):
    pytest.importorskip("rerun")
    (tmp_path / "folder.rrd").mkdir()
    before = listing(tmp_path)
    source = task if command == "run" else log
    assert main([command, str(source), "--rerun", target.format(dir=tmp_path)]) == 2
    line = one_error_line(capsys)
    assert "--rerun" in line and expected in line
    assert listing(tmp_path) == before


@pytest.mark.parametrize("command", ["run", "show"])
def test_the_viewer_needs_a_display(command, task, log, tmp_path, capsys, monkeypatch):
    pytest.importorskip("rerun")
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    before = listing(tmp_path)
    assert main([command, str(task if command == "run" else log), "--rerun"]) == 2
    line = one_error_line(capsys)
    assert "no display to open the viewer on" in line and "--rerun run.rrd" in line
    assert listing(tmp_path) == before
