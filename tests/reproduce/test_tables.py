"""Behavioural check against the paper: the default library's errors on Ude's two
experiments (full setup, the default local-quadratic model only) are at or below the
paper's locally weighted regression figures; the rankings the paper reports hold."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.reproduce import reaching, throwing


@pytest.fixture(scope="module")
def reach():
    return reaching.measure(models=("quadratic",))


@pytest.fixture(scope="module")
def throw():
    return throwing.measure(models=("quadratic",))


def test_reaching_at_or_below_table_1(reach):
    ours = reach["results"]["quadratic"]
    for stat in ("average", "max"):
        assert np.all(np.array(ours[stat]) <= reaching.PAPER_LWR[stat]), (stat, ours[stat])
    # The aim: half the paper's average joint error.
    assert ours["average"][0] <= 0.5 * reaching.PAPER_LWR["average"][0]


def test_one_dmp_is_an_order_of_magnitude_worse_as_in_table_2(reach):
    ours, single = reach["results"]["quadratic"], reach["results"]["single"]
    assert single["average"][0] > 10 * ours["average"][0]
    assert single["average"][0] > reaching.PAPER_SINGLE["average"][0] / 2
    # The goal map still brings the single DMP to the target (Table 2's final errors).
    assert single["average"][2] <= reaching.PAPER_SINGLE["average"][2]


def test_throwing_at_or_below_tables_3_and_4(throw):
    dmp, spline = throw["dmp"]["quadratic"], throw["spline"]["quadratic"]
    for stat in ("average", "max"):
        assert np.all(np.array(dmp[stat]) <= throwing.PAPER_DMP[stat]), (stat, dmp[stat])
        assert np.all(np.array(spline[stat]) <= throwing.PAPER_SPLINE[stat]), stat
    # Section 4.2: Euler integration is markedly worse than Adams-Bashforth-Moulton.
    assert dmp["average"][2] > 5 * dmp["average"][0]
