"""Write the files generated from the key registry: ``docs/reference.md`` and the JSON
Schemas ``oacplan/schemas/NAME.schema.json`` (shipped in the package).

``python -m oacplan.oac.keys.generate [ROOT]`` writes them into the checkout ROOT (default:
the one this module is in) and prints each file it changed; the tests check that the
files are what the registry generates.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from oacplan.oac.keys import FORMATS
from oacplan.oac.keys.reference import reference_text

REFERENCE = Path("docs") / "reference.md"
SCHEMAS = Path("oacplan") / "schemas"


def schema_text(name: str) -> str:
    """The JSON Schema of format ``name`` as the shipped file holds it."""
    return json.dumps(FORMATS[name].schema(), indent=2, ensure_ascii=False) + "\n"


def generated() -> dict[Path, str]:
    """Each generated file (relative to the checkout) and its text."""
    files = {REFERENCE: reference_text()}
    files.update({SCHEMAS / f"{name}.schema.json": schema_text(name) for name in FORMATS})
    return files


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m oacplan.oac.keys.generate",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("root", nargs="?", default=str(Path(__file__).resolve().parents[3]),
                        help="the checkout (default: the one holding this module)")
    root = Path(parser.parse_args(argv).root)
    if not (root / "pyproject.toml").is_file():
        parser.error(f"{root} is not an oacplan checkout (no pyproject.toml)")
    for relative, text in generated().items():
        path = root / relative
        if path.is_file() and path.read_text(encoding="utf-8") == text:
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
