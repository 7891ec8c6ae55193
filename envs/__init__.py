"""Linear-quadratic problems, the plant catalogue and Gymnasium environments.

Importing this package registers the ids ``lqbench/<Plant>[-Finite|-PO|-Sat]-v0`` with Gymnasium,
each with a single-env ``entry_point`` and a natively batched ``vector_entry_point``.
"""

from __future__ import annotations

from lqbench.envs.linear_env import LinearQuadraticEnv, episode_streams
from lqbench.envs.plants import (
    PLANTS,
    cart_pole,
    double_integrator,
    graph_laplacian,
    mass_spring_damper,
    quadrotor,
    random_system,
    shear_building,
    spacecraft,
)
from lqbench.envs.problem import ContinuousModel, LQProblem, ProblemError
from lqbench.envs.registration import (
    VARIANTS,
    env_id,
    env_ids,
    make_plant_env,
    make_plant_vector_env,
    make_task,
    register_envs,
)
from lqbench.envs.vector_env import AutoresetMode, LinearQuadraticVectorEnv, spawn_seeds
from lqbench.lq.equations import RiccatiError
from lqbench.lq.structure import is_detectable, is_stabilisable
from lqbench.lq.validation import MatrixError

register_envs()

__all__ = [
    "PLANTS",
    "VARIANTS",
    "AutoresetMode",
    "ContinuousModel",
    "LQProblem",
    "LinearQuadraticEnv",
    "LinearQuadraticVectorEnv",
    "MatrixError",
    "ProblemError",
    "RiccatiError",
    "cart_pole",
    "double_integrator",
    "env_id",
    "env_ids",
    "episode_streams",
    "graph_laplacian",
    "is_detectable",
    "is_stabilisable",
    "make_plant_env",
    "make_plant_vector_env",
    "make_task",
    "mass_spring_damper",
    "quadrotor",
    "random_system",
    "register_envs",
    "shear_building",
    "spacecraft",
    "spawn_seeds",
]
