"""Rerun recordings of a run (the optional extra ``oacplan[viz]``: ``rerun-sdk``).

>>> from oacplan.execution import RunOptions, run_task
>>> run_task("domains/pick_and_place.yaml", RunOptions(rerun="run.rrd"))  # doctest: +SKIP
>>> from pathlib import Path
>>> from oacplan.execution.logfile import read_log
>>> from oacplan.viz import record_log
>>> record_log(read_log("run.jsonl"), Path("from_log.rrd"))              # doctest: +SKIP

``rerun run.rrd`` opens a recording in the viewer.  Its one timeline, ``sim_time``, is
the simulated time of the run log's ``time``.  Entities (:mod:`.layout`):

=========================  ===========================================================
``world/table``            the table (top face z = 0); ``world/places``: named places
``world/arm/<link>``       each Panda link's collision mesh, moved by its pose
``world/objects/<name>``   each object's shape, moved by its exact pose
``world/water``            the water particles
``world/tcp/measured``     the TCP every control tick (``commanded``: what was sent)
``world/paths/<kind>/<n>`` the n-th step's ``taught`` (demonstration), ``commanded``
                           and ``executed`` (the log's sampled) TCP paths
``world/nearest``          the nearest arm-obstacle pair of points, every tick
``world/goals/<n>``        the n-th step's DMP goal while it runs
``world/collisions/<i>``   contact points
``plots/clearance``        the nearest obstacle's distance (m), every tick
``plots/tracking_error``   commanded - measured TCP position (m), every tick
``plots/step``             the active plan step + 1 (0 outside a movement), every tick
``plots/replans``          the replan count, at each replan
``steps/<n>``              the n-th step run, a span: step, primitive, action,
                           arguments, outcome (``running`` at its start)
``log/<kind>``             every run-log record, whole (``record``: its JSON) and as
                           one line of text
=========================  ===========================================================

A recording built from a log alone (:func:`record_log`) has the records, spans, goals,
collisions and executed paths, the TCP, clearance and active step at the log's samples
and the obstacles as each step perceived them; no arm, water, nearest points, tracking
error or commanded and taught paths.

Modules: :mod:`.sdk` (the SDK and where a recording goes), :mod:`.recording` (the
stream, written whole), :mod:`.layout`, :mod:`.records` (log records),
:mod:`.scene` (what is drawn once), :mod:`.world_state` (what moves),
:mod:`.tracks` (rows sent as columns), :mod:`.recorder` (a run as it runs),
:mod:`.from_log` (a run from its log).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from oacplan.viz.sdk import check_target, rerun_sdk

if TYPE_CHECKING:
    from oacplan.viz.from_log import record_log
    from oacplan.viz.recorder import RunRecorder

__all__ = ["RunRecorder", "check_target", "record_log", "rerun_sdk"]


def __getattr__(name: str):
    # The recorder and the log reader import the SDK: only when asked for.
    if name == "RunRecorder":
        from oacplan.viz.recorder import RunRecorder
        return RunRecorder
    if name == "record_log":
        from oacplan.viz.from_log import record_log
        return record_log
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
