"""Honest labels: each run records its CPU time and its wall-clock time apart, the report's
Progress section states each under its own name (an old store's wall-clock figure as
wall-clock time), and ``lqbench report`` says when its arguments do not fit together."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from lqbench.experiments.cli import main
from lqbench.experiments.report import compute_text, run_seconds
from tests.experiments.test_config import DI, write_config

ROOT = Path(__file__).resolve().parents[2]
PACED = "tests.experiments.toy_learner:PacedLeastSquaresLQR"
#: The paced run's sleep (wall-clock time, no CPU time) and its child's CPU time, seconds.
SLEEP, CHILD_CPU = 1.0, 0.5
CONFIG = {
    "name": "labels",
    "envs": [{"id": DI}],
    "methods": [
        {"name": "LQR"},
        {
            "name": PACED,
            "total_timesteps": 200,
            "hyperparams": {"sleep": SLEEP, "child_cpu": CHILD_CPU},
        },
    ],
    "seeds": [0],
    "evaluation": {"episodes": 4, "seed": 1_000_000, "curve_episodes": 2, "frequency": 100},
}
CPU_KEYS = ("train_cpu_seconds", "eval_cpu_seconds")


def _markers(runs: Path) -> list[Path]:
    return sorted(runs.glob("**/complete.json"))


def _progress(report: Path) -> str:
    """The Progress section of a report."""
    return report.read_text().split("## Progress", 1)[1].split("\n\nRegret of each", 1)[0]


def _report(root: Path, config: Path, capsys) -> tuple[str, str]:
    """``lqbench report`` of the store with ``config``: its Progress section and stderr."""
    runs = root / "runs" / "labels"
    assert main(["report", str(runs), "--out", str(root / "rep"), "--config", str(config)]) == 0
    return _progress(root / "rep" / "report.md"), capsys.readouterr().err


def _forget_cpu(path: Path) -> None:
    """Make a marker look written before CPU time was recorded."""
    marker = {k: v for k, v in json.loads(path.read_text()).items() if k not in CPU_KEYS}
    path.write_text(json.dumps(marker))


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    root = tmp_path_factory.mktemp("labels")
    write_config(root, CONFIG)
    argv = ["run", str(root / "cfg.yaml"), "--runs-dir", str(root / "runs")]
    assert main([*argv, "--report-dir", str(root / "rep")]) == 0
    return root


@pytest.fixture
def copy(store, tmp_path):
    shutil.copytree(store, tmp_path / "s")
    return tmp_path / "s"


def test_cpu_time_and_wall_time_are_recorded_apart(store):
    """The paced run sleeps (wall-clock time, no CPU time) and makes a child compute (CPU
    time of a child, which counts): its CPU time holds the child's and leaves out the sleep.

    The learner times its own phases by the runner's clock; the run's CPU time holds the CPU
    time of the child and of the learning (which may exceed their wall-clock time: BLAS
    threads), and less than half the sleep's length besides. (A sleeping process's threads
    may still spin: BLAS worker threads wait busily for a while after a call.)"""
    run = store / "runs" / "labels" / "DoubleIntegrator-v1" / "PacedLeastSquaresLQR" / "seed0"
    marker = json.loads((run / "complete.json").read_text())
    trained = json.loads((run / "trained.json").read_text())
    phases = json.loads((run / "phases.json").read_text())
    assert marker["train_cpu_seconds"] == trained["train_cpu_seconds"]
    assert phases["sleep"][0] >= SLEEP and phases["sleep"][1] < 0.25 * SLEEP
    assert phases["child"][1] >= CHILD_CPU
    assert marker["train_seconds"] >= sum(wall for wall, _ in phases.values())
    work = phases["child"][1] + phases["learn"][1]
    assert work <= marker["train_cpu_seconds"] < work + 0.5 * SLEEP
    assert 0 < marker["eval_cpu_seconds"] and 0 < marker["eval_seconds"]
    lqr = json.loads(run.parents[1].joinpath("LQR", "seed0", "complete.json").read_text())
    assert lqr["train_cpu_seconds"] == 0.0 and lqr["eval_cpu_seconds"] > 0


def test_the_progress_line_states_cpu_hours_and_wall_clock_hours(store, capsys):
    markers = [json.loads(p.read_text()) for p in _markers(store / "runs")]
    wall = sum(m["train_seconds"] + m["eval_seconds"] for m in markers) / 3600
    cpu = sum(m["train_cpu_seconds"] + m["eval_cpu_seconds"] for m in markers) / 3600
    assert cpu < wall  # the sleep
    progress, err = _report(store, store / "cfg.yaml", capsys)
    assert (
        f"their training and evaluation took {cpu:.3g} CPU-hours and {wall:.3g} wall-clock "
        "hours summed over the runs." in progress
    )
    assert "Warning" not in progress and "report:" not in err  # store and config match


def test_an_old_store_states_its_wall_clock_time_as_such(copy, capsys):
    """A store written before CPU time was recorded has wall-clock figures only: the report
    states them as wall-clock hours, never as CPU-hours; a store with some runs of each
    kind states the CPU-hours of those that recorded them."""
    paths = _markers(copy / "runs")
    walls = [run_seconds(json.loads(p.read_text()))[0] for p in paths]
    _forget_cpu(paths[0])
    progress, _ = _report(copy, copy / "cfg.yaml", capsys)
    cpu = run_seconds(json.loads(paths[1].read_text()))[1]
    assert (
        f"{sum(walls) / 3600:.3g} wall-clock hours summed over the runs, and "
        f"{cpu / 3600:.3g} CPU-hours over the 1 of them that recorded their CPU time" in progress
    )
    for path in paths[1:]:
        _forget_cpu(path)
    progress, _ = _report(copy, copy / "cfg.yaml", capsys)
    assert (
        f"took {sum(walls) / 3600:.3g} wall-clock hours summed over the runs (their CPU time "
        "was not recorded)." in progress
    )
    assert "CPU-hours" not in progress
    # the estimate for the runs still to do (here seed 1) is wall-clock time too
    more = write_config(copy, {**CONFIG, "seeds": [0, 1]}, "more.yaml")
    progress, _ = _report(copy, more, capsys)
    paced = [w for p, w in zip(paths, walls, strict=True) if "Paced" in str(p)]
    assert (  # one more run of the learned method (LQR runs once), at its seed 0's time
        f"they need about {paced[0] / 3600:.3g} wall-clock hours summed over "
        "the runs (not all of the finished runs recorded their CPU time)" in progress
    )
    assert "CPU-hours" not in progress


def test_the_full_benchmark_cost_is_stated_as_the_wall_clock_time_it_measured():
    """The committed store of the full benchmark's first version has the runs' wall-clock
    times only: the README
    states their sum as wall-clock hours (with --jobs 2), not as CPU-hours."""
    times = [run_seconds(json.loads(p.read_text())) for p in _markers(ROOT / "runs" / "full-v0")]
    assert len(times) == 1475 and all(cpu is None for _, cpu in times)
    wall = [w for w, _ in times]
    text = compute_text(wall, [None] * len(wall))
    figure = f"{sum(wall) / 3600:.3g}"
    assert (
        text == f"{figure} wall-clock hours summed over the runs (their CPU time was not recorded)"
    )
    for doc in (ROOT / "README.md",):
        words = " ".join(doc.read_text().replace("#", " ").split())
        assert f"{figure} CPU-hours" not in words, doc
        assert f"wall-clock times of training and evaluation sum to {figure} hours" in words, doc
        assert "--jobs 2" in words


@pytest.mark.parametrize("what", ["missing", "file", "empty"])
def test_report_of_no_store_is_an_error_with_exit_2(tmp_path, capsys, what):
    runs = tmp_path / "runs"
    if what == "file":
        runs.write_text("")
    elif what == "empty":
        runs.mkdir()
    assert main(["report", str(runs), "--out", str(tmp_path / "rep")]) == 2
    err = capsys.readouterr().err
    expected = {
        "missing": f"run store {runs} does not exist (expected the folder of one config's runs",
        "file": f"run store {runs} is not a folder",
        "empty": f"no finished run under {runs}",
    }[what]
    assert err.startswith("lqbench: report: ") and expected in err
    assert "Traceback" not in err and not (tmp_path / "rep").exists()


def test_report_warns_when_the_store_and_the_config_do_not_match(copy, capsys):
    """The config of another store (another name, other runs) gives a warning on stderr and
    in the report; the store's own config, under a renamed store folder, only the name's."""
    other = write_config(copy, {**CONFIG, "name": "other"}, "other.yaml")
    progress, err = _report(copy, other, capsys)
    named = "is named `labels`, but the config"
    unfinished = f"none of the 2 runs of `{other}` is finished in"
    for text in (progress, err):
        assert named in text and "is it this config's store?" in text
        assert unfinished in text and "(2 of them have a folder there, from other settings)" in text
    assert "**Warning:**" in progress and "lqbench: report: " in err

    elsewhere = write_config(copy, {**CONFIG, "envs": [{"id": "lqbench/CartPole-v1"}]}, "e.yaml")
    progress, err = _report(copy, elsewhere, capsys)
    assert named not in err and f"runs of `{elsewhere}` is finished in" in err
    assert "(none of them is there)" in err and "(none of them is there)" in progress

    (copy / "runs" / "labels").rename(copy / "runs" / "renamed")
    runs = copy / "runs" / "renamed"
    argv = ["report", str(runs), "--out", str(copy / "rep"), "--config", str(copy / "cfg.yaml")]
    assert main(argv) == 0
    err = capsys.readouterr().err
    assert "is named `renamed`, but the config" in err and "none of the" not in err
    assert "All 2 runs of" in _progress(copy / "rep" / "report.md")


def test_with_its_config_the_report_shows_that_config_s_runs_alone(copy, capsys):
    """A store also holds runs of earlier settings (here the paced run, whose config has
    changed since): with the config, the tables hold its runs with its current settings alone
    and the Progress section counts the others it left out; without it, every finished run."""
    import pandas as pd

    changed = [CONFIG["methods"][0], {**CONFIG["methods"][1], "hyperparams": {"sleep": 0.5}}]
    later = write_config(copy, {**CONFIG, "methods": changed}, "later.yaml")
    progress, err = _report(copy, later, capsys)
    assert "1 of the 2 runs of" in progress and "Warning" not in progress and not err
    assert (
        "1 finished or failed run in the store is not one of this config's runs with its current "
        "settings (an earlier config's, or a task or method this config no longer has): "
        "the tables leave it out." in " ".join(progress.split())
    )
    regret = pd.read_csv(copy / "rep" / "regret.csv")
    assert list(regret["method"]) == ["LQR"]

    assert main(["report", str(copy / "runs" / "labels"), "--out", str(copy / "all")]) == 0
    everything = pd.read_csv(copy / "all" / "regret.csv")
    assert sorted(everything["method"]) == ["LQR", PACED.rpartition(":")[2]]
