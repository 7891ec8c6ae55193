"""LQG policies and partially observed costs against theory and Monte Carlo."""

from __future__ import annotations

import control
import numpy as np
import pytest
import scipy.stats
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from lqbench.controllers import (
    CONTROLLERS,
    LQG,
    LQR,
    PolePlacementLQG,
    certainty_equivalence_cost,
    kalman_gain,
    optimal_average_cost,
    optimal_cost,
    pole_placement_gain,
)
from lqbench.envs import LinearQuadraticEnv, LQProblem, MatrixError
from lqbench.experiments.evaluation import episode_costs
from tests.problems import ProblemEnvs, random_problem, sequential_episode_costs

EPISODES = 400


def _po(seed: int = 1, **kwargs) -> LQProblem:
    """A random problem with cross term, noise and x0_mean != 0, seen through 2 of 4 outputs."""
    rng = np.random.default_rng(100 + seed)
    H = rng.normal(size=(2, 2))
    pb = random_problem(seed, horizon=30)
    return pb.replace(C=rng.normal(size=(2, 4)), V=H @ H.T + 0.2 * np.eye(2), **kwargs)


def _interval(samples: np.ndarray, level: float = 0.99) -> tuple[float, float]:
    """Sample mean and the half-width of its two-sided Student-t interval."""
    n = samples.size
    half = scipy.stats.t.ppf(0.5 + level / 2, n - 1) * samples.std(ddof=1) / np.sqrt(n)
    return float(samples.mean()), float(half)


def augmented_cost(problem: LQProblem, K: np.ndarray, L: np.ndarray) -> float:
    """E[J] of u = -K_k xhat[k|k] with filter-form observer gains L_k, by brute force.

    Independent of the separation argument: the second moment M of z = (x, xhat[k|k-1])
    propagates exactly, ``z' = Phi z + Gamma v + [I; 0] w``, and each stage cost is a quadratic
    form in (z, v).
    """
    pb, n = problem, problem.n
    mu = pb.x0_mean
    M = np.block([[pb.x0_cov + np.outer(mu, mu), np.outer(mu, mu)], [np.outer(mu, mu)] * 2])
    J = 0.0
    for k in range(pb.horizon):
        Kk, Lk = K[k], L[k]
        F = np.hstack([Lk @ pb.C, np.eye(n) - Lk @ pb.C])  # xhat[k|k] = F z + L v
        X = np.hstack([np.eye(n), np.zeros((n, n + pb.p))])  # x = X (z, v)
        U = -Kk @ np.hstack([F, Lk])  # u = U (z, v)
        H = X.T @ pb.Q @ X + U.T @ pb.R @ U + X.T @ pb.N @ U + U.T @ pb.N.T @ X
        Z = np.block([[M, np.zeros((2 * n, pb.p))], [np.zeros((pb.p, 2 * n)), pb.V]])
        J += np.trace(H @ Z)
        AK = pb.A - pb.B @ Kk
        Phi = np.vstack([np.hstack([pb.A, np.zeros((n, n))]) - pb.B @ Kk @ F, AK @ F])
        Gamma = np.vstack([-pb.B @ Kk @ Lk, AK @ Lk])
        Gw = np.vstack([np.eye(n), np.zeros((n, n))])
        M = Phi @ M @ Phi.T + Gamma @ pb.V @ Gamma.T + Gw @ pb.W @ Gw.T
    return J + float(np.trace(pb.terminal_weight @ M[:n, :n]))


