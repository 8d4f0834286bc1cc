"""Where the runs run: local worker processes, or Ray tasks on a local or remote cluster.

Both backends run :func:`.runs.execute`, at most ``workers`` runs at once, and hand each
record to ``deliver`` as it arrives.  A run whose worker dies -- a crash, a kill, a lost
node -- is run once more; if its worker dies again it is reported as a ``worker lost``
record, never dropped.  Workers run single-threaded numerics (:data:`THREADS`): on a
shared machine the workers, not BLAS threads, use the cores.

Each is a context manager: entering it starts what it needs (the fork server, the Ray
connection), so that a bad ``--ray`` address fails before anything is written.
``LocalBackend`` runs each run in a fresh process, forked from a server process that has
imported the heavy modules once (``forkserver``; ``spawn`` where there is none), so a run
starts in a fraction of a second.  ``RayBackend`` submits each run as a Ray task (one
CPU) to the cluster at ``address``, or to a local Ray instance of ``workers`` CPUs; Ray
runs task after task in its worker processes, which saves each run a worker's start and
the learning of the library's movements (cached per process, deterministic); a run
builds and closes its own simulator, so the records are those of fresh processes
(``tests/evaluation/test_backends.py``).
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
from collections import deque
from collections.abc import Callable
from multiprocessing.connection import Connection, wait
from typing import TYPE_CHECKING, Any, cast

from oacplan.errors import InputError
from oacplan.evaluation.runs import WALL, RunSpec, execute, lost

if TYPE_CHECKING:
    from typing_extensions import Self

ATTEMPTS = 2            # a run is tried this often before it is reported lost
THREADS = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
PRELOAD = ["oacplan.evaluation.runs", "oacplan.execution"]   # imported once, by the fork server

Deliver = Callable[[dict], None]


class _Attempts:
    """Counts each run's attempts and settles a worker's death: again, or lost."""

    def __init__(self, specs: list[RunSpec]):
        self.queue = deque(specs)
        self.count: dict[int, int] = {}

    def next(self) -> RunSpec:
        spec = self.queue.popleft()
        self.count[spec.run] = self.count.get(spec.run, 0) + 1
        return spec

    def finished(self, spec: RunSpec, record: dict, deliver: Deliver) -> None:
        record[WALL]["attempts"] = self.count[spec.run]
        deliver(record)

    def died(self, spec: RunSpec, why: str, deliver: Deliver) -> None:
        if self.count[spec.run] < ATTEMPTS:
            self.queue.appendleft(spec)
        else:
            deliver(lost(spec, why, self.count[spec.run]))


def _child(spec: RunSpec, connection: Connection) -> None:
    """A local worker: run ``spec``, send its record."""
    try:
        connection.send(execute(spec))
    except KeyboardInterrupt:
        pass
    finally:
        connection.close()


def _death(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        return f"the worker was killed by {signal.Signals(-exitcode).name}"
    return f"the worker exited (code {exitcode}) without a record"


def _start_quiet_server() -> None:
    """Start the fork server with its output (and so its children's) going nowhere:
    PyBullet prints a banner when it is imported, and the driver's terminal shows the
    progress bar and the table.  A run's errors come back in its record."""
    import multiprocessing.forkserver

    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        multiprocessing.forkserver.ensure_running()
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


class LocalBackend:
    """Local worker processes, at most ``workers`` at once.  Used as a context manager
    (``with LocalBackend(2) as backend: backend.run(...)``), like :class:`RayBackend`."""

    def __init__(self, workers: int = 1):
        self.workers = workers
        method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() \
            else "spawn"
        self.context: Any = multiprocessing.get_context(method)    # its Process, Pipe

    def __enter__(self) -> Self:
        os.environ.update(THREADS)       # before the fork server starts: it imports numpy
        if self.context.get_start_method() == "forkserver":
            self.context.set_forkserver_preload(PRELOAD)
            _start_quiet_server()
        return self

    def __exit__(self, *exc: object) -> None:
        """The fork server stays for the next evaluation of this process."""

    def run(self, specs: list[RunSpec], deliver: Deliver) -> None:
        """Run ``specs``, each record to ``deliver`` as it arrives."""
        attempts = _Attempts(specs)
        running: dict[Connection, tuple[multiprocessing.process.BaseProcess, RunSpec]] = {}
        try:
            while attempts.queue or running:
                while attempts.queue and len(running) < self.workers:
                    spec = attempts.next()
                    receiver, sender = self.context.Pipe(duplex=False)
                    process = self.context.Process(target=_child, args=(spec, sender),
                                                   daemon=True)
                    process.start()
                    sender.close()
                    running[receiver] = (process, spec)
                for ready in wait(list(running)):
                    receiver = cast(Connection, ready)
                    process, spec = running.pop(receiver)
                    try:
                        record = receiver.recv()
                    except EOFError:          # it died before it sent its record
                        record = None
                    receiver.close()
                    process.join()
                    if record is None:
                        attempts.died(spec, _death(process.exitcode), deliver)
                    else:
                        attempts.finished(spec, record, deliver)
        finally:
            for process, _ in running.values():
                process.terminate()
                process.join()


class RayBackend:
    """Ray tasks on the cluster at ``address`` (None: a new local instance of
    ``workers`` CPUs), at most ``workers`` in flight (None: as many as the cluster has
    CPUs).  Entering it connects (:class:`InputError` when it cannot), leaving it
    disconnects."""

    def __init__(self, address: str | None = None, workers: int | None = None):
        self.address = address
        self.workers = workers

    def __enter__(self) -> Self:
        import logging

        import ray

        # A local instance's workers inherit this environment; a cluster's get it as
        # their runtime environment (which makes each worker start slower).
        os.environ.update(THREADS)
        try:
            ray.init(address=self.address,
                     num_cpus=self.workers if self.address is None else None,
                     include_dashboard=False, log_to_driver=False,
                     logging_level=logging.WARNING,
                     runtime_env=None if self.address is None else {"env_vars": THREADS})
        except (ConnectionError, RuntimeError, ValueError) as error:
            why = (str(error).strip() or type(error).__name__).splitlines()[0]
            where = self.address or "a new local instance"
            raise InputError(f"cannot start or reach Ray at {where}: {why}",
                             field="--ray") from None
        return self

    def __exit__(self, *exc: object) -> None:
        import ray

        ray.shutdown()

    def run(self, specs: list[RunSpec], deliver: Deliver) -> None:
        """Run ``specs``, each record to ``deliver`` as it arrives."""
        import ray

        attempts = _Attempts(specs)
        flying: dict = {}
        try:
            task = ray.remote(num_cpus=1, max_retries=0)(execute)
            limit = self.workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
            while attempts.queue or flying:
                while attempts.queue and len(flying) < limit:
                    spec = attempts.next()
                    flying[task.remote(spec)] = spec
                done, _ = ray.wait(list(flying), num_returns=1)
                for ref in done:
                    spec = flying.pop(ref)
                    try:
                        attempts.finished(spec, ray.get(ref), deliver)
                    except ray.exceptions.RayError as error:
                        why = str(error).strip().splitlines()[0][:200]
                        attempts.died(spec, f"{type(error).__name__}: {why}", deliver)
        finally:
            for ref in flying:          # interrupted: a cluster would run them on
                ray.cancel(ref, force=True)
