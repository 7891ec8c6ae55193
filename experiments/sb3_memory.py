"""The memory an SB3 training run needs, estimated before it starts, and the limit it must fit.

What grows with a config's sizes is the experience the algorithm stores and the envs it steps.
The networks, one minibatch and the interpreter are small beside them and left out, so the
estimate is a lower bound: a run refused for it would not have fitted. With ``d_obs`` the
observation size (times ``frame_stack``) and ``d_act`` the action size::

    on-policy (PPO, A2C, RecurrentPPO), T = n_steps * n_envs transitions per rollout:
        rollout = T * (2 * 4 * (d_obs + d_act + 6 + 4 * L * H) + 8)
    off-policy (SAC, TD3, DDPG), rows = min(buffer_size, total_timesteps + n_envs):
        replay  = rows * 4 * (2 * d_obs + d_act + 3)
    no stored experience (ARS: it keeps the returns of its 2 n_delta candidates only):
        experience = 0
    envs = n_envs * e,  e the bytes one env of the training vector env holds (measured)
    total = rollout or replay (or nothing), + envs

- ``rollout``: SB3's ``RolloutBuffer`` keeps float32 arrays of the observation, the action
  and six scalars per transition (reward, return, episode start, value, log-probability,
  advantage), and for RecurrentPPO the hidden and cell states of the actor's and the
  critic's LSTMs (``L`` layers of ``H`` units). When it trains, SB3 copies every array to
  flatten it into minibatches and computes returns and the explained variance on full-length
  temporaries (the factor 2), and it shuffles an int64 index of the transitions (8 B each).
  PPO's default 2048 steps on 100 000 envs of the double integrator (``d_obs`` 2, ``d_act``
  1) give 2.05e8 transitions of 80 B, 16.4 GB: such a run was measured at 16.8 GB.
- ``replay``: SB3's ``ReplayBuffer`` keeps the observation and the next observation, the
  action, the reward, the done and the timeout flags, float32. Its arrays are allocated with
  ``np.zeros``, whose pages the kernel commits only when written, so only the rows that the
  run's budget can fill count.
- ``e``: the allocations traced by ``tracemalloc`` (numpy's buffers included) while building,
  resetting and stepping a vector env of ``2k`` envs, minus those of one of ``k`` envs,
  divided by ``k``: the env's own state arrays, noise buffers, generators and per-step infos,
  whatever the plant's vector env keeps.

``memory_limit`` is ``MEMORY_FRACTION`` of the machine's physical memory (``os.sysconf``).
"""

from __future__ import annotations

import json
import os
import tracemalloc
from dataclasses import dataclass
from typing import Any

import numpy as np

from lqbench.experiments.learners import EnvFactory

#: The share of the machine's physical memory one run may need.
MEMORY_FRACTION = 0.5
#: Envs of the smaller of the two vector envs whose allocations give the bytes per env.
PROBE_ENVS = 8
#: Float32 scalars a rollout buffer stores per transition besides observation and action.
ROLLOUT_SCALARS = 6
#: Float32 scalars a replay buffer stores per transition besides the observations and action.
REPLAY_SCALARS = 3


def format_bytes(size: float) -> str:
    """``size`` bytes in binary units, three significant digits: ``15.3 GiB``."""
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if abs(size) < 1024 or unit == "TiB":
            return f"{size:.3g} {unit}"
        size /= 1024
    raise AssertionError("unreachable")


def physical_memory() -> int | None:
    """The machine's physical memory in bytes (``os.sysconf``), None where it cannot tell."""
    try:
        pages, page_size = os.sysconf("SC_PHYS_PAGES"), os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None
    return pages * page_size if pages > 0 and page_size > 0 else None


def memory_limit() -> tuple[int, str] | None:
    """The most memory one run may need, with how it was set (for messages); None where the
    physical memory is unknown (then nothing is refused)."""
    total = physical_memory()
    if total is None:
        return None
    limit = int(MEMORY_FRACTION * total)
    return (
        limit,
        f"{MEMORY_FRACTION:.0%} of this machine's {format_bytes(total)} of physical memory",
    )


#: Bytes per env already measured, by env id and keyword arguments.
_ENV_BYTES: dict[tuple[str, str], float] = {}


