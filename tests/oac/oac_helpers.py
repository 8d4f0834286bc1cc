"""Helpers of the OAC tests: a scratch copy of the shipped library and scene, and a way
to find where a text sits in a file (the independent truth for error positions)."""

from __future__ import annotations

import shutil
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LIBRARY = ROOT / "library"
DOMAINS = ROOT / "domains"
SCENE = ROOT / "sim" / "scenes" / "table.yaml"

BASE_TASK = textwrap.dedent("""\
    name: probe
    scene: scene.yaml
    library: library
    objects:
      bottle: {type: bottle, at: home, contains: water}
      cup1: {type: cup, at: spot_a}
      cup2: {type: cup, position: [0.65, -0.04]}
    goal:
      - (filled cup1)
      - (at bottle home)
    """)


def where(text: str, needle: str, nth: int = 0) -> tuple[int, int]:
    """1-based line and column of the ``nth`` occurrence of ``needle`` in ``text``."""
    index = -1
    for _ in range(nth + 1):
        index = text.index(needle, index + 1)
    line = text.count("\n", 0, index) + 1
    return line, index - (text.rfind("\n", 0, index) + 1) + 1


class Workspace:
    """A temporary folder with ``library/``, ``objects/`` and ``scene.yaml`` copied from the
    project."""

    def __init__(self, root: Path):
        self.root = root
        shutil.copytree(LIBRARY, root / "library")
        shutil.copytree(SCENE.parents[1] / "objects", root / "objects")
        scene = SCENE.read_text()
        assert scene.count("objects: ../objects") == 1
        (root / "scene.yaml").write_text(scene.replace("objects: ../objects", "objects: objects"))

    def write(self, relative: str, text: str) -> Path:
        path = self.root / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        return path

    def edit(self, relative: str, old: str, new: str) -> tuple[Path, str]:
        """Replace ``old`` (which must occur once) by ``new`` in a copied file."""
        path = self.root / relative
        text = path.read_text()
        assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times in {relative}"
        text = text.replace(old, new)
        path.write_text(text)
        return path, text
