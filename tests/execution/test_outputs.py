"""Outputs are checked before a run starts, written whole, and a write that fails during
the run is one line and exit 1 with a log that ends in a complete record."""

from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from cli_checks import listing, one_error_line

from oacplan.cli import main
from oacplan.execution.logfile import read_log


@pytest.mark.parametrize("log, expected", [
    ("{task}", "is an input of this command"),
    ("{dir}/missing/run.jsonl", "does not exist"),
    ("{dir}", "expected a regular file"),
    ("/proc/oacplan-run.jsonl", "cannot write"),
    ("{dir}/" + "x" * 300 + ".jsonl", "a file name of at most"),
    ("/dev/full", "expected a regular file"),
])
def test_a_log_that_cannot_be_written_is_bad_input(grasp_task, tmp_path, capsys, log,
                                                   expected):
    before = listing(tmp_path)
    target = log.format(task=grasp_task, dir=tmp_path)
    assert main(["run", str(grasp_task), "--log", target, "--quiet"]) == 2
    line = one_error_line(capsys)
    assert "--log" in line and expected in line
    assert listing(tmp_path) == before              # the task file too, unchanged


@pytest.mark.parametrize("video, expected", [
    ("{dir}", "expected a .gif or .mp4 file"),
    ("{dir}/run.txt", "expected a .gif or .mp4 file"),
    ("{dir}/sub", "expected a .gif or .mp4 file"),
    ("/proc/oacplan-run.gif", "cannot write"),
])
def test_a_video_that_cannot_be_written_is_refused_before_the_run(grasp_task, tmp_path,
                                                                   capsys, video, expected):
    (tmp_path / "sub").mkdir()
    before = listing(tmp_path)
    log = tmp_path / "run.jsonl"
    assert main(["run", str(grasp_task), "--log", str(log), "--video",
                 video.format(dir=tmp_path), "--quiet"]) == 2
    line = one_error_line(capsys)
    assert "--video" in line and expected in line
    assert listing(tmp_path) == before and not log.exists()


def test_plots_into_a_file_or_an_unwritable_folder_are_refused(tmp_path, capsys):
    log = tmp_path / "run.jsonl"
    log.write_text('{"record": "start", "time": 0.0}\n')
    assert main(["show", str(log), "--plot", str(log)]) == 2
    assert "--plot" in one_error_line(capsys) and log.read_text().count("\n") == 1
    assert main(["show", str(log), "--plot", "/proc/oacplan-plots"]) == 2
    assert "cannot write there" in one_error_line(capsys)


def _small_files():
    # In the child: files may grow to 3 kB; a write beyond fails (EFBIG) instead of
    # killing the process with SIGXFSZ.
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (3000, 3000))


@pytest.mark.sim
def test_a_disk_that_fills_during_the_run_is_one_line_and_a_valid_log(grasp_task,
                                                                       tmp_path):
    log = tmp_path / "run.jsonl"
    run = subprocess.run([sys.executable, "-m", "oacplan", "run", str(grasp_task), "--log",
                          str(log), "--quiet"], capture_output=True, text=True,
                         preexec_fn=_small_files, env=dict(os.environ), timeout=300)
    assert run.returncode == 1
    assert run.stderr.strip().splitlines() == [
        f"oacplan: error: {log}: cannot write: File too large"]
    records = read_log(log)             # every line complete: the cut record removed
    assert records[0]["record"] == "start" and 0 < log.stat().st_size <= 3000


def _library_copy(tmp_path: Path) -> Path:
    """A task on a copy of the shipped library (scene and kinds from the project)."""
    import shutil

    root = Path(__file__).resolve().parents[2]
    shutil.copytree(root / "library", tmp_path / "library")
    task = tmp_path / "task.yaml"
    task.write_text(f"scene: {root / 'sim/scenes/table.yaml'}\nlibrary: library\nobjects:\n"
                    "  cup: {type: cup, at: spot_a}\ngoal:\n  - (holding cup)\n")
    return task


@pytest.mark.parametrize("damage", ["nan in a demonstration", "a truncated DMP",
                                    "a DMP whose header claims 1e11 rows"])
def test_a_bad_library_file_is_bad_input_before_the_log_opens(tmp_path, capsys, damage):
    task = _library_copy(tmp_path)
    library = tmp_path / "library"
    if damage == "nan in a demonstration":
        csv = library / "demos" / "release.csv"
        lines = csv.read_text().splitlines(keepends=True)
        lines[5] = lines[5].replace(lines[5].split(",")[1], "nan", 1)
        csv.write_text("".join(lines))
    elif damage == "a truncated DMP":
        npz = library / "dmps" / "pour.npz"
        npz.write_bytes(npz.read_bytes()[:200])
    else:
        _claim_huge_weights(library / "dmps" / "pour.npz")
    log = tmp_path / "run.jsonl"
    assert main(["run", str(task), "--log", str(log), "--quiet"]) == 2
    line = one_error_line(capsys)
    assert line.startswith("oacplan: error: ") and (".yaml:" in line or ".csv:" in line)
    assert not log.exists()


def _claim_huge_weights(npz: Path) -> None:
    """Rewrite ``npz`` with a ``weights`` member whose header claims 1e11 x 4 floats
    (3.2 TB) over the 1.6 kB that are there."""
    import io
    import zipfile

    import numpy as np

    with np.load(npz) as saved:
        arrays = dict(saved)
    with zipfile.ZipFile(npz, "w") as archive:
        for name, value in arrays.items():
            member = io.BytesIO()
            if name == "weights":
                np.lib.format.write_array_header_1_0(member, {
                    "descr": "<f8", "fortran_order": False, "shape": (10 ** 11, 4)})
                member.write(value.tobytes())
            else:
                np.save(member, value)
            archive.writestr(f"{name}.npy", member.getvalue())
