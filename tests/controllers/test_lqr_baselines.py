"""Model-based baselines beside the optimum: the discounted optimum and the zero input."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from lqbench.controllers import (
    LQR,
    DiscountedLQR,
    ZeroInput,
    linear_policy_cost,
    optimal_cost,
)
from lqbench.envs import graph_laplacian
from lqbench.experiments.evaluation import episode_costs, exact_cost, mean_interval
from lqbench.experiments.learners import EnvFactory
from lqbench.experiments.specs import EnvSpec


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


def _open_loop_cost(pb) -> float:
    """E[J] of u = 0 by the forward covariance recursion: with E[x_k] = A^k mu0 and
    Sigma_{k+1} = A Sigma_k A' + W, E[x' M x] = tr(M Sigma) + mu' M mu."""
    mu, S, J = pb.x0_mean, pb.x0_cov, 0.0
    for _ in range(pb.horizon):
        J += np.trace(pb.Q @ S) + mu @ pb.Q @ mu
        mu, S = pb.A @ mu, pb.A @ S @ pb.A.T + pb.W
    return J + np.trace(pb.terminal_weight @ S) + mu @ pb.terminal_weight @ mu


@pytest.mark.parametrize(
    "env_id", ["lqbench/ShearBuilding-v1", "lqbench/MassSpringDamper-Finite-v1"]
)
def test_zero_input_costs_the_open_loop_covariance_sum(env_id):
    """The do-nothing baseline's exact cost (what the report lists) is the open-loop forward
    recursion, and its Monte Carlo mean agrees within the sample's 99.9% interval."""
    env = gym.make(env_id)
    pb = env.unwrapped.problem
    policy = ZeroInput.from_env(env)
    expected = _open_loop_cost(pb)
    assert exact_cost(policy, pb) == pytest.approx(expected, rel=1e-9)
    # the episodes step side by side in the task's native vector env (bit-identical)
    J = episode_costs(policy, EnvFactory(EnvSpec(env_id)), range(7000, 7400))
    mean, lo, hi = mean_interval(J, level=0.999)
    assert lo <= expected <= hi, (mean, expected)
    assert expected > optimal_cost(pb)


def test_zero_input_on_an_unstable_infinite_task_has_infinite_exact_cost():
    pb = graph_laplacian()
    assert exact_cost(ZeroInput.from_problem(pb), pb) == np.inf


@pytest.mark.parametrize("env_id", ["lqbench/CartPole-PO-v1", "lqbench/DoubleIntegrator-Sat-v1"])
def test_zero_input_acts_zero_on_any_observation(env_id):
    env = gym.make(env_id)
    policy = ZeroInput.from_env(env)
    obs, _ = env.reset(seed=3)
    action, state = policy.predict(np.stack([obs, 2 * obs]))
    assert action.shape == (2, env.unwrapped.problem.m) and not action.any()
    np.testing.assert_array_equal(state, [[1], [1]])  # time index only, no memory
