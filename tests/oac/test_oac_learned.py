"""A primitive's movement as one executable Cartesian DMP: demo, saved dmp, or examples."""

from __future__ import annotations

import io
import re
import shutil
import zipfile
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from oac_helpers import LIBRARY, where
from oacplan.dmp import CartesianDMP
from oacplan.errors import InputError
from oacplan.oac import learned_examples, load_library
from oacplan.oac.demonstration import read_demonstration
from oacplan.oac.learn import learn_examples, learn_movement
from oacplan.oac.learned import LearnedMovement
from oacplan.world.teacher import BOTTLE_GRID, BOTTLE_OUTER
from test_oac_learn import snapshot

GRASP_HEIGHT = 0.045      # m: the teacher grasps a cup at half its 9 cm height


@pytest.fixture(scope="module")
def grasp_cup():
    return LearnedMovement(load_library(LIBRARY).variants["grasp_cup"].movement)


def closing_point(demo):
    """Where the hand is when the fingers start to close."""
    closing = np.flatnonzero(demo.gripper < demo.gripper[0] - 0.002)[0]
    return demo.position[closing - 1]


def test_examples_reproduce_themselves_at_their_query_points(grasp_cup):
    assert grasp_cup.query_size == 2
    for example in grasp_cup.movement.examples[::2]:
        recorded = read_demonstration(example.file)
        # a perceived position has a z: the leading coordinates are the query
        generalized = grasp_cup.reference([*example.query, 0.0])
        # LWR is a regression: with a kernel wider than the examples' spacing it blends
        # the neighbours' paths (their via points vary by 5 mm, their tempo by 10 %), but
        # where the fingers close and where the movement ends are the example's
        assert abs(generalized.t[-1] / recorded.t[-1] - 1.0) < 0.05   # tau, eq. 12
        np.testing.assert_allclose(generalized.position[-1], recorded.position[-1], atol=5e-4)
        np.testing.assert_allclose(closing_point(generalized), closing_point(recorded),
                                   atol=2e-3)
        assert abs(generalized.orientation[-1] @ recorded.orientation[-1]) > 1 - 1e-6

@pytest.mark.parametrize("xy", [(0.46, 0.04), (0.55, -0.05), (0.44, -0.06)])
def test_examples_generalize_to_the_grasp_point_between_them(grasp_cup, xy):
    dmp = grasp_cup.dmp(xy)
    assert isinstance(dmp, CartesianDMP)
    np.testing.assert_allclose(closing_point(grasp_cup.reference(xy)), [*xy, GRASP_HEIGHT],
                               atol=2e-3)


def test_a_single_demonstration_or_its_saved_dmp(workspace):
    library = workspace.root / "library"
    movement = load_library(library).variants["pour"].movement
    demo = read_demonstration(movement.demo)
    learned = LearnedMovement(movement)
    direct = CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None])
    # the shipped DMP was fitted on another machine: equal to the fit here up to the
    # rounding of a least-squares solve (1e-12 relative seen between BLAS kernels)
    weights = direct.linear.weights
    np.testing.assert_allclose(learned.dmp().linear.weights, weights, rtol=0.0,
                               atol=1e-9 * np.abs(weights).max())
    np.testing.assert_array_equal(learned.reference().position, demo.position)
    assert learned.query_size is None and learned.dmp([1.0, 2.0]) is learned.dmp()
    # the saved DMP is used, with its own basis
    learn_movement(movement.demo, library, "pour", n_basis=20)
    movement = load_library(library).variants["pour"].movement
    assert LearnedMovement(movement).dmp().linear.n_basis == 20


def test_bad_queries_and_dmp_files(grasp_cup, workspace):
    with pytest.raises(ValueError, match="query: this movement is generalized from examples"):
        grasp_cup.dmp()
    with pytest.raises(ValueError, match="query: expected at least 2 finite coordinates"):
        grasp_cup.dmp([0.5])
    path = workspace.root / "library" / "dmps" / "pour.npz"
    path.write_bytes(b"PK\x03\x04 a truncated archive")
    movement = load_library(workspace.root / "library").variants["pour"].movement
    text = (workspace.root / "library" / "primitives" / "pour.yaml").read_text()
    line, column = where(text, "../dmps/pour.npz")
    with pytest.raises(InputError, match=rf"pour.yaml:{line}:{column}: movement: DMP file "
                                         r".*pour.npz: cannot be read"):
        LearnedMovement(movement)


