"""Mutated shipped files load, or fail with the one-line file:line error; nothing else.

Each example takes one of the shipped files (task, library, primitive or scene), applies
one mutation of the kinds users make (delete, duplicate or swap lines, break the
indentation, retype or swap values, change words, insert stray characters) and loads a
task over it.  Derandomized, so the run is the same every time.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from oacplan.errors import InputError
from oacplan.oac import Task, load_task

from oac_helpers import DOMAINS, LIBRARY, SCENE

FILES = sorted([*(f"domains/{p.name}" for p in DOMAINS.glob("*.yaml")),
                "library/library.yaml",
                *(f"library/primitives/{p.name}" for p in (LIBRARY / "primitives").glob("*.yaml")),
                "sim/scenes/table.yaml"])
TASKS = [f for f in FILES if f.startswith("domains/")]
VALUES = ["[]", "{}", "0", "-2.5", "1e400", "null", "true", "''", "'x'", "[1, 2]",
          "{a: 1}", '"(at ?x ?y)"', "(not (= ?a ?b))", "?obj", "(", "home", "spot_a",
          "cup", "support", "pose(?obj).top", "width(?x)", ".nan", "!!binary AAAA",
          "!custom 3", "&a 1", "*a", "|\n  block", "- - -", "\t", "é"]
STRAY = st.text(alphabet=list("()[]{}:,?!&*#'\"-|> \t\\%@`") + ["é", "\x00", "\x85",
                                                              "\ufeff", "\n"], max_size=4)
ERROR = re.compile(r"^(?P<file>/[^\n]+?):(?P<line>\d+)(:(?P<column>\d+))?: [^\n]+\Z")


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("fuzz")
    shutil.copytree(DOMAINS, root / "domains")
    shutil.copytree(LIBRARY, root / "library")
    (root / "sim" / "scenes").mkdir(parents=True)
    shutil.copy(SCENE, root / "sim" / "scenes" / "table.yaml")
    shutil.copytree(SCENE.parents[1] / "objects", root / "sim" / "objects")
    return root


@st.composite
def mutations(draw):
    file = draw(st.sampled_from(FILES))
    lines = (LIBRARY.parent / file).read_text().splitlines(keepends=True)
    i = draw(st.integers(0, len(lines) - 1))
    j = draw(st.integers(0, len(lines) - 1))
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
    elif kind in ("retype", "swap_values"):
        if ": " in line:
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
                                 st.text(alphabet="abcxyz_?-0123456789", max_size=8)))
            lines[i] = line[:word.start()] + new + line[word.end():]
    else:
        column = draw(st.integers(0, len(line)))
        lines[i] = line[:column] + draw(STRAY) + line[column:]
    task = file if file in TASKS else draw(st.sampled_from(TASKS))
    return file, "".join(lines), task


@settings(max_examples=400, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mutation=mutations())
def test_mutated_files_load_or_fail_on_one_line(tree, mutation):
    file, text, task_file = mutation
    path = tree / file
    original = (LIBRARY.parent / file).read_text()
    path.write_text(text)
    try:
        result = load_task(tree / task_file)
    except InputError as error:
        message = str(error)
        match = ERROR.match(message)
        assert match, f"not a file:line error: {message!r}"
        assert Path(match["file"]).is_file(), message
        assert int(match["line"]) >= 1
    else:
        assert isinstance(result, Task)
    finally:
        path.write_text(original)
