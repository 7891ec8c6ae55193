"""ARS (sb3-contrib's Augmented Random Search, Mania, Guy and Recht 2018) through the SB3
learner: its config entry checked before any run, a short training with a learning curve, and
the saved model acting as the trained one."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.experiments.agents import SB3Learner, algorithm_class, experience
from lqbench.experiments.config import ConfigError, load_config, resolve_method
from lqbench.experiments.learners import EnvFactory, learner_class
from lqbench.experiments.specs import EnvSpec, MethodSpec, curve_points
from lqbench.experiments.training import LearningCurve
from tests.experiments.test_config import DI, _with, write_config


def _ars(**changes):
    method = {"name": "ARS", "total_timesteps": 2000, "hyperparams": {"n_delta": 2}}
    method.update(changes)
    return method


def test_an_ars_entry_resolves_to_the_linear_policy(tmp_path):
    import sb3_contrib

    assert learner_class("ARS") is SB3Learner
    assert algorithm_class("ARS") is sb3_contrib.ARS and experience("ARS") == "none"
    hyperparams = {"n_delta": 4, "n_top": 2, "delta_std": "lin_0.05", "n_eval_episodes": 1}
    cfg = load_config(write_config(tmp_path, _with(methods=[_ars(hyperparams=hyperparams)])))
    method = resolve_method(cfg.methods[0], DI)
    assert method.policy == "LinearPolicy" and method.hyperparams == hyperparams


M = r"cfg.yaml: methods\[0\]"


@pytest.mark.parametrize(
    ("method", "match"),
    [
        (
            _ars(hyperparams={"n_delta": 2, "n_top": 3}),
            rf"{M}.hyperparams.n_top: expected at most n_delta = 2 \(ARS keeps the best n_top of "
            r"its n_delta perturbations\); found 3",
        ),
        (  # an override's n_top against the default n_delta of 8
            _ars(hyperparams={}, overrides={DI: {"hyperparams": {"n_top": 9}}}),
            rf"{M} on {DI}: hyperparams.n_top: expected at most n_delta = 8 .*; found 9",
        ),
        (
            _ars(hyperparams={"n_delta": 0}),
            rf"{M}.hyperparams.n_delta: expected an integer >= 1; found 0",
        ),
        (
            _ars(hyperparams={"n_top": 0}),
            rf"{M}.hyperparams.n_top: expected an integer in \[1, n_delta\]; found 0",
        ),
        (
            _ars(hyperparams={"delta_std": 0.0}),
            rf"{M}.hyperparams.delta_std: expected a finite number > 0; found 0.0",
        ),
        (
            _ars(hyperparams={"delta_std": "lin_-0.1"}),
            r"delta_std: expected a finite number > 0; found 'lin_-0.1' \(a schedule starting at "
            r"-0.1\)",
        ),
        (
            _ars(hyperparams={"learning_rate": 0}),
            rf"{M}.hyperparams.learning_rate: expected a finite number > 0; found 0",
        ),
        (
            _ars(hyperparams={"n_eval_episodes": 0}),
            rf"{M}.hyperparams.n_eval_episodes: expected an integer >= 1; found 0",
        ),
        (
            _ars(n_envs=2),
            rf"{M} on {DI}: n_envs: expected 1 for ARS \(its single-process evaluation of the "
            r"candidates counts the steps of several envs n_envs times over\); found 2",
        ),
        (
            _ars(policy="MlpLstmPolicy"),
            r"policy: unknown ARS policy 'MlpLstmPolicy'; did you mean 'MlpPolicy'\? \(valid: "
            r"\['LinearPolicy', 'MlpPolicy'\]\)",
        ),
        (
            _ars(action_noise={"kind": "normal", "sigma": 0.1}),
            rf"{M}.action_noise: ARS takes no action noise",
        ),
        (
            _ars(hyperparams={"n_detla": 2}),
            r"unknown ARS keyword 'n_detla'; did you mean 'n_delta'\?",
        ),
    ],
)
def test_bad_ars_entries_are_rejected_with_key_path(tmp_path, method, match):
    with pytest.raises(ConfigError, match=match):
        load_config(write_config(tmp_path, _with(methods=[method])))


def test_ars_trains_with_a_learning_curve_and_saves_a_model_that_acts_the_same(tmp_path):
    factory = EnvFactory(EnvSpec(DI))
    method = SB3Learner.resolve(
        MethodSpec(name="ARS", total_timesteps=2000, hyperparams={"n_delta": 2})
    )
    learner = SB3Learner(method)
    points = curve_points(2000, "linear", 4, 500)
    curve = LearningCurve(factory, seeds=[1_500_000, 1_500_001], points=points)
    steps = []

    def callback(step, policy, final=False):
        steps.append((step, final))
        curve(step, policy, final)

    learner.learn(factory, 2000, seed=0, callback=callback)
    # an update evaluates 2 n_delta candidates on one 200-step episode each: 800 steps, and
    # ARS completes the update it is in; every step is reported (SB3's on_step)
    assert steps == [(s, False) for s in range(2401)] + [(2400, True)]
    points = curve.episodes().groupby("steps")["regret"].mean()
    assert list(points.index) == [0, 500, 1000, 1500, 2000, 2400]
    assert curve.finished and np.all(np.isfinite(points))
    # the update moved the linear policy away from its zero start
    weights = learner.model.policy.state_dict()["action_net.0.weight"].numpy()
    assert weights.shape == (1, 2) and np.any(weights)
    learner.save(tmp_path)
    loaded = SB3Learner(method)
    loaded.load(tmp_path)
    obs = np.random.default_rng(0).standard_normal((5, 2)).astype(np.float32)
    trained_actions, _ = learner.policy().predict(obs, deterministic=True)
    np.testing.assert_array_equal(
        loaded.policy().predict(obs, deterministic=True)[0], trained_actions
    )
    # the linear policy, clipped to the action box by SB3's predict
    np.testing.assert_allclose(trained_actions, np.clip(obs @ weights.T, -1, 1), rtol=1e-6)
