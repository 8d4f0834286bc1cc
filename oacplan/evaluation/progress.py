"""How far an evaluation is: a progress bar on a terminal, a line per run elsewhere.

On a terminal (tqdm): runs done of all, the success so far and tqdm's estimate of the
time left from the rate so far.  Written to a file or a pipe, where a bar would be
noise: one line per finished run.
"""

from __future__ import annotations

import sys
from typing import TextIO


class Progress:
    """Counts records as they arrive.

    Parameters
    ----------
    total : int
        How many runs the evaluation has.
    stream : file, optional
        Where it shows (standard error by default).
    """

    def __init__(self, total: int, stream: TextIO | None = None):
        self.total = total
        self.stream = stream or sys.stderr
        self.done = 0
        self.succeeded = 0
        self.bar = None
        if self.stream.isatty():
            from tqdm import tqdm  # type: ignore[import-untyped]

            self.bar = tqdm(total=total, file=self.stream, unit="run", dynamic_ncols=True,
                            smoothing=0.0)     # the mean rate: runs differ widely in length

    def update(self, record: dict) -> None:
        """One more run finished with ``record``."""
        self.done += 1
        self.succeeded += bool(record["success"])
        share = 100.0 * self.succeeded / self.done
        if self.bar is not None:
            self.bar.set_postfix_str(f"success {self.succeeded}/{self.done} ({share:.0f} %)",
                                     refresh=False)
            self.bar.update(1)
            return
        verdict = "success" if record["success"] else f"FAILED ({record['failure']})"
        print(f"run {self.done}/{self.total}: {record['task']} seed {record['seed']} "
              f"{verdict}; success so far {self.succeeded}/{self.done}", file=self.stream,
              flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
