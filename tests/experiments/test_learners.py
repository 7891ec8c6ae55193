"""Learners: the registry, import paths, the protocol, and a learner from outside the package
through the whole pipeline."""

from __future__ import annotations

import json
import re

import numpy as np
import pandas as pd
import pytest
import scipy.stats

from lqbench.controllers import dlqr, linear_policy_cost, optimal_cost
from lqbench.experiments.agents import SB3Learner
from lqbench.experiments.cli import main
from lqbench.experiments.config import ConfigError, expand_runs, load_config
from lqbench.experiments.learners import (
    LEARNERS,
    EnvFactory,
    LearnerError,
    learner_class,
    make_env,
    register_learner,
)
from lqbench.experiments.specs import EnvSpec
from tests.experiments.test_config import DI, write_config
from tests.experiments.toy_learner import GAIN_FILE, LeastSquaresLQR, LinearPolicy, fit_model

TOY = "tests.experiments.toy_learner:LeastSquaresLQR"


def _config(**toy):
    method = {"name": TOY, "total_timesteps": 600, "hyperparams": {"exploration": 1.0}}
    method.update(toy)
    return {
        "name": "toy",
        "envs": [{"id": DI}],
        "methods": [{"name": "LQR"}, method],
        "seeds": [0, 1],
        "evaluation": {
            "episodes": 20,
            "seed": 1_000_000,
            "curve_episodes": 4,
            "curve_spacing": "linear",
            "frequency": 200,
        },
        # whole 200-step episodes: the toy learner refits at each episode's end
        "training": {"state_bound": None},
    }


def test_a_learner_named_by_import_path_trains_evaluates_and_reports(tmp_path):
    path = write_config(tmp_path, _config())
    runs, rep = tmp_path / "runs", tmp_path / "rep"
    assert main(["run", str(path), "--runs-dir", str(runs), "--report-dir", str(rep)]) == 0
    # the store names the method by its class; the resolved config keeps the import path
    run = runs / "toy" / "DoubleIntegrator-v1" / "LeastSquaresLQR" / "seed0"
    assert json.loads((run / "config.json").read_text())["method"]["name"] == TOY
    assert json.loads((run / "complete.json").read_text())["status"] == "ok"
    # the learning curve: the zero policy at step 0, a refit at each episode end (200 steps)
    curve = pd.read_csv(run / "learning_curve.csv")
    assert list(curve["steps"]) == [0, 200, 400, 600]
    assert curve["relative_regret"].iloc[0] > 10 * curve["relative_regret"].iloc[-1]
    # evaluation ran the saved gain: its paired regret is the exact regret of that gain, to
    # within the 99% t-interval of the 20 evaluation episodes
    problem = make_env(EnvSpec(DI)).unwrapped.problem
    G = np.asarray(json.loads((run / GAIN_FILE).read_text())["gain"])
    exact = linear_policy_cost(problem, np.diag(problem.u_scale) @ G) - optimal_cost(problem)
    regret = pd.read_csv(run / "episodes.csv")["regret"].to_numpy()
    half = scipy.stats.t.ppf(0.995, regret.size - 1) * regret.std(ddof=1) / np.sqrt(regret.size)
    assert abs(regret.mean() - exact) <= half
    # certainty-equivalent LQR regret is quadratic in the model error (Mania, Tu and Recht,
    # 2019); 600 transitions under unit-variance inputs pin (A, B) far below 1% regret
    assert 0 <= exact < 0.01 * optimal_cost(problem)
    table = pd.read_csv(rep / "regret.csv").set_index("method")
    assert set(table.index) == {"LQR", "LeastSquaresLQR"}
    assert table.loc["LeastSquaresLQR", "budget (steps)"] == "600"
    assert "LeastSquaresLQR" in (rep / "report.md").read_text()


def test_a_learner_that_never_reports_the_end_fails_its_run(tmp_path, capsys):
    path = write_config(tmp_path, _config(name="tests.experiments.toy_learner:Silent"))
    argv = ["run", str(path), "--runs-dir", str(tmp_path / "runs"), "--method", "Silent"]
    assert main([*argv, "--no-report"]) == 1
    assert "2 of 2 runs failed" in capsys.readouterr().err
    run = tmp_path / "runs" / "toy" / "DoubleIntegrator-v1" / "Silent" / "seed0"
    assert not (run / "trained.json").exists() and not (run / GAIN_FILE).exists()
    error = json.loads((run / "failed.json").read_text())["error"]
    assert re.fullmatch(
        r"RuntimeError: .*Silent.learn returned without calling its callback.*", error
    )


