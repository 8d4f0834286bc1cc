"""The bad-input battery: thousands of mutated files and arguments, each either read or
refused on one line -- ``FILE:LINE[:COLUMN]: ...`` for files, ``oacplan CMD: ...`` for
arguments -- with no traceback and nothing written.

Each mutation is one a user makes: delete, duplicate or swap lines, break the
indentation, retype or swap values, change words, insert stray characters, cut or flip
bytes.  The examples are derandomized: the battery is the same every run.  Counts (a
run covers 5,200 mutated files): YAML of every shipped kind 1,800, demonstration
CSVs 1,000, saved DMPs 400, PDDL 1,600, run logs 400; and every command's bad flags.
"""

from __future__ import annotations

import io
import json
import re
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from oacplan.cli import main
from oacplan.errors import InputError
from oacplan.execution.logfile import read_log_file
from oacplan.execution.runner import check_behaviours
from oacplan.execution.simulation import read_simulation
from oacplan.oac import load_task
from oacplan.oac.demonstration import read_demonstration
from oacplan.oac.learned import LearnedMovement
from oacplan.planning.pddl import read as read_pddl

ROOT = Path(__file__).resolve().parents[1]
YAML = sorted([*(f"domains/{p.name}" for p in (ROOT / "domains").glob("*.yaml")),
               "library/library.yaml",
               *(f"library/primitives/{p.name}"
                 for p in (ROOT / "library/primitives").glob("*.yaml")),
               "sim/scenes/table.yaml",
               *(f"sim/objects/{p.name}" for p in (ROOT / "sim/objects").glob("*.yaml"))])
TASKS = [f for f in YAML if f.startswith("domains/")]
VALUES = ["[]", "{}", "0", "-2.5", "1e400", "1e300", "null", "true", "''", "'x'", "[1, 2]",
          "{a: 1}", '"(at ?x ?y)"', "(not (= ?a ?b))", "?obj", "(", "home", "spot_a",
          "cup", "support", "pose(?obj).top", "width(?x)", ".nan", "!!binary AAAA",
          "!custom 3", "&a 1", "*a", "|\n  block", "- - -", "\t", "é", "[1.5, 1.5]",
          "grasp", "pour", "[0.05, 0.0]", "[[[[[[]]]]]]", "99999999999999999999"]
STRAY = st.text(alphabet=list("()[]{}:,?!&*#'\"-|> \t\\%@`") + ["é", "\x00", "\x85",
                                                              "\ufeff", "\n"], max_size=4)
FILE_ERROR = re.compile(r"^(?P<file>/[^\n]+?):(?P<line>\d+)(:(?P<column>\d+))?: [^\n]+\Z")
BATTERY = settings(deadline=None, derandomize=True,
                   suppress_health_check=[HealthCheck.function_scoped_fixture,
                                          HealthCheck.too_slow])


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    """A copy of the shipped files a task reads (library, scene, kinds, tasks)."""
    root = tmp_path_factory.mktemp("battery")
    for folder in ("domains", "library", "sim"):
        shutil.copytree(ROOT / folder, root / folder)
    return root


def listing(root: Path) -> dict[str, int]:
    return {str(p.relative_to(root)): p.stat().st_size for p in root.rglob("*") if p.is_file()}


@st.composite
def mutated_text(draw, text: str):
    """One edit of a text file, as a user makes it."""
    lines = text.splitlines(keepends=True) or [""]
    i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
    kind = draw(st.sampled_from(["delete", "duplicate", "indent", "swap_lines", "retype",
                                 "swap_values", "word", "stray"]))
    line = lines[i]
    if kind == "delete":
        del lines[i]
    elif kind == "duplicate":
        lines.insert(i, line)
    elif kind == "indent":
        shift = draw(st.integers(-4, 4))
        lines[i] = line[-shift:] if shift < 0 else " " * shift + line
    elif kind == "swap_lines":
        lines[i], lines[j] = lines[j], lines[i]
    elif kind in ("retype", "swap_values") and ": " in line:
        key, _, value = line.partition(": ")
        if kind == "retype":
            lines[i] = f"{key}: {draw(st.sampled_from(VALUES))}\n"
        elif ": " in lines[j]:
            other_key, _, other = lines[j].partition(": ")
            lines[i], lines[j] = f"{key}: {other}", f"{other_key}: {value}"
    elif kind == "word":
        words = list(re.finditer(r"[\w?.-]+", line))
        if words:
            word = draw(st.sampled_from(words))
            new = draw(st.one_of(st.sampled_from(VALUES),
                                 st.text(alphabet="abcxyz_?-0123456789.e", max_size=8)))
            lines[i] = line[:word.start()] + new + line[word.end():]
    else:
        column = draw(st.integers(0, len(line)))
        lines[i] = line[:column] + draw(STRAY) + line[column:]
    return "".join(lines)


