"""The main job end to end on a tiny config: paired regret, run store, resumption, parallel
runs, reports."""

from __future__ import annotations

import json
import re
import shutil

import matplotlib.image
import numpy as np
import pandas as pd
import pytest

from lqbench.envs import make_task
from lqbench.experiments.cli import main
from lqbench.experiments.config import load_config
from lqbench.experiments.protocol import task_discount_floor
from lqbench.experiments.runner import run_sweep
from tests.experiments.test_config import GOOD, write_config

RUN = ("t", "DoubleIntegrator-v1")
#: Files of the report, and the report tables that must not depend on how runs were executed.
TABLES = ("regret.csv", "samples.csv", "curves.csv")


def _argv(root, *extra):
    return [
        "run",
        str(root / "cfg.yaml"),
        "--runs-dir",
        str(root / "runs"),
        "--report-dir",
        str(root / "rep"),
        *extra,
    ]


def _fresh(tmp_path_factory, name):
    root = tmp_path_factory.mktemp(name)
    write_config(root, GOOD)
    return root


def _run_files(root) -> dict[str, bytes]:
    """Every result file of a store (not timings, TensorBoard events or pickles)."""
    files = {}
    for path in sorted((root / "runs").glob("**/*.csv")):
        files[str(path.relative_to(root / "runs"))] = path.read_bytes()
    return files


def _assert_same_tables(a, b):
    for name in TABLES:
        pd.testing.assert_frame_equal(pd.read_csv(a / "rep" / name), pd.read_csv(b / "rep" / name))
    assert _run_files(a) == _run_files(b)


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    """The tiny config's sweep, run once for the module: it trains PPO and TD3 on two seeds, so
    every test that uses it is marked slow (``make test-all``)."""
    root = _fresh(tmp_path_factory, "sweep")
    assert main(_argv(root)) == 0
    return root


@pytest.mark.slow
def test_report_files_exist_and_parse(sweep):
    rep = sweep / "rep"
    text = (rep / "report.md").read_text()
    assert "\n| env " in text and "relative regret" in text and "95% CI (episodes)" in text
    assert text.index("## Summary") < text.index("## Regret")
    assert "## Learning curves" in text and "## Training budgets" in text
    for name in ("summary", "regret", "samples", "budgets"):
        assert not pd.read_csv(rep / f"{name}.csv").empty
        assert "\\begin{tabular}" in (rep / f"{name}.tex").read_text()
        assert f"({name}.csv)" in text or name == "budgets"
    for png in ("relative_regret.png", "curves-DoubleIntegrator.png"):
        assert f"]({png})" in text
        image = matplotlib.image.imread(rep / png)
        assert image.ndim == 3 and image.shape[0] > 200 and image.shape[1] > 400
    # the report states each method's budget
    budgets = pd.read_csv(rep / "budgets.csv").set_index("method")
    assert budgets.loc["PPO", "total timesteps"] == "256"
    assert budgets.loc["TD3", "total timesteps"] == "160"
    assert (
        budgets.loc["PPO", "steps trained"] == "256" and budgets.loc["LQR", "steps trained"] == "—"
    )


@pytest.mark.slow
def test_regret_table_against_theory(sweep):
    table = pd.read_csv(sweep / "rep" / "regret.csv").set_index("method")
    assert list(table.index) == ["LQR", "PPO", "TD3"]
    lqr = table.loc["LQR"]
    # paired against itself the optimal controller's regret is exactly zero, episode by episode
    assert lqr["mean regret"] == 0.0 and lqr["regret low"] == 0.0 and lqr["regret high"] == 0.0
    # its exact regret is zero up to the round-off of two Riccati evaluations
    assert abs(lqr["exact regret"]) <= 1e-12 * lqr["E[J*]"]
    for method in ("PPO", "TD3"):
        row = table.loc[method]
        assert np.isnan(row["exact regret"])  # not a linear policy
        assert row["seeds"] == 2
        # SB3 returns actions inside the box (PPO clips them, TD3 squashes them with tanh): a
        # force of at most u_scale on the double integrator for 200 steps keeps x, and so J,
        # finite, so no episode diverges whatever the agent learned
        assert row["diverged"] == 0.0
        assert row["regret low"] <= row["mean regret"] <= row["regret high"]
        assert row["relative regret"] == pytest.approx(row["mean regret"] / row["E[J*]"])
        # the floor beside it is DiscountedLQR's exact relative regret at the run's gamma
        resolved = json.loads(
            (sweep / "runs" / RUN[0] / RUN[1] / method / "seed0" / "config.json").read_text()
        )
        gamma = resolved["method"]["hyperparams"]["gamma"]
        assert row["gamma"] == gamma
        floor = task_discount_floor("lqbench/DoubleIntegrator-v1", {}, gamma)
        assert row["floor"] == pytest.approx(floor, rel=1e-9)  # the CSV keeps 10 digits


