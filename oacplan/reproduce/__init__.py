"""Reproductions of the papers' experiments: each prints the paper's figures beside ours.

:data:`EXPERIMENTS` maps a name to ``"module:function"``; the function takes
``plot_dir`` (a directory for PNG figures, or None) and returns a
:class:`~oacplan.reproduce._report.Report`.  Modules are imported only when run, so
listing the experiments costs nothing.  To add one, add its entry here.
"""

from __future__ import annotations

import importlib
from pathlib import Path

from ._report import Report, Row, Table

EXPERIMENTS: dict[str, str] = {
    "reaching": "oacplan.reproduce.reaching:run",      # Ude Tables 1-2
    "throwing": "oacplan.reproduce.throwing:run",      # Ude Tables 3-4
    "mirroring": "oacplan.reproduce.mirroring:run",    # Pastor Fig. 2
    "square": "oacplan.reproduce.square:run",          # Pastor Fig. 5
}


def run(name: str, plot_dir: str | Path | None = None) -> Report:
    """Run the experiment ``name`` (a key of :data:`EXPERIMENTS`)."""
    if name not in EXPERIMENTS:
        raise ValueError(f"name: expected one of {', '.join(sorted(EXPERIMENTS))}, got {name!r}")
    module, function = EXPERIMENTS[name].split(":")
    return getattr(importlib.import_module(module), function)(
        plot_dir=None if plot_dir is None else Path(plot_dir))


__all__ = ["EXPERIMENTS", "Report", "Row", "Table", "run"]