def env_bytes(factory: EnvFactory, k: int = PROBE_ENVS) -> float:
    """Bytes one env of ``factory.vector_env`` holds: the allocations traced while building,
    resetting and stepping (zero actions) ``2k`` envs, minus those for ``k`` envs, over ``k``.
    A vector env of one env is built first, untraced, so that imports and caches count in
    neither. Measured once per env id and keyword arguments."""
    key = (factory.spec.id, json.dumps(factory.spec.kwargs, sort_keys=True, default=repr))
    if key not in _ENV_BYTES:
        _ENV_BYTES[key] = _measure_env_bytes(factory, k)
    return _ENV_BYTES[key]


def _measure_env_bytes(factory: EnvFactory, k: int) -> float:

    def probe(n: int) -> None:
        venv = factory.vector_env(n, 0)
        try:
            venv.reset()
            venv.step(np.zeros((n, *venv.action_space.shape), dtype=venv.action_space.dtype))
        finally:
            venv.close()

    probe(1)
    tracing = tracemalloc.is_tracing()
    if not tracing:
        tracemalloc.start()
    try:
        peaks = []
        for n in (k, 2 * k):
            base = tracemalloc.get_traced_memory()[0]
            tracemalloc.reset_peak()
            probe(n)
            peaks.append(tracemalloc.get_traced_memory()[1] - base)
    finally:
        if not tracing:
            tracemalloc.stop()
    return max(peaks[1] - peaks[0], 0) / k


@dataclass(frozen=True)
class MemoryEstimate:
    """A run's estimated memory: ``parts`` maps what (with its sizes) to bytes."""

    parts: dict[str, float]

    @property
    def total(self) -> float:
        """The estimate in bytes."""
        return sum(self.parts.values())

    @property
    def breakdown(self) -> str:
        """The parts as text: ``rollout buffer of ...: 15.3 GiB; 100000 envs of ...: 636 MiB``."""
        return "; ".join(f"{what}: {format_bytes(size)}" for what, size in self.parts.items())


#: What an algorithm stores of its experience (``lqbench.experiments.agents.experience``).
EXPERIENCE_KINDS = ("rollout", "replay", "none")


def estimate_memory(
    experience: str,
    settings: dict[str, Any],
    n_envs: int,
    total_timesteps: int,
    factory: EnvFactory,
    frame_stack: int = 1,
    lstm: tuple[int, int] | None = None,
) -> MemoryEstimate:
    """The memory an SB3 run needs (see the module's formulas).

    Args:
        experience: What the algorithm stores: ``"rollout"`` (PPO, A2C, RecurrentPPO),
            ``"replay"`` (SAC, TD3, DDPG) or ``"none"`` (ARS).
        settings: The algorithm's keywords, its defaults filled in (``n_steps`` of an
            on-policy algorithm, ``buffer_size`` of an off-policy one).
        n_envs: Training envs.
        total_timesteps: The run's budget.
        factory: The env's factory (its spaces, and the bytes per env).
        frame_stack: Observations stacked (``VecFrameStack``).
        lstm: ``(layers, hidden units)`` of a recurrent policy's LSTMs, or None.

    Returns:
        The estimate, by part.

    Raises:
        ValueError: ``experience`` not one of ``EXPERIENCE_KINDS``.
    """
    if experience not in EXPERIENCE_KINDS:
        raise ValueError(
            f"estimate_memory: experience: expected one of {list(EXPERIENCE_KINDS)}; found "
            f"{experience!r}"
        )
    probe = factory()
    d_obs = int(np.prod(probe.observation_space.shape)) * frame_stack
    d_act = int(np.prod(probe.action_space.shape))
    probe.close()
    parts: dict[str, float] = {}
    if experience == "rollout":
        T = int(settings["n_steps"]) * n_envs
        lstm_floats = 0 if lstm is None else 4 * lstm[0] * lstm[1]
        per = 2 * 4 * (d_obs + d_act + ROLLOUT_SCALARS + lstm_floats) + 8
        what = f"rollout buffer of n_steps x n_envs = {settings['n_steps']} x {n_envs}"
        parts[f"{what} transitions of {per} B"] = T * per
    elif experience == "replay":
        rows = min(int(settings["buffer_size"]), total_timesteps + n_envs)
        per = 4 * (2 * d_obs + d_act + REPLAY_SCALARS)
        parts[f"replay buffer of {rows} transitions of {per} B"] = rows * per
    per_env = env_bytes(factory)
    parts[f"{n_envs} env{'s' * (n_envs != 1)} of {format_bytes(per_env)}"] = n_envs * per_env
    return MemoryEstimate(parts)
