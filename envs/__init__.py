"""Linear-quadratic problems, the plant catalogue and Gymnasium environments.

Importing this package registers the ids ``lqbench/<Plant>-v0`` with Gymnasium.
"""

from __future__ import annotations

from lqbench.envs.linalg import RiccatiError, is_detectable, is_stabilisable
from lqbench.envs.linear_env import LinearQuadraticEnv, episode_streams
from lqbench.envs.plants import PLANTS, double_integrator
from lqbench.envs.problem import ContinuousModel, LQProblem, ProblemError
from lqbench.envs.registration import env_ids, make_plant_env, register_envs
from lqbench.envs.validation import MatrixError

register_envs()

__all__ = [
    "PLANTS",
    "ContinuousModel",
    "LQProblem",
    "LinearQuadraticEnv",
    "MatrixError",
    "ProblemError",
    "RiccatiError",
    "double_integrator",
    "env_ids",
    "episode_streams",
    "is_detectable",
    "is_stabilisable",
    "make_plant_env",
    "register_envs",
]
