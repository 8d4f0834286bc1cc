"""Where the planning tests find their inputs, all inside the repository: the project
root (the shipped task files) and the IPC tasks shipped in ``tests/data/ipc``."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
IPC = ROOT / "tests" / "data" / "ipc"
