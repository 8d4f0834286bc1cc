"""The ``oacplan`` command's entry point (``python -m oacplan`` too).

The command line interface is imported inside the interrupt handling: a Ctrl-C or
SIGTERM while the interpreter is still importing it ends the run as one after it does
(one line on stderr, 128 + the signal), not with a traceback.
"""

from __future__ import annotations

import sys

from oacplan.execution.interrupts import Interrupted, terminate_as_interrupt


def main(argv: list[str] | None = None) -> int:
    with terminate_as_interrupt():
        try:
            from oacplan.cli import main as cli
        except KeyboardInterrupt as interrupt:
            print("oacplan: interrupted", file=sys.stderr)
            return 128 + (interrupt.signum if isinstance(interrupt, Interrupted) else 2)
    return cli(argv)
