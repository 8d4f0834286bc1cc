"""Held-out evaluation: generated tasks run in the simulator, counted by failure class.

>>> from oacplan.evaluation import LocalBackend, evaluate, generated_runs, table
>>> specs = generated_runs(range(10000, 10100), "ev", perturb="push")   # doctest: +SKIP
>>> with LocalBackend(workers=2) as backend:                            # doctest: +SKIP
...     print(table(evaluate(specs, backend, "ev")))

Modules
-------
layout     where objects stand: the scene's spots and free reachable positions, no overlap
goals      the goal grammar: fill k cups, cup on coaster, bottle to a spot, serve then
           clear, combinations
generator  seed -> a symbolically solvable task file (:class:`TaskGenerator`)
runs       one run: its spec, and :func:`~.runs.execute`, which runs it and makes its record
failures   the failure classes, read from a run's log records
backends   local worker processes or Ray tasks; a lost worker's run retried once
progress   the progress bar
report     the success table and the failure classes
evaluate   an evaluation end to end: task files, ``results.jsonl``, ``report.txt``

Generator seeds below :data:`HELD_OUT` are for tuning; the README reports only seeds
from it on (and the shipped tasks from seed 1000 on).
"""

from oacplan.evaluation.backends import LocalBackend, RayBackend
from oacplan.evaluation.evaluate import evaluate, generated_runs, shipped_runs
from oacplan.evaluation.failures import CLASSES
from oacplan.evaluation.generator import HELD_OUT, GeneratedTask, TaskGenerator
from oacplan.evaluation.report import seed_range, table
from oacplan.evaluation.runs import RunSpec, execute, without_wall

__all__ = ["CLASSES", "HELD_OUT", "GeneratedTask", "LocalBackend", "RayBackend", "RunSpec",
           "TaskGenerator", "evaluate", "execute", "generated_runs", "seed_range",
           "shipped_runs", "table", "without_wall"]
