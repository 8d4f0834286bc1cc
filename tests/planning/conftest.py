"""Shared fixtures of the planning tests."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
IPC = Path("/work/shared/benchmarks/ipc")
if not IPC.is_dir():
    IPC = ROOT.parent / "shared" / "benchmarks" / "ipc"
sys.path.insert(0, str(ROOT))  # the benchmarks package: task generators, peer planners


@pytest.fixture
def cli(monkeypatch, capsys):
    """Run ``oacplan plan ...`` in-process: (exit code, stdout, stderr)."""
    import oacplan.cli

    # Only this subcommand: the others belong to other parts of the project.
    monkeypatch.setattr(oacplan.cli, "SUBCOMMANDS", ["plan"])

    def run(*argv: str):
        code = oacplan.cli.main(["plan", *argv])
        out, err = capsys.readouterr()
        return code, out, err

    return run
