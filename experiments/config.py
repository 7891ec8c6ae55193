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
    tuning: {trials: 20, steps: 50000, seeds: [100, 101], envs: [lqbench/DoubleIntegrator-v1]}

``tuning`` is the budget of ``lqbench tune`` (``lqbench.experiments.tuning``), one for every
learned method; a method uses what it found with ``tuned: tuned/PPO.yaml``
(``lqbench.experiments.tuned``).

Every unknown key, wrong type, unknown env id or method name fails before any training with a
``ConfigError`` naming the file, the key path and the closest valid name. The schema is
``lqbench.experiments.specs`` (its names are importable from here too), the semantic checks
``lqbench.experiments.checks``, the learners ``lqbench.experiments.learners``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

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
    TuningSpec,
    apply_override,
    parse_config,
    read_yaml,
    to_dict,
)
from lqbench.experiments.tuned import apply_tuned_files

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
    "TuningSpec",
    "expand_runs",
    "load_config",
    "resolve_method",
    "to_dict",
]


def load_config(path: str | Path, tuned: bool = True) -> ExperimentConfig:
    """Read and validate an experiment config.

    Args:
        path: The YAML file.
        tuned: Read the tuned files that methods name (``tuned:``, relative to the config's
            folder) into their per-env entries (``lqbench.experiments.tuned``); False leaves
            them unread (``lqbench tune``, which writes them).

    Raises:
        ConfigError: Unreadable file, invalid YAML, any schema or semantic error, or a
            missing, malformed or unequal tuned file.
    """
    file = str(path)
    cfg = parse_config(read_yaml(path, file, "config"), file)
    if tuned:
        cfg = apply_tuned_files(cfg, file)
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
    """Every run of a config, in config order: env, then method, then seed.

    A learned method runs once per seed; a model-based one once per env, on the first seed:
    its controller and the evaluation episodes do not depend on the seed, so further seeds
    would repeat its numbers exactly.
    """
    return [
        RunSpec(cfg.name, env, resolve_method(method, env), seed, cfg.evaluation, cfg.training)
        for env in cfg.envs
        for method in cfg.methods
        if not method.envs or env.id in method.envs
        for seed in (cfg.seeds if method.learned else cfg.seeds[:1])
    ]