def test_scalar_lqg_cost_by_hand():
    """a = b = c = q = r = w = v = Qf = 1, x0 ~ N(0, 1), T = 2.

    Control: P2 = 1, K1 = 1/2, G1 = 2, P1 = 3/2, K0 = 3/5, G0 = 5/2, P0 = 8/5.
    Filter: Sigma_prior0 = 1, Sigma_post0 = 1/2, Sigma_prior1 = 3/2, Sigma_post1 = 3/5.
    E[J*] = (P0 + P1 + P2) + (Sigma_post0 K0^2 G0 + Sigma_post1 K1^2 G1)
          = 41/10 + (9/20 + 3/10) = 97/20.
    T = 1 by brute force: u = -y0/4, E[x0^2 + u^2 + (x0 + u + w)^2] = 1 + 1/8 + 5/8 + 1 = 11/4.
    """
    pb = LQProblem(1.0, 1.0, 1.0, 1.0, C=1.0, V=1.0, W=1.0, horizon=2, Qf=np.eye(1))
    assert optimal_cost(pb) == pytest.approx(97 / 20, rel=1e-14)
    assert optimal_cost(pb.replace(horizon=1)) == pytest.approx(11 / 4, rel=1e-14)
    policy = LQG.from_problem(pb)
    np.testing.assert_allclose(policy.gains[:, 0, 0], [3 / 5, 1 / 2], rtol=1e-14)
    np.testing.assert_allclose(policy.observer.L[:, 0, 0], [1 / 2, 3 / 5], rtol=1e-14)


def _position_only_double_integrator(di: LQProblem) -> LQProblem:
    """The double integrator (cross term N, double pole at 1) seen through a noisy position."""
    return di.replace(C=[[1.0, 0.0]], V=[[0.01]], horizon=60, name="DoubleIntegrator-PO")


@pytest.mark.parametrize("case", ["infinite", "finite", "double-integrator"])
def test_lqg_monte_carlo_cost_matches_optimal_cost(case, di):
    pb = {
        "infinite": lambda: _po(1),
        "finite": lambda: _po(1, Qf=2.0 * np.eye(4)),
        "double-integrator": lambda: _position_only_double_integrator(di),
    }[case]()
    J = episode_costs(LQG.from_problem(pb), ProblemEnvs(pb), range(EPISODES))
    mean, half = _interval(J)
    exact = optimal_cost(pb)
    assert abs(mean - exact) <= half, f"MC {mean:.6g} +- {half:.3g} excludes E[J*] {exact:.6g}"


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("finite", [False, True])
def test_exact_costs_agree_with_augmented_state_recursion(seed, finite):
    pb = _po(seed, Qf=np.eye(4)) if finite else _po(seed)
    for policy in (
        LQG(pb),
        LQG(pb, steady_state_filter=True),
        PolePlacementLQG(pb, observer_poles=[0.3, 0.4, -0.2, 0.1]),
    ):
        brute = augmented_cost(pb, policy.gains, policy.observer.L)
        exact = certainty_equivalence_cost(pb, policy.observer.L)
        assert exact == pytest.approx(brute, rel=1e-9)
    assert certainty_equivalence_cost(pb, LQG(pb).observer.L) == pytest.approx(
        optimal_cost(pb), rel=1e-13
    )


@pytest.mark.parametrize("finite", [False, True])
def test_time_varying_kalman_gains_beat_perturbed_gains(finite):
    """The exact optimum: no perturbation of the Kalman gains (nor the stationary gain) helps."""
    pb = _po(0, Qf=np.eye(4)) if finite else _po(0)
    L = LQG(pb).observer.L
    best = certainty_equivalence_cost(pb, L)
    assert best == pytest.approx(optimal_cost(pb), rel=1e-14)
    assert certainty_equivalence_cost(pb, LQG(pb, steady_state_filter=True).observer.L) > best
    rng = np.random.default_rng(0)
    for _ in range(10):
        assert certainty_equivalence_cost(pb, L + 0.02 * rng.normal(size=L.shape)) > best


def test_state_observing_lqg_is_lqr_on_a_partially_observed_problem():
    pb = _po(2)
    env = LinearQuadraticEnv(pb, observe="state")
    policy = LQG.from_env(env)
    assert policy.observe == "state" and policy.obs_dim == 4
    make_env = lambda: LinearQuadraticEnv(pb, observe="state")  # noqa: E731
    np.testing.assert_array_equal(
        episode_costs(policy, make_env, range(10)), episode_costs(LQR(pb), make_env, range(10))
    )


