"""The replanning budget: geometric replans counted in a row, failures in all."""

from oacplan.execution.budget import ReplanBudget


def test_geometric_replans_with_no_step_run_between_them_run_out():
    budget = ReplanBudget(after_failure=3, in_a_row=2)
    assert budget.spend(ran_steps=False, geometric=True)
    assert budget.spend(ran_steps=False, geometric=True)
    assert not budget.spend(ran_steps=False, geometric=True)


def test_a_plan_that_ran_steps_before_its_block_starts_the_count_again():
    # a crowded table cleared one object at a time: each plan moves one blocker aside
    # and is blocked further on; 5 replans in all against a budget of 2 in a row
    budget = ReplanBudget(after_failure=3, in_a_row=2)
    assert all(budget.spend(ran_steps=True, geometric=True) for _ in range(5))
    assert budget.spend(ran_steps=False, geometric=True)
    assert not budget.spend(ran_steps=False, geometric=True)


def test_failed_steps_have_the_users_budget_whatever_ran_before_them():
    budget = ReplanBudget(after_failure=1, in_a_row=2)
    assert budget.spend(ran_steps=True, geometric=False)
    assert not budget.spend(ran_steps=True, geometric=False)
    # the geometric budget is its own: untouched by the failures
    assert budget.spend(ran_steps=False, geometric=True)
    assert budget.spend(ran_steps=False, geometric=True)
    assert not budget.spend(ran_steps=False, geometric=True)


def test_no_replans_allowed_means_none():
    budget = ReplanBudget(after_failure=0, in_a_row=0)
    assert not budget.spend(ran_steps=True, geometric=False)
    assert not budget.spend(ran_steps=True, geometric=True)
