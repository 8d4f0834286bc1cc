"""The ``oacplan`` command: a thin layer over the public API.

Each subcommand lives in its own module of this package and exposes
``register(subparsers, help)``, which adds its parser and sets ``func`` to a callable
taking the parsed arguments and returning the exit code.  Only the subcommand that runs
is imported (``oacplan --help`` lists the others from :data:`SUBCOMMANDS`), and a module
imports what its command needs inside ``run``, so start-up costs what the command uses.

Every error is one line on stderr.  Exit codes, for every subcommand: 0 done (``run``:
the goal holds); 1 the command ran and failed (``run``: the goal does not hold; ``plan``:
no plan; an output that could not be written while running, :class:`OutputError`);
2 bad input -- a file, an argument, an output path -- found before anything was written
(:class:`oacplan.errors.InputError`, and a malformed command line, :class:`Parser`);
130 or 143 stopped by SIGINT or SIGTERM (128 + the signal, as a shell reports it).
"""

from __future__ import annotations

import argparse
import importlib
import re
import sys
import time

from oacplan import __version__
from oacplan.errors import InputError
from oacplan.outputs import OutputError

STARTED = time.perf_counter()        # (nearly) when the process started: the wait counts

# Subcommand modules and their one-line help, in the order ``oacplan --help`` lists them.
SUBCOMMANDS = {
    "demo": "learn and generalize DMPs from analytic demos; write plots",
    "describe": "print a task as the planner sees it (places, reach, facts)",
    "evaluate": "run generated (or the shipped) tasks over seeds; count failure classes",
    "learn": "learn a primitive's movement (DMP) from a demonstration",
    "pddl": "write a YAML task as PDDL (domain.pddl, problem.pddl)",
    "plan": "plan a task (YAML or PDDL) and print the plan",
    "reproduce": "reproduce a table or figure of the papers",
    "run": "plan a task and execute it in the simulator",
    "schema": "print the JSON Schema of a file format, for editors",
    "show": "print a run log as a table (and plot it)",
}

# argparse's wording -> ours ("FIELD: what was expected, got what").
_MESSAGES = [
    (re.compile(r"the following arguments are required: (.+)"),
     lambda m: f"{m[1].split(',')[0].strip()}: expected a value"),
    (re.compile(r"unrecognized arguments: (\S+).*"),
     lambda m: f"{m[1]}: not an option of this command"),
    (re.compile(r"argument (\S+?)(?:/\S+)?: invalid choice: '?(.*?)'? \(choose from (.+)\)"),
     lambda m: f"{m[1]}: expected one of {m[3].replace(chr(39), '')}, got {m[2]!r}"),
    (re.compile(r"argument (\S+?)(?:/\S+)?: expected (\w+) arguments?"),
     lambda m: f"{m[1]}: expected {m[2]} value{'s' if m[2] not in ('one', '1') else ''}"),
    (re.compile(r"argument (\S+?)(?:/\S+)?: invalid \w+ value: (.+)"),
     lambda m: f"{m[1]}: expected a number, got {m[2]}"),
    (re.compile(r"argument (\S+?)(?:/\S+)?: (.+)"), lambda m: f"{m[1]}: {m[2]}"),
]


class UsageError(Exception):
    """A malformed command line, already worded as its one line."""


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (``oacplan run: --seed: expected a
    non-negative integer, got '-1'``) instead of the usage block."""

    command: str | None = None      # on the top-level parser: the subcommand given

    def error(self, message: str):  # type: ignore[override]
        for pattern, wording in _MESSAGES:
            match = pattern.fullmatch(message)
            if match:
                message = wording(match)
                break
        # the top-level parser reports unknown options of the subcommand too
        where = f"{self.prog} {self.command}" if self.command else self.prog
        raise UsageError(f"{where}: {message}")


def _whole_number(least: int, wording: str):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = least - 1
        if value < least:
            raise argparse.ArgumentTypeError(f"expected {wording}, got {text!r}")
        return value
    return parse


def _positive_number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


#: ``type=`` of options that take a count or a seed.
non_negative_int = _whole_number(0, "a non-negative integer")
positive_int = _whole_number(1, "a positive integer")
positive_float = _positive_number


def _command(argv: list[str]) -> str | None:
    """The subcommand named on the command line (the first word that is one)."""
    return next((word for word in argv if word in SUBCOMMANDS), None)


def build_parser(command: str | None = None) -> Parser:
    """The parser, with ``command``'s arguments (the others by name and help only)."""
    parser = Parser(
        prog="oacplan",
        description="Plan and execute manipulation tasks from learned movement primitives.")
    parser.add_argument("--version", action="version", version=f"oacplan {__version__}")
    parser.command = command
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND",
                                       parser_class=Parser)
    for name, help in SUBCOMMANDS.items():
        if name == command:
            importlib.import_module(f"oacplan.cli.{name}").register(subparsers, help)
        else:
            subparsers.add_parser(name, help=help, add_help=False)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        parser = build_parser(_command(argv))
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_help(sys.stderr)
            return 2
        return int(args.func(args) or 0)
    except UsageError as error:
        print(error, file=sys.stderr)
        return 2
    except InputError as error:
        print(f"oacplan: error: {error}", file=sys.stderr)
        return 2
    except OutputError as error:
        print(f"oacplan: error: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt as interrupt:
        signum = getattr(interrupt, "signum", 2)        # SIGINT unless SIGTERM said so
        print("oacplan: interrupted", file=sys.stderr)
        return 128 + signum
