"""Short task files for the execution tests (the shipped scene and library)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def write_task(directory: Path, name: str, objects: str, goal: str, extra: str = "") -> Path:
    path = directory / f"{name}.yaml"
    path.write_text(f"name: {name}\nscene: {ROOT / 'sim/scenes/table.yaml'}\n"
                    f"library: {ROOT / 'library'}\nobjects:\n{objects}goal:\n{goal}{extra}",
                    encoding="utf-8")
    return path