@pytest.mark.slow
def test_run_store_layout_and_pairing(sweep):
    runs = sweep / "runs" / RUN[0] / RUN[1]
    run = runs / "PPO" / "seed1"
    for name in (
        "config.json",
        "trained.json",
        "model.zip",
        "vecnormalize.pkl",
        "learning_curve.csv",
        "curve_episodes.csv",
        "episodes.csv",
        "complete.json",
    ):
        assert (run / name).is_file(), name
    assert list((run / "tensorboard").glob("*/events.out.tfevents.*"))
    assert not (runs / "TD3" / "seed0" / "vecnormalize.pkl").exists()  # not normalised
    assert not (runs / "LQR" / "seed0" / "model.zip").exists()
    episodes = pd.read_csv(run / "episodes.csv")
    assert list(episodes["episode_seed"]) == [1_000_000 + i for i in range(4)]
    np.testing.assert_array_equal(episodes["regret"], episodes["J"] - episodes["J_optimal"])
    lqr = pd.read_csv(runs / "LQR" / "seed0" / "episodes.csv")
    np.testing.assert_array_equal(lqr["J_optimal"], episodes["J_optimal"])
    marker = json.loads((run / "complete.json").read_text())
    assert marker["status"] == "ok" and marker["optimal_cost"] > 0
    assert {"stable_baselines3", "torch", "numpy", "python"} <= set(marker["versions"])
    resolved = json.loads((run / "config.json").read_text())
    assert resolved["seed"] == 1 and resolved["method"]["normalize"]["gamma"] == 0.99


@pytest.mark.slow
def test_evaluation_uses_the_frozen_normalisation(sweep):
    """The stored evaluation table is reproduced from the stored model and VecNormalize
    statistics; without the statistics the same model scores differently."""
    from lqbench.experiments.agents import NormalizedPolicy
    from lqbench.experiments.config import expand_runs
    from lqbench.experiments.evaluation import episode_costs
    from lqbench.experiments.learners import EnvFactory
    from lqbench.experiments.training import load_policy

    run = next(
        r for r in expand_runs(load_config(sweep / "cfg.yaml")) if r.name.endswith("PPO/seed0")
    )
    directory = sweep / "runs" / RUN[0] / RUN[1] / "PPO" / "seed0"
    policy = load_policy(run.method, directory)
    assert not policy.normalizer.training and policy.normalizer.norm_obs
    table = pd.read_csv(directory / "episodes.csv")
    seeds = table["episode_seed"].to_numpy()
    J = episode_costs(policy, EnvFactory(run.env), seeds)
    np.testing.assert_array_equal(J, table["J"])
    raw = episode_costs(NormalizedPolicy(policy.model), EnvFactory(run.env), seeds)
    assert not np.array_equal(raw, J)


@pytest.mark.slow
def test_learning_curve(sweep):
    run = sweep / "runs" / RUN[0] / RUN[1] / "PPO" / "seed0"
    curve = pd.read_csv(run / "learning_curve.csv")
    # start, every 128 steps, end: PPO collects 2 envs x 64 steps per rollout
    assert list(curve["steps"]) == [0, 128, 256]
    assert (curve["episodes"] == 2).all()
    episodes = pd.read_csv(run / "curve_episodes.csv")
    seeds = set(episodes["episode_seed"])
    assert seeds == {1_500_000, 1_500_001}  # disjoint from training and final evaluation
    np.testing.assert_array_equal(episodes["regret"], episodes["J"] - episodes["J_optimal"])
    means = episodes.groupby("steps")["regret"].mean().to_numpy()
    np.testing.assert_allclose(curve["mean_regret"], means, rtol=1e-12)
    td3 = pd.read_csv(sweep / "runs" / RUN[0] / RUN[1] / "TD3" / "seed0" / "learning_curve.csv")
    assert list(td3["steps"]) == [0, 128, 160]


