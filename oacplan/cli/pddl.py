"""``oacplan pddl TASK.yaml --out DIR``: write a task as DIR/domain.pddl and DIR/problem.pddl.

Both files are written to temporary names first and renamed into place only when both
are complete, so bad input (or a failed write) leaves nothing half-written.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "pddl", help=help,
        description="Load a task file and its library and write them as PDDL (STRIPS with "
                    "typing, negative pre-conditions, equality and action costs).")
    parser.add_argument("task", help="task file (domains/*.yaml)")
    parser.add_argument("--out", required=True, metavar="DIR",
                        help="folder for domain.pddl and problem.pddl (created)")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.oac import load_task
    from oacplan.planning.pddl import domain_text, problem_text

    task = load_task(args.task)
    texts = {"domain.pddl": domain_text(task.domain),
             "problem.pddl": problem_text(task.problem, task.domain)}
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
        written = []
        try:
            for name, text in texts.items():
                handle, temporary = tempfile.mkstemp(prefix=f".{name}.", dir=out)
                written.append((temporary, out / name))
                with os.fdopen(handle, "w", encoding="utf-8") as stream:
                    stream.write(text)
            for temporary, final in written:
                os.replace(temporary, final)
        finally:
            for temporary, _ in written:
                if os.path.exists(temporary):
                    os.unlink(temporary)
    except OSError as error:
        raise InputError(f"cannot write PDDL there: {error.strerror or error}",
                         field="--out") from None
    for _, final in written:
        print(final)
    return 0
