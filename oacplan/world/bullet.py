"""PyBullet, imported without its banner.

``import pybullet`` prints "pybullet build time: ..." from C on the process's standard
error, where a command's one-line errors go.  Every module of oacplan takes PyBullet from
here: the first import runs with file descriptor 2 pointed at the null device.
"""

from __future__ import annotations

import os
import sys


def _import_quietly():
    sys.stderr.flush()
    saved = os.dup(2)
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 2)
        import pybullet as module
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(null)
    return module


pybullet = _import_quietly()
