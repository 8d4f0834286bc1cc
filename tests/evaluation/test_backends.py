"""Backends: the same records whichever backend and however many workers ran them;
a killed worker's run is run again; a run lost twice is reported, never dropped.

The runs are the cheapest there are: the shipped pick_and_place (3 steps, poses jittered,
a push) at two seeds, and six generated tasks planned in 3 steps.  The local backend's
tests run the first four; the comparison with Ray, all eight (where Ray is installed).
The worker killed mid-run runs water_serving, long enough to be still running when it is
killed.
"""

from __future__ import annotations

import multiprocessing
import os
import signal

import pytest

from oacplan.evaluation import (
    LocalBackend,
    RayBackend,
    RunSpec,
    TaskGenerator,
    shipped_runs,
    without_wall,
)
from oacplan.evaluation.backends import _Attempts

pytestmark = pytest.mark.sim
GENERATED = (6, 19, 24, 25, 58, 61)      # generated tasks planned in 3 steps


@pytest.fixture(scope="module")
def specs() -> list[RunSpec]:
    """Eight runs: pick_and_place at seeds 0 and 1, then the generated tasks, numbered
    0-7."""
    shipped = [s for s in shipped_runs(range(2), "push", randomize=True)
               if s.task == "pick_and_place"]
    generator = TaskGenerator()
    generated = [generator.generate(seed) for seed in GENERATED]
    assert all(len(task.plan) == 3 for task in generated)
    runs = [RunSpec(0, s.seed, s.task, s.file, None, s.perturb, s.randomize) for s in shipped]
    runs += [RunSpec(0, t.seed, t.name, f"tasks/{t.name}.yaml", t) for t in generated]
    return [RunSpec(k, s.seed, s.task, s.file, s.generated, s.perturb, s.randomize)
            for k, s in enumerate(runs)]


def _run(backend, specs: list[RunSpec], deliver=None) -> list[dict]:
    records: list[dict] = []

    def collect(record: dict) -> None:
        records.append(record)
        if deliver is not None:
            deliver(record)

    with backend:
        backend.run(specs, collect)
    return sorted(records, key=lambda r: r["run"])


@pytest.fixture(scope="module")
def two_workers(specs) -> list[dict]:
    return _run(LocalBackend(workers=2), specs[:4])


def test_two_workers_give_what_one_gives(specs, two_workers):
    one = _run(LocalBackend(workers=1), specs[1:3])
    assert [r["run"] for r in two_workers] == list(range(4))
    expected = [without_wall(r) for r in two_workers[1:3]]
    assert [without_wall(r) for r in one] == expected
    executed = [r for r in two_workers if r["steps"]]
    assert executed and all(r["wall"]["attempts"] == 1 for r in two_workers)
    # a run's record is the run's: pick_and_place runs, with its three steps at least
    assert all(r["steps"] >= 3 for r in two_workers if r["task"] == "pick_and_place")


def test_a_killed_worker_is_run_again(specs):
    """The first record to arrive (pick_and_place's, 3 steps) kills the worker of the
    other run, water_serving (6 steps, some 6 s longer: still running then, whatever the
    machine's speed); that run runs again and gives the record an undisturbed run gives."""
    killed: list[int] = []

    def kill_the_others(record: dict) -> None:
        if not killed:
            for child in multiprocessing.active_children():
                killed.append(child.pid)
                os.kill(child.pid, signal.SIGKILL)

    serving = next(s for s in shipped_runs(range(1)) if s.task == "water_serving")
    pair = [specs[0], RunSpec(1, serving.seed, serving.task, serving.file)]
    records = _run(LocalBackend(workers=2), pair, kill_the_others)
    assert len(killed) == 1
    again = [r for r in records if r["wall"]["attempts"] == 2]
    assert len(records) == 2 and [r["run"] for r in again] == [1]
    undisturbed = _run(LocalBackend(workers=1), pair[1:])
    assert without_wall(again[0]) == without_wall(undisturbed[0])


def test_a_run_lost_twice_is_reported_as_such(specs):
    attempts, delivered = _Attempts(specs[:1]), []
    spec = attempts.next()
    attempts.died(spec, "the worker was killed by SIGKILL", delivered.append)
    assert not delivered and attempts.next() == spec       # tried again
    attempts.died(spec, "the worker was killed by SIGKILL", delivered.append)
    assert not attempts.queue and len(delivered) == 1
    lost = delivered[0]
    assert lost["failure"] == "worker lost" and not lost["success"]
    assert lost["wall"]["attempts"] == 2 and lost["task"] == spec.task


def test_ray_gives_what_local_workers_give(specs, two_workers):
    """Ray's workers run one run after another; the local backend, each in a fresh
    process: the records of the eight runs are the same."""
    pytest.importorskip("ray")
    local = two_workers + _run(LocalBackend(workers=2), specs[4:])
    records = _run(RayBackend(workers=2), specs)
    assert [without_wall(r) for r in records] == [without_wall(r) for r in local]
