"""``oacplan reproduce``: tables on stdout, JSON and PNGs on request, exit 2 on bad input."""

from __future__ import annotations

import json

import pytest

import oacplan.cli


@pytest.fixture
def main():
    return oacplan.cli.main


def test_json_and_plots(main, tmp_path, capsys):
    out = tmp_path / "figures"
    assert main(["reproduce", "throwing", "--json", "--plot", str(out)]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["name"] == "throwing"
    titles = [table["title"] for table in report["tables"]]
    assert titles[0].startswith("Ude Table 3") and titles[1].startswith("Ude Table 4")
    abm = next(row for row in report["tables"][1]["rows"]
               if row["label"] == "average, local quadratic (default)")
    assert abm["paper"] == [2.76, 2.16, 5.16, 4.89]
    assert abm["measured"][0] <= 2.76
    assert sorted(p.name for p in out.iterdir()) == ["throwing.json", "throwing_errors.png",
                                                     "throwing_examples.png"]
    assert json.loads((out / "throwing.json").read_text())["tables"] == report["tables"]
    for png in out.glob("*.png"):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_text_table_has_paper_figures_beside_measured(main, capsys):
    assert main(["reproduce", "reaching"]) == 0
    text = capsys.readouterr().out
    assert "Ude Table 1" in text and "Ude Table 2" in text
    assert "(0.240)" in text and "(8.850)" in text


def test_bad_input_exits_2(main, tmp_path, capsys):
    assert main(["reproduce", "nothing"]) == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        "oacplan reproduce: NAME: expected one of mirroring, reaching, square, throwing, "
        "got 'nothing'"]
    occupied = tmp_path / "file"
    occupied.write_text("x")
    assert main(["reproduce", "reaching", "--plot", str(occupied)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == f"oacplan: error: {occupied}: --plot: expected a directory"
    assert occupied.read_text() == "x"