def test_optimal_cost_with_stationary_start_is_affine_in_horizon():
    """x0_cov = Sigma_prior_ss: E[J*] = tr(P x0_cov) + T (tr(P W) + tr(Sigma K'GK)), and the
    steady-state filter is then exactly optimal."""
    pb = _po(2)
    ss = kalman_gain(pb.A, pb.C, pb.W, pb.V)
    pb = pb.replace(x0_cov=ss.Sigma_prior, x0_mean=np.zeros(4))
    P = pb.terminal_weight
    for T in (1, 10, 50):
        task = pb.replace(horizon=T)
        closed = np.trace(P @ pb.x0_cov) + T * optimal_average_cost(task)
        assert optimal_cost(task) == pytest.approx(closed, rel=1e-9)
        L_ss = LQG(task, steady_state_filter=True).observer.L
        assert certainty_equivalence_cost(task, L_ss) == pytest.approx(closed, rel=1e-9)


def test_steady_state_filter_and_pole_placement_have_positive_regret():
    """Exact regret > 0, and paired Monte Carlo regret covers it (99% t-interval)."""
    pb = _po(1)
    make_env = lambda: LinearQuadraticEnv(pb)  # noqa: E731
    seeds = range(EPISODES)
    J_opt = episode_costs(LQG.from_problem(pb), make_env, seeds)
    np.testing.assert_array_equal(episode_costs(LQG.from_problem(pb), make_env, seeds), J_opt)
    for policy in (LQG(pb, steady_state_filter=True), PolePlacementLQG(pb)):
        regret = certainty_equivalence_cost(pb, policy.observer.L) - optimal_cost(pb)
        assert regret > 0
        mean, half = _interval(episode_costs(policy, make_env, seeds) - J_opt)
        assert abs(mean - regret) <= half, f"{type(policy).__name__}: {mean} +- {half} {regret}"
    # the fast observer's regret is large enough to be seen from 400 episodes
    assert mean - half > 0


@pytest.mark.parametrize("finite", [False, True])
def test_lqg_reduces_to_lqr_when_fully_observed(di, finite):
    pb = di.replace(Qf=np.eye(2), horizon=40) if finite else di.replace(horizon=40)
    lqg, lqr = LQG.from_problem(pb), LQR.from_problem(pb)
    assert lqg.observe == "state" and lqg.observer.exact_state
    make_env = lambda: LinearQuadraticEnv(pb)  # noqa: E731
    np.testing.assert_array_equal(
        episode_costs(lqg, make_env, range(20)), episode_costs(lqr, make_env, range(20))
    )
    obs = np.random.default_rng(0).normal(size=(5, 2)).astype(np.float32)
    state = None
    lqr_state = None
    for _ in range(3):
        a_lqg, state = lqg.predict(obs, state)
        a_lqr, lqr_state = lqr.predict(obs, lqr_state)
        np.testing.assert_array_equal(a_lqg, a_lqr)
    assert certainty_equivalence_cost(pb, lqg.observer.L) == pytest.approx(
        optimal_cost(pb), rel=1e-13
    )


def test_lqg_gains_agree_with_python_control():
    pb = _po(3)
    policy = LQG(pb)
    K_ref, _, _ = control.dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)
    Lp_ref, _, _ = control.dlqe(pb.A, np.eye(4), pb.C, pb.W, pb.V)
    np.testing.assert_allclose(policy.K, K_ref, rtol=1e-8, atol=1e-10)
    stationary = LQG(pb, steady_state_filter=True).observer.L[0]
    np.testing.assert_allclose(pb.A @ stationary, Lp_ref, rtol=1e-8, atol=1e-10)


def test_recurrent_state_resets_across_episodes_like_fresh_runs():
    """One env, consecutive episodes with state carried and episode_start at each reset, gives
    bit for bit the costs of independent batched episodes (paired regret exactly 0)."""
    pb = _po(4, horizon=12)
    policy = LQG.from_problem(pb)
    seeds = [3, 9, 27]
    batched = episode_costs(policy, lambda: LinearQuadraticEnv(pb), seeds)
    sequential = sequential_episode_costs(policy, LinearQuadraticEnv(pb), seeds)
    # equal up to the rounding of batched vs single matrix products
    np.testing.assert_allclose(np.array(sequential), batched, rtol=1e-12)


