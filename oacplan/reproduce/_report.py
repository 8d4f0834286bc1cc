"""Tables of measured figures beside the papers' figures, as text and as JSON."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field


@dataclass
class Row:
    """One row: a label, the measured figures and the paper's (None where it has none)."""

    label: str
    measured: list[float]
    paper: Sequence[float | None] | None = None


@dataclass
class Table:
    """A table of figures in one unit; the columns name the measured quantities."""

    title: str
    columns: list[str]
    rows: list[Row]
    unit: str = ""

    def format(self) -> str:
        """Plain text: each cell is ``measured (paper)``."""
        def cell(row: Row, i: int) -> str:
            text = _number(row.measured[i])
            if row.paper is not None and row.paper[i] is not None:
                text += f" ({_number(row.paper[i])})"
            return text

        header = ["", *self.columns]
        body = [[row.label, *(cell(row, i) for i in range(len(self.columns)))]
                for row in self.rows]
        widths = [max(len(line[c]) for line in [header, *body]) for c in range(len(header))]
        lines = [self.title + (f" [{self.unit}; measured (paper)]" if self.unit
                               else " [measured (paper)]")]
        for line in [header, *body]:
            lines.append("  ".join(text.ljust(w) if c == 0 else text.rjust(w)
                                   for c, (text, w) in enumerate(zip(line, widths, strict=True))))
        return "\n".join(lines)


@dataclass
class Report:
    """What one reproduction measured: tables, notes on the setup, figures written."""

    name: str
    tables: list[Table] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    figures: list[str] = field(default_factory=list)

    def format(self) -> str:
        parts = [table.format() for table in self.tables]
        parts += ["\n".join(f"- {note}" for note in self.notes)] if self.notes else []
        parts += ["figures: " + ", ".join(self.figures)] if self.figures else []
        return "\n\n".join(parts)

    def to_dict(self) -> dict:
        return asdict(self)


def _number(value: float | None) -> str:
    return "nan" if value is None or math.isnan(value) else f"{value:.3f}"
