"""Stable-Baselines3 ``VecEnv`` over lqbench's natively batched vector envs
(``LinearQuadraticVectorEnv``, ``MuJoCoQuadraticVectorEnv``)."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvStepReturn

from lqbench.envs.mujoco_vector_env import MuJoCoQuadraticVectorEnv
from lqbench.envs.vector_env import AutoresetMode, LinearQuadraticVectorEnv

#: The vector envs the adapter accepts.
NATIVE_VECTOR_ENVS = (LinearQuadraticVectorEnv, MuJoCoQuadraticVectorEnv)


class SB3VecEnv(VecEnv):
    """SB3's ``VecEnv`` semantics on a native vector env (``NATIVE_VECTOR_ENVS``): a drop-in
    ``DummyVecEnv``.

    ``step`` autoresets every env whose episode ended (all at once on a linear task, each on
    its own on a MuJoCo task, whose episodes end early when lost) and reports, per env, the
    single env's info (``infos[i]["cost"]``, and ``"terminal_cost"``, ``"lost"``,
    ``"large_action"`` where it has them), ``infos[i]["TimeLimit.truncated"]`` (truncated and
    not terminated), and at an episode's end ``infos[i]["terminal_observation"]`` and
    Monitor's ``infos[i]["episode"] = {"r", "l", "t"}`` (so ``env_is_wrapped(Monitor)`` is
    True and SB3 logs episode returns). Rewards are float32, as in ``DummyVecEnv``.

    Seeding follows ``DummyVecEnv``: after ``seed(s)`` the next ``reset`` seeds env i with
    ``s + i``, so this adapter reproduces exactly (observations, rewards, dones and costs) a
    ``DummyVecEnv`` of single envs made by ``make_vec_env(env_id, n_envs, seed=s)``.

    ``get_attr``, ``set_attr`` and ``env_method`` act on the one vector env that all envs share
    (``get_attr("problem")``, ``"observe"``, ``"time_aware"`` return one value per env);
    ``get_attr("state")`` returns each env's plant state.

    A vector wrapper of a native env (the training protocol's ``StateBoundVectorWrapper``)
    is stepped through; its attributes are the native env's.

    Args:
        venv: The vector env, switched to ``SAME_STEP`` autoreset (SB3's convention); or a
            vector wrapper of one already in that mode (``set_same_step``).
    """

    def __init__(self, venv: gym.vector.VectorEnv) -> None:
        native = getattr(venv, "unwrapped", venv)
        if not isinstance(native, NATIVE_VECTOR_ENVS):
            raise TypeError(
                "venv must be a LinearQuadraticVectorEnv or a MuJoCoQuadraticVectorEnv, or a "
                f"vector wrapper of one; found {type(native).__name__}"
            )
        if venv is native:
            set_same_step(native)
        elif native.autoreset_mode != AutoresetMode.SAME_STEP:
            raise ValueError(
                f"{native.name}: a wrapped vector env must autoreset SAME_STEP (SB3's "
                f"convention; set_same_step before wrapping it); found {native.autoreset_mode}"
            )
        self.venv = venv
        self.native = native
        super().__init__(
            native.num_envs, native.single_observation_space, native.single_action_space
        )
        self._actions: NDArray[np.float32] | None = None
        self._returns = np.zeros(venv.num_envs)
        self._lengths = np.zeros(venv.num_envs, dtype=np.int64)
        self._t_start = time.time()

    # -- VecEnv API ----------------------------------------------------------------------

    def reset(self) -> NDArray[np.float32]:
        if any(self._options):
            raise ValueError(f"{self.native.name}: reset takes no options; found {self._options}")
        given = [s for s in self._seeds if s is not None]
        if given and len(given) != self.num_envs:
            raise ValueError(f"{self.native.name}: seed all envs or none; found {self._seeds}")
        obs, _ = self.venv.reset(seed=[int(s) for s in given] if given else None)
        self._reset_seeds()
        self._reset_options()
        self._returns[:] = 0.0
        self._lengths[:] = 0
        return obs

    def step_async(self, actions: NDArray[np.float32]) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self) -> VecEnvStepReturn:
        if self._actions is None:
            raise RuntimeError(f"{self.native.name}: step_async() must come before step_wait()")
        actions = self._actions
        if actions.ndim == 1 and self.native.problem.m == 1:  # SB3 may squeeze a 1-d action
            actions = actions[:, None]
        obs, rewards, terminated, truncated, info = self.venv.step(actions)
        self._actions = None
        done = terminated | truncated
        self._returns += rewards
        self._lengths += 1
        if info.keys() == _COST_ONLY and np.logical_and.reduce(info["_cost"]):  # most steps
            infos = [{"TimeLimit.truncated": False, "cost": c} for c in info["cost"].tolist()]
        else:
            infos = [{"TimeLimit.truncated": False} for _ in range(self.num_envs)]
            _unbatch(info, infos)
        if "final_info" in info:  # SAME_STEP: some episode ended
            _unbatch(info["final_info"], infos)
            t = round(time.time() - self._t_start, 6)
            for i in np.flatnonzero(done):
                infos[i]["terminal_observation"] = info["final_obs"][i]
                infos[i]["episode"] = {
                    "r": round(float(self._returns[i]), 6),
                    "l": int(self._lengths[i]),
                    "t": t,
                }
            self._returns[done] = 0.0
            self._lengths[done] = 0
            for i in np.flatnonzero(truncated & ~terminated):
                infos[i]["TimeLimit.truncated"] = True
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
            states = self.native.states
            return [states[i] for i in idx]
        value = getattr(self.native, attr_name)
        return [value for _ in idx]

    def set_attr(
        self, attr_name: str, value: Any, indices: int | Iterable[int] | None = None
    ) -> None:
        if sorted(self._indices(indices)) != list(range(self.num_envs)):
            raise ValueError(
                f"{self.native.name}: set_attr sets {attr_name!r} for all envs at once (they share "
                f"one vector env); found indices {indices}"
            )
        setattr(self.native, attr_name, value)

    def env_method(
        self,
        method_name: str,
        *method_args: Any,
        indices: int | Iterable[int] | None = None,
        **method_kwargs: Any,
    ) -> list[Any]:
        """Call a method of the shared vector env once; its result is returned for each index."""
        result = getattr(self.native, method_name)(*method_args, **method_kwargs)
        return [result for _ in self._indices(indices)]

    def env_is_wrapped(
        self, wrapper_class: type[gym.Wrapper], indices: int | Iterable[int] | None = None
    ) -> list[bool]:
        """True for ``Monitor`` (episode statistics are in ``info["episode"]``), else False."""
        return [issubclass(Monitor, wrapper_class) for _ in self._indices(indices)]


def set_same_step(venv: LinearQuadraticVectorEnv | MuJoCoQuadraticVectorEnv) -> None:
    """Switch a native vector env to ``SAME_STEP`` autoreset (SB3's convention)."""
    venv.autoreset_mode = AutoresetMode.SAME_STEP
    venv.metadata = {**venv.metadata, "autoreset_mode": AutoresetMode.SAME_STEP}


def make_sb3_vec_env(
    env_id: str,
    n_envs: int = 1,
    seed: int | None = None,
    wrapper: Callable[[gym.vector.VectorEnv], gym.vector.VectorEnv] | None = None,
    **kwargs: Any,
) -> SB3VecEnv:
    """The SB3 ``VecEnv`` of a registered id on the native vector env (``make_vec_env`` analogue).

    Args:
        env_id: A registered lqbench id.
        n_envs: Number of envs.
        seed: Env i is seeded with ``seed + i`` at the first reset (None: OS entropy).
        wrapper: Applied to the native vector env (already ``SAME_STEP``), e.g. the training
            protocol's ``StateBoundVectorWrapper``; None: none.
        **kwargs: Env keyword arguments (``observe``, ``time_aware``, plant arguments).
    """
    venv = gym.make_vec(
        env_id, num_envs=n_envs, vectorization_mode="vector_entry_point", **kwargs
    ).unwrapped
    set_same_step(venv)  # type: ignore[arg-type]
    env = SB3VecEnv(venv if wrapper is None else wrapper(venv))
    if seed is not None:
        env.seed(seed)
    return env


#: The keys of a step's vector info when no episode ends and the task reports nothing else.
_COST_ONLY = {"cost", "_cost"}


def _unbatch(info: dict[str, Any], infos: list[dict[str, Any]]) -> None:
    """Each env's entries of a Gymnasium vector info (``key`` with mask ``_key``) into
    ``infos[i]``, as Python scalars (the single env's types); ``final_obs``/``final_info``
    are left to the caller."""
    for key, values in info.items():
        if key[0] == "_" or key == "final_obs" or key == "final_info":
            continue
        entries = values.tolist()  # Python scalars, as .item()
        mask = info[f"_{key}"]
        if np.logical_and.reduce(mask):  # every env reports it (the common case)
            for entry, value in zip(infos, entries, strict=True):
                entry[key] = value
            continue
        for entry, reported, value in zip(infos, mask.tolist(), entries, strict=True):
            if reported:
                entry[key] = value
