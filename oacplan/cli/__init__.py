"""The ``oacplan`` command: a thin layer over the public API.

Each subcommand lives in its own module of this package and exposes
``register(subparsers)``, which adds its parser and sets ``func`` to a callable taking
the parsed arguments and returning the exit code.  Bad input raises
:class:`oacplan.errors.InputError`; it is printed on one line and the exit code is 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from oacplan import __version__
from oacplan.errors import InputError

# Subcommand modules, in the order ``oacplan --help`` lists them.
SUBCOMMANDS = ["demo", "learn", "pddl", "plan", "reproduce", "run", "show"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="oacplan",
        description="Plan and execute manipulation tasks from learned movement primitives.")
    parser.add_argument("--version", action="version", version=f"oacplan {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in SUBCOMMANDS:
        importlib.import_module(f"oacplan.cli.{name}").register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except InputError as error:
        print(f"oacplan: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("oacplan: interrupted", file=sys.stderr)
        return 130