@pytest.mark.slow
def test_finished_runs_are_not_recomputed(sweep, tmp_path):
    markers = sorted((sweep / "runs").glob("**/complete.json"))
    before = {p: p.stat().st_mtime_ns for p in markers}
    cfg = load_config(sweep / "cfg.yaml")
    results = run_sweep(cfg, sweep / "runs")
    assert {r.action for r in results} == {"skipped"}
    assert {p: p.stat().st_mtime_ns for p in markers} == before


@pytest.mark.slow
def test_a_changed_config_reruns_what_it_changes(tmp_path_factory, sweep):
    root = _fresh(tmp_path_factory, "changed")
    shutil.copytree(sweep / "runs", root / "runs")
    data = json.loads(json.dumps(GOOD))
    data["methods"][2]["total_timesteps"] = 96  # TD3 retrains
    data["evaluation"]["episodes"] = 5  # everything re-evaluates; PPO is not retrained
    cfg = load_config(write_config(root, data))
    ppo_model = root / "runs" / RUN[0] / RUN[1] / "PPO" / "seed0" / "model.zip"
    mtime = ppo_model.stat().st_mtime_ns
    actions = {(r.run.split("/")[-2], r.action) for r in run_sweep(cfg, root / "runs")}
    assert actions == {("LQR", "evaluated"), ("PPO", "evaluated"), ("TD3", "trained")}
    assert ppo_model.stat().st_mtime_ns == mtime
    td3 = pd.read_csv(root / "runs" / RUN[0] / RUN[1] / "TD3" / "seed0" / "learning_curve.csv")
    assert td3["steps"].iloc[-1] == 96


@pytest.mark.slow
def test_killed_sweep_resumes_to_the_same_tables(tmp_path_factory, sweep, monkeypatch):
    """Crash in the middle of training one run (leaving a partial run directory), then in the
    middle of evaluating another; each rerun completes the sweep, and the final tables equal
    those of the uninterrupted sweep."""
    import lqbench.experiments.runner as runner

    root = _fresh(tmp_path_factory, "killed")
    real_train, real_costs = runner.train, runner.episode_costs
    calls = {"train": 0}

    def killed_train(run, directory, progress=False):
        calls["train"] += 1
        if calls["train"] == 2:  # PPO seed1: a half-written run directory, then the kill
            (directory / "model.zip").write_bytes(b"partial")
            raise KeyboardInterrupt
        return real_train(run, directory, progress)

    monkeypatch.setattr(runner, "train", killed_train)
    with pytest.raises(KeyboardInterrupt):
        main(_argv(root))
    partial = root / "runs" / RUN[0] / RUN[1] / "PPO" / "seed1"
    assert partial.is_dir() and not (partial / "trained.json").exists()
    monkeypatch.setattr(runner, "train", real_train)

    def killed_costs(policy, make_env, seeds, **kwargs):
        if type(policy).__name__ == "NormalizedPolicy" and policy.normalizer is None:
            raise KeyboardInterrupt  # TD3 seed0, trained, killed while evaluating
        return real_costs(policy, make_env, seeds, **kwargs)

    monkeypatch.setattr(runner, "episode_costs", killed_costs)
    with pytest.raises(KeyboardInterrupt):
        main(_argv(root))
    td3 = root / "runs" / RUN[0] / RUN[1] / "TD3" / "seed0"
    assert (td3 / "trained.json").exists() and not (td3 / "complete.json").exists()
    monkeypatch.setattr(runner, "episode_costs", real_costs)

    assert main(_argv(root)) == 0
    _assert_same_tables(root, sweep)


@pytest.mark.slow
def test_parallel_jobs_give_the_sequential_results(tmp_path_factory, sweep):
    """Two pool processes, a fresh store: bit-identical result files (the same seeds give the
    same results, whatever process trains them)."""
    root = _fresh(tmp_path_factory, "parallel")
    assert main(_argv(root, "--jobs", "2")) == 0
    _assert_same_tables(root, sweep)


