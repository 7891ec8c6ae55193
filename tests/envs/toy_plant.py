"""A plant defined outside the package: its own problem, its own env class (not lqbench's
``LinearQuadraticEnv``) and its own ``PlantRecord``, without a native vector env.

Importing the module registers ``toy/Scalar-v0``; a config names it as
``tests.envs.toy_plant:toy/Scalar-v0`` (Gymnasium imports the module first).
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from lqbench.envs import LQProblem, PlantRecord, register_plant

ENV_ID = "toy/Scalar-v0"


def scalar_problem(a: float = 1.05, horizon: int = 40) -> LQProblem:
    """``x+ = a x + u + w``, cost ``x^2 + 0.1 u^2``, ``w ~ N(0, 0.01)``, ``x0 ~ N(0, 1)``."""
    return LQProblem(
        [[a]], [[1.0]], [[1.0]], [[0.1]], W=[[0.01]], horizon=horizon, u_scale=2.0, name="Scalar"
    )


class ScalarEnv(gym.Env):
    """The scalar plant, written from scratch with lqbench's conventions: reward ``-c`` with
    ``info["cost"]`` charged on the state before the step, ``info["terminal_cost"]`` at the
    truncation, actions in [-1, 1] scaled by ``u_scale``, and ``x0`` and the noise drawn from
    their own streams of the episode seed (never from the actions)."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": []}

    def __init__(self, a: float = 1.05, horizon: int = 40):
        self.problem = scalar_problem(a, horizon)
        self.observation_space = spaces.Box(-np.inf, np.inf, (1,), np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        entropy = int(self.np_random.integers(2**63 - 1))
        x0_stream, w_stream = (
            np.random.default_rng(s) for s in np.random.SeedSequence(entropy).spawn(2)
        )
        pb = self.problem
        self._w = w_stream.standard_normal((pb.horizon, 1)) * np.sqrt(pb.W[0, 0])
        self._x = x0_stream.standard_normal(1)
        self._k = 0
        return self._x.astype(np.float32), {}

    def step(self, action):
        pb = self.problem
        u = pb.u_scale * np.asarray(action, dtype=np.float64).reshape(1)
        cost = float(self._x @ pb.Q @ self._x + u @ pb.R @ u)
        self._x = pb.A @ self._x + pb.B @ u + self._w[self._k]
        self._k += 1
        info = {"cost": cost}
        truncated = self._k == pb.horizon
        if truncated:
            info["terminal_cost"] = float(self._x @ pb.terminal_weight @ self._x)
        return self._x.astype(np.float32), -cost, False, truncated, info


register_plant(
    PlantRecord(
        id=ENV_ID,
        make_env=ScalarEnv,
        reference="exact",
        make_problem=scalar_problem,
        description="an unstable scalar plant defined in the tests",
    )
)