def test_the_toy_learner_saves_loads_and_predicts_batched(tmp_path):
    learner = LeastSquaresLQR(exploration=0.5)
    learner.learn(EnvFactory(EnvSpec(DI)), 300, seed=3)
    learner.save(tmp_path)
    loaded = LeastSquaresLQR()
    loaded.load(tmp_path)
    np.testing.assert_array_equal(loaded.gain, learner.gain)
    x = np.array([[1.0, -2.0], [0.5, 0.25]], dtype=np.float32)
    batch, state = loaded.policy().predict(x, state="s")
    single, _ = loaded.policy().predict(x[1])
    assert batch.shape == (2, 1) and batch.dtype == np.float32 and state == "s"
    np.testing.assert_array_equal(single, batch[1])


def test_least_squares_recovers_a_noise_free_model():
    """The identification step itself: without noise, least squares is exact."""
    rng = np.random.default_rng(0)
    A, B = rng.standard_normal((3, 3)), rng.standard_normal((3, 2))
    X, U = rng.standard_normal((20, 3)), rng.standard_normal((20, 2))
    A_hat, B_hat = fit_model(X, U, X @ A.T + U @ B.T)
    np.testing.assert_allclose(A_hat, A, atol=1e-12)
    np.testing.assert_allclose(B_hat, B, atol=1e-12)
    K, _ = dlqr(A_hat, B_hat, np.eye(3), np.eye(2))
    np.testing.assert_allclose(LinearPolicy(K).predict(X[:1])[0], -(X[:1] @ K.T), rtol=1e-6)


@pytest.fixture
def registry():
    """``LEARNERS``, restored afterwards."""
    saved = dict(LEARNERS)
    yield LEARNERS
    LEARNERS.clear()
    LEARNERS.update(saved)


def test_registered_names_resolve_to_learner_classes(tmp_path, registry):
    for name in ("PPO", "SAC", "TD3", "A2C", "DDPG", "RecurrentPPO", "ARS"):
        assert learner_class(name) is SB3Learner
    assert learner_class(TOY) is LeastSquaresLQR
    register_learner("LSQ", TOY)
    register_learner("LSQ", TOY)  # the same again is fine
    register_learner("LSQClass", LeastSquaresLQR)
    assert learner_class("LSQ") is learner_class("LSQClass") is LeastSquaresLQR
    data = _config(name="LSQ")
    data["methods"].append({"name": "LSQClass", "total_timesteps": 10})
    cfg = load_config(write_config(tmp_path, data))
    runs = [r for r in expand_runs(cfg) if r.method.learned]
    assert [r.method.key for r in runs] == ["LSQ", "LSQ", "LSQClass", "LSQClass"]
    assert runs[0].method.hyperparams == {"exploration": 1.0}


@pytest.mark.parametrize(
    ("name", "learner", "match"),
    [
        ("LQR", TOY, r"register_learner: name: expected a name that is neither a controller's"),
        ("a:b", TOY, r"neither a controller's nor an import path; found 'a:b'"),
        ("PPO", TOY, r"register_learner: 'PPO' is already registered to 'lqbench.experiments"),
    ],
)
def test_register_learner_rejects_bad_names(registry, name, learner, match):
    with pytest.raises(ValueError, match=match):
        register_learner(name, learner)
    assert registry.get(name) != learner


def test_an_unknown_learner_name_says_what_is_registered():
    with pytest.raises(LearnerError, match=r"unknown learner 'PP0'; did you mean 'PPO'\?"):
        learner_class("PP0")


