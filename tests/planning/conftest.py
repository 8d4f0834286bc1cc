"""Shared fixtures of the planning tests (paths live in ``planning_paths``)."""

from __future__ import annotations

import pytest


@pytest.fixture
def cli(capsys):
    """Run ``oacplan plan ...`` in-process: (exit code, stdout, stderr)."""
    import oacplan.cli

    def run(*argv: str):
        code = oacplan.cli.main(["plan", *argv])
        out, err = capsys.readouterr()
        return code, out, err

    return run
