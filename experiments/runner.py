"""The main job: train every (env, method, seed), evaluate it paired with the optimum, store it.

A run has two stages, each resumable: training (learned methods: model, normalisation
statistics and learning curve, then ``trained.json``) and the final evaluation (the evaluation
table, then ``complete.json``). Runs execute in a local process pool; each run seeds itself,
so the results do not depend on the number of processes or their order.

A run that raises does not stop the sweep: its stage is recorded as failed in ``failed.json``
(the exception and the last lines of its traceback) and the sweep goes on. A failed run is not
rerun while its config is unchanged (the same seed fails the same way), unless the sweep is
asked to retry failed runs (``lqbench run --retry-failed``).
A process works in a run directory only while it holds the run's lock
(``lqbench.experiments.locks``), so sweeps on one store share its runs: a run locked by
another sweep is left to it, and waited for once the other runs are done. Pool workers die
with the sweep's process (``lqbench.experiments.workers``). Each stage records its wall-clock
time and its CPU time (this process's threads and its terminated children) separately.
On a cluster the runs go to Ray instead (``backend="ray"``: ``lqbench.experiments.ray_backend``),
with the same task body, so the same store, hashes, locks and resumption. A store given as an
fsspec URI (``s3://bucket/runs``) is worked on by staging each run in a local scratch store
(``lqbench.experiments.uri_store``), with either backend.
"""

from __future__ import annotations

import contextlib
import json
import logging
import multiprocessing
import os
import resource
import shutil
import tempfile
import time
import traceback
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np
import pandas as pd

from lqbench.envs.registration import reference_kind
from lqbench.experiments.config import expand_runs
from lqbench.experiments.evaluation import (
    episode_costs,
    exact_cost,
    exact_regret,
    mean_interval,
    reference_policy,
)
from lqbench.experiments.learners import EnvFactory, make_env
from lqbench.experiments.locks import LockedRunError, RunLock
from lqbench.experiments.specs import ExperimentConfig, RunSpec
from lqbench.experiments.store import (
    COMPLETE_FILE,
    CONFIG_FILE,
    CURVE_EPISODES_FILE,
    CURVE_FILE,
    EPISODES_FILE,
    FAILED_FILE,
    TRAINED_FILE,
    StoreURIError,
    atomic_write,
    completion_marker,
    config_hash,
    failure_marker,
    is_trained,
    is_uri,
    library_versions,
    read_json,
    run_dir,
    write_json,
)
from lqbench.experiments.training import load_policy, train
from lqbench.experiments.tuned import check_tuned_runs
from lqbench.experiments.uri_store import download, open_store, store_join, upload
from lqbench.experiments.workers import init_worker

log = logging.getLogger("lqbench")

Stage = Literal["all", "train", "evaluate"]
Backend = Literal["local", "ray"]
#: Where a sweep's runs execute: a local process pool, or Ray tasks.
BACKENDS = ("local", "ray")
#: Lines of a failed run's traceback kept in ``failed.json`` (the innermost frames).
TRACEBACK_LINES = 20
#: Actions of a run whose failure is on record (``RunResult.action``).
FAILED_ACTIONS = ("failed", "failed earlier")


@dataclass(frozen=True)
class RunResult:
    """What one call did to one run: ``action`` is ``skipped``, ``trained``, ``evaluated``,
    ``baseline failed`` (a model-based controller that cannot be built for the env, stored as
    a finished run with status ``failed``: a result of the benchmark), ``untrained`` (asked to
    evaluate a learned run that has no model), ``failed`` (the run raised; ``failed.json``
    holds the exception), ``failed earlier`` (its failure with this config is on record, so
    it was not rerun) or ``locked`` (another process works in it: ``holder`` names it; nothing
    was written). ``error`` is the exception of a failed run, ``Type: message``."""

    run: str
    directory: Path | str  # a URI (str) for a run of a URI store
    action: str
    seconds: float = 0.0
    relative_regret: float | None = None
    error: str = ""
    holder: str = ""


