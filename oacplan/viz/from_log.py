"""A recording from a run log alone (``oacplan show LOG --rerun``).

A log has no link poses, no water and no commanded path; it has every record
(:mod:`.records`: the steps as spans, checks, collisions, replans, the plan), the TCP
path each step sampled (``step_end``'s ``path``: the measured TCP and the executed
paths), the clearance to the nearest obstacle at the same samples, and the obstacles
as perceived when each step started (``step_start``'s ``obstacle_poses``: drawn as
upright cylinders there from that time on).  Nothing else is read: the same log gives
the same recording.
"""

from __future__ import annotations

from pathlib import Path

from oacplan.viz import layout
from oacplan.viz.recording import Recording, recording_id
from oacplan.viz.records import RecordWriter
from oacplan.viz.scene import shape
from oacplan.viz.tracks import Track, points, scalars

OBSTACLE_COLOUR = (150, 150, 150, 255)


def record_log(records: list[dict], target: Path | None) -> Recording:
    """Write the recording of a run log's ``records`` to ``target`` (a ``.rrd`` path,
    or None: a spawned viewer); returns the closed recording."""
    start = records[0] if records and records[0]["record"] == "start" else {}
    name = Path(str(start.get("task", "run"))).stem
    recording = Recording(target, recording_id(start, "log"), name)
    writer = RecordWriter(recording)
    tcp = Track(layout.TCP_MEASURED, points)
    clearance = Track(layout.CLEARANCE, scalars)
    active = Track(layout.ACTIVE_STEP, scalars)
    recording.log(None, layout.TCP_MEASURED, recording.rr.Points3D.from_fields(
        radii=[0.006], colors=[layout.PATH_COLOURS["executed"]]))
    drawn: set[str] = set()
    for record in records:
        writer(record)
        if record["record"] == "step_start":
            _log_obstacles(recording, record, drawn)
        elif record["record"] == "step_end":
            for t, *position in record["path"]:
                tcp.add(t, [position])
                active.add(t, record["step"] + 1)
            for t, distance in record["clearance"]:
                clearance.add(t, distance)
    for track in (tcp, clearance, active):
        track.flush(recording)
    recording.close()
    return recording


def _log_obstacles(recording: Recording, record: dict, drawn: set[str]) -> None:
    """Each obstacle where the step saw it; its shape the first time it is seen."""
    rr, t = recording.rr, float(record["time"])
    for name, seen in record.get("obstacle_poses", {}).items():
        entity = layout.object_entity(name)
        if name not in drawn:
            recording.log(None, entity, shape(rr, "cylinder", (2 * seen["radius"],
                                                               seen["height"]),
                                              OBSTACLE_COLOUR, name))
            drawn.add(name)
        recording.log(t, entity, rr.Transform3D(translation=seen["position"]))

