"""The replanning budget: geometric replans counted from the goal's best, failures in all."""

from oacplan.execution.budget import ReplanBudget


def test_geometric_replans_with_the_goal_no_nearer_run_out():
    budget = ReplanBudget(after_failure=3, in_a_row=2)
    assert budget.spend(goal_held=1, geometric=True)
    assert budget.spend(goal_held=1, geometric=True)
    assert not budget.spend(goal_held=1, geometric=True)


def test_more_of_the_goal_holding_starts_the_count_again():
    # a crowded table cleared one object at a time, a goal fact more after each move:
    # 5 replans in all against a budget of 2 in a row
    budget = ReplanBudget(after_failure=3, in_a_row=2)
    assert all(budget.spend(goal_held=n, geometric=True) for n in range(5))
    assert budget.spend(goal_held=4, geometric=True)
    assert not budget.spend(goal_held=4, geometric=True)


def test_carrying_objects_to_and_fro_is_no_progress():
    # the goal's count falls and comes back to its best: never beyond it, never reset
    budget = ReplanBudget(after_failure=3, in_a_row=3)
    assert [budget.spend(goal_held=n, geometric=True) for n in (2, 1, 2, 1)] == \
        [True, True, True, False]


def test_failed_steps_have_the_users_budget_however_near_the_goal():
    budget = ReplanBudget(after_failure=1, in_a_row=2)
    assert budget.spend(goal_held=1, geometric=False)
    assert not budget.spend(goal_held=2, geometric=False)
    # the geometric budget is its own: untouched by the failures
    assert budget.spend(goal_held=2, geometric=True)
    assert budget.spend(goal_held=2, geometric=True)
    assert not budget.spend(goal_held=2, geometric=True)


def test_no_replans_allowed_means_none():
    budget = ReplanBudget(after_failure=0, in_a_row=0)
    assert not budget.spend(goal_held=1, geometric=False)
    assert not budget.spend(goal_held=2, geometric=True)
