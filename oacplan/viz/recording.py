"""A Rerun recording being made: one timeline of simulated time, written whole.

A recording for a file is kept in memory and written when it is closed
(:func:`oacplan.outputs.write_whole`: a reader never sees half of it); one for the
viewer is streamed to a viewer spawned on this machine as it is made.  Only the
simulated time is a timeline (Rerun's wall-clock ``log_time`` and ``log_tick`` are
off) and the recording id is derived from what identifies the run, so the same run
gives the same recording -- the same entities, times and values; Rerun's own chunk and
row ids and the id of the layout (blueprint) it carries are drawn afresh each time.
"""

from __future__ import annotations

import json
import uuid
from pathlib import Path
from typing import Any

import numpy as np

from oacplan.outputs import write_whole
from oacplan.viz.layout import TIMELINE, blueprint
from oacplan.viz.sdk import rerun_sdk, viewer_executable

APPLICATION = "oacplan"
_NAMESPACE = uuid.UUID("6f1d7a8e-2f57-4c1e-9c55-0a4b7f3e2d10")     # oacplan recordings


def recording_id(identity: dict, source: str) -> str:
    """A recording id that the same run (``identity``: its start record, wall clock
    aside) made from the same ``source`` (``"run"``, ``"log"``) always gets."""
    text = json.dumps({k: v for k, v in identity.items() if k != "wall"}, sort_keys=True)
    return str(uuid.uuid5(_NAMESPACE, f"{source}:{text}"))


class Recording:
    """A recording stream with its sink.

    Parameters
    ----------
    target : Path or None
        The ``.rrd`` file written by :meth:`close`, or None to spawn a viewer and stream
        to it.
    identity : str
        The recording id (:func:`recording_id`).
    name : str
        The name the viewer shows.
    """

    def __init__(self, target: Path | None, identity: str, name: str):
        self.rr = rr = rerun_sdk()
        self.target = target
        self.stream = rr.RecordingStream(APPLICATION, recording_id=identity,
                                         send_properties=False)
        self.stream.set_log_time_enabled(False)
        self.stream.set_log_tick_enabled(False)
        self.memory = None
        if target is None:
            viewer = rr.Viewer.spawn(executable_path=viewer_executable(),
                                     hide_welcome_screen=True)
            self.stream.connect_grpc(viewer.url)
        else:
            self.memory = self.stream.memory_recording()
        self.stream.send_recording_name(name)
        self.stream.send_blueprint(blueprint(rr))
        self.stream.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)

    def log(self, time: float | None, entity: str, *archetypes: Any) -> None:
        """Log ``archetypes`` at ``entity`` at simulated ``time`` (None: static, for
        all time)."""
        if time is None:
            self.stream.log(entity, *archetypes, static=True)
            return
        self.stream.set_time(TIMELINE, duration=float(time))
        self.stream.log(entity, *archetypes)

    def columns(self, entity: str, times, columns: Any) -> None:
        """Send many rows of ``entity`` at once: ``columns`` (an archetype's
        ``.columns(...)``) at the simulated ``times``."""
        index = self.rr.TimeColumn(TIMELINE, duration=np.asarray(times, dtype=float))
        self.stream.send_columns(entity, indexes=[index], columns=columns)

    def close(self) -> None:
        """Finish the recording: write the file whole, or let the viewer have the rest."""
        self.stream.flush()
        if self.memory is not None and self.target is not None:
            memory = self.memory

            def write(path: Path) -> None:
                path.write_bytes(memory.drain_as_bytes())

            write_whole(self.target, write)
        self.stream.disconnect()
