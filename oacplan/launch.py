"""The ``oacplan`` command's entry point (``python -m oacplan`` too).

The command line interface is imported inside the interrupt handling: a Ctrl-C or
SIGTERM while the interpreter is still importing it ends the run as one after it does
(one line on stderr, 128 + the signal), not with a traceback.  Once the command has
returned, its exit status stands: a signal while the interpreter shuts down is ignored,
where it would otherwise kill the process without a word after a complete log.
"""

from __future__ import annotations

import sys

from oacplan.execution.interrupts import ignore_from_now, signal_number, terminate_as_interrupt


def main(argv: list[str] | None = None) -> int:
    try:
        with terminate_as_interrupt():
            from oacplan.cli import main as cli
        status = cli(argv)
        ignore_from_now()
        return status
    except KeyboardInterrupt as interrupt:       # in the import, or just as it returned
        print("oacplan: interrupted", file=sys.stderr)
        return 128 + signal_number(interrupt)
