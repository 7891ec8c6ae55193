"""Riccati solvers, Kalman filters, exact costs and model-based controllers usable as SB3
policies."""

from __future__ import annotations

from lqbench.controllers.costs import (
    certainty_equivalence_cost,
    linear_policy_cost,
    optimal_average_cost,
    optimal_cost,
)
from lqbench.controllers.kalman import (
    KalmanFilter,
    LinearObserver,
    SteadyStateKalman,
    error_covariances,
    filter_gain,
    kalman_gain,
    kalman_recursion,
    predictor_gain,
)
from lqbench.controllers.lqg import LQG, PolePlacementLQG, pole_placement_gain
from lqbench.controllers.lqr import LQR, ContinuousLQR, DiscountedLQR
from lqbench.controllers.policy import Controller, ZeroInput, env_setup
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
CONTROLLERS: dict[str, type[Controller]] = {
    "LQR": LQR,
    "ContinuousLQR": ContinuousLQR,
    "DiscountedLQR": DiscountedLQR,
    "LQG": LQG,
    "PolePlacementLQG": PolePlacementLQG,
    "ZeroInput": ZeroInput,
}

__all__ = [
    "CONTROLLERS",
    "LQG",
    "LQR",
    "ContinuousLQR",
    "Controller",
    "DiscountedLQR",
    "KalmanFilter",
    "LinearObserver",
    "PolePlacementLQG",
    "RiccatiError",
    "SteadyStateKalman",
    "ZeroInput",
    "care_finite_horizon",
    "certainty_equivalence_cost",
    "controllability_rank",
    "dlqr",
    "env_setup",
    "error_covariances",
    "filter_gain",
    "is_detectable",
    "is_stabilisable",
    "kalman_gain",
    "kalman_recursion",
    "linear_policy_cost",
    "lqr",
    "observability_rank",
    "optimal_average_cost",
    "optimal_cost",
    "pole_placement_gain",
    "predictor_gain",
    "riccati_recursion",
    "solve_care",
    "solve_dare",
    "solve_dare_batched",
]
