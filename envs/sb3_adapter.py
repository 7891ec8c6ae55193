"""Stable-Baselines3 ``VecEnv`` over the natively batched ``LinearQuadraticVectorEnv``."""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvStepReturn

from lqbench.envs.vector_env import AutoresetMode, LinearQuadraticVectorEnv


class SB3VecEnv(VecEnv):
    """SB3's ``VecEnv`` semantics on a ``LinearQuadraticVectorEnv``: a drop-in ``DummyVecEnv``.

    ``step`` autoresets every env whose episode ended and reports, per env,
    ``infos[i]["cost"]``, ``infos[i]["TimeLimit.truncated"]`` (truncated and not terminated),
    and at an episode's end ``infos[i]["terminal_observation"]``, ``infos[i]["terminal_cost"]``
    and Monitor's ``infos[i]["episode"] = {"r", "l", "t"}`` (so ``env_is_wrapped(Monitor)`` is
    True and SB3 logs episode returns). Rewards are float32, as in ``DummyVecEnv``.

    Seeding follows ``DummyVecEnv``: after ``seed(s)`` the next ``reset`` seeds env i with
    ``s + i``, so this adapter reproduces exactly (observations, rewards, dones and costs) a
    ``DummyVecEnv`` of single envs made by ``make_vec_env(env_id, n_envs, seed=s)``.

    ``get_attr``, ``set_attr`` and ``env_method`` act on the one vector env that all envs share
    (``get_attr("problem")``, ``"observe"``, ``"time_aware"`` return one value per env);
    ``get_attr("state")`` returns each env's plant state.

    Args:
        venv: The vector env; it is switched to ``SAME_STEP`` autoreset, SB3's convention.
    """

    def __init__(self, venv: LinearQuadraticVectorEnv) -> None:
        if not isinstance(venv, LinearQuadraticVectorEnv):
            raise TypeError(f"venv must be a LinearQuadraticVectorEnv; found {type(venv).__name__}")
        venv.autoreset_mode = AutoresetMode.SAME_STEP
        venv.metadata = {**venv.metadata, "autoreset_mode": AutoresetMode.SAME_STEP}
        self.venv = venv
        super().__init__(venv.num_envs, venv.single_observation_space, venv.single_action_space)
        self._actions: NDArray[np.float32] | None = None
        self._returns = np.zeros(venv.num_envs)
        self._t_start = time.time()

    # -- VecEnv API ----------------------------------------------------------------------

    def reset(self) -> NDArray[np.float32]:
        if any(self._options):
            raise ValueError(f"{self.venv.name}: reset takes no options; found {self._options}")
        given = [s for s in self._seeds if s is not None]
        if given and len(given) != self.num_envs:
            raise ValueError(f"{self.venv.name}: seed all envs or none; found {self._seeds}")
        obs, _ = self.venv.reset(seed=[int(s) for s in given] if given else None)
        self._reset_seeds()
        self._reset_options()
        self._returns[:] = 0.0
        self._length = 0
        return obs

    def step_async(self, actions: NDArray[np.float32]) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self) -> VecEnvStepReturn:
        if self._actions is None:
            raise RuntimeError(f"{self.venv.name}: step_async() must come before step_wait()")
        actions = self._actions
        if actions.ndim == 1 and self.venv.problem.m == 1:  # SB3 may squeeze a 1-d action
            actions = actions[:, None]
        obs, rewards, terminated, truncated, info = self.venv.step(actions)
        self._actions = None
        done = terminated | truncated
        self._returns += rewards
        self._length += 1
        if done.any():
            final = info["final_info"]
            t = round(time.time() - self._t_start, 6)
            infos = [
                {
                    "cost": float(final["cost"][i]),
                    "terminal_cost": float(final["terminal_cost"][i]),
                    "TimeLimit.truncated": bool(truncated[i] and not terminated[i]),
                    "terminal_observation": info["final_obs"][i],
                    "episode": {"r": round(float(self._returns[i]), 6), "l": self._length, "t": t},
                }
                for i in range(self.num_envs)
            ]
            self._returns[:] = 0.0
            self._length = 0
        else:
            cost = info["cost"].tolist()
            infos = [{"cost": c, "TimeLimit.truncated": False} for c in cost]
        return obs, rewards.astype(np.float32), done, infos

    def close(self) -> None:
        self.venv.close()

    def seed(self, seed: int | None = None) -> Sequence[int | None]:
        """Seeds ``seed + i`` for env i at the next ``reset`` (``DummyVecEnv``'s convention)."""
        if seed is None:
            seed = int(np.random.default_rng().integers(2**32 - 1))
        self._seeds = [seed + i for i in range(self.num_envs)]
        return self._seeds

    def _indices(self, indices: int | Iterable[int] | None) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        if isinstance(indices, int | np.integer):
            return [int(indices)]
        return list(indices)

    def get_attr(self, attr_name: str, indices: int | Iterable[int] | None = None) -> list[Any]:
        idx = self._indices(indices)
        if attr_name == "state":
            states = self.venv.states
            return [states[i] for i in idx]
        value = getattr(self.venv, attr_name)
        return [value for _ in idx]

    def set_attr(
        self, attr_name: str, value: Any, indices: int | Iterable[int] | None = None
    ) -> None:
        if sorted(self._indices(indices)) != list(range(self.num_envs)):
            raise ValueError(
                f"{self.venv.name}: set_attr sets {attr_name!r} for all envs at once (they share "
                f"one vector env); found indices {indices}"
            )
        setattr(self.venv, attr_name, value)

    def env_method(
        self,
        method_name: str,
        *method_args: Any,
        indices: int | Iterable[int] | None = None,
        **method_kwargs: Any,
    ) -> list[Any]:
        """Call a method of the shared vector env once; its result is returned for each index."""
        result = getattr(self.venv, method_name)(*method_args, **method_kwargs)
        return [result for _ in self._indices(indices)]

    def env_is_wrapped(
        self, wrapper_class: type[gym.Wrapper], indices: int | Iterable[int] | None = None
    ) -> list[bool]:
        """True for ``Monitor`` (episode statistics are in ``info["episode"]``), else False."""
        return [issubclass(Monitor, wrapper_class) for _ in self._indices(indices)]


def make_sb3_vec_env(
    env_id: str, n_envs: int = 1, seed: int | None = None, **kwargs: Any
) -> SB3VecEnv:
    """The SB3 ``VecEnv`` of a registered id on the native vector env (``make_vec_env`` analogue).

    Args:
        env_id: A registered lqbench id.
        n_envs: Number of envs.
        seed: Env i is seeded with ``seed + i`` at the first reset (None: OS entropy).
        **kwargs: Env keyword arguments (``observe``, ``time_aware``, plant arguments).
    """
    venv = gym.make_vec(
        env_id, num_envs=n_envs, vectorization_mode="vector_entry_point", **kwargs
    ).unwrapped
    env = SB3VecEnv(venv)  # type: ignore[arg-type]
    if seed is not None:
        env.seed(seed)
    return env
