"""Riccati solvers, exact costs and model-based controllers usable as SB3 policies."""

from __future__ import annotations

from lqbench.controllers.costs import linear_policy_cost, optimal_cost
from lqbench.controllers.lqr import LQR, ContinuousLQR
from lqbench.controllers.policy import Controller, env_setup
from lqbench.controllers.riccati import (
    care_finite_horizon,
    dlqr,
    lqr,
    riccati_recursion,
    solve_care,
    solve_dare,
    solve_dare_batched,
)
from lqbench.controllers.structure import (
    controllability_rank,
    is_detectable,
    is_stabilisable,
    observability_rank,
)
from lqbench.envs.linalg import RiccatiError

#: Controller class name -> class, for configs.
CONTROLLERS: dict[str, type[Controller]] = {"LQR": LQR, "ContinuousLQR": ContinuousLQR}

__all__ = [
    "CONTROLLERS",
    "LQR",
    "ContinuousLQR",
    "Controller",
    "RiccatiError",
    "care_finite_horizon",
    "controllability_rank",
    "dlqr",
    "env_setup",
    "is_detectable",
    "is_stabilisable",
    "linear_policy_cost",
    "lqr",
    "observability_rank",
    "optimal_cost",
    "riccati_recursion",
    "solve_care",
    "solve_dare",
    "solve_dare_batched",
]
