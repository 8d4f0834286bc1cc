"""The guide's examples run as written, in a scratch copy of the checkout's library and
sim folders.

``docs/guide.md`` marks what a reader writes: a fenced block after
``<!-- file: PATH -->`` is a file, a ``diff`` block after ``<!-- edit: PATH -->`` an edit
(each ``@@`` hunk's old lines must occur once in the file), a ``console`` block commands
(``$ ...``) and what they print.  The lines shown must be what the command printed
(stdout; its errors, where the guide shows ``oacplan: error:`` and the command must exit
2), line by line, where ``...`` alone stands for lines left out and ``...`` within a line
for any text.  Progress on stderr (``oacplan run``'s steps) is not shown.

Each example (``##`` section) replays the files and commands of the ones before it.
``oacplan run`` starts the simulator: those commands run in the ``sim`` test of their
example, the others in both tests.
"""

from __future__ import annotations

import json
import re
import runpy
import shlex
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import pytest

import oacplan.cli
from authoring_helpers import ROOT

GUIDE = ROOT / "docs" / "guide.md"


@dataclass
class Step:
    kind: str                       # "file", "edit" or "command"
    target: str                     # the path, or the command line
    text: str = ""                  # the file's text, or the diff
    expected: list[str] = field(default_factory=list)

    @property
    def runs_the_simulator(self) -> bool:
        return self.kind == "command" and self.target.startswith("oacplan run")


def examples() -> list[tuple[str, list[Step]]]:
    """The guide's sections (title, steps), those without steps left out."""
    sections: list[tuple[str, list[Step]]] = []
    lines = GUIDE.read_text().splitlines()
    marker = None
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("## "):
            sections.append((line[3:], []))
        elif match := re.fullmatch(r"<!-- (file|edit): (\S+) -->", line):
            marker = match.groups()
        elif line.startswith("```") and len(line) > 3:
            end = lines.index("```", i + 1)
            body = lines[i + 1:end]
            if marker is not None:
                sections[-1][1].append(Step(marker[0], marker[1], "\n".join(body) + "\n"))
            elif line == "```console":
                for row in body:
                    if row.startswith("$ "):
                        sections[-1][1].append(Step("command", row[2:]))
                    else:
                        sections[-1][1][-1].expected.append(row)
            marker = None
            i = end
        i += 1
    return [(title, steps) for title, steps in sections if steps]


EXAMPLES = examples()


@pytest.fixture
def workspace(tmp_path, monkeypatch):
    shutil.copytree(ROOT / "library", tmp_path / "library")
    shutil.copytree(ROOT / "sim", tmp_path / "sim")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _apply(diff: str, path: Path) -> None:
    text = path.read_text()
    for hunk in diff.split("@@\n")[1:]:
        rows = hunk.splitlines()
        old = "".join(r[1:] + "\n" for r in rows if r[:1] in (" ", "-"))
        new = "".join(r[1:] + "\n" for r in rows if r[:1] in (" ", "+"))
        assert text.count(old) == 1, f"{path}: the edit's old lines are not there once"
        text = text.replace(old, new)
    path.write_text(text)


def _pattern(expected: list[str]) -> re.Pattern:
    pieces = []
    for line in expected:
        if line == "...":
            pieces.append(r"(?:[^\n]*\n)*?")
        else:
            pieces.append("[^\n]*".join(map(re.escape, line.split("..."))) + r"[ \t]*\n")
    return re.compile("".join(pieces))


def _run(step: Step, capsys) -> tuple[int, str, str]:
    """Run a command of the guide: its exit code, what it printed and its errors."""
    argv = shlex.split(step.target)
    if argv[0] == "oacplan":
        code = oacplan.cli.main(argv[1:])
        out = capsys.readouterr()
        return code, out.out, out.err
    if argv[0] == "python":
        runpy.run_path(argv[1], run_name="__main__")
        out = capsys.readouterr()
        return 0, out.out, out.err
    done = subprocess.run(argv, capture_output=True, text=True, check=False)
    return done.returncode, done.stdout, done.stderr


def _replay(steps: list[Step], capsys, simulate: bool) -> None:
    for step in steps:
        if step.kind == "file":
            Path(step.target).parent.mkdir(parents=True, exist_ok=True)
            Path(step.target).write_text(step.text)
        elif step.kind == "edit":
            _apply(step.text, Path(step.target))
        elif simulate or not step.runs_the_simulator:
            code, out, err = _run(step, capsys)
            fails = any(line.startswith("oacplan: error:") for line in step.expected)
            assert code == (2 if fails else 0), f"$ {step.target} exited {code}:\n{err}"
            printed = (err if fails else out).rstrip("\n")
            assert _pattern(step.expected).fullmatch(printed + "\n" if printed else ""), \
                f"$ {step.target} printed what the guide does not show:\n{printed}"


def _earlier(index: int) -> list[Step]:
    return [step for _, steps in EXAMPLES[:index] for step in steps
            if not step.runs_the_simulator]


def test_the_guide_has_its_three_examples():
    assert [title for title, _ in EXAMPLES] == [
        "1. A task for your own table", "2. A new object kind",
        "3. A primitive with a new predicate, from one demonstration"]


@pytest.mark.parametrize("index", range(len(EXAMPLES)), ids=[t for t, _ in EXAMPLES])
def test_example_up_to_running_it(index, workspace, capsys):
    _replay(_earlier(index) + EXAMPLES[index][1], capsys, simulate=False)


RUN = [i for i, (_, steps) in enumerate(EXAMPLES) if any(s.runs_the_simulator for s in steps)]


@pytest.mark.sim
@pytest.mark.parametrize("index", RUN, ids=[EXAMPLES[i][0] for i in RUN])
def test_example_runs_on_the_simulated_arm(index, workspace, capsys):
    _replay(_earlier(index) + EXAMPLES[index][1], capsys, simulate=True)
    log = workspace / "show.jsonl"
    if log.exists():
        # the show step lifts the mug 15 cm (the demonstration's rise) and brings it back
        records = [json.loads(line) for line in log.read_text().splitlines()]
        path = next(r["path"] for r in records
                    if r["record"] == "step_end" and r["action"] == "show")
        heights = [row[3] for row in path]
        assert max(heights) - heights[0] == pytest.approx(0.15, abs=0.015)
        assert heights[-1] == pytest.approx(heights[0], abs=0.01)
