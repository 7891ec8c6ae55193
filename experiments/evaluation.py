"""Evaluation: episode costs on fixed seeds, paired with the optimal controller, and intervals."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
import scipy.stats
from numpy.typing import NDArray


def episode_costs(
    policy: Any, make_env: Callable[[], gym.Env], seeds: Sequence[int]
) -> NDArray[np.float64]:
    """Episode costs ``J = sum_k c_k + x_T' Qf x_T`` of a policy, one episode per seed.

    All episodes run side by side and the policy is queried on the batch of observations
    (``predict(obs, state, episode_start, deterministic=True)``, SB3's protocol). ``J`` is
    summed from ``info["cost"]`` and ``info["terminal_cost"]``, never from rewards. An episode
    whose state or cost stops being finite is *diverged*: its ``J`` is ``inf`` (counted, never
    dropped or capped).

    Args:
        policy: Anything with SB3's ``predict`` signature.
        make_env: Factory of a fresh env.
        seeds: Episode seeds; episode i resets with ``seed=seeds[i]``.

    Returns:
        ``J`` per episode, shape ``(len(seeds),)``.
    """
    envs = [make_env() for _ in seeds]
    obs = np.stack([env.reset(seed=int(s))[0] for env, s in zip(envs, seeds, strict=True)])
    J = np.zeros(len(seeds))
    done = np.zeros(len(seeds), dtype=bool)
    state = None
    episode_start = np.ones(len(seeds), dtype=bool)
    with np.errstate(over="ignore", invalid="ignore"):
        while not done.all():
            actions, state = policy.predict(
                obs, state=state, episode_start=episode_start, deterministic=True
            )
            episode_start = np.zeros(len(seeds), dtype=bool)
            for i in np.flatnonzero(~done):
                o, _, terminated, truncated, info = envs[i].step(actions[i])
                J[i] += info["cost"]
                if terminated or truncated:
                    J[i] += info["terminal_cost"]
                    done[i] = True
                if not (np.isfinite(J[i]) and np.all(np.isfinite(o))):
                    J[i], done[i] = np.inf, True
                obs[i] = o if not done[i] else 0.0
    for env in envs:
        env.close()
    return J


def mean_interval(x: NDArray[np.float64], level: float = 0.95) -> tuple[float, float, float]:
    """Sample mean and its two-sided Student-t confidence interval.

    ``mean +- t_{(1+level)/2, n-1} * s / sqrt(n)`` with ``s`` the sample standard deviation.

    Returns:
        ``(mean, low, high)``; the bounds are NaN with fewer than two values or when a value is
        not finite (a diverged episode makes the mean ``inf``, and no interval is meaningful).
    """
    x = np.asarray(x, dtype=np.float64)
    mean = float(np.mean(x))
    if x.size < 2 or not np.all(np.isfinite(x)):
        return mean, float("nan"), float("nan")
    t = float(scipy.stats.t.ppf(0.5 + level / 2, x.size - 1))
    half = t * float(np.std(x, ddof=1)) / np.sqrt(x.size)
    return mean, mean - half, mean + half
