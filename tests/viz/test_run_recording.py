"""A recording of a run, read back with the Rerun SDK, holds what the run log says: every
record, the run's time range, every step as a span with its outcome, every replan; and
its geometry agrees with the simulator's own readings (short physical runs)."""

from __future__ import annotations

import numpy as np
import pytest

from oacplan.execution import RunOptions, run_task
from oacplan.execution.logfile import read_log
from oacplan.execution.perturb import Fault
from oacplan.world.frames import to_matrix
from recordings import ROOT, by_time, logged_records, read_recording, time_range, write_task

pytest.importorskip("rerun")
pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def replanned(tmp_path_factory):
    """Carry a cup from spot_a to spot_b past a fixed ball; after the release someone
    moves the cup to spot_d: the check fails, the run replans and brings it back (6
    steps, 1 replan)."""
    folder = tmp_path_factory.mktemp("replanned")
    task = write_task(folder, "move_cup", "  cup: {type: cup, at: spot_a}\n"
                      "  ball: {type: ball, position: [0.40, 0.05], size: [0.05], mass: 0.0}\n",
                      "  - (at cup spot_b)\n  - hand_empty\n")
    fault = Fault("move", step=2, at=0.9, target="cup", offset=(0.13, 0.02))
    log, recording = folder / "run.jsonl", folder / "run.rrd"
    result = run_task(task, RunOptions(seed=0, faults=[fault], log=log, rerun=recording))
    assert result.success and result.replans == 1, result.reason
    return read_log(log), read_recording(recording)


def test_the_recording_holds_every_record_of_the_log(replanned):
    records, entities = replanned
    held = logged_records(entities)
    assert [r for _, r in held] == by_time(records)
    for t, record in held:          # each at its own simulated time (ns on the timeline)
        assert t == pytest.approx(record["time"], abs=1e-9)


def test_its_time_range_is_the_logs(replanned):
    records, entities = replanned
    first, last = time_range(entities)
    assert first == pytest.approx(records[0]["time"], abs=1e-6)     # the start record
    assert last == pytest.approx(records[-1]["time"], abs=1e-6)     # done
    assert records[-1]["record"] == "done"


def test_every_step_is_a_span_with_its_primitive_and_outcome(replanned):
    records, entities = replanned
    starts = [r for r in records if r["record"] == "step_start"]
    ends = [r for r in records if r["record"] == "step_end"]
    assert len(starts) == len(ends) == 6
    spans = sorted(e for e in entities if e.startswith("steps/"))
    assert spans == [f"steps/{n}" for n in range(6)]
    for n, (start, end) in enumerate(zip(starts, ends, strict=True)):
        span = entities[f"steps/{n}"]
        assert span.times == pytest.approx([start["time"], end["time"]], abs=1e-9)
        assert span.column("outcome") == [["running"], [end["outcome"]]]
        assert span.column("primitive") == [[start["primitive"]]] * 2
        assert span.column("step") == [[start["step"]]] * 2
        assert span.column("arguments") == [[" ".join(start["arguments"])]] * 2


def test_every_replan_is_marked(replanned):
    records, entities = replanned
    replans = [r for r in records if r["record"] == "replan"]
    marks = entities["plots/replans"].timed("scalars")
    assert [t for t, _ in marks] == pytest.approx([r["time"] for r in replans], abs=1e-9)
    assert [count for _, count in marks] == [[r["count"]] for r in replans]
    lines = entities["log/replan"].column("text")
    assert lines == [[f"replan {r['count']}: {r['reason']}"] for r in replans]


def test_the_arm_and_every_object_are_there_for_the_whole_run(replanned):
    records, entities = replanned
    first, last = records[0]["time"], records[-1]["time"]
    links = [e for e in entities if e.startswith("world/arm/")]
    assert len(links) == 11                     # base, 7 links, hand, two fingers
    for entity in [*links, "world/objects/cup"]:
        times = [t for t in entities[entity].times if t is not None]
        if entity == "world/arm/link0":         # the base is fixed: placed once
            assert not times
            continue
        assert min(times) == pytest.approx(first) and max(times) == pytest.approx(last)
        assert max(np.diff(times)) < 1.0 / 60 + 1e-6        # 60 samples a second


