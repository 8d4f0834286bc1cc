"""The shipped grasp demonstrations, generalized to new cup positions, grasp there."""

from pathlib import Path

import numpy as np
import pytest

from oacplan.world import ObjectSpec, World
from oacplan.world.gripper import reach_end
from oacplan.world.teacher import read_csv, read_grid
from oacplan.world.trials import (
    Generalizers,
    follow,
    grasp_succeeded,
    grid_trials,
    pastor_grasp,
    ude_grasp,
    ude_library,
)

DEMOS = Path(__file__).resolve().parents[2] / "library" / "demos"
DT = 1.0 / 240.0


@pytest.fixture(scope="module")
def single():
    return read_csv(DEMOS / "grasp_cup.csv")


@pytest.fixture(scope="module")
def library():
    return ude_library(read_grid(DEMOS))


def closing_point(samples):
    """Where the hand is when the fingers start to close."""
    return samples[0][reach_end(samples[4]) - 1]


def test_each_kind_reproduces_its_own_demonstrations(single, library):
    # Pastor: the demonstration's own goal gives the demonstration back
    np.testing.assert_allclose(closing_point(pastor_grasp(single, (0, 0), DT)),
                               [0.5, 0.0, 0.045], atol=1e-3)
    # Ude: at an example's query point the regression returns that example
    for demo in read_grid(DEMOS)[::4]:
        point = closing_point(ude_grasp(library, single, demo.query, DT))
        np.testing.assert_allclose(point, [*demo.query, 0.045], atol=1e-3)


@pytest.mark.parametrize("xy", [(0.46, 0.04), (0.54, -0.05)])
def test_both_kinds_close_near_a_new_grasp_point(single, library, xy):
    target = np.array([xy[0], xy[1], 0.045])
    for samples in (pastor_grasp(single, (xy[0] - 0.5, xy[1]), DT),
                    ude_grasp(library, single, xy, DT)):
        assert np.linalg.norm(closing_point(samples) - target) < 0.012


@pytest.mark.sim
@pytest.mark.parametrize("kind", ["pastor", "ude"])
def test_generalized_grasp_lifts_the_cup_at_a_new_pose(single, library, kind):
    xy = (0.54, 0.04)
    with World([ObjectSpec("cup", "cup", xy)]) as world:
        samples = (pastor_grasp(single, (xy[0] - 0.5, xy[1]), world.dt) if kind == "pastor"
                   else ude_grasp(library, single, xy, world.dt))
        follow(world, *samples)
        assert grasp_succeeded(world, "cup")


@pytest.mark.sim
@pytest.mark.parametrize("primitive, grid", [
    ("grasp_cup", [(0.45, -0.05), (0.55, 0.06)]),
    ("place_cup", [(0.45, 0.20), (0.56, 0.11)]),
])
def test_both_kinds_grasp_and_place_on_a_grid_of_new_poses(primitive, grid):
    # physical truth: the cup is held and lifted / stands upright at the spot, still held
    results = grid_trials(Generalizers(DEMOS), primitive, grid)
    for kind, outcomes in results.items():
        assert [o.xy for o in outcomes] == grid
        assert all(o.success for o in outcomes), (kind, outcomes)
        # a grasp closes within a finger's slack of the grasp point, a place within its radius
        assert max(o.error_mm for o in outcomes) < (12.0 if primitive == "grasp_cup" else 20.0)
    # LWR interpolates examples recorded around the pose: it misses by less than moving
    # one demonstration's goal (which drags its interior along only partly)
    assert max(o.error_mm for o in results["ude"]) < 2.0


@pytest.mark.sim
def test_the_bottle_grasp_away_from_home_needs_the_examples():
    # physical truth at a spot between the examples, 0.3 m from the bottle's home: LWR
    # over the bottle's grid closes on the bottle (held and lifted) within 2 mm; the home
    # demonstration with its goal moved drags its approach along only partly, and its
    # hand closes far off the grasp point (measured: 209 mm, the bottle pushed away)
    results = grid_trials(Generalizers(DEMOS), "grasp_bottle", [(0.45, -0.01)])
    ude, pastor = results["ude"][0], results["pastor"][0]
    assert ude.success and ude.error_mm < 2.0
    assert not pastor.success and pastor.error_mm > 10.0
