"""The command's entry point: an interrupt while the interpreter is still importing the
command line interface ends the run as one after it does (one line, 128 + the signal);
one after the command has returned leaves its exit status as it is."""

from __future__ import annotations

import builtins
import signal
import subprocess
import sys

import pytest

from oacplan.execution.interrupts import Interrupted
from oacplan.launch import main


@pytest.mark.parametrize("interrupt, code", [(KeyboardInterrupt(), 130),
                                             (Interrupted(signal.SIGTERM), 143)])
def test_an_interrupt_while_the_cli_is_imported_is_one_line(monkeypatch, capsys,
                                                            interrupt, code):
    real = builtins.__import__

    def importing(name, *args, **kwargs):
        if name == "oacplan.cli":
            raise interrupt
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", importing)
    assert main(["--help"]) == code
    captured = capsys.readouterr()
    assert captured.err == "oacplan: interrupted\n" and captured.out == ""


def test_the_entry_point_runs_the_cli(capsys):
    with pytest.raises(SystemExit) as done:
        main(["--help"])
    assert done.value.code == 0 and capsys.readouterr().out.startswith("usage: oacplan")


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=lambda s: s.name)
def test_a_signal_after_the_command_returned_leaves_its_status(signum):
    # as when Ctrl-C lands while the interpreter shuts down after a complete log: its
    # default action would kill the process silently (status -signum)
    child = ("import os, signal, sys, time\n"
             "from oacplan.launch import main\n"
             "status = main([])\n"
             f"os.kill(os.getpid(), {int(signum)})\n"
             "time.sleep(0.2)\n"
             "sys.exit(status)\n")
    done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 2, done.stderr
    assert done.stderr.startswith("usage: oacplan") and "Traceback" not in done.stderr
