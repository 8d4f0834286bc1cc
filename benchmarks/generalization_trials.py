"""The two kinds of generalized movement side by side, in the simulator (issue 5).

On the same grid of new poses, for the grasp and place of the cup and of the bottle:

- one demonstration with its goal moved by the object's (target's) displacement (Pastor,
  section II: ``library/demos/grasp_cup.csv``, ``place_cup.csv``, ``grasp_bottle.csv``,
  ``place_bottle.csv``);
- locally weighted regression over the demonstrations of the workspace grid at the
  perceived position (Ude, section 3: ``grasp_cup_0..18.csv``, ``place_cup_0..18.csv``
  over ``GRID``; ``grasp_bottle_0..10.csv``, ``place_bottle_0..10.csv`` over
  ``BOTTLE_GRID``).

Success is physical: the grasped cup is held and lifted 10 cm; the placed cup stands
upright on the table within 2 cm of the target, still held.  The miss is the hand's
distance from the grasp point when the fingers start to close (grasp) and the placed
cup's distance from the target (place), in mm.

Usage::

    python benchmarks/generalization_trials.py [--n 4] [--wide]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from oacplan.world.trials import Generalizers, grid_trials

DEMOS = Path(__file__).resolve().parents[1] / "library" / "demos"
# New poses among the demonstrations (oacplan.world.teacher.GRID: x 0.33-0.67,
# y -0.31-0.27; BOTTLE_GRID: x 0.42-0.66, y -0.30-0.15; the corner x + y / 2 > 0.727 m
# left out of both)
GRIDS = {"grasp_cup": ((0.36, 0.60), (-0.28, 0.12)),
         "place_cup": ((0.36, 0.60), (-0.28, 0.12)),
         "grasp_bottle": ((0.45, 0.63), (-0.27, 0.12)),
         "place_bottle": ((0.45, 0.63), (-0.27, 0.12))}
# --wide: 3-4 cm beyond the demonstrations on every side (extrapolation)
WIDE = {"grasp_cup": ((0.30, 0.64), (-0.34, 0.31)),
        "place_cup": ((0.30, 0.64), (-0.34, 0.31)),
        "grasp_bottle": ((0.38, 0.66), (-0.34, 0.19)),
        "place_bottle": ((0.38, 0.66), (-0.34, 0.19))}
LABELS = {"pastor": "one demo, goal moved (Pastor)", "ude": "LWR over the grid (Ude)"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=4, help="poses per axis (default 4)")
    parser.add_argument("--wide", action="store_true",
                        help="extend the grid 4 cm beyond the demonstrations (extrapolation)")
    args = parser.parse_args()
    generalizers = Generalizers(DEMOS)
    for primitive, (xs, ys) in (WIDE if args.wide else GRIDS).items():
        grid = [(x, y) for x in np.linspace(*xs, args.n) for y in np.linspace(*ys, args.n)]
        start = time.perf_counter()
        results = grid_trials(generalizers, primitive, grid)
        wall = time.perf_counter() - start
        print(f"{primitive}: {args.n} x {args.n} grid x {xs}, y {ys}  ({wall:.0f} s)")
        print(f"   {'kind':<32} {'success':>9} {'miss mm mean / max':>20}   failed at")
        for kind, outcomes in results.items():
            wins = sum(o.success for o in outcomes)
            miss = np.array([o.error_mm for o in outcomes])
            failed = " ".join(f"({o.xy[0]:.3f}, {o.xy[1]:.3f})" for o in outcomes
                              if not o.success) or "-"
            print(f"   {LABELS[kind]:<32} {wins:>4}/{len(outcomes):<4} "
                  f"{miss.mean():10.1f} / {miss.max():5.1f}   {failed}")


if __name__ == "__main__":
    main()
