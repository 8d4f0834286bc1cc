"""``oacplan plan``: output formats and exit codes (0 plan, 1 no plan, 2 bad input)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

from planning_paths import IPC, ROOT
from test_planning_unsolvable import KEYS

GRIPPER = [str(IPC / "gripper" / "domain.pddl"), str(IPC / "gripper" / "task01.pddl")]


def test_json_has_exactly_the_documented_keys(cli):
    code, out, err = cli("--pddl", *GRIPPER, "--planner", "astar-lmcut", "--json")
    assert code == 0 and err == ""
    result = json.loads(out)
    assert set(result) == {"plan", "cost", "expanded", "time_s"}
    assert result["cost"] == len(result["plan"]) == 11  # pyperplan's A*+LM-cut: 11
    assert all(step.startswith("(") and step.endswith(")") for step in result["plan"])
    assert result["expanded"] > 0 and result["time_s"] > 0


def test_table_lists_step_primitive_arguments_conditions_adds(cli):
    code, out, _ = cli("--pddl", *GRIPPER)
    lines = out.splitlines()
    assert code == 0
    assert lines[0].split() == ["step", "primitive", "arguments", "relies", "on", "adds"]
    first = lines[1].split()
    assert first[:2] == ["1", "pick"] or first[:2] == ["1", "move"]
    assert "(at-robby rooma)" in lines[1]
    assert lines[-1].startswith("cost ")


def test_unsolvable_exits_1_with_reason_on_stderr(cli, tmp_path):
    (tmp_path / "d.pddl").write_text(KEYS)
    (tmp_path / "p.pddl").write_text("(define (problem p) (:domain keys) (:objects d1 - door)"
                                     " (:init (locked d1)) (:goal (painted d1)))")
    code, out, err = cli("--pddl", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"))
    assert (code, out) == (1, "")
    assert "unreachable even" in err and "(painted d1)" in err
    assert len(err.strip().splitlines()) == 1


def test_limit_exits_1(cli):
    code, _, err = cli("--pddl", *GRIPPER, "--planner", "bfs", "--max-expansions", "3")
    assert code == 1 and "limit" in err


def test_bad_pddl_exits_2_with_line_and_column(cli, tmp_path):
    broken = tmp_path / "d.pddl"
    broken.write_text(Path(GRIPPER[0]).read_text().replace("(:action move", "(:action"))
    code, out, err = cli("--pddl", str(broken), GRIPPER[1])
    assert (code, out) == (2, "")
    assert err.startswith(f"oacplan: error: {broken}:")
    line, column = err.split(f"{broken}:")[1].split(":")[:2]
    assert int(line) > 1 and int(column) > 0
    assert "Traceback" not in err


def test_bad_arguments_exit_2(cli):
    assert cli()[0] == 2
    assert cli("--pddl", *GRIPPER, "--max-time", "0")[0] == 2


def test_causal_graph_links_producers_to_consumers(cli, tmp_path):
    import networkx as nx

    out = tmp_path / "links.graphml"
    assert cli("--pddl", *GRIPPER, "--causal-graph", str(out), "--json")[0] == 0
    graph = nx.read_graphml(out)
    assert nx.is_directed_acyclic_graph(graph)
    # every goal fact has an incoming link into the goal node
    goal = max(graph.nodes, key=int)
    assert {d["fact"] for _, _, d in graph.in_edges(goal, data=True)} == \
        {"(at ball1 roomb)", "(at ball2 roomb)", "(at ball3 roomb)", "(at ball4 roomb)"}


HAS_OAC = importlib.util.find_spec("oacplan.oac") is not None


@pytest.mark.skipif(not HAS_OAC, reason="the OAC YAML layer (oacplan.oac) is not there")
def test_yaml_task_plans_and_agrees_with_its_pddl_export(cli, tmp_path):
    from oacplan.oac import load_task
    from oacplan.planning.pddl import domain_text, problem_text

    task_file = ROOT / "domains" / "water_serving.yaml"
    code, out, _ = cli(str(task_file), "--planner", "astar-lmcut", "--json")
    assert code == 0
    from_yaml = json.loads(out)
    task = load_task(task_file)
    (tmp_path / "d.pddl").write_text(domain_text(task.domain))
    (tmp_path / "p.pddl").write_text(problem_text(task.problem, task.domain))
    code, out, _ = cli("--pddl", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"),
                       "--planner", "astar-lmcut", "--json")
    assert code == 0 and json.loads(out)["cost"] == from_yaml["cost"]


@pytest.mark.skipif(not HAS_OAC, reason="the OAC YAML layer (oacplan.oac) is not there")
def test_shipped_tasks_optimal_cost_equals_fast_downward(tmp_path):
    # pyperplan rejects negative pre-conditions, which the shipped primitives use, so
    # the independent optimal planner here is Fast Downward's A* + LM-cut.
    from benchmarks.planning_peers import fast_downward, fast_downward_driver
    from oacplan.oac import load_task
    from oacplan.planning.pddl import domain_text, problem_text
    from oacplan.planning.planner import plan

    if fast_downward_driver() is None:
        pytest.skip("up-fast-downward (bench extra) is not installed")
    for task_file in sorted((ROOT / "domains").glob("*.yaml")):
        task = load_task(task_file)
        (tmp_path / "d.pddl").write_text(domain_text(task.domain))
        (tmp_path / "p.pddl").write_text(problem_text(task.problem, task.domain))
        length, _, _, status = fast_downward(str(tmp_path / "d.pddl"),
                                             str(tmp_path / "p.pddl"), "fd A*+LM-cut", 60)
        assert status == "solved", task_file
        assert plan(task.domain, task.problem, "astar-lmcut").cost == length, task_file
