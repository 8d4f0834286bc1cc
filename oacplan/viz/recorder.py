"""The recorder of a run: the control loop's ticks, the world's state and the run log's
records into one Rerun recording.

It is a recorder of the control loop (:mod:`oacplan.execution.recorders`) and a
listener of the run log (:meth:`oacplan.execution.runlog.RunLog.listen`): each record
is drawn as it is written (:mod:`.records`), so the log and the recording agree.  Per
control tick it keeps the measured and commanded TCP, the tracking error, the
clearance to the nearest obstacle and the nearest pair of points; at ``rate`` per
simulated second the world (:mod:`.world_state`); per step the taught path (the
demonstration, where it was taught) and the commanded path.  The rows are sent as
columns every ``flush_every`` simulated seconds (a spawned viewer follows the run) and
when the recorder is closed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from oacplan.execution.recorders import TickSample
from oacplan.viz import layout
from oacplan.viz.recording import Recording, recording_id
from oacplan.viz.records import RecordWriter
from oacplan.viz.scene import log_world
from oacplan.viz.tracks import Track, points, scalars, segments
from oacplan.viz.world_state import WorldSampler

RATE = 60.0             # world samples per simulated second
FLUSH_EVERY = 1.0       # simulated s between sends


class RunRecorder:
    """Records a run into ``target`` (a ``.rrd`` path, or None: a spawned viewer).

    Parameters
    ----------
    world : World
    log : RunLog
        Its records so far and from now on are recorded; its first is the run's
        ``start`` (the recording's identity).
    target : Path or None
    rate : float
        World samples per simulated second.
    flush_every : float
        Simulated seconds between sends.
    """

    def __init__(self, world, log, target: Path | None, rate: float = RATE,
                 flush_every: float = FLUSH_EVERY):
        start = log.records[0] if log.records else {}
        name = Path(str(start.get("task", "run"))).stem
        self.recording = Recording(target, recording_id(start, "run"), name)
        self.world = world
        self.every = max(1, int(round(1.0 / (rate * world.dt))))
        self.flush_every = flush_every
        self.ticks = 0
        self.world_state = WorldSampler(self.recording, world, log_world(self.recording,
                                                                          world))
        self.series = {entity: Track(entity, columns) for entity, columns in (
            (layout.TCP_MEASURED, points), (layout.TCP_COMMANDED, points),
            (layout.TRACKING, scalars), (layout.CLEARANCE, scalars),
            (layout.NEAREST, segments), (layout.ACTIVE_STEP, scalars))}
        self._style()
        self.records = RecordWriter(self.recording)
        self.commanded: list[np.ndarray] = []      # the running step's commanded path
        self.taught_drawn = -1                     # the last step whose taught path is drawn
        self.world_state.sample()
        self.next_flush = world.time + flush_every
        log.listen(self.record)

    def _style(self) -> None:
        rr, log = self.recording.rr, self.recording.log
        log(None, layout.TCP_MEASURED, rr.Points3D.from_fields(
            radii=[0.006], colors=[layout.PATH_COLOURS["executed"]]))
        log(None, layout.TCP_COMMANDED, rr.Points3D.from_fields(
            radii=[0.004], colors=[layout.PATH_COLOURS["commanded"]]))
        log(None, layout.NEAREST, rr.LineStrips3D.from_fields(
            radii=[0.002], colors=[layout.NEAREST_COLOUR]))

    def record(self, record: dict) -> None:
        """A run-log record, as it is written."""
        self.records(record)
        if record["record"] == "step_end":
            self._end_step(float(record["time"]))

    def tick(self, sample: TickSample) -> None:
        """One control tick (after its physics step)."""
        t = sample.time
        self.series[layout.TCP_MEASURED].add(t, sample.measured.position)
        if sample.commanded is not None:
            self.series[layout.TCP_COMMANDED].add(t, sample.commanded.position)
            self.series[layout.TRACKING].add(t, float(np.linalg.norm(
                sample.commanded.position - sample.measured.position)))
        nearest = sample.clearance
        if nearest is not None:
            self.series[layout.CLEARANCE].add(t, nearest.distance)
        self.series[layout.NEAREST].add(t, None if nearest is None else
                                        np.array([nearest.on_arm, nearest.on_obstacle]))
        self.series[layout.ACTIVE_STEP].add(t, 0 if sample.step is None else sample.step + 1)
        if sample.step is not None:
            self._in_step(sample)
        self.ticks += 1
        if self.ticks % self.every == 0:
            self.world_state.sample()
        if t >= self.next_flush:
            self.flush()
            self.next_flush = t + self.flush_every

    def _in_step(self, sample: TickSample) -> None:
        """The running step's taught path (drawn at its first tick) and commanded path."""
        n = self.records.steps - 1
        if sample.commanded is not None:
            self.commanded.append(sample.commanded.position)
        if sample.taught is not None and self.taught_drawn < n:
            self.recording.log(sample.time, layout.path_entity("taught", n),
                               self.recording.rr.LineStrips3D(
                                   [sample.taught], radii=0.0015,
                                   colors=[layout.PATH_COLOURS["taught"]]))
            self.taught_drawn = n

    def _end_step(self, time: float) -> None:
        """The ended step's commanded path, as one strip."""
        if len(self.commanded) > 1:
            self.recording.log(time, layout.path_entity("commanded", self.records.steps - 1),
                               self.recording.rr.LineStrips3D(
                                   [np.array(self.commanded)], radii=0.0015,
                                   colors=[layout.PATH_COLOURS["commanded"]]))
        self.commanded = []

    def flush(self) -> None:
        """Send the rows kept so far."""
        for track in [*self.series.values(), *self.world_state.tracks]:
            track.flush(self.recording)

    def close(self) -> None:
        """The world as it ends, every row sent; the file written whole."""
        if self.world.time > self.world_state.time:
            self.world_state.sample()
        self.flush()
        self.recording.close()
