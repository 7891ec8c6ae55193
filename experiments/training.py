"""Training SB3 agents on lqbench envs, with a paired-regret learning curve.

Reads top to bottom: the env factories, the policy a trained model evaluates as, the callbacks
(learning curve, progress bar), the training function.
"""

from __future__ import annotations

import copy
import pickle
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pandas as pd
from stable_baselines3.common.callbacks import BaseCallback

from lqbench.experiments.agents import algorithm_class, build_agent
from lqbench.experiments.config import EnvSpec, MethodSpec, NormalizeSpec, RunSpec
from lqbench.experiments.evaluation import episode_costs, reference_policy
from lqbench.experiments.store import MODEL_FILE, NORMALIZE_FILE, TENSORBOARD_DIR, atomic_file


def make_env(env: EnvSpec) -> gym.Env:
    """A fresh env of the sweep (registered id with its kwargs)."""
    import lqbench.envs  # noqa: F401  (registers the ids)

    return gym.make(env.id, **env.kwargs)


def env_factory(env: EnvSpec) -> Callable[[], gym.Env]:
    """A factory of fresh envs of the sweep for evaluation: deep copies of one never-reset
    prototype (building a plant discretises it, which costs far more than a copy; a copy
    reset with a seed behaves exactly like a new env reset with it)."""
    prototype = make_env(env)
    return lambda: copy.deepcopy(prototype)


def make_training_env(
    env_spec: EnvSpec,
    n_envs: int,
    seed: int,
    normalize: NormalizeSpec | None,
    frame_stack: int = 1,
) -> Any:
    """The SB3 ``VecEnv`` an agent trains on: ``n_envs`` envs of the native batched vector env
    (``lqbench.envs.sb3_adapter``), env ``i`` seeded ``seed + i``, under ``VecNormalize``
    (training mode) when ``normalize`` is given, then ``VecFrameStack`` of ``frame_stack``
    observations when it exceeds 1.

    This is the only place that builds training envs, so the vector env implementation is
    chosen here alone.
    """
    from stable_baselines3.common.vec_env import VecFrameStack, VecNormalize

    from lqbench.envs.sb3_adapter import make_sb3_vec_env

    venv = make_sb3_vec_env(env_spec.id, n_envs, seed, **env_spec.kwargs)
    if normalize is not None:
        venv = VecNormalize(
            venv,
            norm_obs=normalize.norm_obs,
            norm_reward=normalize.norm_reward,
            clip_obs=normalize.clip_obs,
            clip_reward=normalize.clip_reward,
            gamma=0.99 if normalize.gamma is None else normalize.gamma,
            epsilon=normalize.epsilon,
        )
    if frame_stack > 1:
        venv = VecFrameStack(venv, frame_stack)
    return venv


class NormalizedPolicy:
    """A trained model behind frozen ``VecNormalize`` observation statistics and, when it was
    trained on stacked frames, the same frame stack.

    ``predict`` normalises raw env observations as training did, stacks the last
    ``frame_stack`` of them as SB3's ``VecFrameStack`` does (zeros before the episode's first
    observation; a row restarts where ``episode_start`` is True) and queries the model
    deterministically; rewards are never involved, so evaluation scores ``J`` from the env's
    ``info`` exactly as for any other policy.

    Args:
        model: An SB3 model.
        normalizer: The ``VecNormalize`` whose ``obs_rms`` the model trained under, or None.
        frame_stack: Number of stacked observations the model expects (1: none).
    """

    def __init__(self, model: Any, normalizer: Any = None, frame_stack: int = 1):
        self.model = model
        self.normalizer = normalizer
        self.frame_stack = frame_stack
        self._frames: np.ndarray | None = None

    def _stack(self, observation: np.ndarray, episode_start: np.ndarray | None) -> np.ndarray:
        obs = np.atleast_2d(observation)
        d = obs.shape[-1]
        if self._frames is None or self._frames.shape[0] != obs.shape[0]:
            self._frames = np.zeros((obs.shape[0], d * self.frame_stack), dtype=obs.dtype)
        elif episode_start is not None:
            self._frames[np.asarray(episode_start, dtype=bool).reshape(-1)] = 0
        self._frames = np.roll(self._frames, -d, axis=-1)
        self._frames[:, -d:] = obs
        stacked = self._frames.copy()
        return stacked[0] if np.ndim(observation) == 1 else stacked

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3's ``predict`` on raw observations."""
        if self.normalizer is not None:
            observation = self.normalizer.normalize_obs(observation)
        if self.frame_stack > 1:
            if state is None and episode_start is None:
                self._frames = None  # a new batch of episodes
            observation = self._stack(observation, episode_start)
        return self.model.predict(
            observation, state=state, episode_start=episode_start, deterministic=deterministic
        )


