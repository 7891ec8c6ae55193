"""Training SB3 agents on lqbench envs."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym

from lqbench.experiments.config import LEARNED_METHODS, EnvSpec, MethodSpec


def algorithm_class(name: str) -> type[Any]:
    """The SB3 algorithm class of a config method name (``PPO``, ``SAC``, ...)."""
    if name not in LEARNED_METHODS:
        raise ValueError(f"unknown learned method {name!r}; valid: {list(LEARNED_METHODS)}")
    import stable_baselines3

    return getattr(stable_baselines3, name)


def make_env(env: EnvSpec) -> gym.Env:
    """A fresh env of the sweep (registered id with its kwargs)."""
    import lqbench.envs  # noqa: F401  (registers the ids)

    return gym.make(env.id, **env.kwargs)


def train(env: EnvSpec, method: MethodSpec, seed: int, model_path: Path) -> Any:
    """Train one SB3 agent and save it.

    Seeding: the algorithm (torch, action noise) and the training envs (``seed + rank`` for
    env ``rank`` of ``method.n_envs``) are seeded from ``seed`` here and nowhere else.

    Returns:
        The trained model.
    """
    import torch
    from stable_baselines3.common.env_util import make_vec_env

    torch.set_num_threads(1)  # small MLPs: one thread is fastest and keeps runs reproducible
    vec_env = make_vec_env(lambda: make_env(env), n_envs=method.n_envs, seed=seed)
    model = algorithm_class(method.name)(
        method.policy, vec_env, seed=seed, device="cpu", verbose=0, **method.hyperparams
    )
    model.learn(total_timesteps=method.total_timesteps)
    model.save(model_path)
    vec_env.close()
    return model


def load_model(method: MethodSpec, model_path: Path) -> Any:
    """Load a model saved by ``train``."""
    return algorithm_class(method.name).load(model_path, device="cpu")
