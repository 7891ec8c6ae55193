"""The Ray backend (``lqbench run --backend ray``): the tables of the local backend, a worker
killed mid-run retried without loss, a killed driver resumed, and the inputs it refuses.

The sweeps are those of ``test_processes`` (LQR and a least-squares learner that sleeps, on
two seeds) on a local Ray cluster of two CPUs: the one the sweep starts itself where
``lqbench`` runs in a subprocess, the module's ``cluster`` where it runs in this process.
Every wait is bounded, and every process a test starts is killed at its end if it still runs.
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
from collections import Counter
from pathlib import Path

import pytest

from lqbench.experiments import cli, runner
from lqbench.experiments.cli import main
from lqbench.experiments.config import load_config
from lqbench.experiments.ray_backend import RayNotInstalledError
from lqbench.experiments.runner import run_sweep
from lqbench.experiments.tuned import read_tuned_file
from lqbench.experiments.tuning import tune_config
from lqbench.experiments.uri_store import StoreURIError
from tests.experiments import test_processes
from tests.experiments.test_config import DI, write_config
from tests.experiments.test_pipeline import _assert_same_tables
from tests.experiments.test_processes import (
    _alive,
    _argv,
    _config,
    _descendants,
    _kill,
    _lqbench,
    _stat,
    _wait_until,
    _work_log,
)
from tests.experiments.test_tuning import PACED, _study, assert_one_study_of_workers
from tests.experiments.test_tuning import _config as _tuning_config

ray = pytest.importorskip("ray")

#: The uninterrupted sequential sweep of ``_config`` on the local backend (a fixture).
reference = test_processes.reference
KILLED_ONCE = "tests.experiments.toy_learner:KilledOnce"
RAY = ("--backend", "ray", "--jobs", "2")
#: The runs of ``_config``, as the log names them.
ALL_RUNS = test_processes.ALL_RUNS


@pytest.fixture(scope="module")
def cluster():
    """A local Ray cluster of two CPUs, shared by the module's in-process sweeps (which use a
    Ray already initialised as it is, and leave it running)."""
    ray.init(address="local", num_cpus=2, include_dashboard=False)
    yield
    ray.shutdown()


def _markers(root: Path) -> dict[str, tuple[bytes, int]]:
    """Every completion marker of a store: run -> (contents, mtime in ns)."""
    store = root / "runs"
    return {
        str(path.parent.relative_to(store)): (path.read_bytes(), path.stat().st_mtime_ns)
        for path in store.glob("**/complete.json")
    }


def _assert_all_finished(root: Path, reference: Path) -> None:
    """Every run finished ok, with the reference's content hash where its resolved config is
    the reference's; no lock or temporary file is left, and the tables are the reference's."""
    for run in ALL_RUNS:
        marker, expected = (
            json.loads((store / "runs" / run / "complete.json").read_text())
            for store in (root, reference)
        )
        config, expected_config = (
            json.loads((store / "runs" / run / "config.json").read_text())
            for store in (root, reference)
        )
        assert marker["status"] == "ok"
        assert (marker["config_hash"] == expected["config_hash"]) == (config == expected_config)
    store = root / "runs"
    assert not list(store.glob("**/*.lock")) and not list(store.glob("**/*.tmp*"))
    _assert_same_tables(root, reference)


@pytest.mark.slow
def test_a_killed_driver_resumes_without_recomputing_finished_runs(tmp_path, reference):
    """``kill -9`` of ``lqbench run --backend ray`` and its local cluster (as when its
    machine dies) once a run has finished and before all have: a rerun does the others and
    only them, leaves the finished runs' markers as they were (contents and modification
    time) and gives the tables of the uninterrupted sweep."""
    write_config(tmp_path, _config(sleep=2.0))
    driver = _lqbench(*_argv(tmp_path, "rep", *RAY))
    processes: dict[int, int] = {}
    rerun = None
    try:
        _wait_until(lambda: _markers(tmp_path), 120, "a finished run", driver)
        processes = _descendants(driver.pid)  # the cluster's: its own, the workers
        driver.kill()
        _kill(processes)
        _wait_until(lambda: not _alive(processes), 10, f"the end of the cluster {processes}")
        before = _markers(tmp_path)
        assert 0 < len(before) < len(ALL_RUNS), before  # killed mid-sweep
        rerun = _lqbench(*_argv(tmp_path, "rep", *RAY))
        assert rerun.wait(timeout=180) == 0, rerun.output
    finally:
        driver.kill()
        if rerun is not None:
            rerun.kill()
        _kill(processes)
    after = _markers(tmp_path)
    assert {run: after[run] for run in before} == before
    assert _work_log(rerun.output) == Counter(r for r in ALL_RUNS if r not in before)
    _assert_all_finished(tmp_path, reference)


def test_an_unknown_backend_is_rejected_by_the_parser(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(_argv(tmp_path, "rep", "--backend", "dask"))
    assert exit_.value.code == 2
    assert "argument --backend: invalid choice: 'dask'" in capsys.readouterr().err
    assert cli.BACKENDS == runner.BACKENDS


def test_an_address_needs_the_ray_backend(tmp_path, capsys):
    write_config(tmp_path, _config(sleep=0.0))
    assert main(_argv(tmp_path, "rep", "--address", "auto")) == 2
    err = capsys.readouterr().err
    assert "lqbench: --address: only used with --backend ray; found --backend local" in err
    assert not (tmp_path / "runs").exists()
    cfg = load_config(tmp_path / "cfg.yaml")
    with pytest.raises(ValueError, match=r"address: only used with backend 'ray'; found .*local"):
        run_sweep(cfg, tmp_path / "runs", address="auto")
    with pytest.raises(ValueError, match=r"backend: expected one of \('local', 'ray'\); found"):
        run_sweep(cfg, tmp_path / "runs", backend="dask")  # type: ignore[arg-type]


def _uri_argv(root: Path, *extra: str) -> list[str]:
    """``_argv`` with the store as a ``file://`` URI (fsspec's local file system)."""
    argv = _argv(root, "rep", *extra)
    argv[argv.index("--runs-dir") + 1] = f"file://{root / 'runs'}"
    return argv


