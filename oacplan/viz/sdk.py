"""The Rerun SDK (the optional extra ``oacplan[viz]``) and where a recording goes.

A command that records checks, before it reads or runs anything, that the SDK is there
in a version it was built for, and that the recording can go where it was asked to:
a ``.rrd`` file (:func:`oacplan.outputs.check_file`), or -- ``--rerun`` without a path
-- a viewer spawned on this machine's display.  Each problem is an
:class:`~oacplan.errors.InputError` (one line, exit 2).
"""

from __future__ import annotations

import os
import shutil
import sys
from collections.abc import Iterable
from pathlib import Path
from types import ModuleType

from oacplan.errors import InputError
from oacplan.outputs import check_file

MINIMUM_VERSION = (0, 46)       # the SDK's column API as this package uses it
SUFFIX = ".rrd"


def rerun_sdk(field: str = "--rerun") -> ModuleType:
    """The ``rerun`` module, or :class:`InputError` naming the extra to install."""
    try:
        import rerun
    except ImportError:
        raise InputError("rerun-sdk is not installed: install oacplan[viz] "
                         "(pip install 'oacplan[viz]')", field=field) from None
    version = _version(str(getattr(rerun, "__version__", "0")))
    if version < MINIMUM_VERSION:
        wanted = ".".join(map(str, MINIMUM_VERSION))
        raise InputError(f"rerun-sdk {rerun.__version__} is installed, {wanted} or newer "
                         "expected: install oacplan[viz]", field=field)
    return rerun


def _version(text: str) -> tuple[int, ...]:
    numbers = []
    for part in text.split(".")[:2]:
        digits = "".join(c for c in part if c.isdigit()) if part[:1].isdigit() else ""
        numbers.append(int(digits) if digits else 0)
    return tuple(numbers)


def has_display() -> bool:
    """Whether a viewer window can open: always on macOS and Windows; on other systems
    when an X11 or Wayland display is set."""
    if sys.platform in ("darwin", "win32"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def viewer_executable() -> str | None:
    """The Rerun viewer that came with the SDK: beside this Python (a virtual
    environment need not be on PATH), else ``rerun`` on PATH; None if neither."""
    beside = Path(sys.executable).with_name("rerun.exe" if sys.platform == "win32" else "rerun")
    return str(beside) if beside.is_file() else shutil.which("rerun")


def check_target(target: str | os.PathLike | bool, field: str = "--rerun",
                 inputs: Iterable[Path] = ()) -> Path | None:
    """Where a recording goes: its ``.rrd`` path, or None to spawn the viewer
    (``target`` True); :class:`InputError` when the SDK is missing, the path cannot be
    written (``inputs``: files it must not replace) or there is no display to spawn on."""
    rerun_sdk(field)
    if target is True:
        if not has_display():
            raise InputError("no display to open the viewer on: expected a recording "
                             f"path, e.g. {field} run{SUFFIX}", field=field)
        if viewer_executable() is None:
            raise InputError("the Rerun viewer (rerun) is not installed: install "
                             "oacplan[viz], or give a recording path", field=field)
        return None
    if target is False:
        raise InputError(f"expected a {SUFFIX} path or True (spawn the viewer)", field=field)
    return check_file(target, field, inputs, suffixes=(SUFFIX,))
