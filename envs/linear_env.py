"""Gymnasium environment for a linear plant with a quadratic cost."""

from __future__ import annotations

from typing import Any, Literal

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from lqbench.envs.problem import LQProblem
from lqbench.envs.validation import psd_factor

Observe = Literal["state", "output"]


def episode_streams(entropy: int) -> tuple[np.random.Generator, ...]:
    """The three independent generators of one episode: ``(x0, process noise w, sensor noise v)``.

    They are spawned from ``numpy.random.SeedSequence(entropy)``, so the noise realisation of an
    episode depends on its seed alone, never on the actions taken.
    """
    return tuple(np.random.default_rng(s) for s in np.random.SeedSequence(entropy).spawn(3))


class LinearQuadraticEnv(gym.Env[NDArray[np.float32], NDArray[np.float32]]):
    r"""## Description

    A discrete-time linear plant ``x[k+1] = A x[k] + B u[k] + w[k]`` with the quadratic stage
    cost ``c[k] = x'Qx + u'Ru + 2x'Nu``, all given by an ``LQProblem``
    (``env.unwrapped.problem``). Its optimum is known exactly, which is what makes it a
    benchmark.

    ## Action Space

    ``Box(-1, 1, (m,), float32)``, a normalised input: the plant receives ``u = u_scale * a``.
    On an unsaturated task (``problem.saturate=False``) actions outside the box are applied as
    given, so the Riccati optimum stays exact; on a saturated task they are clipped.

    ## Observation Space

    ``Box(-inf, inf, (d,), float32)``:

    | observe    | entries                     | d               |
    |------------|-----------------------------|-----------------|
    | `"state"`  | the state ``x`` (plant units) | n (+1)        |
    | `"output"` | ``y = C x + v``             | p (+1)          |

    With ``time_aware=True`` the normalised time ``k / T`` in [0, 1] is appended.

    ## Rewards

    ``r[k] = -c[k]`` in physical units; ``info["cost"] = c[k]``. On the last step
    ``info["terminal_cost"] = x[T]' Qf x[T]``: finite-horizon tasks add it to the last reward,
    infinite-horizon tasks keep it out (agents bootstrap; ``Qf = P_inf`` there). Evaluate the
    episode cost ``J`` from ``info``, never from (possibly normalised) rewards.

    ## Starting State

    ``x[0] ~ N(x0_mean, x0_cov)``. ``x0``, ``w`` and ``v`` come from three generators derived
    from the episode seed (``episode_streams``), so the noise never depends on the actions.

    ## Episode End

    After ``T = problem.horizon`` steps: ``terminated`` on a finite-horizon task, ``truncated``
    on an infinite-horizon one.

    ## Arguments

    * ``problem``: the ``LQProblem``.
    * ``observe``: ``"state"`` or ``"output"``; default ``"state"`` when the problem is fully
      observed, ``"output"`` otherwise.
    * ``time_aware``: append ``k / T`` to the observation.

    ## Version History

    * v0: initial version.
    """

    metadata = {"render_modes": []}  # noqa: RUF012

    def __init__(
        self,
        problem: LQProblem,
        *,
        observe: Observe | None = None,
        time_aware: bool = False,
        render_mode: None = None,
    ) -> None:
        if not isinstance(problem, LQProblem):
            raise TypeError(f"problem must be an LQProblem; found {type(problem).__name__}")
        if observe is None:
            observe = "state" if problem.fully_observed else "output"
        if observe not in ("state", "output"):
            raise ValueError(
                f"observe of {problem.name or 'LinearQuadraticEnv'} must be 'state' or "
                f"'output'; found {observe!r}"
            )
        if render_mode is not None:
            raise ValueError(f"render_mode must be None (no rendering); found {render_mode!r}")
        self.problem = problem
        self.observe: Observe = observe
        self.time_aware = bool(time_aware)
        obs_dim = (problem.n if observe == "state" else problem.p) + int(self.time_aware)
        self.observation_space = spaces.Box(-np.inf, np.inf, (obs_dim,), np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (problem.m,), np.float32)
        self._x0_factor = psd_factor(problem.x0_cov)
        self._w_factor = psd_factor(problem.W)
        self._v_factor = psd_factor(problem.V)
        self._k = -1
        self._x = np.zeros(problem.n)

    @property
    def name(self) -> str:
        """The env's name in messages: the spec id when registered, else the problem name."""
        if self.spec is not None:
            return self.spec.id
        return self.problem.name or type(self).__name__

    @property
    def state(self) -> NDArray[np.float64]:
        """The current plant state (float64, a copy)."""
        return self._x.copy()

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        super().reset(seed=seed)
        if options:
            raise ValueError(f"{self.name}: reset takes no options; found {sorted(options)}")
        pb = self.problem
        x0_rng, w_rng, v_rng = episode_streams(int(self.np_random.integers(2**63 - 1)))
        self._x = pb.x0_mean + self._x0_factor @ x0_rng.standard_normal(pb.n)
        self._w = w_rng.standard_normal((pb.horizon, pb.n)) @ self._w_factor.T
        self._v = v_rng.standard_normal((pb.horizon + 1, pb.p)) @ self._v_factor.T
        self._k = 0
        return self._observation(), {}

    def step(
        self, action: NDArray[np.float32]
    ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        pb = self.problem
        if self._k < 0 or self._k >= pb.horizon:
            raise RuntimeError(f"{self.name}: call reset() before step() (episode is over)")
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (pb.m,) and not (a.shape == () and pb.m == 1):
            raise ValueError(
                f"{self.name}: action must have shape ({pb.m},); found shape {a.shape}"
            )
        a = a.reshape(pb.m)
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{self.name}: action must be finite; found {a}")
        if pb.saturate:
            a = np.clip(a, -1.0, 1.0)
        u = pb.u_scale * a
        x = self._x
        cost = float(x @ pb.Q @ x + u @ pb.R @ u + 2.0 * x @ pb.N @ u)
        self._x = pb.A @ x + pb.B @ u + self._w[self._k]
        self._k += 1
        info: dict[str, Any] = {"cost": cost}
        reward = -cost
        done = self._k == pb.horizon
        if done:
            terminal = float(self._x @ pb.terminal_weight @ self._x)
            info["terminal_cost"] = terminal
            if not pb.infinite_horizon:
                reward -= terminal
        terminated = done and not pb.infinite_horizon
        truncated = done and pb.infinite_horizon
        return self._observation(), reward, terminated, truncated, info

    def _observation(self) -> NDArray[np.float32]:
        pb = self.problem
        obs = self._x if self.observe == "state" else pb.C @ self._x + self._v[self._k]
        if self.time_aware:
            obs = np.append(obs, self._k / pb.horizon)
        return obs.astype(np.float32)