@pytest.mark.parametrize("store", ["s3://bucket/runs", "foo://bucket/runs"])
def test_the_ray_backend_refuses_a_store_uri_fsspec_cannot_open(tmp_path, capsys, store):
    write_config(tmp_path, _config(sleep=0.0))
    argv = ["run", str(tmp_path / "cfg.yaml"), "--runs-dir", store, "--no-report", *RAY]
    if store.startswith("s3") and importlib.util.find_spec("s3fs") is not None:
        pytest.skip("s3fs is installed: s3:// opens")
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "lqbench: --runs-dir: expected a directory path or a URI whose scheme fsspec" in err
    scheme = store.partition(":")[0]
    assert f"found {store!r}, whose scheme {scheme!r}" in err and "Traceback" not in err
    # through the API, as a Path (which keeps one slash of the scheme's two)
    with pytest.raises(StoreURIError, match=r"^runs_root: expected a URI as a string"):
        run_sweep(load_config(tmp_path / "cfg.yaml"), Path(store), backend="ray")


def test_the_ray_backend_without_ray_says_how_to_install_it(tmp_path, capsys, monkeypatch):
    write_config(tmp_path, _config(sleep=0.0))
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    assert main(_argv(tmp_path, "rep", *RAY)) == 2
    err = capsys.readouterr().err
    assert "lqbench: --backend ray needs the ray extra: pip install lqbench[ray]" in err
    assert not (tmp_path / "runs").exists()
    with pytest.raises(RayNotInstalledError, match=r"pip install lqbench\[ray\]"):
        run_sweep(load_config(tmp_path / "cfg.yaml"), tmp_path / "runs", backend="ray")


@pytest.mark.slow
def test_ray_gives_the_tables_of_the_local_backend_and_resumes(
    tmp_path, reference, cluster, capsys
):
    """One Ray task per run: the same results, bit for bit, and the same content hashes as
    the local backend; a second sweep finds every run finished and rewrites nothing."""
    write_config(tmp_path, _config(sleep=0.0))
    assert main(_argv(tmp_path, "rep", *RAY)) == 0
    assert _work_log(capsys.readouterr().err) == Counter(ALL_RUNS)
    _assert_all_finished(tmp_path, reference)
    before = _markers(tmp_path)
    assert main(_argv(tmp_path, "rep", *RAY)) == 0
    assert _work_log(capsys.readouterr().err) == Counter()
    assert _markers(tmp_path) == before
    assert ray.is_initialized()  # the sweep used the cluster it found, and left it running


