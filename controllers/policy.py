"""Base class of every controller: SB3's ``PolicyPredictor`` protocol on lqbench envs; the
zero-input baseline."""

from __future__ import annotations

from typing import Any, Self

import numpy as np
from numpy.typing import NDArray

from lqbench.envs import LinearQuadraticEnv, LQProblem


def env_setup(env: Any) -> tuple[LQProblem, str, bool]:
    """``(problem, observe, time_aware)`` of an lqbench env, a wrapper of one, or an SB3 VecEnv.

    Raises:
        TypeError: If ``env`` is not (a wrapper or vector of) a ``LinearQuadraticEnv``.
    """
    if hasattr(env, "get_attr") and hasattr(env, "num_envs"):  # SB3 VecEnv
        problem, observe, time_aware = (
            env.get_attr(name, indices=[0])[0] for name in ("problem", "observe", "time_aware")
        )
        return problem, observe, time_aware
    base = getattr(env, "unwrapped", env)
    if not isinstance(base, LinearQuadraticEnv):
        raise TypeError(
            f"env must be an lqbench LinearQuadraticEnv (or a wrapper of one); "
            f"found {type(base).__name__}"
        )
    return base.problem, base.observe, base.time_aware


class Controller:
    """A model-based policy with SB3's ``predict`` signature.

    Subclasses implement ``_control(obs, k) -> u`` on a batch of observations (float64,
    time column removed) at time indices ``k`` and return physical inputs; ``predict`` handles
    shapes, the time index carried in ``state`` and the conversion to normalised actions
    ``a = u / u_scale`` (not clipped).

    Args:
        problem: The ``LQProblem`` the controller is designed for.
        observe: What the observation holds: ``"state"`` or ``"output"``.
        time_aware: Whether the observation ends with the time feature ``k / T``.
    """

    def __init__(self, problem: LQProblem, *, observe: str = "state", time_aware: bool = False):
        self.problem = problem
        self.observe = observe
        self.time_aware = bool(time_aware)
        self.obs_dim = (problem.n if observe == "state" else problem.p) + int(self.time_aware)

    @classmethod
    def from_problem(cls, problem: LQProblem, **options: Any) -> Self:
        """The controller for a problem observed through its full state."""
        return cls(problem, **options)

    @classmethod
    def from_env(cls, env: Any, **options: Any) -> Self:
        """The controller for the problem, observation and time feature of an lqbench env."""
        problem, observe, time_aware = env_setup(env)
        return cls(problem, observe=observe, time_aware=time_aware, **options)

    def _control(self, obs: NDArray[np.float64], k: NDArray[np.int64]) -> NDArray[np.float64]:
        raise NotImplementedError

    def _observation_batch(self, observation: Any) -> tuple[NDArray[np.float64], bool]:
        """``(obs, single)``: the observation(s) as a float64 batch ``(n_envs, obs_dim)`` and
        whether a single observation was given.

        Raises:
            ValueError: Naming the controller, the expected and the found shape.
        """
        obs = np.asarray(observation, dtype=np.float64)
        single = obs.ndim == 1
        obs = np.atleast_2d(obs)
        if obs.ndim != 2 or obs.shape[1] != self.obs_dim:
            raise ValueError(
                f"{type(self).__name__}.predict: observation must have shape "
                f"({self.obs_dim},) or (n_envs, {self.obs_dim}); found {np.shape(observation)}"
            )
        return obs, single

    def predict(
        self,
        observation: NDArray[Any],
        state: NDArray[np.int64] | None = None,
        episode_start: NDArray[np.bool_] | None = None,
        deterministic: bool = True,
    ) -> tuple[NDArray[np.float32], NDArray[np.int64]]:
        """Actions for one observation ``(obs_dim,)`` or a batch ``(n_envs, obs_dim)``.

        Args:
            observation: The env's observation(s).
            state: Per-env time index returned by the previous call (None: episode start).
            episode_start: Per-env flags; where True the time index restarts at 0.
            deterministic: Ignored (model-based policies are deterministic).

        Returns:
            ``(action, state)``: normalised actions of shape ``(m,)`` or ``(n_envs, m)``
            (float32, unclipped) and the next per-env time index.
        """
        obs, single = self._observation_batch(observation)
        batch = obs.shape[0]
        k = np.zeros(batch, dtype=np.int64) if state is None else np.asarray(state).copy()
        if k.shape != (batch,):
            k = np.zeros(batch, dtype=np.int64)
        if episode_start is not None:
            k[np.asarray(episode_start, dtype=bool).reshape(-1)[:batch]] = 0
        if self.time_aware:
            obs = obs[:, :-1]
        u = self._control(obs, k)
        action = (u / self.problem.u_scale).astype(np.float32)
        return (action[0] if single else action), k + 1


class ZeroInput(Controller):
    """The uncontrolled plant, ``u = 0``: the do-nothing baseline.

    Its regret is what leaving the plant alone costs, so a learned policy at or above it has
    learned nothing useful for the benchmark's cost. It is the linear policy ``K = 0`` (exact
    cost ``linear_policy_cost(problem, 0)``, infinite on an infinite-horizon task whose plant is
    not strictly stable) and acts on any observation: states or outputs, with or without
    saturation.
    """

    def __init__(self, problem: LQProblem, *, observe: str = "state", time_aware: bool = False):
        super().__init__(problem, observe=observe, time_aware=time_aware)
        self.K = np.zeros((problem.m, problem.n))

    def _control(self, obs: NDArray[np.float64], k: NDArray[np.int64]) -> NDArray[np.float64]:
        return np.zeros((obs.shape[0], self.problem.m))
