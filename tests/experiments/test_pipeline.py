"""The main job end to end on a tiny config: paired regret, run store, resumption, report."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import yaml

from lqbench.experiments.cli import main
from lqbench.experiments.evaluation import mean_interval
from tests.experiments.test_config import GOOD


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    root = tmp_path_factory.mktemp("sweep")
    cfg = root / "cfg.yaml"
    cfg.write_text(yaml.safe_dump(GOOD))
    argv = ["run", str(cfg), "--runs-dir", str(root / "runs"), "--report-dir", str(root / "rep")]
    assert main(argv) == 0
    return root, argv


def test_report_has_regret_table(sweep):
    root, _ = sweep
    text = (root / "rep" / "report.md").read_text()
    assert "| env " in text and "mean regret" in text and "95% CI (episodes)" in text
    table = pd.read_csv(root / "rep" / "regret.csv")
    assert set(table["method"]) == {"LQR", "PPO"}
    lqr = table.set_index("method").loc["LQR"]
    # paired against itself the optimal controller's regret is exactly zero, episode by episode
    assert lqr["mean regret"] == 0.0 and lqr["regret low"] == 0.0 and lqr["regret high"] == 0.0
    ppo = table.set_index("method").loc["PPO"]
    assert np.isfinite(ppo["regret low"]) and ppo["regret low"] <= ppo["mean regret"]


def test_run_store_layout_and_pairing(sweep):
    root, _ = sweep
    run = root / "runs" / "t" / "DoubleIntegrator-v0" / "PPO" / "seed1"
    for name in ("config.json", "episodes.csv", "complete.json", "model.zip"):
        assert (run / name).is_file()
    episodes = pd.read_csv(run / "episodes.csv")
    assert list(episodes["episode_seed"]) == [1_000_000 + i for i in range(4)]
    np.testing.assert_array_equal(episodes["regret"], episodes["J"] - episodes["J_optimal"])
    lqr = pd.read_csv(
        root / "runs" / "t" / "DoubleIntegrator-v0" / "LQR" / "seed0" / "episodes.csv"
    )
    np.testing.assert_array_equal(lqr["J_optimal"], episodes["J_optimal"])
    marker = json.loads((run / "complete.json").read_text())
    assert "stable_baselines3" in marker["versions"] and marker["optimal_cost"] > 0


def test_finished_runs_are_not_recomputed(sweep):
    root, argv = sweep
    markers = sorted((root / "runs").glob("**/complete.json"))
    before = {p: p.stat().st_mtime_ns for p in markers}
    assert main(argv) == 0
    assert {p: p.stat().st_mtime_ns for p in markers} == before


def test_mean_interval_is_the_t_interval():
    x = np.array([1.0, 2.0, 3.0, 4.0])
    mean, lo, hi = mean_interval(x)
    half = 3.182446305284263 * np.std(x, ddof=1) / 2  # t_{0.975, 3}
    assert (mean, lo, hi) == pytest.approx((2.5, 2.5 - half, 2.5 + half), rel=1e-12)
    assert np.isnan(mean_interval(np.array([1.0, np.inf]))[1])
