"""LinearQuadraticEnv: DESIGN.md's conventions, checkers and bad actions."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import lqbench.envs  # noqa: F401
from lqbench.envs import (
    LinearQuadraticEnv,
    LinearQuadraticVectorEnv,
    LQProblem,
    double_integrator,
    env_ids,
    make_plant_env,
)


def _rollout(env, actions, seed):
    env.reset(seed=seed)
    states, infos = [env.state], []
    for a in actions:
        *_, info = env.step(a)
        states.append(env.state)
        infos.append(info)
    return np.array(states), infos


@pytest.mark.parametrize("env_id", env_ids())
def test_gymnasium_and_sb3_checkers_pass(env_id):
    gym_check_env(gym.make(env_id).unwrapped, skip_render_check=True)
    sb3_check_env(gym.make(env_id), warn=True)


def test_registered_ids_exist():
    assert "lqbench/DoubleIntegrator-v1" in env_ids()


def test_cost_is_charged_on_pre_step_state(di):
    env = LinearQuadraticEnv(di)
    env.reset(seed=1)
    x = env.state
    a = np.array([0.3], dtype=np.float32)
    _, reward, *_, info = env.step(a)
    u = di.u_scale * a.astype(np.float64)
    expected = x @ di.Q @ x + u @ di.R @ u + 2 * x @ di.N @ u
    assert info["cost"] == pytest.approx(expected, rel=1e-14)
    assert reward == -info["cost"]


def test_noise_does_not_depend_on_actions(di):
    """x[k+1] - A x[k] - B u[k] is the same realisation whatever the actions."""
    rng = np.random.default_rng(0)
    T = di.horizon
    acts = [rng.uniform(-1, 1, (T, 1)).astype(np.float32) for _ in range(2)]
    w = []
    for a in acts:
        X, _ = _rollout(LinearQuadraticEnv(di), a, seed=7)
        w.append(X[1:] - X[:-1] @ di.A.T - (di.u_scale * a.astype(np.float64)) @ di.B.T)
    np.testing.assert_allclose(w[0], w[1], atol=1e-12)


#: Noise vectors per covariance test: 5-sigma bounds of about 3.5% of sqrt(W_ii W_jj) per entry.
NOISE_SAMPLES = 40_000


def _correlated_noise_problem() -> LQProblem:
    """A stable plant whose W has strong correlations and unequal scales, so a wrong factor
    (W^2, L'L instead of LL', rows of L permuted) moves the covariance far beyond sampling
    error."""
    G = np.array([[1.0, 0.0, 0.0], [0.8, 0.5, 0.0], [-0.6, 0.3, 0.2]])
    return LQProblem(0.5 * np.eye(3), np.ones((3, 1)), np.eye(3), np.eye(1), W=G @ G.T)


def _noise_of_single_env(problem: LQProblem) -> np.ndarray:
    """NOISE_SAMPLES process-noise vectors of one long zero-input episode of the single env:
    w[k] = x[k+1] - A x[k]."""
    pb = problem.replace(horizon=NOISE_SAMPLES)
    env = LinearQuadraticEnv(pb)
    env.reset(seed=2024)
    zero = np.zeros(pb.m, np.float32)
    X = [env.state]
    for _ in range(pb.horizon):
        env.step(zero)
        X.append(env.state)
    X = np.array(X)
    return X[1:] - X[:-1] @ pb.A.T


def _noise_of_vector_env(problem: LQProblem) -> np.ndarray:
    """NOISE_SAMPLES process-noise vectors of 400 zero-input episodes of 100 steps, side by side."""
    pb, E = problem.replace(horizon=100), 400
    venv = LinearQuadraticVectorEnv(pb, E)
    venv.reset(seed=2024)
    zero = np.zeros((E, pb.m), np.float32)
    w = []
    for _ in range(pb.horizon):
        x = venv.states
        venv.step(zero)
        w.append(venv.states - x @ pb.A.T)
    return np.concatenate(w)


@pytest.mark.parametrize("make_problem", [double_integrator, _correlated_noise_problem])
@pytest.mark.parametrize("noise_of", [_noise_of_single_env, _noise_of_vector_env])
def test_process_noise_has_mean_zero_and_covariance_W(make_problem, noise_of):
    """The n = NOISE_SAMPLES noise vectors are i.i.d. N(0, W), so (mean known) the sample
    covariance S = w'w / n is Wishart: E[S_ij] = W_ij, Var(S_ij) = (W_ij^2 + W_ii W_jj) / n,
    and the sample mean has Var = W_ii / n. Every entry must lie within 5 standard deviations
    (a false alarm has probability below 1e-5 for the few entries tested)."""
    pb = make_problem()
    w = noise_of(pb)
    n, W = len(w), pb.W
    assert n == NOISE_SAMPLES
    z_mean = w.mean(axis=0) / np.sqrt(np.diag(W) / n)
    S = w.T @ w / n
    z_cov = (S - W) / np.sqrt((W**2 + np.outer(np.diag(W), np.diag(W))) / n)
    assert np.abs(z_mean).max() <= 5.0, z_mean
    assert np.abs(z_cov).max() <= 5.0, (S, W, z_cov)


def test_same_seed_same_episode_and_different_seed_differs(di):
    a = np.zeros((di.horizon, 1), dtype=np.float32)
    X1, _ = _rollout(LinearQuadraticEnv(di), a, seed=3)
    X2, _ = _rollout(LinearQuadraticEnv(di), a, seed=3)
    X3, _ = _rollout(LinearQuadraticEnv(di), a, seed=4)
    np.testing.assert_array_equal(X1, X2)
    assert not np.allclose(X1, X3)


def test_infinite_task_truncates_and_keeps_terminal_value_out_of_reward(di):
    env = LinearQuadraticEnv(di)
    env.reset(seed=0)
    for k in range(di.horizon):
        _, reward, terminated, truncated, info = env.step(np.zeros(1, np.float32))
        assert not terminated
        assert truncated == (k == di.horizon - 1)
    x = env.state
    assert info["terminal_cost"] == pytest.approx(x @ di.terminal_weight @ x, rel=1e-14)
    assert reward == -info["cost"]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(1, np.float32))


def test_finite_task_terminates_and_charges_terminal_cost(di):
    pb = di.replace(Qf=np.eye(2) * 3.0, horizon=5)
    env = LinearQuadraticEnv(pb, time_aware=True)
    obs, _ = env.reset(seed=0)
    assert obs[-1] == 0.0 and env.observation_space.shape == (3,)
    for _ in range(5):
        obs, reward, terminated, truncated, info = env.step(np.zeros(1, np.float32))
    assert terminated and not truncated and obs[-1] == 1.0
    x = env.state
    assert info["terminal_cost"] == pytest.approx(3.0 * x @ x, rel=1e-14)
    assert reward == pytest.approx(-info["cost"] - info["terminal_cost"], rel=1e-14)


def test_saturated_task_clips_and_unsaturated_does_not(di):
    for saturate, applied in [(False, 3.0), (True, 1.0)]:
        env = LinearQuadraticEnv(di.replace(saturate=saturate, W=np.zeros((2, 2))))
        env.reset(seed=0)
        x = env.state
        env.step(np.array([3.0], np.float32))
        u = di.u_scale[0] * applied
        np.testing.assert_allclose(env.state, di.A @ x + di.B[:, 0] * u, rtol=1e-13)


@pytest.mark.parametrize(
    ("action", "match"),
    [
        (np.array([np.nan], np.float32), r"DoubleIntegrator-v1: action must be finite"),
        (np.array([np.inf], np.float32), r"action must be finite"),
        (np.zeros(2, np.float32), r"DoubleIntegrator-v1: action must have shape \(1,\); found"),
        (np.zeros((1, 1), np.float32), r"action must have shape"),
    ],
)
def test_bad_actions_raise_value_error_naming_the_env(action, match):
    env = gym.make("lqbench/DoubleIntegrator-v1")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        env.unwrapped.step(action)


def test_unknown_plant_lists_valid_choices():
    with pytest.raises(ValueError, match=r"unknown plant 'DoubleIntegrater'.*DoubleIntegrator"):
        make_plant_env("DoubleIntegrater")


def test_bad_constructor_arguments(di):
    with pytest.raises(TypeError, match="LQProblem"):
        LinearQuadraticEnv("not a problem")
    with pytest.raises(ValueError, match=r"observe .*'state' or 'output'"):
        LinearQuadraticEnv(di, observe="pixels")


def test_actions_far_outside_the_box_are_applied_and_flagged():
    """The convention: an unsaturated task applies any finite action (1e30 costs about 1e60);
    a step above ``large_action`` says so in ``info``, single and vector env alike."""
    import gymnasium as gym

    env = gym.make("lqbench/DoubleIntegrator-v1")
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([1e30], dtype=np.float32))
    r = env.unwrapped.problem.R[0, 0] * env.unwrapped.problem.u_scale[0] ** 2
    assert info["cost"] == pytest.approx(r * 1e60, rel=1e-6)
    assert info["large_action"] == pytest.approx(1e30, rel=1e-6)
    _, _, _, _, info = env.step(np.array([5.0], dtype=np.float32))
    assert "large_action" not in info
    quiet = gym.make("lqbench/DoubleIntegrator-v1", large_action=None)
    quiet.reset(seed=0)
    assert "large_action" not in quiet.step(np.array([1e30], dtype=np.float32))[4]
    venv = gym.make_vec(
        "lqbench/DoubleIntegrator-v1", num_envs=3, vectorization_mode="vector_entry_point"
    )
    venv.reset(seed=0)
    info = venv.step(np.array([[0.5], [-2e3], [1.0]], dtype=np.float32))[4]
    np.testing.assert_array_equal(info["_large_action"], [False, True, False])
    assert info["large_action"][1] == 2e3
    assert "large_action" not in venv.step(np.zeros((3, 1), dtype=np.float32))[4]
    with pytest.raises(ValueError, match=r"large_action of DoubleIntegrator must be a number > 0"):
        gym.make("lqbench/DoubleIntegrator-v1", large_action=-1.0)