BOTTLE_DMP = "../dmps/grasp_bottle.npz"
BOTTLE_EXAMPLES = len(BOTTLE_GRID) + len(BOTTLE_OUTER)      # the shipped bottle grasp's


def three_bottle_examples(workspace) -> Path:
    """The workspace's bottle grasp cut to its first three examples (its file, learned
    from all of them, no longer matches); returns the primitive file."""
    path = workspace.root / "library" / "primitives" / "grasp.yaml"
    text = path.read_text()
    for k in range(3, BOTTLE_EXAMPLES):
        line = next(ln for ln in text.splitlines(keepends=True)
                    if f"grasp_bottle_{k}.csv" in ln)
        text = text.replace(line, "")
    path.write_text(text)
    return path


def assert_same_dmp(a: CartesianDMP, b: CartesianDMP, exact: bool = False) -> None:
    for key, value in a.parameters().items():
        other = b.parameters()[key]
        if exact or not isinstance(value, np.ndarray):
            np.testing.assert_array_equal(other, value, err_msg=key)
        else:     # learned on another machine: its rounding (1e-12 relative seen)
            np.testing.assert_allclose(other, value, rtol=0.0,
                                       atol=1e-9 * max(1.0, np.abs(value).max()), err_msg=key)


def test_examples_are_read_from_their_file_when_made_and_learned_here_alike(workspace,
                                                                            monkeypatch):
    library = workspace.root / "library"
    movement = load_library(library).variants["grasp_bottle"].movement
    # truth: the same examples learned here from their recordings (no file named)
    learned_here = LearnedMovement(replace(movement, dmp=None))
    monkeypatch.setattr(learned_examples, "learn", None)       # the file must do
    from_file = LearnedMovement(movement)
    recordings = {p.name: read_demonstration(p) for p in (library / "demos").glob("*.csv")}
    shutil.rmtree(library)                       # everything was read when it was made
    for query in [(0.47, -0.12, 0.0), (0.62, 0.04, 0.0), (0.9, 0.9, 0.0)]:
        try:
            generalized = from_file.dmp(query)
        except ValueError as error:          # outside the examples: as learned here
            with pytest.raises(ValueError, match=re.escape(str(error))):
                learned_here.dmp(query)
        else:
            assert_same_dmp(learned_here.dmp(query), generalized)
        (near_here, recorded_here), (near, recorded) = (learned_here.nearest(query),
                                                        from_file.nearest(query))
        assert_same_dmp(near_here, near)
        assert recorded.file == recorded_here.file
        np.testing.assert_array_equal(recorded.position, recordings[recorded.file.name].position)
        np.testing.assert_array_equal(recorded.t, recorded_here.t)


def test_changed_examples_are_learned_again_with_a_note(workspace, capsys):
    library = workspace.root / "library"
    primitive = three_bottle_examples(workspace)
    before = snapshot(library)
    movement = load_library(library).variants["grasp_bottle"].movement
    stale = LearnedMovement(movement)
    line, column = where(primitive.read_text(), BOTTLE_DMP)
    assert capsys.readouterr().err == (
        f"oacplan: note: {primitive}:{line}:{column}: movement: grasp_bottle.npz was "
        f"learned from {BOTTLE_EXAMPLES} examples, the movement has 3: learning the examples "
        "again in "
        "memory (`oacplan learn --all` updates the file)\n")
    assert snapshot(library) == before                       # a run writes nothing
    # truth: the three examples learned here with no file to read
    truth = LearnedMovement(replace(movement, dmp=None))
    assert capsys.readouterr().err == ""
    query = (0.45, -0.2, 0.0)
    assert_same_dmp(truth.dmp(query), stale.dmp(query), exact=True)
    # learned into the file, the examples are read from it: then an edited recording
    learn_examples(library, "grasp", "bottle")
    LearnedMovement(movement)
    assert capsys.readouterr().err == ""
    demo = library / "demos" / "grasp_bottle_1.csv"
    demo.write_text(demo.read_text().replace("\n0.002083,", "\n0.002084,", 1))
    LearnedMovement(movement)
    assert "grasp_bottle_1.csv changed since grasp_bottle.npz was learned" in \
        capsys.readouterr().err


