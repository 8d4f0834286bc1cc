"""Each shipped task is solvable, optimally in the length worked out by hand, and its plan
makes physical sense when replayed step by step here (not by the planner's validator).

Hand counts: water_serving grasp, 3 pours, retreat, release = 6; pick_and_place grasp,
place, release = 3; clear_coaster moves the blue cup away, then the red cup on = 6;
serve_far moves the bottle to spot_a (in reach of all cups) and back, or the two far
cups closer: 12; swap_coasters parks one cup on a free spot: 3 moves of 3 steps = 9.
Fast Downward's A* + LM-cut on the exported PDDL is the independent check of optimality.
"""

from __future__ import annotations

import pytest

from oac_helpers import DOMAINS
from oacplan.oac import load_task
from oacplan.planning.pddl import domain_text, problem_text
from oacplan.planning.planner import plan

OPTIMAL = {"water_serving": 6, "pick_and_place": 3, "clear_coaster": 6, "serve_far": 12,
           "swap_coasters": 9}


def replay(task, steps):
    """Apply the steps with the STRIPS semantics, checking each pre-condition and the
    physical invariants in every state; the final state."""
    schemas = {a.name: a for a in task.domain.actions}
    state = set(task.problem.init)
    places = {a.args[0] for a in state if a.predicate == "support"}
    check_physics(task, state, places)
    for name, args in steps:
        schema = schemas[name]
        binding = dict(zip((p.name for p in schema.parameters), args, strict=True))
        for p, arg in zip(schema.parameters, args, strict=True):
            assert task.domain.is_subtype(task.problem.objects[arg], p.type)
        assert {a.substitute(binding) for a in schema.precondition} <= state, (name, args)
        assert not {a.substitute(binding) for a in schema.negative_precondition} & state
        assert all(binding[a] != binding[b] for a, b in schema.inequalities)
        state = (state - {a.substitute(binding) for a in schema.delete}) | \
            {a.substitute(binding) for a in schema.add}
        check_physics(task, state, places)
    return state


def check_physics(task, state, places):
    held = [a.args[0] for a in state if a.predicate == "holding"]
    assert len(held) + (1 if any(a.predicate == "hand_empty" for a in state) else 0) == 1
    standing: dict[str, str] = {}
    for atom in state:
        if atom.predicate == "at":
            thing, place = atom.args
            assert thing not in standing, f"{thing} at two places"
            standing[thing] = place
    assert len(set(standing.values())) == len(standing), "two things at one place"
    for place in places:
        assert (f"(clear {place})" in map(str, state)) == (place not in standing.values())
    for atom in state:
        if atom.predicate == "lifted_from":
            assert atom.args[0] in held and atom.args[0] not in standing
        if atom.predicate == "pouring":
            assert atom.args[0] in held


@pytest.mark.parametrize("name", sorted(OPTIMAL))
def test_optimal_plan_is_physically_sensible(name):
    task = load_task(DOMAINS / f"{name}.yaml")
    result = plan(task.domain, task.problem, planner="astar-lmcut")
    steps = [(s.action, s.args) for s in result.steps]
    assert len(steps) == result.cost == OPTIMAL[name]
    final = replay(task, steps)
    assert set(task.problem.goal) <= final
    assert not set(task.problem.negative_goal) & final
    moved = {args[0] for _, args in steps}
    # only graspable things move; the obstacle and the coasters never do
    assert all(task.domain.is_subtype(task.objects[o].type, "graspable") for o in moved)
    # a greedy plan is valid too, and no shorter than the optimum
    greedy = plan(task.domain, task.problem, planner="gbfs-ff")
    assert len(greedy.steps) >= len(steps)
    replay(task, [(s.action, s.args) for s in greedy.steps])


def test_water_serving_pours_every_cup_once_and_brings_the_bottle_home():
    task = load_task(DOMAINS / "water_serving.yaml")
    steps = [(s.action, s.args) for s in plan(task.domain, task.problem,
                                              planner="astar-lmcut").steps]
    pours = [args[1] for action, args in steps if action == "pour"]
    assert sorted(pours) == ["cup1", "cup2", "cup3"]
    assert steps[0] == ("grasp_bottle", ("bottle", "home"))
    assert steps[-2:] == [("retreat", ("bottle", "home")), ("release", ("bottle", "home"))]


def test_serve_far_cannot_pour_from_home_into_the_far_cups():
    task = load_task(DOMAINS / "serve_far.yaml")
    steps = [(s.action, s.args) for s in plan(task.domain, task.problem,
                                              planner="astar-lmcut").steps]
    final = replay(task, steps)
    assert {"(filled cup1)", "(filled cup2)", "(filled cup3)"} <= set(map(str, final))
    for action, args in steps:
        if action == "pour":
            source, target = args[2], args[3]
            assert f"(pour_reach {source} {target})" in map(str, task.problem.init)


@pytest.mark.filterwarnings("ignore:Name .* already defined")
@pytest.mark.parametrize("name", sorted(OPTIMAL))
def test_fast_downward_finds_the_same_optimal_length(name, tmp_path):
    shortcuts = pytest.importorskip("unified_planning.shortcuts")
    from unified_planning.io import PDDLReader

    task = load_task(DOMAINS / f"{name}.yaml")
    (tmp_path / "domain.pddl").write_text(domain_text(task.domain))
    (tmp_path / "problem.pddl").write_text(problem_text(task.problem, task.domain))
    environment = shortcuts.get_environment()
    environment.credits_stream = None
    environment.error_used_name = False     # an object may share its type's name in PDDL
    problem = PDDLReader(environment).parse_problem(str(tmp_path / "domain.pddl"),
                                                    str(tmp_path / "problem.pddl"))
    try:
        planner = shortcuts.OneshotPlanner(name="fast-downward-opt")
    except Exception as error:          # engine not installed in this environment
        pytest.skip(f"fast-downward-opt unavailable: {error}")
    with planner:
        result = planner.solve(problem)
    assert len(result.plan.actions) == OPTIMAL[name]
