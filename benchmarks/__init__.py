"""Benchmark scripts (run them as ``python benchmarks/NAME.py``) and the modules they
share: the task generators and the peer planners' harness, which the planning tests
import too.  A regular package so ``benchmarks.X`` names this folder only; not shipped
(``pyproject.toml`` packages ``oacplan*``)."""
