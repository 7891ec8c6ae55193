"""Model-based baselines beside the optimum: the discounted optimum."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.controllers import LQR, DiscountedLQR, linear_policy_cost, optimal_cost
from lqbench.envs import graph_laplacian


def test_discount_one_is_the_lqr(di):
    np.testing.assert_allclose(DiscountedLQR.from_problem(di, gamma=1.0).K, LQR.from_problem(di).K)


@pytest.mark.parametrize("gamma", [0.9, 0.98, 0.999])
def test_discounting_costs_a_nonnegative_exact_regret_that_vanishes_as_gamma_goes_to_one(di, gamma):
    K = DiscountedLQR.from_problem(di, gamma=gamma).K
    regret = linear_policy_cost(di, K) - optimal_cost(di)
    assert regret > 0
    closer = linear_policy_cost(di, DiscountedLQR.from_problem(di, gamma=(1 + gamma) / 2).K)
    assert closer - optimal_cost(di) < regret


def test_small_discount_does_not_stabilise_an_unstable_plant():
    """Graph Laplacian: rho(A) = 1.024 and a tiny state weight; with gamma = 0.9 the discounted
    optimum only needs rho(A - BK) < 1/sqrt(0.9), so it leaves the plant unstable."""
    pb = graph_laplacian()
    K = DiscountedLQR.from_problem(pb, gamma=0.9).K
    assert np.max(np.abs(np.linalg.eigvals(pb.A - pb.B @ K))) > 1
    assert linear_policy_cost(pb, K) == np.inf


@pytest.mark.parametrize("gamma", [0.0, 1.5, -1, "high"])
def test_bad_gamma_is_named(di, gamma):
    with pytest.raises(ValueError, match=r"gamma of DiscountedLQR must be in \(0, 1\]"):
        DiscountedLQR.from_problem(di, gamma=gamma)
