"""Where commands write: output paths checked before anything runs, files written whole.

A command checks every path it will write (:func:`check_file`, :func:`check_folder`)
before it reads its first input byte that costs time, so bad paths are bad input (exit 2)
and nothing is left behind.  A file is written to a temporary name in its own folder and
renamed over the target when complete (:func:`write_whole`), so a reader never sees half
a plot or half a video, and a failed write leaves the old file (or none).  A write that
fails anyway (a disk that fills during a run) is an :class:`OutputError`: one line, no
traceback.
"""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

from oacplan.errors import InputError


class OutputError(Exception):
    """An output could not be written although its path was checked (disk full, the
    folder removed meanwhile).  ``str`` is one line naming the file and the reason."""

    def __init__(self, path, error: OSError):
        self.path = str(path)
        super().__init__(f"{self.path}: cannot write: "
                         f"{error.strerror or type(error).__name__}".replace("\n", " "))


def _probe(folder: Path) -> OSError | None:
    """Create and remove a file in ``folder``: the one test of writability that holds on
    every file system (``os.access`` says yes to root on /proc and on read-only mounts)."""
    try:
        handle, name = tempfile.mkstemp(prefix=".oacplan-probe-", dir=folder)
    except OSError as error:
        return error
    os.close(handle)
    os.unlink(name)
    return None


def check_folder(path, field: str, create: bool = True) -> Path:
    """A folder a command writes files into: an existing writable folder, or (with
    ``create``) a path whose nearest existing ancestor is one."""
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise InputError(f"{folder}: expected a folder, got a file", field=field)
    existing = folder
    while not existing.exists():
        if not create or existing.parent == existing:
            raise InputError(f"{folder}: expected an existing folder", field=field)
        existing = existing.parent
    if not existing.is_dir():
        raise InputError(f"{folder}: {existing} is not a folder", field=field)
    error = _probe(existing)
    if error is not None:
        raise InputError(f"{folder}: cannot write there ({error.strerror or error})",
                         field=field)
    return folder


def make_folder(path) -> Path:
    """Create the (checked) folder ``path`` and its parents; a failure is an
    :class:`OutputError`."""
    folder = Path(path)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise OutputError(folder, error) from None
    return folder


def check_file(path, field: str, inputs: Iterable[Path] = (),
               suffixes: tuple[str, ...] = ()) -> Path:
    """A file a command will write: in an existing writable folder, a name the file
    system takes, not a folder or device, and not one of the command's ``inputs``."""
    target = Path(path)
    if not target.name or target.name in (".", ".."):
        raise InputError(f"expected a file name, got {str(path)!r}", field=field)
    if suffixes and target.suffix.lower() not in suffixes:
        raise InputError(f"expected a {' or '.join(suffixes)} file, got {target.name}",
                         field=field)
    folder = target.parent
    if not folder.is_dir():
        raise InputError(f"{target}: the folder {folder} does not exist", field=field)
    limit = _name_limit(folder)
    if len(os.fsencode(target.name)) > limit:
        raise InputError(f"{target.name[:40]}...: a file name of at most {limit} bytes "
                         "expected", field=field)
    if target.exists() or target.is_symlink():
        mode = os.stat(target).st_mode if target.exists() else 0
        if not stat.S_ISREG(mode):
            raise InputError(f"{target}: expected a regular file (or a new one)",
                             field=field)
        resolved = target.resolve()
        for source in inputs:
            if Path(source).exists() and resolved == Path(source).resolve():
                raise InputError(f"{target}: is an input of this command; writing it "
                                 "would replace it", field=field)
    error = _probe(folder)
    if error is not None:
        raise InputError(f"{target}: cannot write in {folder} "
                         f"({error.strerror or error})", field=field)
    return target


def _name_limit(folder: Path) -> int:
    try:
        return int(os.pathconf(folder, "PC_NAME_MAX"))
    except (OSError, ValueError):
        return 255


def write_whole(path, write: Callable[[Path], None]) -> Path:
    """Write a file through ``write(temporary_path)`` and rename it to ``path`` when
    complete; :class:`OutputError` if it cannot be written."""
    target = Path(path)
    handle, name = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=target.suffix,
                                    dir=target.parent)
    os.close(handle)
    temporary = Path(name)
    try:
        write(temporary)
        os.replace(temporary, target)
    except OSError as error:
        raise OutputError(target, error) from None
    finally:
        if temporary.exists():
            temporary.unlink()
    return target
