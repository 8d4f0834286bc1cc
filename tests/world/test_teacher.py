"""The teacher's demonstrations: seeded, physically checked, learnable by the DMP core."""

import numpy as np
import pytest

from oacplan.dmp import CartesianDMP
from oacplan.world.teacher import RATE, Teacher, read_csv, write_csv

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def release():
    return Teacher(seed=3).release("release")


def test_same_seed_same_demonstration(release):
    again = Teacher(seed=3).release("release")
    assert np.array_equal(release.position, again.position)
    other = Teacher(seed=4).release("release")
    assert not np.array_equal(release.position, other.position)


def test_recorded_at_480_hz_with_unit_quaternions_and_the_gripper(release):
    np.testing.assert_allclose(np.diff(release.t), 1.0 / RATE, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(release.orientation, axis=1), 1.0, atol=1e-9)
    assert np.all(np.sum(release.orientation[1:] * release.orientation[:-1], axis=1) > 0)
    assert release.gripper[0] < 0.06 and release.gripper[-1] > 0.075    # it opened


def test_csv_round_trip_and_bad_files(release, tmp_path):
    path = tmp_path / "release.csv"
    write_csv(path, release)
    back = read_csv(path)
    np.testing.assert_allclose(back.position, release.position, atol=1e-6)
    np.testing.assert_allclose(back.gripper, release.gripper, atol=1e-6)
    (tmp_path / "bad.csv").write_text("t,x,y\n0,1,2\n")
    with pytest.raises(ValueError, match="bad.csv: expected the header"):
        read_csv(tmp_path / "bad.csv")


def test_a_dmp_learned_from_the_demonstration_reproduces_it(release):
    dmp = CartesianDMP.learn(release.t, release.position, release.orientation,
                             release.gripper[:, None])
    path = dmp.rollout(dt=1.0 / RATE)
    n = min(len(path.t), len(release.t))
    error = np.linalg.norm(path.position[:n] - release.position[:n], axis=1)
    assert error.max() < 2e-3


def test_a_demonstration_that_bumps_the_table_is_refused():
    # a level approach at half the cup's height rests the wrist on the table (measured)
    with pytest.raises(RuntimeError, match=r"arm links \[5, 6\] touched the table"):
        Teacher(seed=0).grasp("cup", (0.5, 0.0), [0.0, -1.0, 0.0], "level")


def test_the_shipped_demonstrations_are_the_seeded_teachers(tmp_path):
    # the first recording of each of record_library's teachers, byte for byte
    from pathlib import Path

    from oacplan.world.teacher import APPROACH, BOTTLE_FROM_RIGHT, BOTTLE_GRID, GRID, SINGLE
    shipped = Path(__file__).resolve().parents[2] / "library" / "demos"
    for teacher, kind, xy, approach, name in (
            (Teacher(0), "cup", SINGLE["grasp_cup"], APPROACH["cup"], "grasp_cup"),
            (Teacher(1), "cup", GRID[0], APPROACH["cup"], "grasp_cup_0"),
            (Teacher(2), "bottle", BOTTLE_GRID[0], APPROACH["bottle"], "grasp_bottle_0"),
            (Teacher(5), "bottle", BOTTLE_GRID[0], BOTTLE_FROM_RIGHT,
             "grasp_bottle_from_right_0")):
        recorded = teacher.grasp(kind, xy, approach, name)
        write_csv(tmp_path / f"{name}.csv", recorded)
        again, taught = read_csv(tmp_path / f"{name}.csv"), read_csv(shipped / f"{name}.csv")
        # the same recording up to the physics' rounding on another CPU: two machines'
        # recordings differ by up to 3e-5 once the fingers touch the bottle (1e-6
        # before), so 0.2 mm and 2e-4 of a unit quaternion (0.02 degrees), far below the
        # DMP's fit error (2 mm) and any change to the teacher's script
        np.testing.assert_array_equal(again.t, taught.t)
        for field in ("position", "orientation", "gripper"):
            np.testing.assert_allclose(getattr(again, field), getattr(taught, field),
                                       rtol=0.0, atol=2e-4, err_msg=f"{name}: {field}")