def load_policy(method: MethodSpec, directory: Path) -> NormalizedPolicy:
    """The policy of a trained run: its model with its frozen normalisation statistics."""
    import torch

    torch.set_num_threads(1)  # as in training: the same arithmetic in every process
    model = algorithm_class(method.name).load(directory / MODEL_FILE, device="cpu")
    normalizer = None
    if (directory / NORMALIZE_FILE).exists():
        with open(directory / NORMALIZE_FILE, "rb") as f:
            normalizer = pickle.load(f)
        normalizer.training = False
        normalizer.norm_reward = False
    return NormalizedPolicy(model, normalizer, method.frame_stack)


class RegretCurveCallback(BaseCallback):
    """Paired regret on fixed episode seeds every ``frequency`` environment steps.

    Evaluates at the start of training, whenever the step count reaches the next multiple of
    ``frequency``, and at the end. Each point runs the current model (deterministic, current
    normalisation statistics, which evaluation does not update) on the seeds; the reference
    costs on the same seeds are computed once.

    Args:
        make_env: Factory of a fresh evaluation env.
        seeds: Episode seeds (disjoint from training and from the final evaluation).
        frequency: Environment steps between points.
    """

    def __init__(
        self,
        make_env: Callable[[], gym.Env],
        seeds: Sequence[int],
        frequency: int,
        frame_stack: int = 1,
    ):
        super().__init__()
        self.frame_stack = frame_stack
        self.make_env = make_env
        self.seeds = np.asarray(seeds)
        self.frequency = frequency
        probe = make_env()
        self.J_reference = episode_costs(reference_policy(probe), make_env, self.seeds)
        probe.close()
        self.rows: list[pd.DataFrame] = []
        self._next = 0
        self._last = -1

    def _evaluate(self) -> None:
        from stable_baselines3.common.vec_env import unwrap_vec_normalize

        policy = NormalizedPolicy(
            self.model, unwrap_vec_normalize(self.training_env), self.frame_stack
        )
        J = episode_costs(policy, self.make_env, self.seeds)
        self.rows.append(
            pd.DataFrame(
                {
                    "steps": self.num_timesteps,
                    "episode_seed": self.seeds,
                    "J": J,
                    "J_optimal": self.J_reference,
                    "regret": J - self.J_reference,
                }
            )
        )
        self._last = self.num_timesteps
        self._next = (self.num_timesteps // self.frequency + 1) * self.frequency

    def _on_training_start(self) -> None:
        self._evaluate()

    def _on_step(self) -> bool:
        if self.num_timesteps >= self._next:
            self._evaluate()
        return True

    def _on_training_end(self) -> None:
        if self.num_timesteps != self._last:
            self._evaluate()

    def episodes(self) -> pd.DataFrame:
        """One row per (evaluation step, episode): steps, episode_seed, J, J_optimal, regret."""
        return pd.concat(self.rows, ignore_index=True)


class ProgressCallback(BaseCallback):
    """A tqdm bar of environment steps (off when stderr is not a terminal)."""

    def __init__(self, total: int, desc: str, enabled: bool = True):
        super().__init__()
        self.total, self.desc, self.enabled = total, desc, enabled
        self.bar: Any = None

    def _on_training_start(self) -> None:
        from tqdm import tqdm

        self.bar = tqdm(
            total=self.total,
            desc=self.desc,
            unit="step",
            leave=False,
            dynamic_ncols=True,
            disable=None if self.enabled else True,
        )

    def _on_step(self) -> bool:
        self.bar.update(self.num_timesteps - self.bar.n)
        return True

    def _on_training_end(self) -> None:
        self.bar.close()


def train(run: RunSpec, directory: Path, progress: bool = False) -> pd.DataFrame:
    """Train one SB3 agent, save it (and its normalisation statistics) into ``directory``.

    Seeding: the algorithm (torch, exploration, action noise) and the training envs (``seed +
    i`` for env ``i`` of ``n_envs``) are seeded from the run's seed here and nowhere else.

    Returns:
        The learning curve's episodes (see ``RegretCurveCallback.episodes``).
    """
    import torch

    torch.set_num_threads(1)  # small MLPs: one thread is fastest and keeps runs reproducible
    method, ev = run.method, run.evaluation
    venv = make_training_env(run.env, method.n_envs, run.seed, method.normalize, method.frame_stack)
    model = build_agent(method, venv, run.seed, tensorboard_log=str(directory / TENSORBOARD_DIR))
    curve = RegretCurveCallback(
        env_factory(run.env),
        np.arange(ev.curve_seed, ev.curve_seed + ev.curve_episodes),
        ev.frequency,
        method.frame_stack,
    )
    bar = ProgressCallback(method.total_timesteps, run.name, enabled=progress)
    model.learn(total_timesteps=method.total_timesteps, callback=[curve, bar], tb_log_name="run")
    with atomic_file(directory / MODEL_FILE) as tmp:
        model.save(tmp)
    if method.normalize is not None:
        with atomic_file(directory / NORMALIZE_FILE) as tmp:
            venv.save(tmp)
    venv.close()
    return curve.episodes()