def test_learn_all_writes_the_examples_file_and_inserts_its_line(workspace):
    library = workspace.root / "library"
    primitive = three_bottle_examples(workspace)
    text = primitive.read_text()
    path, _ = workspace.edit("library/primitives/grasp.yaml",
                             f"      dmp: {BOTTLE_DMP}\n", "")
    (library / "dmps" / "grasp_bottle.npz").unlink()
    learned = learn_examples(library, "grasp", "bottle")
    assert path.read_text() == text            # the line back where it was, nothing else
    assert learned.dmp == library / "dmps" / "grasp_bottle.npz" and learned.demo is None
    assert [p.name for p in learned.examples] == [f"grasp_bottle_{k}.csv" for k in range(3)]
    movement = load_library(library).variants["grasp_bottle"].movement
    saved = learned_examples.load(movement.dmp)
    assert len(saved.library) == 3 and saved.n_basis == 50
    # truth: the examples learned in memory
    truth = LearnedMovement(replace(movement, dmp=None))
    assert_same_dmp(truth.dmp((0.43, -0.2)), LearnedMovement(movement).dmp((0.43, -0.2)),
                    exact=True)
    with pytest.raises(InputError, match=r"pour.yaml:\d+:\d+: movement: this movement is "
                                         r"not generalized from examples"):
        learn_examples(library, "pour")


def huge_member(path: Path, name: str) -> bytes:
    """The NPZ archive ``path`` with member ``name``'s header claiming 1e11 x 3 floats."""
    stream = io.BytesIO()
    header = {"descr": "<f8", "fortran_order": False, "shape": (10 ** 11, 3)}
    with zipfile.ZipFile(path) as source, zipfile.ZipFile(stream, "w") as archive:
        for info in source.infolist():
            data = source.read(info)
            if info.filename == name:
                member = io.BytesIO()
                np.lib.format.write_array_header_1_0(member, header)
                data = member.getvalue() + data[-24:]
            archive.writestr(info.filename, data)
    return stream.getvalue()


def test_bad_examples_files(workspace):
    library = workspace.root / "library"
    movement = load_library(library).variants["grasp_bottle"].movement
    text = (library / "primitives" / "grasp.yaml").read_text()
    line, column = where(text, BOTTLE_DMP)
    file = library / "dmps" / "grasp_bottle.npz"
    cases = [(huge_member(file, "library.gram.npy"), "library.gram.npy: the header claims "
              "shape (100000000000, 3) (2400000000000 bytes)"),
             (file.read_bytes()[:5000], "not a readable NPZ archive"),
             (b"", "not a readable NPZ archive"),
             ((library / "dmps" / "pour.npz").read_bytes(),
              "expected a saved CartesianExamples, got 'CartesianDMP'")]
    for data, reason in cases:
        file.write_bytes(data)
        with pytest.raises(InputError, match=rf"grasp.yaml:{line}:{column}: movement: DMP "
                                             rf"file .*grasp_bottle.npz: cannot be read "
                                             rf"\(.*{re.escape(reason)}"):
            LearnedMovement(movement)
    file.unlink()
    with pytest.raises(InputError, match=rf"grasp.yaml:{line}:{column}: movement: DMP file "
                                         r".*No such file"):
        LearnedMovement(movement)
    (library / "demos" / "grasp_bottle_5.csv").unlink()
    line, column = where(text, "../demos/grasp_bottle_5.csv")
    with pytest.raises(InputError, match=rf"grasp.yaml:{line}:{column}: movement: movement "
                                         r"file .*grasp_bottle_5.csv: not found"):
        LearnedMovement(movement)


def test_a_dmp_file_with_nan_weights_is_refused_at_its_line(workspace):
    library = workspace.root / "library"
    path = library / "dmps" / "pour.npz"
    dmp = CartesianDMP.load(path)
    dmp.orientation_weights[7, 2] = np.nan
    dmp.save(path)
    text = (library / "primitives" / "pour.yaml").read_text()
    line, column = where(text, "../dmps/pour.npz")
    with pytest.raises(InputError, match=rf"pour.yaml:{line}:{column}: movement: DMP file "
                                         r".*orientation_weights.npy: expected finite"):
        LearnedMovement(load_library(library).variants["pour"].movement)
