"""The evaluation's report: which seeds were run, the success table, the failure classes.

Rows are the grammar's rules for generated tasks and the task names for shipped ones;
"after a replan" counts the successes that needed one.  The failure classes
(:data:`.failures.CLASSES`) are counted by each failed run's first failure, with the
first seeds that failed so, to rerun them (``oacplan run``, see each record's ``rerun``).
"""

from __future__ import annotations

from collections import Counter

from oacplan.evaluation.failures import CLASSES
from oacplan.evaluation.generator import HELD_OUT
from oacplan.evaluation.runs import HELD_OUT_SHIPPED

EXAMPLES = 4            # seeds shown per failure class


def seed_range(seeds: list[int], shipped: bool) -> str:
    """Which seeds these are, and whether the README may report them (issue 14:
    tuning happens on the seeds below the held-out threshold)."""
    low, high = min(seeds), max(seeds)
    threshold = HELD_OUT_SHIPPED if shipped else HELD_OUT
    what = "shipped tasks" if shipped else "generated tasks"
    span = f"seed {low}" if low == high else f"seeds {low}-{high}"
    if low >= threshold:
        kind = f"held-out (seeds >= {threshold}: the README reports these)"
    elif high < threshold:
        kind = f"tuning (seeds < {threshold}: never reported in the README)"
    else:
        kind = (f"MIXED: seeds < {threshold} are tuning seeds and >= {threshold} held-out; "
                f"report held-out seeds only")
    return f"{what}, {span}: {kind}"


def _table(rows: list[tuple[str, ...]], left: tuple[int, ...] = (0,)) -> list[str]:
    """Columns of text, numbers right-aligned, the columns in ``left`` left-aligned."""
    widths = [max(len(row[k]) for row in rows) for k in range(len(rows[0]))]
    return ["  ".join(cell.ljust(w) if k in left else cell.rjust(w)
                      for k, (cell, w) in enumerate(zip(row, widths, strict=True))).rstrip()
            for row in rows]


def _share(count: int, total: int) -> str:
    return f"{100.0 * count / total:.1f} %" if total else "-"


def table(records: list[dict]) -> str:
    """The success table and the failure classes of ``records`` (any order)."""
    records = sorted(records, key=lambda r: r["run"])
    key = "rule" if all(r["source"] == "generated" for r in records) else "task"
    groups: dict[str, list[dict]] = {}
    for r in records:
        groups.setdefault(str(r[key]), []).append(r)
    rows: list[tuple[str, ...]] = [(key, "runs", "success", "", "after a replan")]
    for name, group in [*sorted(groups.items()), ("all", records)]:
        ok = [r for r in group if r["success"]]
        rows.append((name, str(len(group)), str(len(ok)), _share(len(ok), len(group)),
                     str(sum(1 for r in ok if r.get("replans")))))
    lines = _table(rows)
    failed = [r for r in records if not r["success"]]
    counts = Counter(r["failure"] for r in failed)
    if counts:
        rows = [("failure class", "runs", "share", "first seeds")]
        for kind, count in sorted(counts.items(), key=lambda kc: (-kc[1], kc[0])):
            seeds = [str(r["seed"]) for r in failed if r["failure"] == kind][:EXAMPLES]
            rows.append((kind, str(count), _share(count, len(records)), " ".join(seeds)))
        lines += ["", *_table(rows, left=(0, 3)), ""]
        lines += [f"{kind}: {CLASSES[kind]}" for kind in sorted(counts)]
    return "\n".join(lines)