@pytest.mark.slow
def test_train_then_evaluate_subcommands(tmp_path_factory, sweep, capsys):
    root = _fresh(tmp_path_factory, "stages")
    common = [str(root / "cfg.yaml"), "--runs-dir", str(root / "runs"), "--method", "PPO"]
    assert main(["evaluate", *common, "--seed", "0"]) == 1  # nothing trained yet
    assert "not trained yet" in capsys.readouterr().err
    assert main(["train", str(root / "cfg.yaml"), "--runs-dir", str(root / "runs")]) == 0
    assert not (root / "runs" / RUN[0] / RUN[1] / "LQR").exists()  # nothing to train
    run = root / "runs" / RUN[0] / RUN[1] / "PPO" / "seed0"
    assert (run / "trained.json").exists() and not (run / "complete.json").exists()
    assert main(["evaluate", *common]) == 0
    assert (run / "episodes.csv").read_bytes() == (
        sweep / "runs" / RUN[0] / RUN[1] / "PPO" / "seed0" / "episodes.csv"
    ).read_bytes()
    assert main(["report", str(root / "runs" / "t"), "--out", str(root / "rep")]) == 0
    assert set(pd.read_csv(root / "rep" / "regret.csv")["method"]) == {"PPO"}


@pytest.mark.slow
def test_different_seeds_give_different_agents(sweep):
    runs = sweep / "runs" / RUN[0] / RUN[1] / "PPO"
    a, b = (pd.read_csv(runs / f"seed{k}" / "episodes.csv") for k in (0, 1))
    np.testing.assert_array_equal(a["J_optimal"], b["J_optimal"])  # same evaluation episodes
    assert not np.array_equal(a["J"], b["J"])


def test_failed_and_diverging_baselines_are_reported(tmp_path_factory, monkeypatch):
    """A baseline that cannot be built is reported as failed; one whose episodes diverge is
    counted with infinite cost (never dropped or capped), and its exact cost is infinite."""
    from lqbench.controllers import CONTROLLERS, LQR, RiccatiError

    class Unsolvable(LQR):
        def __init__(self, problem, *, observe="state", time_aware=False):
            raise RiccatiError("no stabilising solution (test)")

    class Destabilising(LQR):
        def __init__(self, problem, *, observe="state", time_aware=False, gain: float = -50.0):
            super().__init__(problem, observe=observe, time_aware=time_aware)
            self.K = gain * self.K
            self.gains = np.broadcast_to(self.K, self.gains.shape)

    monkeypatch.setitem(CONTROLLERS, "Unsolvable", Unsolvable)
    monkeypatch.setitem(CONTROLLERS, "Destabilising", Destabilising)
    root = _fresh(tmp_path_factory, "failed")
    methods = [{"name": "LQR"}, {"name": "Unsolvable"}, {"name": "Destabilising"}]
    write_config(root, {**GOOD, "methods": methods})
    assert main(_argv(root)) == 0
    text = (root / "rep" / "report.md").read_text()
    assert "failed (1/1 seeds)" in text and "## Failed baselines" in text
    assert "RiccatiError: no stabilising solution (test)" in text
    table = pd.read_csv(root / "rep" / "regret.csv").set_index("method")
    assert table.loc["Unsolvable", "status"].startswith("failed")
    assert np.isnan(table.loc["Unsolvable", "mean regret"])
    unstable = table.loc["Destabilising"]
    assert unstable["diverged"] == 1.0 and unstable["mean regret"] == np.inf
    assert unstable["exact regret"] == np.inf and np.isnan(unstable["regret low"])
    episodes = pd.read_csv(
        root / "runs" / "t" / RUN[1] / "Destabilising" / "seed0" / "episodes.csv"
    )
    assert len(episodes) == 4 and np.isinf(episodes["J"]).all()
    assert matplotlib.image.imread(root / "rep" / "relative_regret.png").ndim == 3


@pytest.mark.slow
def test_large_reports_get_one_regret_figure_per_plant(sweep, tmp_path, monkeypatch):
    from lqbench.experiments import report

    out = tmp_path / "rep"
    shutil.copytree(sweep / "rep", out)
    assert (out / "relative_regret.png").exists()
    monkeypatch.setattr(report, "MAX_FIGURE_ROWS", 1)
    text = report.write_report(sweep / "runs" / "t", out).read_text()
    for name in ("relative_regret-DoubleIntegrator.png", "relative_regret-overview.png"):
        assert f"]({name})" in text
        assert matplotlib.image.imread(out / name).ndim == 3
    assert not (out / "relative_regret.png").exists()  # the figure it replaces is removed
    assert (out / "curves-DoubleIntegrator.png").exists()


def test_subcommands_have_help(capsys):
    for command in ("run", "train", "evaluate", "report", "list-envs", "bench"):
        with pytest.raises(SystemExit) as exit_info:
            main([command, "--help"])
        assert exit_info.value.code == 0
        assert f"lqbench {command}" in capsys.readouterr().out


