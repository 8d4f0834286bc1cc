"""The shipped water-serving task (``domains/water_serving.yaml``, the real library in
``library/``) scaled to N cups, written as YAML and loaded through ``oacplan.oac``.

The shipped scene has six spots; the scaled scene keeps ``home`` where it is and lays
N + 4 spots on a 0.1 m grid over the table (within the library's arm reach, nearest
home first), cups on the first N of them, so for larger N some cups stand out of pour
reach of the bottle's home and the bottle (or the cups) must move: the ordering
decisions of ``domains/serve_far.yaml``, N times over.  The primitives' ``?from``
parameters make the ground task large: about N (N + 5)^2 ``place_cup`` operators.
"""

from __future__ import annotations

import math
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HOME = (0.55, -0.30)


def grid_spots() -> list[tuple[str, float, float]]:
    """Spots on a 0.1 m grid within arm reach [0.30, 0.80] m, nearest home first."""
    spots = []
    for i in range(6):
        for j in range(13):
            x, y = round(0.35 + 0.1 * i, 2), round(-0.6 + 0.1 * j, 2)
            if 0.31 <= math.hypot(x, y) <= 0.79 and math.dist((x, y), HOME) > 0.05:
                spots.append((x, y))
    spots.sort(key=lambda p: (round(math.dist(p, HOME), 6), p))
    return [(f"s{k:02d}", x, y) for k, (x, y) in enumerate(spots)]


def write_task(n: int, directory: Path) -> Path:
    """Write scene + task for ``n`` cups (n >= 1) into ``directory``; the task's path."""
    spots = grid_spots()[:n + 4]
    if not 1 <= n <= len(spots) - 4:
        raise ValueError(f"n: expected 1 to {len(grid_spots()) - 4} cups, got {n}")
    directory.mkdir(parents=True, exist_ok=True)
    scene = ["table:", "  size: [1.2, 1.4, 0.05]", "  center: [0.35, 0.0]", "locations:",
             f"  home: {{position: [{HOME[0]}, {HOME[1]}, 0.0], radius: 0.04}}"]
    scene += [f"  {name}: {{position: [{x}, {y}, 0.0], radius: 0.04}}"
              for name, x, y in spots]
    (directory / "scene.yaml").write_text("\n".join(scene) + "\n")
    cups = [f"cup{k}" for k in range(1, n + 1)]
    task = [f"name: water_serving_{n}", "scene: scene.yaml",
            f"library: {ROOT / 'library'}", "objects:",
            "  bottle: {type: bottle, at: home, contains: water}"]
    # the first n of the spots (four are left free)
    task += [f"  {cup}: {{type: cup, at: {spot[0]}}}"
             for cup, spot in zip(cups, spots, strict=False)]
    task += ["goal:"] + [f"  - (filled {cup})" for cup in cups]
    task += ["  - (at bottle home)", "  - hand_empty"]
    path = directory / f"water_serving_{n}.yaml"
    path.write_text("\n".join(task) + "\n")
    return path