def test_sb3_evaluate_policy_with_vector_env():
    """SB3's loop (state passed back, episode_start = dones) on a finite task: return = -J."""
    pb = _po(5, horizon=15, Qf=np.eye(4))
    vec = DummyVecEnv([lambda: Monitor(LinearQuadraticEnv(pb))] * 2)
    vec.seed(11)
    returns, lengths = evaluate_policy(
        LQG.from_env(vec), vec, n_eval_episodes=6, return_episode_rewards=True
    )
    assert lengths == [15] * 6 and np.all(np.isfinite(returns))
    # the same episodes replayed one env at a time, seeded as DummyVecEnv seeds them
    expected = []
    for i in range(2):
        env, policy = LinearQuadraticEnv(pb), LQG.from_problem(pb)
        obs, _ = env.reset(seed=11 + i)
        for _ in range(3):
            state, ret = None, 0.0
            for _ in range(pb.horizon):
                action, state = policy.predict(obs, state)
                obs, reward, _, _, _ = env.step(action)
                ret += reward
            expected.append(ret)
            obs, _ = env.reset()
    # Monitor rounds episode returns to 6 decimals
    np.testing.assert_allclose(sorted(returns), sorted(expected), rtol=0, atol=5e-7 + 1e-9)


def test_time_feature_is_ignored_and_actions_match():
    pb = _po(6, horizon=10)
    plain = episode_costs(LQG.from_problem(pb), lambda: LinearQuadraticEnv(pb), range(5))
    timed_env = LinearQuadraticEnv(pb, time_aware=True)
    policy = LQG.from_env(timed_env)
    assert policy.time_aware and policy.obs_dim == 3
    timed = episode_costs(policy, lambda: LinearQuadraticEnv(pb, time_aware=True), range(5))
    np.testing.assert_array_equal(timed, plain)


def test_predict_single_and_batched_agree():
    pb = _po(7)
    policy = LQG(pb)
    obs = np.random.default_rng(0).normal(size=(4, 2)).astype(np.float32)
    batched, state = policy.predict(obs)
    assert batched.shape == (4, 2) and batched.dtype == np.float32 and state.shape == (4, 7)
    # a batched matrix product may round differently from a single one (a few ulp)
    single, single_state = policy.predict(obs[1])
    np.testing.assert_allclose(single, batched[1], rtol=1e-6)  # float32 actions
    np.testing.assert_allclose(single_state[0], state[1], rtol=1e-13, atol=1e-15)
    nxt, _ = policy.predict(obs, state)
    nxt_single, _ = policy.predict(obs[1], single_state)
    np.testing.assert_allclose(nxt_single, nxt[1], rtol=1e-6)


def test_saturated_task_filters_with_the_clipped_input():
    pb = _po(8, saturate=True, u_scale=0.05)
    policy = LQG(pb)
    obs = np.full((1, 2), 10.0, dtype=np.float32)
    action, state = policy.predict(obs)
    assert np.max(np.abs(action)) > 1
    np.testing.assert_array_equal(state[0, 4:6], 0.05 * np.clip(action[0].astype(float), -1, 1))


def test_pole_placement_observer_places_the_error_poles():
    pb = _po(9)
    poles = [0.5, -0.3, 0.2 + 0.1j, 0.2 - 0.1j]
    L = pole_placement_gain(pb.A, pb.C, poles)
    placed = np.linalg.eigvals((np.eye(4) - L @ pb.C) @ pb.A)
    np.testing.assert_allclose(np.poly(placed), np.poly(poles), atol=1e-9)
    policy = PolePlacementLQG.from_env(LinearQuadraticEnv(pb), observer_poles=poles)
    np.testing.assert_array_equal(policy.observer.L[0], L)
    default = PolePlacementLQG.from_problem(pb).observer.L[0]
    placed = np.sort(np.linalg.eigvals((np.eye(4) - default @ pb.C) @ pb.A).real)
    np.testing.assert_allclose(placed, np.linspace(0.1, 0.2, 4), atol=1e-9)


