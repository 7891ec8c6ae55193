"""The plant catalogue: each function returns a documented ``LQProblem``.

Every plant function takes ``horizon``, ``u_scale`` (``None``: the catalogue's rule,
``with_nominal_u_scale``) and ``measure_outputs`` (observe the plant's sensors ``y = C x + v``
instead of the state: the partially observed variant), plus its physical parameters.
"""

from __future__ import annotations

from collections.abc import Callable

from lqbench.envs.plants._common import (
    SAT_LOST_FACTOR,
    U_SCALE_SIGMAS,
    clipped_lqr_costs,
    closed_loop_input_std,
    lost_episodes,
    saturated_box,
    with_nominal_u_scale,
)
from lqbench.envs.plants.cart_pole import cart_pole
from lqbench.envs.plants.double_integrator import double_integrator
from lqbench.envs.plants.graph_laplacian import graph_laplacian
from lqbench.envs.plants.mass_spring_damper import mass_spring_damper, mass_spring_damper_6
from lqbench.envs.plants.quadrotor import quadrotor
from lqbench.envs.plants.random_system import random_system
from lqbench.envs.plants.shear_building import shear_building
from lqbench.envs.plants.spacecraft import spacecraft
from lqbench.envs.problem import LQProblem

#: Plant name -> factory. Registered env ids are built from this table.
PLANTS: dict[str, Callable[..., LQProblem]] = {
    "DoubleIntegrator": double_integrator,
    "MassSpringDamper": mass_spring_damper,
    "MassSpringDamper6": mass_spring_damper_6,
    "GraphLaplacian": graph_laplacian,
    "CartPole": cart_pole,
    "Quadrotor": quadrotor,
    "Spacecraft": spacecraft,
    "ShearBuilding": shear_building,
    "Random": random_system,
}

__all__ = [
    "PLANTS",
    "SAT_LOST_FACTOR",
    "U_SCALE_SIGMAS",
    "cart_pole",
    "clipped_lqr_costs",
    "closed_loop_input_std",
    "double_integrator",
    "graph_laplacian",
    "lost_episodes",
    "mass_spring_damper",
    "mass_spring_damper_6",
    "quadrotor",
    "random_system",
    "saturated_box",
    "shear_building",
    "spacecraft",
    "with_nominal_u_scale",
]