def test_link_poses_agree_with_the_measured_tcp(replanned):
    # The TCP is read from PyBullet's TCP link, the hand's pose from its inertial frame:
    # seen from the recorded hand frame, the recorded TCP must stand still whatever the
    # hand does -- which it only does if the poses' quaternions are read as Rerun
    # means them (x, y, z, w).
    _, entities = replanned
    hand = entities["world/arm/hand"]
    tcp = dict(entities["world/tcp/measured"].timed("positions"))
    offsets = []
    for (t, position), (_, quaternion) in zip(hand.timed("translation"),
                                              hand.timed("quaternion"), strict=True):
        if t not in tcp:            # the world as the recorder began, before a tick
            continue
        x, y, z, w = quaternion[0]
        offsets.append(to_matrix([w, x, y, z]).T @ (np.array(tcp[t][0]) - position[0]))
    offsets = np.array(offsets)
    assert len(offsets) > 500 and np.ptp(offsets, axis=0).max() < 2e-4   # m: float32
    turned = [q[0] for _, q in hand.timed("quaternion")]
    assert np.ptp(np.array(turned), axis=0).max() > 0.3     # the hand did turn


def test_clearance_and_path_agree_with_the_logs_samples(replanned):
    records, entities = replanned
    clearance = dict(entities["plots/clearance"].timed("scalars"))
    tcp = dict(entities["world/tcp/measured"].timed("positions"))
    times = np.array(sorted(tcp))
    ends = [r for r in records if r["record"] == "step_end"]
    assert sum(len(r["clearance"]) for r in ends) > 100
    for end in ends:
        for t, distance in end["clearance"]:    # logged at 4 decimals of time, 5 of m
            near = min(clearance, key=lambda s: abs(s - t))
            assert abs(near - t) < 1e-4 and clearance[near][0] == pytest.approx(
                distance, abs=6e-6)
        for t, *position in end["path"]:
            near = times[np.argmin(abs(times - t))]
            assert np.allclose(tcp[near][0], position, atol=6e-5)


def test_each_step_has_its_taught_commanded_and_executed_path(replanned):
    records, entities = replanned
    ends = [r for r in records if r["record"] == "step_end"]
    for n, end in enumerate(ends):
        for kind in ("taught", "commanded", "executed"):
            strips = entities[f"world/paths/{kind}/{n}"].column("strips")
            assert len(strips) == 1 and len(strips[0][0]) > 10
        executed = np.array(entities[f"world/paths/executed/{n}"].column("strips")[0][0])
        assert np.allclose(executed, np.array(end["path"])[:, 1:], atol=1e-6)


def test_a_recording_of_water_serving_holds_every_record_and_the_water(tmp_path):
    # The acceptance: the shipped task, recorded.  Every record of its log is in the
    # recording; and the water drawn there, read against the cups drawn there, fills
    # the cups the simulator's own check found filled.
    log, recording = tmp_path / "ws.jsonl", tmp_path / "ws.rrd"
    result = run_task(ROOT / "domains/water_serving.yaml",
                      RunOptions(seed=0, log=log, rerun=recording))
    assert result.success, result.reason
    records, entities = read_log(log), read_recording(recording)
    assert [r for _, r in logged_records(entities)] == by_time(records)
    for name in ("bottle", "cup1", "cup2", "cup3"):
        assert f"world/objects/{name}" in entities
    assert time_range(entities) == pytest.approx((records[0]["time"], records[-1]["time"]),
                                                 abs=1e-6)
    water = entities["world/water"].timed("positions")
    assert all(len(points) == 40 for _, points in water)
    end_time, particles = water[-1]
    assert end_time == pytest.approx(records[-1]["time"])
    particles = np.array(particles)
    done = records[-1]
    for cup in ("cup1", "cup2", "cup3"):
        rows = entities[f"world/objects/{cup}"]
        position = np.array(rows.timed("translation")[-1][1][0])
        x, y, z, w = rows.timed("quaternion")[-1][1][0]
        radius, height = rows.column("radii")[0][0], rows.column("lengths")[0][0]
        local = (particles - position) @ to_matrix([w, x, y, z])
        inside = (np.hypot(local[:, 0], local[:, 1]) < radius) & (local[:, 2] > 0) & \
            (local[:, 2] < height)
        assert done["goal"][f"(filled {cup})"] is True
        assert inside.sum() >= 6, cup           # the task's share: 6 of 40