def test_unstable_observer_costs_inf_on_infinite_task():
    pb = _po(3)
    assert np.max(np.abs(np.linalg.eigvals(pb.A))) > 1
    assert certainty_equivalence_cost(pb, np.zeros((4, 2))) == np.inf  # error follows A
    assert np.isfinite(certainty_equivalence_cost(pb.replace(Qf=np.eye(4)), np.zeros((4, 2))))


def test_controllers_registry_lists_lqg():
    assert CONTROLLERS["LQG"] is LQG and CONTROLLERS["PolePlacementLQG"] is PolePlacementLQG


# -- bad input -------------------------------------------------------------------------------


def test_lqg_bad_inputs_are_named():
    pb = _po(1)
    noiseless = pb.replace(V=np.diag([1.0, 0.0]), name="Noiseless")
    with pytest.raises(MatrixError, match=r"V of Noiseless must be positive definite; found"):
        LQG(noiseless)
    with pytest.raises(MatrixError, match=r"V of Noiseless must be positive definite"):
        optimal_cost(noiseless)
    hidden = LQProblem(
        np.diag([1.2, 0.5]), np.eye(2), np.eye(2), np.eye(2), C=[[0.0, 1.0]], V=1.0, name="H"
    )
    with pytest.raises(MatrixError, match=r"\(A, C\) of H must be detectable"):
        LQG(hidden)
    with pytest.raises(ValueError, match=r"observe of LQG must be 'state' or 'output'; found 'y'"):
        LQG(pb, observe="y")
    with pytest.raises(TypeError, match=r"problem must be an LQProblem"):
        LQG("DoubleIntegrator")
    policy = LQG(pb)
    with pytest.raises(ValueError, match=r"observation must have shape \(2,\) or"):
        policy.predict(np.zeros(4))
    with pytest.raises(ValueError, match=r"state must have shape \(3, 7\)"):
        policy.predict(np.zeros((3, 2)), state=np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"episode_start must have 3 entries"):
        policy.predict(np.zeros((3, 2)), episode_start=np.ones(2, bool))
    with pytest.raises(MatrixError, match=r"time-varying L must be finite with shape \(T, 4, 2\)"):
        certainty_equivalence_cost(pb, np.zeros((3, 4, 2)))
    with pytest.raises(ValueError, match=r"needs an unsaturated task; found saturate=True"):
        certainty_equivalence_cost(pb.replace(saturate=True), policy.observer.L)


def test_pole_placement_with_several_outputs_places_the_poles_without_a_warning():
    """With several outputs scipy's robust placement may stop its conditioning iterations
    early and warn; the poles are placed all the same (and checked), so no warning leaks."""
    import warnings

    import gymnasium as gym

    pb = gym.make("lqbench/MassSpringDamper6-PO-v1").unwrapped.problem
    poles = np.linspace(0.1, 0.2, pb.n)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        L = pole_placement_gain(pb.A, pb.C, poles)
    placed = np.sort(np.linalg.eigvals(pb.A - L @ pb.C @ pb.A).real)
    np.testing.assert_allclose(placed, poles, atol=1e-8)


def test_pole_placement_bad_inputs_are_named(di):
    pb = _po(1)
    with pytest.raises(MatrixError, match=r"observer_poles must be 4 finite numbers"):
        PolePlacementLQG(pb, observer_poles=[0.1, 0.2])
    with pytest.raises(MatrixError, match=r"observer_poles must lie inside the unit disc"):
        pole_placement_gain(pb.A, pb.C, [0.1, 0.2, 0.3, 1.5])
    with pytest.raises(ValueError, match=r"needs a partially observed problem"):
        PolePlacementLQG(di)
    hidden_A = np.diag([1.2, 0.5])
    with pytest.raises(MatrixError, match=r"placement on \(A, C\) failed.*unobservable.*1\.2"):
        pole_placement_gain(hidden_A, [[0.0, 1.0]], [0.1, 0.2])
