"""The linter and the type checker pass on the tree, as configured in pyproject.toml
([tool.ruff], [tool.mypy]); both are pinned in the test extra."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def check(*command: str) -> None:
    """Run ``python -m COMMAND`` in the project root; its output is the failure message."""
    done = subprocess.run([sys.executable, "-m", *command], cwd=ROOT, capture_output=True,
                          text=True)
    assert done.returncode == 0, f"{' '.join(command)} exited {done.returncode}:\n" \
                                 f"{done.stdout}{done.stderr}"


def test_ruff_finds_nothing():
    check("ruff", "check", ".")


def test_mypy_finds_nothing():
    # its cache is the default .mypy_cache in the root (ignored by git): a run after a
    # small change takes seconds, the first one some tens of seconds
    check("mypy", "oacplan")