def run_directory(run: RunSpec, runs_root: Path) -> Path:
    """Where a run lives in the store."""
    return run_dir(runs_root, run.config, run.env, run.method.key, run.seed)


def _key(directory: Path, runs_root: Path) -> str:
    """A run's name in logs: its store path, ``<config>/<env>/<method>/seed<k>``."""
    return str(directory.relative_to(runs_root))


def cpu_seconds() -> float:
    """CPU time (user + system) so far of this process, all its threads, and its children
    that have terminated and been waited for; differences of it time a stage."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def _csv(frame: pd.DataFrame) -> str:
    return frame.to_csv(index=False, float_format="%.17g")


def curve_summary(episodes: pd.DataFrame, optimal: float) -> pd.DataFrame:
    """Learning curve from its episodes: per evaluation step, mean J and mean regret with its
    95% t-interval, relative regret and the fraction of diverged episodes."""
    rows = []
    for steps, g in episodes.groupby("steps", sort=True):
        regret, lo, hi = mean_interval(g["regret"].to_numpy())
        rows.append(
            {
                "steps": int(steps),
                "episodes": len(g),
                "mean_J": float(g["J"].mean()),
                "mean_regret": regret,
                "regret_low": lo,
                "regret_high": hi,
                "relative_regret": regret / optimal,
                "diverged": float(np.mean(~np.isfinite(g["J"].to_numpy()))),
            }
        )
    return pd.DataFrame(rows)


def train_run(
    run: RunSpec, runs_root: Path, progress: bool = False, retry_failed: bool = False
) -> RunResult:
    """The training stage of one learned run, unless it already trained with this config, or
    failed to with this config and ``retry_failed`` is False.

    A directory holding anything else (another config's results, a crashed or failed run) is
    wiped first. Writes ``config.json``, the model, ``learning_curve.csv``,
    ``curve_episodes.csv`` and last ``trained.json``.
    """
    from lqbench.controllers import optimal_cost

    directory = run_directory(run, runs_root)
    train_hash = config_hash(run.resolved_training())
    if is_trained(directory, train_hash):
        return RunResult(_key(directory, runs_root), directory, "skipped")
    earlier = failure_marker(directory, "train", train_hash)
    if earlier is not None and not retry_failed:
        return _failed_earlier(directory, runs_root, earlier)
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    write_json(directory / CONFIG_FILE, run.resolved())
    start, cpu = time.perf_counter(), cpu_seconds()
    episodes = train(run, directory, progress=progress)
    seconds, cpu = time.perf_counter() - start, cpu_seconds() - cpu
    optimal = optimal_cost(make_env(run.env).unwrapped.problem)
    atomic_write(directory / CURVE_EPISODES_FILE, _csv(episodes))
    atomic_write(directory / CURVE_FILE, _csv(curve_summary(episodes, optimal)))
    write_json(
        directory / TRAINED_FILE,
        {
            "train_hash": train_hash,
            "total_timesteps": run.method.total_timesteps,
            # SB3 finishes the rollout it is in, so it may collect a few more steps
            "trained_timesteps": int(episodes["steps"].max()),
            "train_seconds": seconds,  # wall-clock
            "train_cpu_seconds": cpu,
            "versions": library_versions(),
        },
    )
    return RunResult(_key(directory, runs_root), directory, "trained", seconds)


def evaluate_run(run: RunSpec, runs_root: Path, retry_failed: bool = False) -> RunResult:
    """The final evaluation of one run, unless it already finished with this config, or
    failed to with this config and ``retry_failed`` is False (a baseline that could not be
    built counts as finished, stored as failed, and is built again with ``retry_failed``).

    Paired episodes of the method and ``reference_policy`` on the evaluation seeds; writes
    ``episodes.csv`` (episode_seed, J, J_optimal, regret; on a task with a state set also
    violation_steps and steps, see ``episode_costs``) and last ``complete.json`` (the config
    hash, the exact optimal cost, the exact cost the policy states, a solver-based
    controller's ``statistics()``, timings, library versions). A model-based controller that
    cannot be built for the env is stored as a failed run with the reason. Timings:
    ``train_seconds`` and ``eval_seconds`` are wall-clock, ``train_cpu_seconds`` and
    ``eval_cpu_seconds`` CPU time (``cpu_seconds``).
    """
    from lqbench.controllers import CONTROLLERS, optimal_cost

    directory = run_directory(run, runs_root)
    digest = config_hash(run.resolved())
    done = completion_marker(directory, digest)
    if done is not None and not (retry_failed and done.get("status") == "failed"):
        return RunResult(_key(directory, runs_root), directory, "skipped")
    earlier = failure_marker(directory, "evaluate", digest)
    if earlier is not None and not retry_failed:
        return _failed_earlier(directory, runs_root, earlier)
    start, cpu = time.perf_counter(), cpu_seconds()
    trained = read_json(directory / TRAINED_FILE)
    if run.method.learned:
        train_hash = config_hash(run.resolved_training())
        if not is_trained(directory, train_hash):
            failed = failure_marker(directory, "train", train_hash)
            if failed is not None:  # its training failed: say so, not "untrained"
                return _failed_earlier(directory, runs_root, failed)
            return RunResult(_key(directory, runs_root), directory, "untrained")
        (directory / COMPLETE_FILE).unlink(missing_ok=True)
        (directory / FAILED_FILE).unlink(missing_ok=True)
    elif directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True, exist_ok=True)
    write_json(directory / CONFIG_FILE, run.resolved())
    probe = make_env(run.env)
    problem = probe.unwrapped.problem
    marker: dict = {
        "config_hash": digest,
        "optimal_cost": optimal_cost(problem),
        "total_timesteps": run.method.total_timesteps,
        "trained_timesteps": trained["trained_timesteps"] if trained else 0,
        "train_seconds": trained["train_seconds"] if trained else 0.0,
        # None: trained by a version that did not record CPU time
        "train_cpu_seconds": trained.get("train_cpu_seconds") if trained else 0.0,
        "versions": library_versions(),
    }
    if run.method.learned:
        policy = load_policy(run.method, directory)
    else:
        try:
            policy = CONTROLLERS[run.method.name].from_env(probe, **run.method.options)
        except (ValueError, TypeError) as exc:
            write_json(
                directory / COMPLETE_FILE,
                {**marker, "status": "failed", "error": f"{type(exc).__name__}: {exc}"},
            )
            return RunResult(
                _key(directory, runs_root),
                directory,
                "baseline failed",
                time.perf_counter() - start,
            )
    ev = run.evaluation
    seeds = np.arange(ev.seed, ev.seed + ev.episodes)
    factory = EnvFactory(run.env)
    violations: dict = {}
    J = episode_costs(policy, factory, seeds, violations=violations)
    J_opt = episode_costs(reference_policy(probe), factory, seeds)
    regret = J - J_opt
    table = pd.DataFrame(
        {"episode_seed": seeds, "J": J, "J_optimal": J_opt, "regret": regret, **violations}
    )
    atomic_write(directory / EPISODES_FILE, _csv(table))
    statistics = getattr(policy, "statistics", None)
    if callable(statistics):  # a solver-based baseline's per-step record (MPC: status, time)
        marker["controller_statistics"] = json.loads(json.dumps(statistics(), default=_plain))
    exact = None if run.method.learned else exact_cost(policy, problem)
    write_json(
        directory / COMPLETE_FILE,
        {
            **marker,
            "status": "ok",
            "exact_cost": exact,
            "exact_regret": exact_regret(exact, marker["optimal_cost"], reference_kind(probe)),
            "eval_seconds": time.perf_counter() - start,
            "eval_cpu_seconds": cpu_seconds() - cpu,
        },
    )
    relative = float(np.mean(regret)) / marker["optimal_cost"]
    return RunResult(
        _key(directory, runs_root), directory, "evaluated", time.perf_counter() - start, relative
    )


def _plain(value: Any) -> Any:
    """A numpy scalar or array as the plain Python value JSON can hold."""
    if isinstance(value, np.generic | np.ndarray):
        return value.tolist()
    raise TypeError(f"controller statistics must be JSON values; found {type(value).__name__}")


def record_failure(run: RunSpec, runs_root: Path, stage: str, exc: Exception) -> RunResult:
    """Store that ``stage`` (``"train"`` or ``"evaluate"``) of a run raised ``exc``.

    Writes ``failed.json``: status ``failed``, the stage and the hash of its config (what
    ``failure_marker`` matches), the exception as ``Type: message`` (whole: SB3's can run
    to many lines) and the last ``TRACEBACK_LINES`` lines of its traceback (the innermost
    frames, where it was raised), the exact optimal cost where the env still
    builds (the report's ``E[J*]``) and the library versions; the resolved config goes beside
    it, and a completion marker of an earlier config is removed. A model trained before a
    failed evaluation is kept.
    """
    from lqbench.controllers import optimal_cost

    directory = run_directory(run, runs_root)
    error = f"{type(exc).__name__}: {exc}"
    frames = "".join(traceback.format_tb(exc.__traceback__)).splitlines()
    resolved = run.resolved_training() if stage == "train" else run.resolved()
    try:
        optimal: float | None = optimal_cost(make_env(run.env).unwrapped.problem)
    except Exception:  # the env itself may be what failed
        optimal = None
    directory.mkdir(parents=True, exist_ok=True)
    write_json(directory / CONFIG_FILE, run.resolved())
    (directory / COMPLETE_FILE).unlink(missing_ok=True)
    write_json(
        directory / FAILED_FILE,
        {
            "status": "failed",
            "stage": stage,
            "hash": config_hash(resolved),
            "error": error,
            "traceback": frames[-TRACEBACK_LINES:],
            "optimal_cost": optimal,
            "versions": library_versions(),
        },
    )
    return RunResult(_key(directory, runs_root), directory, "failed", error=error)


def _failed_earlier(directory: Path, runs_root: Path, marker: dict) -> RunResult:
    return RunResult(
        _key(directory, runs_root), directory, "failed earlier", error=str(marker.get("error"))
    )


def _guarded(stage: str, run: RunSpec, runs_root: Path, **kwargs) -> RunResult:
    """``train_run`` or ``evaluate_run`` (``stage``), with an exception recorded as the run's
    failure (``record_failure``) instead of raised; interrupts (``KeyboardInterrupt``,
    ``SystemExit``) still propagate, leaving a crashed run that the next sweep reruns."""
    function = train_run if stage == "train" else evaluate_run
    try:
        return function(run, runs_root, **kwargs)
    except Exception as exc:
        return record_failure(run, runs_root, stage, exc)


def execute_run(
    run: RunSpec,
    runs_root: Path,
    stage: Stage = "all",
    progress: bool = False,
    retry_failed: bool = False,
) -> RunResult:
    """One run's stages (``all``: train if learned, then evaluate); finished stages are
    skipped, so calling it again after a crash completes the run. A stage that raises is
    recorded as failed (``record_failure``) and ends the run; a stage that failed with the
    same config before is not rerun unless ``retry_failed``."""
    trained = None
    if stage == "train" and not run.method.learned:  # a controller has nothing to train
        directory = run_directory(run, runs_root)
        return RunResult(_key(directory, runs_root), directory, "skipped")
    if run.method.learned and stage in ("all", "train"):
        trained = _guarded("train", run, runs_root, progress=progress, retry_failed=retry_failed)
        if stage == "train" or trained.action in FAILED_ACTIONS:
            return trained
    result = _guarded("evaluate", run, runs_root, retry_failed=retry_failed)
    if trained is not None and trained.action == "trained" and result.action == "evaluated":
        return RunResult(
            result.run,
            result.directory,
            "trained",
            trained.seconds + result.seconds,
            result.relative_regret,
        )
    return result


def _finished(run: RunSpec, directory: Path, stage: Stage, retry_failed: bool = False) -> bool:
    """True when ``execute_run`` would skip the run (read only, so no lock is needed)."""
    if stage == "train":
        return not run.method.learned or is_trained(directory, config_hash(run.resolved_training()))
    marker = completion_marker(directory, config_hash(run.resolved()))
    complete = marker is not None and not (retry_failed and marker.get("status") == "failed")
    if stage == "all" and run.method.learned:
        return complete and is_trained(directory, config_hash(run.resolved_training()))
    return complete


def locked_run(
    run: RunSpec,
    runs_root: Path | str,
    stage: Stage = "all",
    progress: bool = False,
    wait: bool = False,
    retry_failed: bool = False,
) -> RunResult:
    """``execute_run`` holding the run's lock (``RunLock``); a finished run is skipped
    without it. In a store given as a URI string, the run is staged in a local scratch store
    instead (``staged_run``).

    Args:
        wait: Wait for a lock that another process holds; otherwise return at once, with
            action ``locked``, without touching the run.
        retry_failed: Rerun a run whose failure with this config is on record.
    """
    if is_uri(runs_root):
        return staged_run(run, str(runs_root), stage, progress, retry_failed)
    directory = run_directory(run, runs_root)
    if _finished(run, directory, stage, retry_failed):
        return RunResult(_key(directory, runs_root), directory, "skipped")
    lock = RunLock(directory, wait=wait)
    try:
        lock.acquire()
    except LockedRunError as exc:
        holder = str(exc.holder or "another process")
        return RunResult(_key(directory, runs_root), directory, "locked", holder=holder)
    try:
        return execute_run(run, runs_root, stage, progress, retry_failed)
    finally:
        lock.release()


def staged_run(
    run: RunSpec, store: str, stage: Stage, progress: bool, retry_failed: bool
) -> RunResult:
    """``locked_run`` of a run in the URI store ``store`` (which ``locked_run`` calls for a
    URI): skipped when its markers (read through fsspec) say it is finished, else downloaded
    into a scratch store, run there, and its changes uploaded (``upload``). The result's
    ``directory`` is the run's URI."""
    fs, root = open_store(store)
    with tempfile.TemporaryDirectory(prefix="lqbench-stage-") as scratch:
        local_root = Path(scratch) / "store"
        directory = run_directory(run, local_root)
        relative = directory.relative_to(local_root).as_posix()
        remote = store_join(root, relative)
        markers = Path(scratch) / "markers"  # the markers alone, to decide whether to skip
        for marker in (TRAINED_FILE, COMPLETE_FILE):
            if fs.exists(store_join(remote, marker)):
                markers.mkdir(parents=True, exist_ok=True)
                fs.get_file(store_join(remote, marker), str(markers / marker))
        if not _finished(run, markers, stage, retry_failed):
            before = download(fs, remote, directory)
            result = locked_run(run, local_root, stage, progress, retry_failed=retry_failed)
            upload(fs, directory, remote, before)
        else:
            result = RunResult(relative, directory, "skipped")
    return replace(result, directory=store_join(store, relative))


def _worker(
    run: RunSpec,
    runs_root: Path | str,
    stage: Stage,
    wait: bool = False,
    retry_failed: bool = False,
) -> RunResult:
    """Top-level (spawn-safe) entry of a pool process."""
    return locked_run(run, runs_root, stage, progress=False, wait=wait, retry_failed=retry_failed)


def worker_pool(
    jobs: int, backend: Backend = "local", address: str | None = None
) -> tuple[Any, Callable[[Iterable[Any]], Iterator[Any]]]:
    """Where a sweep's runs or a study's trials execute, unentered: ``(pool, as_completed)``.

    ``backend="ray"``: a ``RayPool`` (one Ray task per call, on the cluster at ``address`` or
    a new local one of ``jobs`` CPUs) and its ``as_completed``; ``"local"`` with ``jobs > 1``:
    a pool of ``jobs`` fresh (spawned) processes that die with this one, and
    ``concurrent.futures.as_completed``; ``"local"`` with one job: ``(None, as_completed)``,
    for work done in this process. Either pool takes ``submit(function, *args)`` with an
    importable ``function``.

    Raises:
        ValueError: An unknown ``backend``, an ``address`` without ``backend="ray"``, or
            ``jobs`` below 1.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: expected one of {BACKENDS}; found {backend!r}")
    if address is not None and backend != "ray":
        raise ValueError(f"address: only used with backend 'ray'; found backend {backend!r}")
    if jobs < 1:
        raise ValueError(f"jobs: expected an integer >= 1; found {jobs}")
    if backend == "ray":
        from lqbench.experiments.ray_backend import RayPool

        pool = RayPool(jobs, address, log.getEffectiveLevel())
        return pool, pool.as_completed
    if jobs == 1:
        return None, as_completed
    pool = ProcessPoolExecutor(
        max_workers=jobs,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=init_worker,
        initargs=(os.getpid(), log.getEffectiveLevel()),
    )
    return pool, as_completed


@contextlib.contextmanager
def entered(pool: Any) -> Iterator[Any]:
    """``with pool``, except that an interrupt (Ctrl-C) or an error ends a process pool's work
    at once: leaving a ``ProcessPoolExecutor`` would wait for every task submitted to run,
    and cancelling them leaves those already handed to its call queue. The tasks not started
    are cancelled and the workers terminated; what they were running is left as a crashed run
    or an interrupted trial, which the next sweep or study reruns (breaking their locks)."""
    with pool:
        try:
            yield pool
        except BaseException:
            if isinstance(pool, ProcessPoolExecutor):
                # its workers, read before shutdown forgets them
                workers = list((getattr(pool, "_processes", None) or {}).values())
                pool.shutdown(wait=False, cancel_futures=True)
                for process in workers:
                    process.terminate()
            raise


def run_sweep(
    cfg: ExperimentConfig,
    runs_root: Path | str,
    jobs: int = 1,
    stage: Stage = "all",
    runs: list[RunSpec] | None = None,
    retry_failed: bool = False,
    backend: Backend = "local",
    address: str | None = None,
) -> list[RunResult]:
    """Every run of a config (or the given subset), ``jobs`` at a time.

    With ``jobs > 1`` runs go to a pool of fresh (spawned) processes, which die with this
    one; results are the same as sequentially since every run seeds itself. With
    ``backend="ray"`` each run is one Ray task (one CPU; ``lqbench.experiments.ray_backend``)
    on the cluster at ``address``, or on a local cluster of ``jobs`` CPUs, with the same
    results. A ``runs_root`` that is a URI string (``s3://bucket/runs``, ``file:///...``) is
    opened with fsspec and each run staged (``staged_run``),
    with either backend. Finished runs are skipped; so are failed runs whose config is
    unchanged, unless ``retry_failed``. A run that raises is recorded as failed and the
    sweep goes on. A run that another process has locked is left alone, then waited for
    after the other runs (and skipped if that process finished it, run if it died).

    Args:
        runs_root: The run store: a directory, or a URI string that fsspec can open.
        backend: ``"local"`` (this process, or a process pool) or ``"ray"``.
        address: The Ray cluster's address (``backend="ray"`` only); None starts a local one.

    Returns:
        One ``RunResult`` per run, in config order.

    Raises:
        ValueError: An unknown ``backend``, or an ``address`` without ``backend="ray"``.
        StoreURIError: A URI ``runs_root`` that fsspec cannot open, a ``pathlib.Path`` made
            from a URI, or a ``memory://`` store with other processes.
        RayNotInstalledError: ``backend="ray"`` without the ray extra.
        ConfigError: A learned method without a tuned file among the runs of a config that
            uses tuned files (``check_tuned_runs``).
    """
    from tqdm import tqdm
    from tqdm.contrib.logging import logging_redirect_tqdm

    todo = expand_runs(cfg) if runs is None else runs
    check_tuned_runs(cfg, todo)
    pool, completed = worker_pool(jobs, backend, address)  # nothing starts before a submit
    if is_uri(runs_root):
        fs, _ = open_store(str(runs_root))  # its errors before any work
        if "memory" in fs.protocol and (jobs > 1 or backend == "ray"):
            raise StoreURIError(
                f"runs_root: a memory:// store exists in this process only, so it needs "
                f"jobs=1 and backend 'local'; found jobs={jobs}, backend {backend!r}"
            )
    results: list[RunResult | None] = [None] * len(todo)
    bar = tqdm(total=len(todo), desc=f"sweep {cfg.name}", unit="run", disable=None)
    with logging_redirect_tqdm(loggers=[log]), bar:
        if pool is None:
            locked = []
            for i, run in enumerate(todo):
                bar.set_postfix_str(run.name)
                results[i] = _report(
                    locked_run(run, runs_root, stage, progress=True, retry_failed=retry_failed)
                )
                if results[i].action == "locked":
                    locked.append(i)
                else:
                    bar.update()
            for i in locked:
                bar.set_postfix_str(todo[i].name)
                result = locked_run(
                    todo[i], runs_root, stage, True, wait=True, retry_failed=retry_failed
                )
                results[i] = _report(result, True)
                bar.update()
        else:
            with entered(pool):
                futures = {
                    pool.submit(_worker, run, runs_root, stage, False, retry_failed): i
                    for i, run in enumerate(todo)
                }
                waits = {}  # queued behind every first attempt
                for future in completed(futures):
                    i = futures[future]
                    results[i] = _report(future.result())
                    if results[i].action == "locked":
                        retry = pool.submit(_worker, todo[i], runs_root, stage, True, retry_failed)
                        waits[retry] = i
                    else:
                        bar.update()
                for future in completed(waits):
                    results[waits[future]] = _report(future.result(), waited=True)
                    bar.update()
    return [r for r in results if r is not None]


def _report(result: RunResult, waited: bool = False) -> RunResult:
    if result.action == "locked":
        log.info("%s: locked by %s; waiting for it after the other runs", result.run, result.holder)
    elif result.action == "skipped" and waited:
        log.info("%s: finished by the process that held its lock", result.run)
    elif result.action == "skipped":
        log.debug("%s: finished earlier, skipped", result.run)
    elif result.action == "untrained":
        log.warning("%s: not trained yet (run `lqbench train` first)", result.run)
    elif result.action == "baseline failed":
        log.warning("%s: baseline failed, stored as failed (see complete.json)", result.run)
    elif result.action == "failed":
        log.error(
            "%s: failed: %s (see %s)",
            result.run,
            first_line(result.error),
            f"{result.directory}/{FAILED_FILE}",
        )
    elif result.action == "failed earlier":
        log.warning(
            "%s: failed earlier with this config, not rerun (--retry-failed reruns it): %s",
            result.run,
            first_line(result.error),
        )
    else:
        regret = (
            ""
            if result.relative_regret is None
            else (f", relative regret {result.relative_regret:.3g}")
        )
        log.info("%s: %s in %.1f s%s", result.run, result.action, result.seconds, regret)
    return result


def first_line(text: str, limit: int = 200) -> str:
    """The first line of an error message, cut to ``limit`` characters (SB3's messages can
    hold whole tensors)."""
    line = text.strip().partition("\n")[0]
    return line if len(line) <= limit else line[: limit - 3] + "..."