def assert_one_line(error: InputError) -> None:
    message = str(error)
    match = FILE_ERROR.match(message)
    assert match, f"not a FILE:LINE error: {message!r}"
    assert Path(match["file"]).exists(), message
    assert int(match["line"]) >= 1


def mutate_and_read(tree: Path, relative: str, text: str, read) -> None:
    path = tree / relative
    original = path.read_bytes()
    before = listing(tree)
    path.write_text(text, encoding="utf-8", errors="surrogateescape")
    try:
        read()
    except InputError as error:
        assert_one_line(error)
    finally:
        path.write_bytes(original)
    assert listing(tree) == before            # nothing written (and nothing removed)


@st.composite
def yaml_case(draw):
    relative = draw(st.sampled_from(YAML))
    text = draw(mutated_text((ROOT / relative).read_text()))
    task = relative if relative in TASKS else draw(st.sampled_from(TASKS))
    return relative, text, task


@settings(BATTERY, max_examples=1800)
@given(case=yaml_case())
def test_mutated_yaml_is_read_as_a_run_reads_it_or_refused_on_one_line(tree, case):
    # what plan and run read before anything runs: the task, library, primitives, scene
    # and kinds (load_task), the simulation section and the primitives' behaviours
    relative, text, task_file = case

    def read():
        task = load_task(tree / task_file)
        read_simulation(task)
        check_behaviours(task)

    mutate_and_read(tree, relative, text, read)


DEMOS = sorted(f"library/demos/{p.name}" for p in (ROOT / "library/demos").glob("*.csv"))


@st.composite
def csv_case(draw):
    relative = draw(st.sampled_from(DEMOS[:6] + ["library/demos/release.csv",
                                                 "library/demos/pour.csv"]))
    text = (ROOT / relative).read_text()
    if draw(st.booleans()):
        return relative, draw(mutated_text(text))
    lines = text.splitlines(keepends=True)
    i = draw(st.integers(1, len(lines) - 1))
    cells = lines[i].rstrip("\n").split(",")
    k = draw(st.integers(0, len(cells) - 1))
    cells[k] = draw(st.sampled_from(["nan", "inf", "-inf", "1e300", "", "x", "1,2",
                                     "0x10", "1e-400", "-0"]))
    lines[i] = ",".join(cells) + "\n"
    return relative, "".join(lines)


@settings(BATTERY, max_examples=1000)
@given(case=csv_case())
def test_mutated_demonstrations_are_read_or_refused_on_one_line(tree, case):
    relative, text = case
    mutate_and_read(tree, relative, text, lambda: read_demonstration(tree / relative))


@st.composite
def npz_case(draw):
    data = bytearray((ROOT / "library/dmps/pour.npz").read_bytes())
    kind = draw(st.sampled_from(["cut", "flip", "header"]))
    if kind == "cut":
        return bytes(data[:draw(st.integers(0, len(data) - 1))])
    if kind == "flip":
        for _ in range(draw(st.integers(1, 8))):
            data[draw(st.integers(0, len(data) - 1))] ^= 1 << draw(st.integers(0, 7))
        return bytes(data)
    # a well-formed archive whose array headers lie about shape or type
    with np.load(io.BytesIO(bytes(data))) as saved:
        arrays = dict(saved)
    name = draw(st.sampled_from(sorted(arrays)))
    shape = draw(st.sampled_from([(10 ** 11, 4), (0,), (50,), (3, 3, 3), (-1, 4)]))
    descr = draw(st.sampled_from(["<f8", "|O", "<i8", "<c16"]))
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for key, value in arrays.items():
            member = io.BytesIO()
            if key == name:
                header = {"descr": descr, "fortran_order": False, "shape": shape}
                try:
                    np.lib.format.write_array_header_1_0(member, header)
                except ValueError:
                    np.save(member, value)
                member.write(value.tobytes())
            else:
                np.save(member, value)
            archive.writestr(f"{key}.npy", member.getvalue())
    return out.getvalue()


@settings(BATTERY, max_examples=400)
@given(data=npz_case())
def test_damaged_dmp_files_are_read_or_refused_on_one_line(tree, data):
    from oacplan.oac import load_library

    path = tree / "library" / "dmps" / "pour.npz"
    original = path.read_bytes()
    path.write_bytes(data)
    try:
        movement = load_library(tree / "library").variants["pour"].movement
        LearnedMovement(movement)
    except InputError as error:
        assert_one_line(error)
    finally:
        path.write_bytes(original)


IPC = ROOT / "tests" / "data" / "ipc"
PDDL = [(f"{d}/domain.pddl", f"{d}/task01.pddl") for d in ("gripper", "blocks", "logistics",
                                                          "depot", "miconic", "zenotravel")]


