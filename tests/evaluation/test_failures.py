"""Failure classes read from run logs: each scenario written as the run logs it.

The records below are shaped as :mod:`oacplan.execution.runlog` writes them (only the
fields the classes are read from); each scenario's class is what physically happened.
"""

from __future__ import annotations

from oacplan.evaluation.failures import CLASSES, failure_events

GRASP = {"record": "step_start", "step": 0, "primitive": "grasp", "behaviour": "grasp",
         "action": "grasp_cup", "arguments": ["cup1", "spot_a"]}
PLACE = {"record": "step_start", "step": 1, "primitive": "place", "behaviour": "place",
         "action": "place_cup", "arguments": ["cup1", "spot_a", "spot_b"]}
POUR = {"record": "step_start", "step": 1, "primitive": "pour", "behaviour": "pour",
        "action": "pour", "arguments": ["bottle", "cup1", "home", "spot_a"]}
PLAN = {"record": "plan", "steps": []}


def _check(step: int, *facts: tuple[str, bool, bool]) -> dict:
    return {"record": "check", "step": step,
            "ok": all(e == o for _, e, o in facts),
            "facts": [{"fact": f, "expected": e, "observed": o} for f, e, o in facts]}


def _replan(*init: str) -> dict:
    return {"record": "replan", "reason": "...", "init": list(init), "count": 1}


def _done(success: bool, reason: str = "") -> dict:
    return {"record": "done", "success": success, "reason": reason}


GRASP_FAILED = _check(0, ("(holding cup1)", True, False), ("(at cup1 spot_a)", False, True))


def kinds(records: list[dict], movable=("cup1", "cup2", "bottle")) -> list[str]:
    return [e.kind for e in failure_events(records, list(movable))]


def test_a_success_has_no_failure():
    assert kinds([PLAN, GRASP, _check(0, ("(holding cup1)", True, True)), _done(True)]) == []


def test_a_grasp_that_closed_on_nothing_is_a_missed_grasp():
    records = [PLAN, GRASP, GRASP_FAILED,
               _replan("(at cup1 spot_a)", "(at cup2 spot_b)", "(at bottle home)"),
               PLAN, GRASP, GRASP_FAILED, _done(False, "gave up after 1 replans: step 1")]
    assert kinds(records) == ["grasp missed", "grasp missed"]


def test_a_cup_left_lying_is_knocked_over_and_the_replan_that_follows_counts_after():
    records = [PLAN, GRASP, GRASP_FAILED, _replan("(at cup2 spot_b)", "(at bottle home)"),
               _done(False, "no plan: unsolvable: ...; cup1 lying at (0.5, 0.0, 0.03)")]
    assert kinds(records) == ["knocked over", "no plan"]


def test_a_cup_that_left_the_hand_on_the_way_was_dropped():
    records = [PLAN, GRASP, _check(0, ("(holding cup1)", True, True)), PLACE,
               _check(1, ("(at cup1 spot_b)", True, False)),
               _replan("(at cup1 cup1_stands)", "(at cup2 spot_b)", "hand_empty")]
    assert kinds(records) == ["dropped"]


def test_a_cup_set_down_still_held_beside_its_place_is_a_missed_place():
    records = [PLAN, GRASP, PLACE, _check(1, ("(at cup1 spot_b)", True, False)),
               _replan("(holding cup1)", "(at cup2 spot_c)", "(at bottle home)")]
    assert kinds(records) == ["place missed"]


def test_too_little_water_is_a_short_pour():
    records = [PLAN, POUR, _check(1, ("(filled cup1)", True, False)),
               _replan("(holding bottle)", "(at cup1 spot_a)", "(at cup2 spot_b)")]
    assert kinds(records) == ["pour short"]


def test_collisions_and_time_outs_count_before_the_check_they_cause():
    collided = [PLAN, GRASP, {"record": "collision", "step": 0, "part": "link6",
                              "obstacle": "ball1"}, GRASP_FAILED,
                _done(False, "gave up after 0 replans: step 1: the link6 hit ball1")]
    assert kinds(collided) == ["collision"]
    stuck = [PLAN, GRASP, {"record": "step_end", "step": 0, "outcome": "timeout",
                           "action": "grasp_cup"}, _done(False, "gave up: the arm ...")]
    assert kinds(stuck) == ["arm did not follow"]


def test_a_goal_that_fails_after_every_check_passed_was_undone():
    records = [PLAN, GRASP, _check(0, ("(holding cup1)", True, True)),
               _done(False, "gave up after 3 replans: the goal does not hold: (filled cup1)")]
    assert kinds(records) == ["goal undone"]


def test_a_step_predicted_to_collide_until_the_replans_ran_out_is_predicted_blocked():
    why = ("step 2 (place_cup cup1 spot_a spot_b): predicted to pass -3 mm from cup2 (its "
           "link6): not run")
    records = [PLAN, GRASP, _check(0, ("(holding cup1)", True, True)),
               {**_replan("(holding cup1)"), "reason": why},
               _done(False, f"gave up after 8 replans: {why}")]
    assert kinds(records) == ["predicted blocked", "predicted blocked"]


def test_no_plan_at_the_start():
    assert kinds([_done(False, "no plan: unsolvable: (filled cup1)")]) == ["no plan"]


def test_every_class_has_a_legend():
    assert all(text and text[0].islower() for text in CLASSES.values())
