"""Exact costs against Monte Carlo with intervals computed from the sample, and the oracle."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor

from lqbench.controllers import LQR, linear_policy_cost, optimal_cost
from lqbench.envs import LinearQuadraticEnv
from lqbench.experiments.evaluation import episode_costs
from tests.problems import ProblemEnvs, random_problem


def _within_interval(samples, value, level=0.99):
    """|mean - value| <= t_{(1+level)/2, n-1} s / sqrt(n)."""
    n = samples.size
    half = scipy.stats.t.ppf(0.5 + level / 2, n - 1) * samples.std(ddof=1) / np.sqrt(n)
    return abs(samples.mean() - value) <= half, samples.mean(), half


class FixedGain:
    """u = -K x as a predict-protocol policy (physical K, normalised actions)."""

    def __init__(self, problem, K):
        self.K, self.scale = np.asarray(K), problem.u_scale

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return (-(np.asarray(obs, np.float64) @ self.K.T) / self.scale).astype(np.float32), None


@pytest.mark.parametrize("seed", range(5))
def test_noise_free_lqr_episode_cost_equals_x0_P_x0(di, seed):
    """dm_control's oracle: with Qf = P_inf the episode cost telescopes to x0' P x0."""
    pb = di.replace(W=np.zeros((2, 2)))
    env = LinearQuadraticEnv(pb)
    policy = LQR.from_env(env)
    obs, _ = env.reset(seed=seed)
    x0, J, state = env.state, 0.0, None
    for _ in range(pb.horizon):
        action, state = policy.predict(obs, state)
        obs, _, _, truncated, info = env.step(action)
        J += info["cost"]
    assert truncated
    J += info["terminal_cost"]
    assert J == pytest.approx(x0 @ policy.P @ x0, rel=1e-9)


def test_monte_carlo_optimal_cost_inside_its_99_interval(di):
    J = episode_costs(LQR.from_problem(di), ProblemEnvs(di), range(400))
    ok, mean, half = _within_interval(J, optimal_cost(di))
    assert ok, f"MC mean {mean:.5g} +- {half:.3g} excludes E[J*] = {optimal_cost(di):.5g}"


@pytest.mark.parametrize("finite", [False, True])
def test_linear_policy_cost_matches_monte_carlo(finite):
    pb = random_problem(1, horizon=30)
    if finite:
        pb = pb.replace(Qf=2.0 * np.eye(pb.n))
    K = LQR.from_problem(pb).K * 0.8 + 0.05
    exact = linear_policy_cost(pb, K)
    J = episode_costs(FixedGain(pb, K), ProblemEnvs(pb), range(600))
    ok, mean, half = _within_interval(J, exact)
    assert ok, f"MC mean {mean:.5g} +- {half:.3g} excludes exact {exact:.5g}"


def test_finite_horizon_optimum_matches_monte_carlo():
    pb = random_problem(2, horizon=25).replace(Qf=np.eye(4))
    policy = LQR.from_problem(pb)
    J = episode_costs(policy, ProblemEnvs(pb), range(600))
    ok, mean, half = _within_interval(J, optimal_cost(pb))
    assert ok, f"MC mean {mean:.5g} +- {half:.3g} excludes {optimal_cost(pb):.5g}"
    # the time-varying gains are optimal: their exact cost is E[J*]
    assert linear_policy_cost(pb, policy.gains) == pytest.approx(optimal_cost(pb), rel=1e-12)


@pytest.mark.parametrize("seed", range(4))
def test_optimal_gain_beats_perturbed_gains(seed):
    pb = random_problem(seed)
    K = LQR.from_problem(pb).K
    best = linear_policy_cost(pb, K)
    assert best == pytest.approx(optimal_cost(pb), rel=1e-10)
    rng = np.random.default_rng(seed)
    for _ in range(10):
        assert linear_policy_cost(pb, K + 0.05 * rng.normal(size=K.shape)) >= best


def test_diverging_gain_costs_inf_on_infinite_task(di):
    assert linear_policy_cost(di, np.zeros((1, 2))) == np.inf  # double pole at 1
    assert np.isfinite(linear_policy_cost(di.replace(Qf=np.eye(2)), np.zeros((1, 2))))


def test_bad_gain_shape_is_named(di):
    with pytest.raises(ValueError, match=r"K of DoubleIntegrator must have shape \(1, 2\)"):
        linear_policy_cost(di, np.zeros((2, 2)))


def test_sb3_evaluate_policy_runs_with_lqr(di):
    env = Monitor(LinearQuadraticEnv(di))
    mean_reward, _ = evaluate_policy(LQR.from_env(env), env, n_eval_episodes=5)
    assert np.isfinite(mean_reward) and mean_reward < 0


def test_lqr_predict_single_and_batched_agree(di):
    policy = LQR.from_problem(di)
    obs = np.random.default_rng(0).normal(size=(5, 2)).astype(np.float32)
    batched, state = policy.predict(obs)
    assert batched.shape == (5, 1) and batched.dtype == np.float32 and state.shape == (5, 1)
    single, _ = policy.predict(obs[2])
    np.testing.assert_array_equal(single, batched[2])
    np.testing.assert_allclose(batched, -(obs @ policy.K.T) / di.u_scale, rtol=1e-6)
    with pytest.raises(ValueError, match=r"observation must have shape \(2,\)"):
        policy.predict(np.zeros(3))


def test_overflowing_time_varying_gains_cost_inf_not_nan(di):
    K = np.broadcast_to(np.array([[-1e80, -1e80]]), (di.horizon, 1, 2))
    assert linear_policy_cost(di, K) == np.inf


@pytest.mark.parametrize(
    "problem",
    [
        random_problem(3, n=3, m=1, horizon=12, Qf=np.eye(3)),  # finite: time-varying gains
        random_problem(4, n=3, m=2, horizon=12, C=np.array([[1.0, 0.0, 0.5]]), V=[[0.2]]),
    ],
    ids=["finite-state", "infinite-output"],
)
def test_optimal_state_moments_match_monte_carlo(problem):
    """The state mean and variance under the optimal policy (LQR, or LQG with the
    time-varying filter) against 4000 simulated episodes: each sample mean within its 99.9%
    z-interval and each sample variance within its chi-square interval, Bonferroni-corrected
    over the (step, state) pairs tested."""
    from lqbench.controllers import LQG
    from lqbench.controllers.costs import optimal_state_moments
    from lqbench.envs import LinearQuadraticVectorEnv

    mean, variance = optimal_state_moments(problem)
    assert mean.shape == variance.shape == (problem.horizon + 1, problem.n)
    episodes = 4000
    env = LinearQuadraticVectorEnv(problem, episodes)  # resets on the step after the last
    policy = LQG.from_problem(problem)
    obs, _ = env.reset(seed=11)
    states, state, start = [env.states], None, np.ones(episodes, dtype=bool)
    for _ in range(problem.horizon):
        action, state = policy.predict(obs, state, episode_start=start)
        obs, *_ = env.step(action)
        start = np.zeros(episodes, dtype=bool)
        states.append(env.states)
    x = np.stack(states)  # (T + 1, episodes, n)
    tests = x.shape[0] * problem.n
    z = scipy.stats.norm.ppf(1 - 0.001 / (2 * tests))
    sample_mean, sample_var = x.mean(axis=1), x.var(axis=1, ddof=1)
    assert np.all(np.abs(sample_mean - mean) <= z * np.sqrt(variance / episodes))
    lo = scipy.stats.chi2.ppf(0.001 / (2 * tests), episodes - 1) / (episodes - 1)
    hi = scipy.stats.chi2.ppf(1 - 0.001 / (2 * tests), episodes - 1) / (episodes - 1)
    assert np.all((sample_var >= lo * variance) & (sample_var <= hi * variance))
    # the estimate adds variance: more than the full-information closed loop's
    if not problem.fully_observed:
        full = optimal_state_moments(problem.replace(C=np.eye(problem.n), V=np.zeros((3, 3))))
        assert np.all(variance[2:] >= full[1][2:])
