"""A bottle the taught diagonal grasp cannot reach past a cup is taken from the right:
the planner chooses grasp_from_right where every approach of the diagonal is predicted
blocked, sets the bottle down from the right (held_from_right admits no other place),
and the simulator agrees: the bottle ends where the goal puts it, the cup stands where
it stood, nothing touched."""

from __future__ import annotations

import numpy as np
import pytest

from execution_tasks import taken_another_way, write_task
from oacplan.execution import RunOptions, run_task
from oacplan.world.frames import z_axis

pytestmark = pytest.mark.sim

# the bottle at spot_g, a cup 0.22 m to its near left: on the diagonal's way in, link 7
# passes through it (16 mm), and no turn of it gets past (tuning seed 152 of the task
# generator put the cup 3 cm further out, where the diagonal's hand, steered off the
# grasp point, grazes the bottle 5 mm or less on its way back and gets through)
BEHIND = ("  cup1: {type: cup, position: [0.61, 0.0]}\n"
          "  bottle: {type: bottle, at: spot_g}\n")
GOAL = "  - (at bottle spot_e)\n  - (at cup1 cup1_stands)\n  - hand_empty\n"


def test_a_bottle_behind_a_cup_is_taken_from_the_right(tmp_path):
    task = write_task(tmp_path, "behind", BEHIND, GOAL)
    # the bottle stands at spot_e, the cup where it stood, the hand empty
    starts = taken_another_way(run_task(task, RunOptions(seed=0)), "grasp_bottle",
                               ["grasp_from_right_bottle", "place_from_right_bottle",
                                "release"])
    # the hand came in from the right: pointing along +y (and +x) when the fingers closed
    approach = z_axis(np.array(starts[0]["goal"]["quaternion"]))
    assert approach[1] > 0.5 and abs(approach[2]) < 0.2
