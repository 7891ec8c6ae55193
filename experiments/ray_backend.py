"""Ray as a sweep's backend (``lqbench run --backend ray``): one Ray task per run.

``RayPool`` is what ``run_sweep`` submits its runs to instead of the local process pool: the
same task body (the runner's pool worker, which works in a run only while it holds the run's
lock), the same results, collected with ``ray.wait`` in the order they finish. Each task
declares ``RUN_RESOURCES``, one CPU and no GPU: every learner trains on the CPU (the SB3
learner pins ``device="cpu"``), so no method asks for a GPU.

A task whose worker process dies (``kill -9``, out of memory, a lost node) is run again by Ray,
up to ``MAX_RETRIES`` times. Nothing of the dead attempt survives as a result: its run lock
(an ``flock``) was released by the kernel when the process died, and the retry breaks the
stale lock file and restarts the run's unfinished stage from scratch, as any sweep restarts a
crashed run (finished stages are kept). A retry that finds the lock still held (a worker on a
lost node that still runs) returns ``locked``, and the sweep waits for the run after the
others, as it does for a run that another sweep holds.

The run store is either a directory that every node sees at the same path (a shared file
system with working ``flock``: a local disk for a one-machine cluster, NFS), or a URI that
fsspec can open on every node (``s3://bucket/runs``, ``gs://...``, with s3fs or gcsfs
installed there; ``file:///...``). With a URI, each task stages its run: it downloads the
run into a scratch store on its node, runs it there under the same lock, and uploads what
changed with the markers last (``lqbench.experiments.uri_store``, which also says what
replaces the run locks there). A killed worker's retry downloads the run again, finds the dead
attempt's uploads without their marker, and redoes the run. Every worker must import lqbench, and
the modules of learners named by import path, from the same versions as the driver: a local
cluster's workers use the driver's interpreter and ``sys.path``; on a remote cluster install
lqbench on every node, or start the driver as a Ray job that carries it in its runtime
environment (``ray job submit --working-dir . --runtime-env-json '{"pip": ["lqbench"]}' --
lqbench run CONFIG --backend ray``), or call ``ray.init(address=..., runtime_env=...)``
before ``run_sweep(..., backend="ray")``: a Ray that is already initialised is used as it is.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable, Iterator
from types import ModuleType, TracebackType
from typing import Any

from lqbench.experiments.workers import configure_logging

#: Resources each run's task declares.
RUN_RESOURCES = {"num_cpus": 1, "num_gpus": 0}
#: Times Ray reruns a task whose worker process died before giving up on the sweep.
MAX_RETRIES = 3
#: The message when the ray extra is not installed.
RAY_MISSING = "--backend ray needs the ray extra: pip install lqbench[ray]"


class RayNotInstalledError(ImportError):
    """``--backend ray`` without the ray extra installed."""


def import_ray() -> ModuleType:
    """``import ray``, with the install hint when it is missing.

    Raises:
        RayNotInstalledError: ray is not installed.
    """
    try:
        import ray
    except ImportError as exc:
        raise RayNotInstalledError(RAY_MISSING) from exc
    return ray


def _call(function: Callable[..., Any], args: tuple, log_level: int) -> Any:
    """The body of every task: log as the sweep does, then ``function(*args)``."""
    configure_logging(log_level)
    return function(*args)


class RayFuture:
    """A submitted task: ``result()`` waits for its value (``ray.get``).

    Args:
        ref: The task's object reference.
    """

    def __init__(self, ref: Any):
        self.ref = ref

    def result(self) -> Any:
        """The task's return value.

        Raises:
            ray.exceptions.RayError: Its worker died more than ``MAX_RETRIES`` times, or the
                task raised.
        """
        return import_ray().get(self.ref)


class RayPool:
    """Ray tasks with ``RUN_RESOURCES`` as a context manager, submitted as to an executor.

    Entering connects to Ray: to the cluster at ``address`` (``"auto"``: the one started on
    this machine with ``ray start``, or ``RAY_ADDRESS``), else to a new local cluster of
    ``jobs`` CPUs; a Ray already initialised in this process is used as it is. Leaving shuts
    Ray down only if entering started it.

    Args:
        jobs: CPUs of the local cluster (ignored with ``address``).
        address: Address of a running cluster, or None for a local one.
        log_level: Level of the ``lqbench`` logger in the tasks (their output reaches the
            driver's stderr, prefixed by Ray with the worker's pid).

    Raises:
        RayNotInstalledError: On entering, when ray is not installed.
    """

    def __init__(self, jobs: int, address: str | None = None, log_level: int = logging.INFO):
        if jobs < 1:
            raise ValueError(f"jobs: expected an integer >= 1; found {jobs}")
        self.jobs, self.address, self.log_level = jobs, address, log_level
        self._started = False
        self._remote: Any = None

    def __enter__(self) -> RayPool:
        ray = import_ray()
        if not ray.is_initialized():
            if self.address is None:  # "local": a new cluster, never one found on the machine
                ray.init(
                    address="local",
                    num_cpus=self.jobs,
                    include_dashboard=False,
                    logging_level=logging.WARNING,
                )
            else:
                ray.init(address=self.address, logging_level=logging.WARNING)
            self._started = True
        self._remote = ray.remote(**RUN_RESOURCES, max_retries=MAX_RETRIES)(_call)
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self._started:
            import_ray().shutdown()
            self._started = False

    def submit(self, function: Callable[..., Any], *args: Any) -> RayFuture:
        """Run ``function(*args)`` as a task (``function`` must be importable by name)."""
        if self._remote is None:
            raise RuntimeError("RayPool.submit: enter the pool first (`with RayPool(...)`)")
        return RayFuture(self._remote.remote(function, args, self.log_level))

    @staticmethod
    def as_completed(futures: Iterable[RayFuture]) -> Iterator[RayFuture]:
        """The futures as their tasks finish (``ray.wait``), whatever the order given."""
        ray = import_ray()
        pending = {future.ref: future for future in futures}
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                yield pending.pop(ref)
