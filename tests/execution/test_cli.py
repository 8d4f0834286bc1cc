"""``oacplan run`` and ``oacplan show`` from the command line."""

from __future__ import annotations

import pytest

from oacplan.cli import main


@pytest.mark.sim
def test_run_then_show(grasp_task, tmp_path, capsys):
    log = tmp_path / "run.jsonl"
    assert main(["run", str(grasp_task), "--log", str(log), "--quiet"]) == 0
    assert "success" in capsys.readouterr().out
    assert main(["show", str(log), "--plot", str(tmp_path / "plots")]) == 0
    out = capsys.readouterr().out
    assert "(grasp_cup cup spot_a)" in out and "success" in out
    assert (tmp_path / "plots" / "path.png").stat().st_size > 0
    assert (tmp_path / "plots" / "clearance.png").stat().st_size > 0


def test_bad_input_exits_2(tmp_path, capsys):
    assert main(["run", str(tmp_path / "missing.yaml")]) == 2
    assert "error" in capsys.readouterr().err
    bad = tmp_path / "bad.jsonl"
    bad.write_text("{not json\n", encoding="utf-8")
    assert main(["show", str(bad)]) == 2
    capsys.readouterr()
    assert main(["run", str(tmp_path / "missing.yaml"), "--perturb", "shove"]) == 2
    err = capsys.readouterr().err
    assert "--perturb" in err and "push, move, knock" in err and len(err.splitlines()) == 1


@pytest.mark.sim
def test_video_is_an_animated_gif(grasp_task, tmp_path):
    from PIL import Image

    video = tmp_path / "run.gif"
    assert main(["run", str(grasp_task), "--video", str(video), "--quiet"]) == 0
    with Image.open(video) as image:
        assert image.n_frames > 20 and image.size == (320, 240)


def test_video_needs_a_known_format(grasp_task, tmp_path, capsys):
    assert main(["run", str(grasp_task), "--video", str(tmp_path / "run.avi")]) == 2
    assert "--video" in capsys.readouterr().err
