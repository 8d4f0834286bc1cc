"""The report, the progress display and an interrupted evaluation (no simulator)."""

from __future__ import annotations

import io
import json

import pytest

from oacplan.evaluation import evaluate, table
from oacplan.evaluation.evaluate import Interrupted
from oacplan.evaluation.progress import Progress


def _record(run: int, rule: str, failure: str | None, replans: int = 0) -> dict:
    return {"run": run, "seed": 10000 + run, "task": f"generated_{10000 + run}",
            "source": "generated", "rule": rule, "success": failure is None,
            "failure": failure, "replans": replans}


RECORDS = [_record(0, "fill", None), _record(1, "fill", "pour short"),
           _record(2, "coaster", None, replans=1), _record(3, "coaster", "grasp missed"),
           _record(4, "coaster", "grasp missed"), _record(5, "bottle", "no plan")]


def _row(text: str, first: str) -> list[str]:
    return next(line.split() for line in text.splitlines() if line.startswith(first + " "))


def test_the_table_counts_successes_by_rule_and_failures_by_class():
    text = table(list(reversed(RECORDS)))            # records arrive in any order
    assert _row(text, "fill")[:4] == ["fill", "2", "1", "50.0"]
    assert _row(text, "coaster")[:4] == ["coaster", "3", "1", "33.3"]
    assert _row(text, "coaster")[-1] == "1"          # one success after a replan
    assert _row(text, "all")[:4] == ["all", "6", "2", "33.3"]
    assert _row(text, "grasp")[:5] == ["grasp", "missed", "2", "33.3", "%"]
    assert _row(text, "grasp")[-2:] == ["10003", "10004"]
    assert "pour short: a pour left too little water in the cup" in text


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_is_a_bar_on_a_terminal_and_a_line_per_run_elsewhere():
    terminal = _Terminal()
    bar = Progress(3, terminal)
    for record in RECORDS[:2]:
        bar.update(record)
    bar.close()
    shown = terminal.getvalue()
    assert "2/3" in shown and "success 1/2 (50 %)" in shown and "<" in shown  # time left
    log = io.StringIO()
    lines = Progress(3, log)
    for record in RECORDS[:2]:
        lines.update(record)
    assert log.getvalue().splitlines() == [
        "run 1/3: generated_10000 seed 10000 success; success so far 1/1",
        "run 2/3: generated_10001 seed 10001 FAILED (pour short); success so far 1/2"]


class _StoppedBackend:
    """Delivers two records, then Ctrl-C."""

    def run(self, specs, deliver):
        deliver(RECORDS[1])
        deliver(RECORDS[0])
        raise KeyboardInterrupt


def test_an_interrupted_evaluation_keeps_what_arrived(tmp_path):
    with pytest.raises(Interrupted) as stop:
        evaluate([], _StoppedBackend(), tmp_path, Progress(6, io.StringIO()))
    assert [r["run"] for r in stop.value.records] == [0, 1]
    lines = (tmp_path / "results.jsonl").read_text().splitlines()
    assert [json.loads(line)["run"] for line in lines] == [1, 0]     # as they arrived
    assert not (tmp_path / "report.txt").exists()
