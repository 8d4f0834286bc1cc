"""Interrupts of a run: SIGINT and SIGTERM end it the same way, never mid-record.

A run that is stopped (Ctrl-C, or SIGTERM from ``timeout``, CI or a container) writes its
log's ``done`` record with ``interrupted: true`` and exits 128 + the signal's number
(130, 143), as a shell reports a process killed by it.  :func:`terminate_as_interrupt`
makes SIGTERM raise like SIGINT does; :func:`deferred` holds both back while a record or
the log's first line is written, so a log is never cut inside a line or left empty.
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager

_SIGNALS = {signal.SIGINT, signal.SIGTERM}


class Interrupted(KeyboardInterrupt):
    """The run was stopped by ``signum`` (SIGINT raises a plain KeyboardInterrupt)."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def signal_number(interrupt: KeyboardInterrupt) -> int:
    """The signal behind an interrupt: SIGTERM's, else SIGINT's."""
    return interrupt.signum if isinstance(interrupt, Interrupted) else int(signal.SIGINT)


def _raise_interrupted(signum: int, _frame) -> None:
    raise Interrupted(signum)


@contextmanager
def terminate_as_interrupt() -> Iterator[None]:
    """Within the block SIGTERM raises :class:`Interrupted` (in the main thread)."""
    try:
        previous = signal.signal(signal.SIGTERM, _raise_interrupted)
    except ValueError:          # not the main thread: signals go to the main thread anyway
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def ignore_from_now() -> None:
    """SIGINT and SIGTERM are ignored for the rest of the process.

    For the moment a command's outcome is decided: the interpreter's own shutdown puts
    back the default action of a signal it handles (killing the process silently), but
    not of an ignored one.
    """
    for s in _SIGNALS:
        signal.signal(s, signal.SIG_IGN)


_PENDING: list[int] = []          # signals that arrived while deferred


def _defer(signum: int, _frame) -> None:
    _PENDING.append(signum)


@contextmanager
def deferred() -> Iterator[None]:
    """SIGINT and SIGTERM wait until the block is done, then act.

    Python runs signal handlers in the main thread between bytecodes, whichever thread
    the kernel delivered the signal to (numpy's threads included), so the handlers are
    swapped for one that notes the signal; at the end the old ones are back and a noted
    signal is handled by them.  Outside the main thread signals cannot arrive here.
    """
    try:
        previous = {s: signal.signal(s, _defer) for s in _SIGNALS}
    except ValueError:                  # not the main thread
        yield
        return
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        if _PENDING:
            signum = _PENDING[0]
            _PENDING.clear()
            handler = previous[signal.Signals(signum)]
            if callable(handler):
                handler(signum, None)
            elif handler == signal.SIG_DFL:
                raise KeyboardInterrupt if signum == signal.SIGINT else Interrupted(signum)
