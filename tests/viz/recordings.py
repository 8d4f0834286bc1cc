"""Reading a recording back with the Rerun SDK (``rerun.chunk.RrdReader``), and the
tasks the recording tests run."""

from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


@dataclass
class Rows:
    """One entity's rows: their simulated times (s; None for static rows) and each
    component's value per row, in time order (static rows first)."""

    times: list = field(default_factory=list)
    columns: dict = field(default_factory=lambda: defaultdict(list))

    def column(self, name: str) -> list:
        """The values of the component whose column name ends with ``name``, one per
        row that has it."""
        matches = [k for k in self.columns if k == name or k.endswith(":" + name)]
        assert len(matches) == 1, (name, list(self.columns))
        return [v for v in self.columns[matches[0]] if v is not None]

    def timed(self, name: str) -> list[tuple[float, object]]:
        """(time, value) of the component ``name`` in its rows with a time."""
        key = next(k for k in self.columns if k == name or k.endswith(":" + name))
        return [(t, v) for t, v in zip(self.times, self.columns[key], strict=True)
                if t is not None and v is not None]


def read_recording(path) -> dict[str, Rows]:
    """Every entity of the recording in ``path`` (its first recording store), by path
    without the leading ``/``."""
    from rerun.chunk import RrdReader

    raw: dict[str, list] = defaultdict(list)
    for chunk in RrdReader(str(path)).stream().to_chunks():
        batch = chunk.to_record_batch()
        names = [n for n in batch.schema.names if n not in ("rerun.controls.RowId", "sim_time")]
        times = [None] * batch.num_rows if chunk.is_static else \
            [t / 1e9 for t in batch.column("sim_time").cast("int64").to_pylist()]
        values = {n: batch.column(n).to_pylist() for n in names}
        for i, t in enumerate(times):
            raw[chunk.entity_path.lstrip("/")].append((t, {n: values[n][i] for n in names}))
    entities = {}
    for entity, rows in raw.items():
        rows.sort(key=lambda row: -np.inf if row[0] is None else row[0])
        out = Rows()
        names = {n for _, components in rows for n in components}
        for t, components in rows:
            out.times.append(t)
            for name in names:
                out.columns[name].append(components.get(name))
        entities[entity] = out
    return entities


def stores(path) -> list[tuple[str, str, str]]:
    """(kind, application id, recording id) of each store in the file."""
    from rerun.chunk import RrdReader

    reader = RrdReader(str(path))
    return [(s.kind, s.application_id, s.recording_id)
            for s in [*reader.recordings(), *reader.blueprints()]]


def logged_records(entities: dict[str, Rows]) -> list[tuple[float, dict]]:
    """The run-log records the recording holds (``log/<kind>``) with the time each is
    logged at, ordered by time and then by content (records at one time are in no
    order across kinds)."""
    found = []
    for entity, rows in entities.items():
        if entity.startswith("log/"):
            found += [(t, json.loads(v[0])) for t, v in rows.timed("record")]
    return sorted(found, key=lambda item: (item[0], json.dumps(item[1], sort_keys=True)))


def by_time(records: list[dict]) -> list[dict]:
    """Log records in the order :func:`logged_records` gives."""
    return sorted(records, key=lambda r: (r["time"], json.dumps(r, sort_keys=True)))


def time_range(entities: dict[str, Rows]) -> tuple[float, float]:
    times = [t for rows in entities.values() for t in rows.times if t is not None]
    return min(times), max(times)


def write_task(directory: Path, name: str, objects: str, goal: str) -> Path:
    """A task on the shipped scene and library."""
    path = directory / f"{name}.yaml"
    path.write_text(f"name: {name}\nscene: {ROOT / 'sim/scenes/table.yaml'}\n"
                    f"library: {ROOT / 'library'}\nobjects:\n{objects}goal:\n{goal}",
                    encoding="utf-8")
    return path
