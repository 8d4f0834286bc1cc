"""The optional C extension of the planner: heuristics and successor generation (the
rest of the build is in pyproject.toml).

``optional=True``: where it cannot be compiled, ``pip install .`` still succeeds and the
planner runs the same algorithms in Python (slower)."""

from setuptools import Extension, setup

setup(ext_modules=[Extension("oacplan.planning._native",
                             ["oacplan/planning/_native.c"],
                             extra_compile_args=["-O2"], optional=True)])
