"""``oacplan schema NAME [--path]``: the JSON Schema of a file format (task, scene, kind,
library, primitive), as shipped in the package (``oacplan/schemas/``), for editors with
a YAML language server: a file that begins with
``# yaml-language-server: $schema=PATH`` is checked and completed as it is typed.

``--path`` prints where the installed schema file is (for that line) instead of the
schema.  Exit 0.
"""

from __future__ import annotations

FORMATS = ("task", "scene", "kind", "library", "primitive")


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "schema", help=help,
        description="Print the JSON Schema (draft-07) of a file format, generated from the "
                    "key registry (docs/reference.md lists the same keys). Put "
                    "'# yaml-language-server: $schema=PATH' at the top of a file to have "
                    "an editor check it against the schema at PATH (--path).")
    parser.add_argument("format", choices=FORMATS, help="the file format")
    parser.add_argument("--path", action="store_true",
                        help="print the installed schema file's path instead")
    parser.set_defaults(func=run)


def run(args) -> int:
    from importlib.resources import as_file, files

    resource = files("oacplan") / "schemas" / f"{args.format}.schema.json"
    if args.path:
        with as_file(resource) as path:
            print(path.resolve())
    else:
        print(resource.read_text(encoding="utf-8"), end="")
    return 0