M = r"cfg.yaml: methods\[1\]"
BAD = [
    # import paths that do not give a learner class
    (
        {"name": "tests.experiments.no_such_module:Learner"},
        rf"{M}.name: cannot import module 'tests.experiments.no_such_module' of "
        r".*ModuleNotFoundError.*is it installed or on PYTHONPATH\?",
    ),
    (
        {"name": "tests.experiments.toy_learner:LeastSquaresLQ"},
        rf"{M}.name: .*module 'tests.experiments.toy_learner' has no attribute "
        r"'LeastSquaresLQ'; did you mean 'LeastSquaresLQR'\?",
    ),
    (
        {"name": "tests.experiments.toy_learner:LeastSquaresLQR.Inner"},
        r"LeastSquaresLQR has no attribute 'Inner'",
    ),
    (
        {"name": "tests.experiments.toy_learner:"},
        rf"{M}.name: expected an import path 'package.module:Class'; found "
        r"'tests.experiments.toy_learner:'",
    ),
    ({"name": "not a path:X"}, r"expected an import path 'package.module:Class'"),
    (
        {"name": "tests.experiments.toy_learner:fit_model"},
        rf"{M}.name: 'tests.experiments.toy_learner:fit_model': expected a learner class; "
        r"found function",
    ),
    (
        {"name": "tests.experiments.toy_learner:NoSave"},
        r"NoSave does not satisfy the Learner protocol: it lacks \['validate', 'resolve', "
        r"'from_method', 'policy', 'save', 'load'\]",
    ),
    (
        {"name": "tests.experiments.toy_learner:Unfinished"},
        r"Unfinished is abstract: it does not implement \['learn', 'load', 'policy', 'save'\]",
    ),
    (
        {"name": "tests.experiments.toy_learner:OldLearn"},
        r"OldLearn.learn must accept \(self, env_factory, budget, seed, callback, "
        r"log_dir=None\); found learn\(self, env_factory\)",
    ),
    # the learner's own checks of its entry (BaseLearner: the constructor's signature)
    (
        {"hyperparams": {"exploraton": 1.0}},
        rf"{M}.hyperparams: unknown LeastSquaresLQR keyword 'exploraton'; did you mean "
        r"'exploration'\? \(valid: \['exploration'\]\)",
    ),
    (
        {"hyperparams": {"exploration": "high"}},
        rf"{M}.hyperparams.exploration: expected float; found 'high'",
    ),
    (
        {"overrides": {DI: {"hyperparams": {"exploration": [1]}}}},
        rf"{M}.overrides\['lqbench/DoubleIntegrator-v1'\].hyperparams.exploration: "
        r"expected float; found \[1\]",
    ),
    (
        {"hyperparams": {"exploration": -1.0}},
        rf"{M} on lqbench/DoubleIntegrator-v1: cannot build the learner: ValueError: "
        r"exploration: expected a number > 0; found -1.0",
    ),
    (
        {"normalize": True, "frame_stack": 2},
        rf"{M}: LeastSquaresLQR takes the entries \['total_timesteps', 'hyperparams'\]; "
        r"found \['normalize', 'frame_stack'\]",
    ),
    (
        {"overrides": {DI: {"n_envs": 2}}},
        rf"{M}.overrides\['lqbench/DoubleIntegrator-v1'\]: LeastSquaresLQR takes the entries "
        r".*; found \['n_envs'\]",
    ),
    # what every learner needs
    (
        {"options": {"exploration": 1.0}},
        rf"{M}.options: {TOY} is a learned method; found controller options",
    ),
    (
        {"total_timesteps": 0},
        rf"{M} on lqbench/DoubleIntegrator-v1: total_timesteps: expected an integer >= 1 for "
        rf"learned method {TOY}; found 0",
    ),
]


@pytest.mark.parametrize(("toy", "match"), BAD)
def test_bad_learner_entries_are_rejected_with_key_path(tmp_path, toy, match):
    path = write_config(tmp_path, _config(**toy))
    with pytest.raises(ConfigError, match=match):
        load_config(path)


def test_cli_exits_2_on_a_missing_learner_before_any_run(tmp_path, capsys):
    path = write_config(tmp_path, _config(name="tests.experiments.toy_learner:Missing"))
    assert main(["run", str(path), "--runs-dir", str(tmp_path / "runs")]) == 2
    err = capsys.readouterr().err
    assert "config error" in err and "methods[1].name" in err and "no attribute 'Missing'" in err
    assert not (tmp_path / "runs").exists()


def test_two_import_paths_to_one_class_name_need_labels(tmp_path):
    data = _config()
    data["methods"].append({"name": TOY, "total_timesteps": 10})
    with pytest.raises(ConfigError, match=r"each method may appear once.*'LeastSquaresLQR'"):
        load_config(write_config(tmp_path, data))
    data["methods"][-1]["label"] = "LSQ-short"
    cfg = load_config(write_config(tmp_path, data))
    assert [m.key for m in cfg.methods] == ["LQR", "LeastSquaresLQR", "LSQ-short"]
