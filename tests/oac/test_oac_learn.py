"""``oacplan learn``: DMPs fitted from demonstrations into the library, files edited in place."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from oac_helpers import LIBRARY, where
from oacplan.cli import main
from oacplan.dmp import CartesianDMP
from oacplan.errors import InputError
from oacplan.oac import load_library
from oacplan.oac.demonstration import read_demonstration
from oacplan.oac.learn import learn_library, learn_movement

RELEASE_DMP = "  dmp: ../dmps/release.npz\n"


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file()}


def assert_same_dmp_file(refitted: Path, shipped: Path) -> None:
    """The same saved DMP up to the rounding of the machine that fitted it: a least-
    squares fit's weights differ in the last bits between BLAS kernels (1e-12 relative
    seen between two CPUs), so floats agree to 1e-9 of the array's scale; the rest exactly."""
    with np.load(refitted) as a, np.load(shipped) as b:
        assert sorted(a.files) == sorted(b.files), refitted.name
        for key in a.files:
            x, y = a[key], b[key]
            assert x.dtype == y.dtype and x.shape == y.shape, f"{refitted.name}: {key}"
            if x.dtype.kind == "f":
                scale = max(1.0, float(np.abs(y).max(initial=0.0)))
                np.testing.assert_allclose(x, y, rtol=0.0, atol=1e-9 * scale,
                                           err_msg=f"{refitted.name}: {key}")
            else:
                np.testing.assert_array_equal(x, y, err_msg=f"{refitted.name}: {key}")


def test_the_shipped_library_is_its_demonstrations_refitted(workspace):
    # truth: the shipped files; a refit of a copy must give them back (the DMPs to within
    # the fit's rounding, every other file byte for byte), and a second refit must change
    # nothing (fitting and saving are deterministic on one machine)
    library = workspace.root / "library"
    learned = learn_library(library)
    assert {item.dmp.name for item in learned} == \
        {p.name for p in (LIBRARY / "dmps").glob("*.npz")}
    refitted, shipped = snapshot(library), snapshot(LIBRARY)
    assert refitted.keys() == shipped.keys()
    for name in refitted:
        if name.endswith(".npz"):
            assert_same_dmp_file(library / name, LIBRARY / name)
        else:
            assert refitted[name] == shipped[name], name
    before = snapshot(library)
    learn_library(library)
    assert snapshot(library) == before


def test_learn_fits_the_demonstration_and_inserts_the_dmp_line(workspace):
    path, text = workspace.edit("library/primitives/release.yaml", RELEASE_DMP, "")
    library = workspace.root / "library"
    (library / "dmps" / "release.npz").unlink()
    learned = learn_movement(library / "demos" / "release.csv", library, "release")
    # the file is the shipped one: one line inserted after demo:, comments and layout kept
    assert path.read_text() == (LIBRARY / "primitives" / "release.yaml").read_text()
    # the saved DMP is the demonstration's fit (independent: learned here directly)
    demo = read_demonstration(library / "demos" / "release.csv")
    direct = CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None])
    saved = CartesianDMP.load(learned.dmp)
    np.testing.assert_array_equal(saved.linear.weights, direct.linear.weights)
    np.testing.assert_array_equal(saved.orientation_weights, direct.orientation_weights)
    movement = load_library(library).variants["release"].movement
    assert movement.dmp == learned.dmp and movement.demo == learned.demo


def bottle_grasp_from_one_demo(workspace) -> str:
    """The shipped grasp.yaml with the bottle's examples replaced by one demonstration
    (every shipped variant is generalized from examples); returns the edited text."""
    path = workspace.root / "library" / "primitives" / "grasp.yaml"
    text = path.read_text()
    start = text.index("    parameters: {obj: bottle}\n    movement:\n") + len(
        "    parameters: {obj: bottle}\n    movement:\n")
    end = text.index("      goal:", start)
    text = text[:start] + "      demo: ../demos/grasp_bottle_4.csv\n" + text[end:]
    path.write_text(text)
    return text


