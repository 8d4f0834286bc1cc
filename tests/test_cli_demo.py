"""``oacplan demo``: runs, creates its folder, writes the plots, prints measured figures."""

from __future__ import annotations

import re

from oacplan.cli import main


def test_demo_writes_plots_and_table(tmp_path, capsys):
    out = tmp_path / "new" / "folder"
    assert main(["demo", "--out", str(out)]) == 0
    names = {"joint_dmp.png", "goal_change.png", "obstacle.png", "cartesian_dmp.png"}
    assert {p.name for p in out.iterdir()} == names
    for name in names:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = capsys.readouterr().out
    figures = {line.rsplit("  ", 1)[0].strip(): float(re.findall(r"\s(\S+)\s*\S*$", line)[0])
               for line in text.splitlines() if not line.startswith("plots:")}
    assert figures["minimum jerk, 7 joints: max reproduction error"] < 1e-4
    assert figures["Cartesian: max orientation reproduction error"] < 0.01     # degrees
    assert (figures["obstacle: closest approach with Pastor eq. 10"]
            > figures["obstacle: closest approach without coupling"])
    assert (figures["goal changed at 0.4 s: acceleration change per tick at the switch"]
            < 0.1 * figures["(unfiltered it would be K |dg| / tau^2 =)"])


def test_demo_refuses_a_file_as_output(tmp_path, capsys):
    target = tmp_path / "file.txt"
    target.write_text("keep")
    assert main(["demo", "--out", str(target)]) == 2
    assert "--out: expected a directory" in capsys.readouterr().err
    assert target.read_text() == "keep"
