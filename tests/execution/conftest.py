"""Short task files for the execution tests (the shipped scene and library)."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def write_task(directory: Path, name: str, objects: str, goal: str, extra: str = "") -> Path:
    path = directory / f"{name}.yaml"
    path.write_text(f"name: {name}\nscene: {ROOT / 'sim/scenes/table.yaml'}\n"
                    f"library: {ROOT / 'library'}\nobjects:\n{objects}goal:\n{goal}{extra}",
                    encoding="utf-8")
    return path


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