def test_learn_into_a_variant_with_another_demo_and_basis(workspace):
    library = workspace.root / "library"
    before = bottle_grasp_from_one_demo(workspace)
    demo = workspace.write("elsewhere/new_grasp.csv",
                           (library / "demos" / "grasp_bottle_4.csv").read_text())
    learn_movement(demo, library, "grasp", "bottle", n_basis=20)
    text = (library / "primitives" / "grasp.yaml").read_text()
    assert "      demo: ../../elsewhere/new_grasp.csv\n      dmp: ../dmps/grasp_bottle.npz\n" \
        in text
    assert CartesianDMP.load(library / "dmps" / "grasp_bottle.npz").linear.n_basis == 20
    # the other variant and the comments are untouched
    assert text.replace("../../elsewhere/new_grasp.csv", "../demos/grasp_bottle_4.csv"
                        ).replace("      dmp: ../dmps/grasp_bottle.npz\n", "") == before
    # a refit of the library keeps the basis chosen for this movement
    learn_library(library)
    assert CartesianDMP.load(library / "dmps" / "grasp_bottle.npz").linear.n_basis == 20


def test_learn_a_flow_style_movement(workspace):
    path, _ = workspace.edit(
        "library/primitives/release.yaml",
        "movement:\n  demo: ../demos/release.csv\n" + RELEASE_DMP,
        "movement: {demo: ../demos/release.csv,  # the demo\n"
        "  goal: {position: relative, orientation: start, gripper: open}, duration: 1.0}\n"
        "unused:\n")
    text = path.read_text()
    text = text[:text.index("unused:\n")]           # drop the old block goal/duration
    path.write_text(text)
    library = workspace.root / "library"
    learn_movement(library / "demos" / "release.csv", library, "release")
    assert "{demo: ../demos/release.csv, dmp: ../dmps/release.npz,  # the demo\n" in \
        path.read_text()
    assert load_library(library).variants["release"].movement.dmp.name == "release.npz"


def test_bad_csv_cell_is_reported_at_its_line_and_column(workspace):
    lines = (LIBRARY / "demos" / "release.csv").read_text().splitlines(keepends=True)
    cells = lines[4].split(",")
    cells[6] = "x0.5"
    lines[4] = ",".join(cells)
    text = "".join(lines)
    path = workspace.write("bad.csv", text)
    before = snapshot(workspace.root / "library")
    line, column = where(text, "x0.5")
    with pytest.raises(InputError, match=rf"^{path}:{line}:{column}: qy: expected a finite "
                                         r"number, got 'x0.5'"):
        learn_movement(path, workspace.root / "library", "release")
    assert snapshot(workspace.root / "library") == before


@pytest.mark.parametrize("text, message", [
    ("t,x,y\n", r":1:1: expected the header t,x,y,z,qw,qx,qy,qz,gripper"),
    ("t,x,y,z,qw,qx,qy,qz,gripper\n0,0,0,0,1,0,0,0,0\n",
     r":3: expected at least 3 samples, got 1"),
    ("t,x,y,z,qw,qx,qy,qz,gripper\n0,0,0,0,1,0,0,0,0\n0.1,0,0,0,1,0,0,0\n",
     r":3:1: expected 9 comma-separated numbers"),
    ("t,x,y,z,qw,qx,qy,qz,gripper\n0,0,0,0,1,0,0,0,0\n0.2,0,0,0,1,0,0,0,0\n"
     "0.1,0,0,0,1,0,0,0,0\n", r":4:1: t: expected t > 0.2"),
    ("t,x,y,z,qw,qx,qy,qz,gripper\n0,0,0,0,1,0,0,0,0\n0.1,0,0,0,0,0,0,0,0\n"
     "0.2,0,0,0,1,0,0,0,0\n", r":3:11: qw: expected a unit quaternion"),
    ("t,x,y,z,qw,qx,qy,qz,gripper\n0,0,0,nan,1,0,0,0,0\n", r":2:7: z: expected a finite"),
])
def test_bad_demonstrations(workspace, text, message):
    path = workspace.write("bad.csv", text)
    with pytest.raises(InputError, match=rf"^{path}{message}"):
        read_demonstration(path)


