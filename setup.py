"""The optional C extension of the planner's heuristics (the rest is in pyproject.toml).

``optional=True``: where it cannot be compiled, ``pip install .`` still succeeds and the
planner runs its pure-Python heuristics (slower)."""

from setuptools import Extension, setup

setup(ext_modules=[Extension("oacplan.planning.heuristics._relaxation",
                             ["oacplan/planning/heuristics/_relaxation.c"],
                             extra_compile_args=["-O2"], optional=True)])
