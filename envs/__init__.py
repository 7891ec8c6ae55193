"""Linear-quadratic problems, the plant catalogue and Gymnasium environments.

Importing this package registers the catalogue's ids ``lqbench/<Plant>[-Finite|-PO|-Sat]-v<k>``
with Gymnasium, each through a ``PlantRecord`` with a single-env ``entry_point`` and a natively
batched ``vector_entry_point``; other modules register their plants with ``register_plant``.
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
    PLANT_VERSIONS,
    RECORDS,
    REFERENCE_KINDS,
    VARIANTS,
    PlantRecord,
    env_id,
    env_ids,
    make_plant_env,
    make_plant_vector_env,
    make_task,
    plant_family,
    plant_record,
    reference_kind,
    register_envs,
    register_plant,
    task_fingerprint,
)
from lqbench.envs.vector_env import AutoresetMode, LinearQuadraticVectorEnv, spawn_seeds
from lqbench.lq.equations import RiccatiError
from lqbench.lq.structure import is_detectable, is_stabilisable
from lqbench.lq.validation import MatrixError

register_envs()

__all__ = [
    "PLANTS",
    "PLANT_VERSIONS",
    "RECORDS",
    "REFERENCE_KINDS",
    "VARIANTS",
    "AutoresetMode",
    "ContinuousModel",
    "LQProblem",
    "LinearQuadraticEnv",
    "LinearQuadraticVectorEnv",
    "MatrixError",
    "PlantRecord",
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
    "plant_family",
    "plant_record",
    "quadrotor",
    "random_system",
    "reference_kind",
    "register_envs",
    "register_plant",
    "shear_building",
    "spacecraft",
    "spawn_seeds",
    "task_fingerprint",
]
