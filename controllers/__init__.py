"""Riccati solvers, exact costs and model-based controllers usable as SB3 policies."""

from __future__ import annotations

from lqbench.controllers.costs import linear_policy_cost, optimal_cost
from lqbench.controllers.lqr import LQR
from lqbench.controllers.policy import Controller, env_setup
from lqbench.controllers.riccati import (
    dlqr,
    lqr,
    riccati_recursion,
    solve_care,
    solve_dare,
)
from lqbench.envs.linalg import RiccatiError

#: Controller class name -> class, for configs.
CONTROLLERS: dict[str, type[Controller]] = {"LQR": LQR}

__all__ = [
    "CONTROLLERS",
    "LQR",
    "Controller",
    "RiccatiError",
    "dlqr",
    "env_setup",
    "linear_policy_cost",
    "lqr",
    "optimal_cost",
    "riccati_recursion",
    "solve_care",
    "solve_dare",
]
