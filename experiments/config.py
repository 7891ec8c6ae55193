"""Experiment configs: read a YAML file, check it, and expand it into runs.

A config names envs, methods, seeds and the evaluation protocol; learned methods carry
rl-baselines3-zoo style hyperparameters with a per-env override table::

    name: quick
    envs:
      - id: lqbench/DoubleIntegrator-v1
    methods:
      - name: LQR
      - name: PPO
        n_envs: 4
        total_timesteps: 40000
        normalize: {norm_obs: false, norm_reward: true}
        hyperparams: {gamma: 0.98, learning_rate: lin_3e-4, policy_kwargs: {net_arch: [64, 64]}}
        overrides:
          lqbench/DoubleIntegrator-v1: {total_timesteps: 50000}
      - name: mypackage.learners:IdentifiedLQR  # any learner class, by import path
        total_timesteps: 2000
        hyperparams: {exploration: 0.5}
    seeds: [0, 1]
    evaluation: {episodes: 100, seed: 1000000, curve_episodes: 20, frequency: 5000}

Every unknown key, wrong type, unknown env id or method name fails before any training with a
``ConfigError`` naming the file, the key path and the closest valid name. The schema is
``lqbench.experiments.specs`` (its names are importable from here too), the semantic checks
``lqbench.experiments.checks``, the learners ``lqbench.experiments.learners``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import yaml

from lqbench.experiments.checks import check_config
from lqbench.experiments.learners import learner_class
from lqbench.experiments.protocol import task_default_gamma
from lqbench.experiments.specs import (
    MIN_EVAL_SEED,
    ActionNoiseSpec,
    ConfigError,
    EnvSpec,
    EvaluationSpec,
    ExperimentConfig,
    MethodOverride,
    MethodSpec,
    NormalizeSpec,
    RunSpec,
    TrainingSpec,
    apply_override,
    parse_config,
    to_dict,
)

__all__ = [
    "MIN_EVAL_SEED",
    "ActionNoiseSpec",
    "ConfigError",
    "EnvSpec",
    "EvaluationSpec",
    "ExperimentConfig",
    "MethodOverride",
    "MethodSpec",
    "NormalizeSpec",
    "RunSpec",
    "TrainingSpec",
    "expand_runs",
    "load_config",
    "resolve_method",
    "to_dict",
]


def load_config(path: str | Path) -> ExperimentConfig:
    """Read and validate an experiment config.

    Raises:
        ConfigError: Unreadable file, invalid YAML, or any schema or semantic error.
    """
    file = str(path)
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise ConfigError(f"{file}: cannot read config: {exc.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{file}: invalid YAML: {exc}") from None
    cfg = parse_config(data, file)
    check_config(cfg, file)
    return cfg


def resolve_method(method: MethodSpec, env: EnvSpec | str) -> MethodSpec:
    """The method for ``env`` (an ``EnvSpec``, or an env id without kwargs): its override
    merged in, the task's default discount for a learner that discounts and is given no
    ``gamma`` (``Learner.discounted``; the protocol's ``task_default_gamma``), then its
    learner's defaults (``Learner.resolve``; the SB3 learner fills the default policy and
    ``VecNormalize``). A controller keeps its name, label and options."""
    env = EnvSpec(env) if isinstance(env, str) else env
    merged = apply_override(method, env.id)
    if not method.learned:
        return merged
    cls = learner_class(method.name)
    discounted = getattr(cls, "discounted", None)
    if "gamma" not in merged.hyperparams and callable(discounted) and discounted(merged):
        gamma = task_default_gamma(env.id, env.kwargs)
        merged = dataclasses.replace(merged, hyperparams={**merged.hyperparams, "gamma": gamma})
    return cls.resolve(merged)


def expand_runs(cfg: ExperimentConfig) -> list[RunSpec]:
    """Every run of a config, in config order: env, then method, then seed."""
    return [
        RunSpec(cfg.name, env, resolve_method(method, env), seed, cfg.evaluation, cfg.training)
        for env in cfg.envs
        for method in cfg.methods
        if not method.envs or env.id in method.envs
        for seed in cfg.seeds
    ]