@pytest.mark.slow
def test_list_envs(capsys):
    from lqbench.experiments.protocol import (
        DEFAULT_STATE_BOUND,
        default_gamma,
        discount_floor,
        state_bound,
    )

    assert main(["list-envs"]) == 0
    out = capsys.readouterr().out
    assert "lqbench/DoubleIntegrator-v1" in out and "E[J*]" in out
    rows = {line.split()[0]: line.split() for line in out.splitlines()[1:] if line}
    sat = make_task("CartPole", "sat")
    reach = state_bound(sat, DEFAULT_STATE_BOUND).probability
    floor = discount_floor(sat, default_gamma(sat))
    expected = ["bound", f"{reach:.1e}", f"{default_gamma(sat):g}", f"{floor:.2%}"]
    assert rows["lqbench/CartPole-Sat-v1"][-5:-1] == expected
    assert rows["lqbench/CartPole-Sat-v1"][-1] == f"{sat.u_scale[0]:.3g}"
    assert rows["lqbench/CartPole-v1"][-5] == "exact"
    assert rows["lqbench/CartPole-v1"][-1] == f"{make_task('CartPole').u_scale[0]:.3g}"
    assert "P(bound): upper bound on the chance" in out


def test_bench_runs_the_benchmark_scripts(tmp_path, capfd):
    (tmp_path / "bench_speed.py").write_text("print('speed ratio 1.0')\n")
    (tmp_path / "bench_fails.py").write_text("raise SystemExit(3)\n")
    out = ["--out", str(tmp_path / "page")]
    assert main(["bench", "--dir", str(tmp_path), "--list"]) == 0
    assert capfd.readouterr().out.split() == ["fails", "speed"]
    assert main(["bench", "--dir", str(tmp_path), "speed", *out]) == 0
    assert "speed ratio 1.0" in capfd.readouterr().out
    assert main(["bench", "--dir", str(tmp_path), *out]) == 3
    capfd.readouterr()
    assert main(["bench", "--dir", str(tmp_path), "sped"]) == 2
    assert "did you mean 'speed'?" in capfd.readouterr().err
    assert main(["bench", "--dir", str(tmp_path), "--quick-for", "speed,sped"]) == 2
    assert "--quick-for: unknown benchmark 'sped'" in capfd.readouterr().err
    assert main(["bench", "--dir", str(tmp_path / "none")]) == 0


def test_report_counts_the_runs_still_to_do(tmp_path):
    cfg = {
        "name": "partial",  # model-based methods run once per env
        "envs": [{"id": "lqbench/DoubleIntegrator-v1"}, {"id": "lqbench/GraphLaplacian-v0"}],
        "methods": [{"name": "LQR"}, {"name": "DiscountedLQR", "options": {"gamma": 0.9}}],
        "seeds": [0, 1],
        "evaluation": {"episodes": 4, "seed": 1_000_000, "curve_episodes": 2},
    }
    path = write_config(tmp_path, cfg)
    runs = tmp_path / "runs"
    assert main(["run", str(path), "--runs-dir", str(runs), "--method", "LQR", "--no-report"]) == 0
    out = tmp_path / "rep"
    assert main(["report", str(runs / "partial"), "--out", str(out), "--config", str(path)]) == 0
    text = (out / "report.md").read_text()
    assert "2 of the 4 runs of" in text and "Runs still to do: DiscountedLQR 2." in text
    assert "no finished run yet to estimate DiscountedLQR" in text
    # a method with finished runs is estimated from their run times
    (runs / "partial" / "GraphLaplacian-v0" / "LQR" / "seed0" / "complete.json").unlink()
    assert main(["report", str(runs / "partial"), "--out", str(out), "--config", str(path)]) == 0
    text = (out / "report.md").read_text()
    assert "Runs still to do: DiscountedLQR 2, LQR 1." in text
    assert re.search(r"they need about \S+ CPU-hours and \S+ wall-clock hours summed over", text)
    # a finished sweep says so, with the compute it took
    assert main(["run", str(path), "--runs-dir", str(runs), "--no-report"]) == 0
    assert main(["report", str(runs / "partial"), "--out", str(out), "--config", str(path)]) == 0
    text = (out / "report.md").read_text()
    assert "All 4 runs of" in text
    assert re.search(r"evaluation took \S+ CPU-hours and \S+ wall-clock hours summed over", text)
    assert "still to do" not in text
