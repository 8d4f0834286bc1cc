"""``oacplan reproduce mirroring`` (Pastor Fig. 2) and ``square`` (Pastor Fig. 5)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import oacplan.cli
from oacplan.reproduce import mirroring, square


@pytest.fixture(scope="module")
def fig2():
    return mirroring.measure()


def test_old_formulation_scales_and_mirrors_with_goal_minus_start(fig2):
    """Pastor eq. 1 per DOF: y - y0 scales by (g' - y0) / (g - y0) exactly, so Y2 is
    4 times the demonstration for goal 0.4 and its mirror image for goal -0.1."""
    demo = fig2["schaal", "demo goal (1, 0.1)", False]["y"]
    higher = fig2["schaal", "higher (1, 0.4)", False]["y"]
    across = fig2["schaal", "across the start (1, -0.1)", False]["y"]
    np.testing.assert_allclose(higher[:, 1], 4 * demo[:, 1], atol=1e-9)
    np.testing.assert_allclose(across[:, 1], -demo[:, 1], atol=1e-9)
    assert fig2["schaal", "across the start (1, -0.1)", False]["bump"] < -0.4
    assert (fig2["schaal", "higher (1, 0.4)", False]["peak_acceleration"]
            > 3.5 * fig2["schaal", "demo goal (1, 0.1)", False]["peak_acceleration"])


def test_new_formulation_keeps_the_bump_and_the_accelerations(fig2):
    reference = fig2["pastor", "demo goal (1, 0.1)", False]
    for name in mirroring.GOALS:
        for during in (False, True):
            result = fig2["pastor", name, during]
            assert 0.7 * reference["bump"] < result["bump"] < 1.3 * reference["bump"]
            assert result["peak_acceleration"] < 1.2 * reference["peak_acceleration"]
            assert result["final_error"] < 2e-3
    # Changed during the movement, the old one still swings the other way, hard.
    old = fig2["schaal", "across the start (1, -0.1)", True]
    assert old["peak_acceleration"] > 2.5 * reference["peak_acceleration"]


def row(table: dict, label: str) -> dict:
    values = next(r["measured"] for r in table["rows"] if r["label"] == label)
    return dict(zip(table["columns"], values, strict=True))


def test_square_report_and_plot(tmp_path, capsys):
    out = tmp_path / "figures"
    assert oacplan.cli.main(["reproduce", "square", "--json", "--plot", str(out)]) == 0
    report = json.loads(capsys.readouterr().out)
    assert sorted(p.name for p in out.iterdir()) == ["square.json", "square.png"]
    assert (out / "square.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for table in report["tables"]:
        rows = [row(table, f"switch at {f:.1f} tau") for f in square.FRACTIONS]
        distances = [r["corner dist. (m)"] for r in rows]
        assert np.all(np.diff(distances) > 0)                 # earlier: more cut
        for r in rows[2:]:                                    # switching at <= 0.8 tau
            assert r["min speed (m/s)"] > 0.01
            assert r["jump (mm/s^2)"] * 1e-3 < 1e-4 * r["jump x,v only (m/s^2)"]
            assert r["final error (m)"] < 2e-3
    schaal = row(report["tables"][0], "switch at 1.0 tau")
    assert schaal["speed at corners (m/s)"] < 1e-3            # run to the end: a stop


def test_mirroring_command_writes_its_figure(tmp_path, capsys):
    assert oacplan.cli.main(["reproduce", "mirroring", "--plot", str(tmp_path)]) == 0
    text = capsys.readouterr().out
    assert "Pastor Fig. 2, goal set before onset" in text
    assert "old, eq. 1: across the start (1, -0.1)" in text
    assert (tmp_path / "mirroring.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    saved = json.loads((tmp_path / "mirroring.json").read_text())
    assert saved["name"] == "mirroring" and len(saved["tables"]) == 2
