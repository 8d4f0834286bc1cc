"""Fixtures of the execution tests (task-file helpers live in ``execution_tasks``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from execution_tasks import write_task


@pytest.fixture
def grasp_task(tmp_path) -> Path:
    """One step: grasp the cup at spot_a."""
    return write_task(tmp_path, "grasp_one", "  cup: {type: cup, at: spot_a}\n",
                      "  - (holding cup)\n")


@pytest.fixture
def move_task(tmp_path) -> Path:
    """Three steps: grasp the cup at spot_a, place it at spot_b, release it."""
    return write_task(tmp_path, "move_cup", "  cup: {type: cup, at: spot_a}\n",
                      "  - (at cup spot_b)\n  - hand_empty\n")
