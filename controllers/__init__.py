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
CONTROLLERS: dict[str, type[Controller]] = {
    "LQR": LQR,
    "LQG": LQG,
    "PolePlacementLQG": PolePlacementLQG,
}

__all__ = [
    "CONTROLLERS",
    "LQG",
    "LQR",
    "Controller",
    "KalmanFilter",
    "LinearObserver",
    "PolePlacementLQG",
    "RiccatiError",
    "SteadyStateKalman",
    "certainty_equivalence_cost",
    "dlqr",
    "env_setup",
    "error_covariances",
    "filter_gain",
    "kalman_gain",
    "kalman_recursion",
    "linear_policy_cost",
    "lqr",
    "optimal_average_cost",
    "optimal_cost",
    "pole_placement_gain",
    "predictor_gain",
    "riccati_recursion",
    "solve_care",
    "solve_dare",
]
