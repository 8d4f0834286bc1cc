"""What the tests of bad input and outputs look at: a folder's files, and stderr being
one line."""

from __future__ import annotations

from pathlib import Path


def listing(folder: Path) -> dict[str, bytes]:
    """Each file in ``folder`` and its bytes (what was written, or left alone)."""
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


def one_error_line(capsys) -> str:
    """The one line on stderr (fails when there are more or none)."""
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    return lines[0]
