"""``oacplan pddl``: writes both files, or exits 2 with one line and writes nothing."""

from __future__ import annotations

import pytest

import oacplan.cli
from oac_helpers import DOMAINS
from oacplan.oac import load_task
from oacplan.planning.pddl import domain_text, problem_text, read


@pytest.fixture
def main():
    return oacplan.cli.main


def test_writes_domain_and_problem(main, tmp_path, capsys):
    out = tmp_path / "out" / "water"
    assert main(["pddl", str(DOMAINS / "water_serving.yaml"), "--out", str(out)]) == 0
    task = load_task(DOMAINS / "water_serving.yaml")
    assert (out / "domain.pddl").read_text() == domain_text(task.domain)
    assert (out / "problem.pddl").read_text() == problem_text(task.problem, task.domain)
    assert sorted(p.name for p in out.iterdir()) == ["domain.pddl", "problem.pddl"]
    assert capsys.readouterr().out.split() == [str(out / "domain.pddl"),
                                               str(out / "problem.pddl")]
    # the planner's reader reads it back to the same task
    domain, problem = read(out / "domain.pddl", out / "problem.pddl")
    assert [a.name for a in domain.actions] == [a.name for a in task.domain.actions]
    assert problem.init == task.problem.init and problem.goal == task.problem.goal


def test_bad_input_exits_2_with_one_line_and_writes_nothing(main, workspace, capsys):
    path = workspace.write("task.yaml", "scene: scene.yaml\nlibrary: library\n"
                                        "objects: {cup1: {type: mug, at: spot_a}}\n"
                                        "goal: [(filled cup1)]\n")
    out = workspace.root / "out"
    assert main(["pddl", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert err.startswith(f"oacplan: error: {path}:3:24: objects.cup1.type: type 'mug'")
    assert not out.exists()


def test_unwritable_output_exits_2(main, tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["pddl", str(DOMAINS / "pick_and_place.yaml"), "--out", str(blocker)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--out: cannot write PDDL there" in err
    assert blocker.read_text() == "not a folder"
