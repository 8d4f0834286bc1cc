"""Where the planning tests find their inputs: the repository and the IPC tasks."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# shared/ stands beside the checkout (CI clones main next to a copy of it).
IPC = ROOT.parent / "shared" / "benchmarks" / "ipc"
if not IPC.is_dir():
    IPC = Path("/work/shared/benchmarks/ipc")
sys.path.insert(0, str(ROOT))  # the benchmarks package: task generators, peer planners