def test_blank_lines_and_crlf_read_as_the_plain_file(workspace):
    # truth: the shipped file, read as it is
    plain = LIBRARY / "demos" / "release.csv"
    lines = plain.read_text().splitlines(keepends=True)
    messy = ("".join(lines[:5]) + "\n   \n" + "".join(lines[5:])).replace("\n", "\r\n")
    path = workspace.write("messy.csv", messy)
    a, b = read_demonstration(plain), read_demonstration(path)
    for name in ("t", "position", "orientation", "gripper"):
        np.testing.assert_array_equal(getattr(b, name), getattr(a, name), err_msg=name)
    # a bad cell after the blank lines is found where it is
    cells = lines[9].split(",")
    bad = messy.replace(lines[9].rstrip("\n"), ",".join([*cells[:3], " 1e999", *cells[4:]])
                        .rstrip("\n"))
    line, column = where(bad, " 1e999")
    path = workspace.write("messy.csv", bad)
    with pytest.raises(InputError, match=rf"^{path}:{line}:{column + 1}: z: expected a finite "
                                         r"number, got '1e999'"):
        read_demonstration(path)


def test_unknown_primitive_variant_and_example_movements_are_refused(workspace):
    library = workspace.root / "library"
    demo = library / "demos" / "release.csv"
    before = snapshot(library)
    text = (library / "library.yaml").read_text()
    line, column = where(text, "primitives", nth=text.count("primitives") - 1)
    with pytest.raises(InputError, match=rf"library.yaml:{line}:\d+: --name: unknown "
                                         r"primitive 'fly' \(the library has grasp, "
                                         r"grasp_from_above, grasp_from_right, place"):
        learn_movement(demo, library, "fly")
    grasp = (library / "primitives" / "grasp.yaml").read_text()
    line, column = where(grasp, "variants:")
    with pytest.raises(InputError, match=rf"grasp.yaml:{line}:{column}: .*unknown variant "
                                         r"'can' of primitive 'grasp' \(variants: cup, bottle\)"):
        learn_movement(demo, library, "grasp", "can")
    with pytest.raises(InputError, match=rf"grasp.yaml:{line}:{column}: .*has variants "
                                         r"\(cup, bottle\): give --variant"):
        learn_movement(demo, library, "grasp")
    line, column = where(grasp, "demos:")
    with pytest.raises(InputError, match=rf"grasp.yaml:{line}:{column}: .*generalized from "
                                         r"examples"):
        learn_movement(demo, library, "grasp", "cup")
    assert snapshot(library) == before


def test_cli(workspace, capsys):
    library = workspace.root / "library"
    assert main(["learn", str(library / "demos" / "pour.csv"), "--name", "pour",
                 "--library", str(library), "--n-basis", "30"]) == 0
    assert "pour.npz  (30 basis functions)" in capsys.readouterr().out
    assert main(["learn", "--all", "--library", str(library)]) == 0
    assert len(capsys.readouterr().out.splitlines()) == len(list((LIBRARY / "dmps").iterdir()))
    assert main(["learn", str(library / "demos" / "pour.csv"), "--library", str(library)]) == 2
    assert "--name" in capsys.readouterr().err
    assert main(["learn", "nothing.csv", "--name", "pour", "--library", str(library)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("oacplan: error: ") and "not found" in err and len(err.splitlines()) == 1
    assert main(["learn", str(library / "demos" / "pour.csv"), "--name", "pour",
                 "--library", str(library), "--n-basis", "0"]) == 2