@pytest.mark.slow
def test_a_worker_killed_mid_run_is_retried_and_nothing_is_lost(
    tmp_path, reference, cluster, capsys
):
    """The first learned run to start ``kill -9``s its Ray worker: Ray runs the task again,
    the retry takes over the dead worker's lock and restarts the run, and the sweep ends with
    every run done once and the tables of the uninterrupted sweep."""
    config = _config(sleep=0.0)
    marker = tmp_path / "killed"
    config["methods"][1] = {
        "name": KILLED_ONCE,
        "label": "PacedLeastSquaresLQR",  # the reference's runs and tables
        "total_timesteps": 200,
        "hyperparams": {"marker": str(marker)},
    }
    write_config(tmp_path, config)
    assert main(_argv(tmp_path, "rep", *RAY)) == 0
    assert _work_log(capsys.readouterr().err) == Counter(ALL_RUNS)
    pid = int(marker.read_text())  # the worker that died in a run
    assert pid != os.getpid() and (_stat(pid) is None or _stat(pid)[0] in "ZX")
    # another learner class under the reference's label: other hashes, the same tables
    _assert_all_finished(tmp_path, reference)


@pytest.mark.slow
def test_ray_workers_tune_one_study(tmp_path, cluster, capsys):
    """``lqbench tune --backend ray``: one Ray task per trial, two at a time on one study."""

    path = write_config(tmp_path, _tuning_config(tmp_path, methods=[PACED]))
    cfg = load_config(path, tuned=False)
    results = tune_config(cfg, "cfg.yaml", out=tmp_path / "tuned", trials=4, backend="ray", jobs=2)
    assert len(assert_one_study_of_workers(tmp_path, results, 4, 4)) == 4


@pytest.mark.slow
def test_a_dead_tuning_workers_trial_is_run_again_and_does_not_count(tmp_path, cluster, capsys):
    """The first trial to train ``kill -9``s its Ray worker: Ray runs the task again, the
    dead trial is marked interrupted, and the study still ends with exactly the budget's
    trials counted."""

    marker = tmp_path / "killed"
    killed = {
        **PACED,
        "name": "tests.experiments.toy_learner:TunableKilledOnce",
        "label": "TunablePaced",
        "hyperparams": {**PACED["hyperparams"], "marker": str(marker)},
    }
    data = _tuning_config(tmp_path, methods=[killed], tuning={"trials": 3})
    path = write_config(tmp_path, data)
    assert main(["tune", str(path), "--out", str(tmp_path / "tuned"), *RAY]) == 0
    err = capsys.readouterr().err
    assert "TunablePaced on lqbench/DoubleIntegrator-v1: 3 trials (3 run now): 3 complete" in err
    assert int(marker.read_text()) != os.getpid()
    trials = _study(tmp_path, "TunablePaced").trials
    dead = [t for t in trials if t.user_attrs.get("interrupted")]
    assert len(trials) == 4 and [t.state.name for t in dead] == ["FAIL"]
    tuned = read_tuned_file(tmp_path / "tuned" / "TunablePaced.yaml", "here")
    assert (tuned.trials, tuned.studies[DI].complete, tuned.studies[DI].failed) == (3, 3, 0)


@pytest.mark.slow
def test_ray_on_a_uri_store_gives_the_tables_of_the_local_backend_and_resumes(
    tmp_path, reference, cluster, capsys
):
    """Each task stages its run from a ``file://`` store and uploads it: the tables and
    content hashes of the local backend on a directory store; a second sweep finds every run
    finished (through fsspec) and rewrites nothing."""
    write_config(tmp_path, _config(sleep=0.0))
    assert main(_uri_argv(tmp_path, *RAY)) == 0
    assert _work_log(capsys.readouterr().err) == Counter(ALL_RUNS)
    _assert_all_finished(tmp_path, reference)
    before = _markers(tmp_path)
    assert main(_uri_argv(tmp_path, *RAY)) == 0
    assert _work_log(capsys.readouterr().err) == Counter()
    assert _markers(tmp_path) == before


@pytest.mark.slow
def test_a_worker_killed_mid_run_on_a_uri_store_is_retried_and_nothing_is_partial(
    tmp_path, reference, cluster, capsys
):
    """The first learned run to start ``kill -9``s its Ray worker while staged: nothing of it
    reaches the store (its files are in the dead worker's scratch store), Ray's retry stages
    the run again, and the sweep ends with every run done once and the reference's tables."""
    config = _config(sleep=0.0)
    marker = tmp_path / "killed"
    config["methods"][1] = {
        "name": KILLED_ONCE,
        "label": "PacedLeastSquaresLQR",
        "total_timesteps": 200,
        "hyperparams": {"marker": str(marker)},
    }
    write_config(tmp_path, config)
    assert main(_uri_argv(tmp_path, *RAY)) == 0
    assert _work_log(capsys.readouterr().err) == Counter(ALL_RUNS)
    pid = int(marker.read_text())
    assert pid != os.getpid() and (_stat(pid) is None or _stat(pid)[0] in "ZX")
    _assert_all_finished(tmp_path, reference)