@st.composite
def pddl_case(draw):
    domain, problem = draw(st.sampled_from(PDDL))
    target = draw(st.sampled_from([domain, problem]))
    text = (IPC / target).read_text()
    if draw(st.booleans()):
        return domain, problem, target, draw(mutated_text(text))
    # a parenthesis or word removed, doubled or moved
    tokens = re.findall(r"\(|\)|[^\s()]+|\s+", text)
    i = draw(st.integers(0, len(tokens) - 1))
    edit = draw(st.sampled_from(["drop", "double", "swap"]))
    if edit == "drop":
        del tokens[i]
    elif edit == "double":
        tokens.insert(i, tokens[i])
    else:
        j = draw(st.integers(0, len(tokens) - 1))
        tokens[i], tokens[j] = tokens[j], tokens[i]
    return domain, problem, target, "".join(tokens)


@pytest.fixture(scope="module")
def ipc_tree(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("pddl")
    for domain, _ in PDDL:
        shutil.copytree(IPC / Path(domain).parent, root / Path(domain).parent)
    return root


@settings(BATTERY, max_examples=1600)
@given(case=pddl_case())
def test_mutated_pddl_is_read_or_refused_on_one_line(ipc_tree, case):
    domain, problem, target, text = case
    mutate_and_read(ipc_tree, target, text,
                    lambda: read_pddl(ipc_tree / domain, ipc_tree / problem))


# a short run's log: one JSON record a line
LOG = "".join(json.dumps(record) + "\n" for record in [
    {"record": "start", "time": 0.0, "wall": 0.0, "task": "t.yaml"},
    {"record": "plan", "time": 0.25, "wall": 0.1, "steps": ["(grasp_cup cup spot_a)"], "cost": 1,
     "planner": "gbfs-ff", "expanded": 2},
    {"record": "step_start", "time": 0.25, "wall": 0.2, "step": 0,
     "start": {"position": [0.3, 0.0, 0.4]}, "obstacles": []},
    {"record": "step_end", "time": 4.0, "wall": 1.0, "step": 0, "action": "grasp_cup",
     "arguments": ["cup", "spot_a"], "outcome": "ok",
     "tracking_error": {"rms": 0.001, "max": 0.002}, "min_clearance": None, "tau": 3.7,
     "duration": 3.7, "path": [[0.5, 0.3, 0.0, 0.4]], "clearance": [],
     "goal_error": {"position_mm": 0.1, "angle_deg": 0.2}},
    {"record": "check", "time": 4.5, "wall": 1.1, "step": 0, "ok": True,
     "facts": [{"fact": "(holding cup)", "expected": True, "observed": True}]},
    {"record": "done", "time": 4.5, "wall": 1.2, "success": True, "reason": "",
     "goal": {"(holding cup)": True}, "replans": 0, "interrupted": False},
])


@settings(BATTERY, max_examples=400)
@given(text=mutated_text(LOG))
def test_mutated_logs_are_shown_or_refused_on_one_line(tmp_path_factory, text):
    folder = tmp_path_factory.mktemp("log")
    path = folder / "run.jsonl"
    path.write_text(text, encoding="utf-8", errors="surrogateescape")
    try:
        log = read_log_file(path)
    except InputError as error:
        assert_one_line(error)
        return
    from oacplan.execution.show import table
    table(log.records)


BAD_ARGUMENTS = [
    ["run"], ["run", "{task}", "--seed", "abc"], ["run", "{task}", "--seed", "-1"],
    ["run", "{task}", "--max-replans", "x"], ["run", "{task}", "--perturb", "shove"],
    ["run", "{task}", "--planner", "nope"], ["run", "{task}", "--bogus"],
    ["run", "{task}", "--log", "{dir}"], ["run", "{task}", "--log", "{task}"],
    ["run", "{task}", "--video", "{dir}/v.avi"], ["run", "{dir}/missing.yaml"],
    ["plan"], ["plan", "{task}", "--max-expansions", "0"], ["plan", "{task}", "--max-time", "-3"],
    ["plan", "{task}", "--max-time", "nan"], ["plan", "--pddl", "{task}"],
    ["plan", "{task}", "--pddl", "a", "b"], ["pddl", "{task}"],
    ["pddl", "{task}", "--out", "{task}"],
    ["show"], ["show", "{task}"], ["show", "{dir}/missing.jsonl"],
    ["learn"], ["learn", "--n-basis", "0", "--all"], ["learn", "{dir}/x.csv", "--name", "pour"],
    ["reproduce"], ["reproduce", "nothing"], ["demo", "--out", "{task}"], ["nonsense"],
]


@pytest.mark.parametrize("arguments", BAD_ARGUMENTS, ids=" ".join)
def test_bad_arguments_are_one_line_and_exit_2(tmp_path, capsys, arguments):
    task = tmp_path / "task.yaml"
    shutil.copy(ROOT / "domains" / "pick_and_place.yaml", task)
    task.write_text(task.read_text().replace("../", f"{ROOT}/"))
    argv = [a.format(task=task, dir=tmp_path) for a in arguments]
    before = listing(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in err[0], err
    assert err[0].startswith("oacplan")
    assert listing(tmp_path) == before
