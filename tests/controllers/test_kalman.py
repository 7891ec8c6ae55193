"""Kalman filter against closed forms, python-control's ``dlqe`` and the Riccati theory."""

from __future__ import annotations

import control
import numpy as np
import pytest

from lqbench.controllers import (
    KalmanFilter,
    RiccatiError,
    filter_gain,
    kalman_gain,
    kalman_recursion,
    predictor_gain,
)
from lqbench.envs import LQProblem, MatrixError
from lqbench.lq.equations import dare_residual


def _estimation_data(seed: int, n: int = 4, p: int = 2):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) / np.sqrt(n) * 1.2  # often unstable
    C = rng.normal(size=(p, n))
    G = rng.normal(size=(n, n))
    H = rng.normal(size=(p, p))
    return A, C, 0.2 * G @ G.T, H @ H.T + 0.1 * np.eye(p)


@pytest.mark.parametrize("seed", range(5))
def test_steady_state_gain_agrees_with_python_control_dlqe(seed):
    """``control.dlqe`` returns the predictor-form gain A L and P = Sigma_prior."""
    A, C, W, V = _estimation_data(seed)
    ss = kalman_gain(A, C, W, V)
    Lp_ref, P_ref, E_ref = control.dlqe(A, np.eye(4), C, W, V)
    # both solve the same DARE to a verified relative residual <= 1e-8 (RESIDUAL_RTOL)
    np.testing.assert_allclose(ss.Sigma_prior, P_ref, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(ss.L_predictor, Lp_ref, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(predictor_gain(A, ss.L), Lp_ref, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(filter_gain(A, Lp_ref), ss.L, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(
        np.sort_complex(np.linalg.eigvals(A - Lp_ref @ C)), np.sort_complex(E_ref), atol=1e-10
    )
    assert dare_residual(ss.Sigma_prior, A.T, C.T, W, V, np.zeros(C.T.shape)) < 1e-12
    # the error dynamics (I - L C) A of the filter form share the predictor's stable spectrum
    rho = np.max(np.abs(np.linalg.eigvals((np.eye(4) - ss.L @ C) @ A)))
    assert rho == pytest.approx(np.max(np.abs(E_ref)), rel=1e-9) and rho < 1


@pytest.mark.parametrize("seed", range(3))
def test_a_posteriori_covariance_formula(seed):
    """Sigma = S - S C'(C S C' + V)^-1 C S (optimal gain) equals the Joseph form."""
    A, C, W, V = _estimation_data(seed)
    ss = kalman_gain(A, C, W, V)
    S = ss.Sigma_prior
    direct = S - S @ C.T @ np.linalg.solve(C @ S @ C.T + V, C @ S)
    np.testing.assert_allclose(ss.Sigma_post, direct, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(S, A @ ss.Sigma_post @ A.T + W, rtol=1e-8, atol=1e-10)


@pytest.mark.parametrize("seed", range(3))
def test_time_varying_covariance_converges_to_steady_state(seed):
    """Sigma_prior[k] - Sigma_ss contracts like rho(A - Lp C)^(2k)."""
    A, C, W, V = _estimation_data(seed)
    ss = kalman_gain(A, C, W, V)
    rho = np.max(np.abs(np.linalg.eigvals(A - ss.L_predictor @ C)))
    steps = int(np.ceil(np.log(1e-16) / (2 * np.log(rho)))) + 20
    L, Sigma_prior, Sigma_post = kalman_recursion(A, C, W, V, 5.0 * np.eye(4), steps)
    assert L.shape == (steps, 4, 2) and Sigma_prior.shape == (steps + 1, 4, 4)
    np.testing.assert_allclose(Sigma_prior[-1], ss.Sigma_prior, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(Sigma_post[-1], ss.Sigma_post, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(L[-1], ss.L, rtol=1e-9, atol=1e-12)
    # early on the gain is larger: x0_cov = 5 I is far above the steady state
    assert np.trace(Sigma_post[0]) > np.trace(ss.Sigma_post)


def test_scalar_recursion_and_steady_state_closed_form():
    """Scalar filter: Sigma+ = S v / (c^2 S + v), S' = a^2 Sigma+ + w, L = S c / (c^2 S + v);
    the stationary S is the positive root of c^2 S^2 + (v - a^2 v - w c^2) S - w v = 0."""
    a, c, w, v, s0 = 1.3, 0.7, 0.4, 0.9, 2.0
    L, Sigma_prior, Sigma_post = kalman_recursion(a, c, w, v, s0, 6)
    S = s0
    for k in range(6):
        assert Sigma_prior[k, 0, 0] == pytest.approx(S, rel=1e-14)
        assert L[k, 0, 0] == pytest.approx(S * c / (c * c * S + v), rel=1e-14)
        assert Sigma_post[k, 0, 0] == pytest.approx(S * v / (c * c * S + v), rel=1e-14)
        S = a * a * S * v / (c * c * S + v) + w
    qa, qb, qc = c * c, v - a * a * v - w * c * c, -w * v
    S_ss = (-qb + np.sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)
    ss = kalman_gain(a, c, w, v)
    assert ss.Sigma_prior[0, 0] == pytest.approx(S_ss, rel=1e-12)
    assert ss.L[0, 0] == pytest.approx(S_ss * c / (c * c * S_ss + v), rel=1e-12)
    assert ss.L_predictor[0, 0] == pytest.approx(a * ss.L[0, 0], rel=1e-14)
    assert ss.Sigma_post[0, 0] == pytest.approx(S_ss * v / (c * c * S_ss + v), rel=1e-12)


def test_filter_and_predictor_forms_give_the_same_prediction():
    """xhat[k+1|k] = A xhat[k|k] + B u = A xhat[k|k-1] + B u + (A L)(y - C xhat[k|k-1])."""
    A, C, W, V = _estimation_data(7)
    B = np.random.default_rng(7).normal(size=(4, 1))
    ss = kalman_gain(A, C, W, V)
    rng = np.random.default_rng(8)
    x_filter = x_pred = rng.normal(size=4)
    for _ in range(20):
        y, u = rng.normal(size=2), rng.normal(size=1)
        x_filter = A @ (x_filter + ss.L @ (y - C @ x_filter)) + B @ u
        x_pred = A @ x_pred + B @ u + ss.L_predictor @ (y - C @ x_pred)
        np.testing.assert_allclose(x_filter, x_pred, rtol=1e-10, atol=1e-10)


def test_kalman_filter_error_covariance_matches_simulated_errors():
    """The filter's errors x - xhat[k|k] over many episodes have covariance Sigma_post[k]."""
    A, C, W, V = _estimation_data(3)
    pb = LQProblem(A, np.ones((4, 1)), np.eye(4), np.eye(1), C=C, V=V, W=W, horizon=8)
    kf = KalmanFilter(pb)
    rng = np.random.default_rng(0)
    episodes = 4000
    x = rng.multivariate_normal(pb.x0_mean, pb.x0_cov, size=episodes)
    x_prior = kf.initial_estimate(episodes)
    sq = np.zeros((pb.horizon, episodes))
    for k in range(pb.horizon):
        y = x @ C.T + rng.multivariate_normal(np.zeros(2), V, size=episodes)
        x_post = kf.measurement_update(x_prior, y, np.full(episodes, k))
        sq[k] = np.sum((x - x_post) ** 2, axis=1)
        u = rng.normal(size=(episodes, 1))  # any input: it cancels in the error
        x = x @ A.T + u @ pb.B.T + rng.multivariate_normal(np.zeros(4), W, size=episodes)
        x_prior = kf.time_update(x_post, u)
    total = sq.sum(axis=0)  # one statistic, one 99% t-interval
    half = 2.576 * total.std(ddof=1) / np.sqrt(episodes)
    expected = np.trace(kf.Sigma_post, axis1=1, axis2=2).sum()
    assert abs(total.mean() - expected) <= half, (total.mean(), expected, half)


def test_fully_observed_problem_needs_no_filter(di):
    kf = KalmanFilter(di)
    assert kf.exact_state
    np.testing.assert_array_equal(kf.L[0], np.eye(2))
    assert not np.any(kf.Sigma_post)
    y = np.array([[0.3, -1.0]])
    np.testing.assert_array_equal(kf.measurement_update(np.zeros((1, 2)), y, np.zeros(1, int)), y)


# -- bad input -------------------------------------------------------------------------------


def test_singular_sensor_noise_is_named():
    pb = LQProblem(np.eye(2), np.eye(2), np.eye(2), np.eye(2), C=[[1.0, 0.0]], V=[[0.0]])
    with pytest.raises(
        MatrixError, match=r"V of LQProblem must be positive definite; found smallest eigenvalue 0"
    ):
        KalmanFilter(pb)
    with pytest.raises(MatrixError, match=r"V must be positive definite; found smallest eig"):
        kalman_gain(np.eye(2), [[1.0, 0.0], [0.0, 1.0]], np.eye(2), np.diag([1.0, 0.0]))


def test_undetectable_pair_is_named():
    A = np.diag([1.2, 0.5])
    C = np.array([[0.0, 1.0]])
    with pytest.raises(MatrixError, match=r"\(A, C\) must be detectable.*1\.2"):
        kalman_gain(A, C, np.eye(2), np.eye(1))
    pb = LQProblem(A, np.eye(2), np.eye(2), np.eye(2), C=C, V=np.eye(1), name="Hidden")
    with pytest.raises(MatrixError, match=r"\(A, C\) of Hidden must be detectable"):
        KalmanFilter(pb)
    # a finite-horizon task has an exact optimum all the same (time-varying filter)
    finite = KalmanFilter(pb.replace(Qf=np.eye(2), horizon=5))
    assert finite.Sigma_post[-1, 0, 0] > finite.Sigma_post[0, 0, 0]
    with pytest.raises(MatrixError, match=r"\(A, C\) of Hidden must be detectable"):
        KalmanFilter(pb.replace(Qf=np.eye(2)), steady_state=True)


def test_wrong_shapes_are_named():
    with pytest.raises(MatrixError, match=r"C must have shape \(any, 3\); found shape \(1, 2\)"):
        kalman_gain(np.eye(3), [[1.0, 0.0]], np.eye(3), np.eye(1))
    with pytest.raises(MatrixError, match=r"V must have shape \(2, 2\); found shape \(1, 1\)"):
        kalman_recursion(np.eye(3), np.ones((2, 3)), np.eye(3), np.eye(1), np.eye(3), 4)
    with pytest.raises(MatrixError, match=r"C of Bad must have shape \(any, 2\)"):
        LQProblem(np.eye(2), np.eye(2), np.eye(2), np.eye(2), C=np.ones((1, 3)), name="Bad")
    with pytest.raises(TypeError, match=r"problem must be an LQProblem; found dict"):
        KalmanFilter({})


def test_no_stationary_filter_without_process_noise_on_the_unit_circle():
    with pytest.raises(RiccatiError, match=r"dual DARE \(A', C', W, V\) has no stabilising"):
        kalman_gain(1.0, 1.0, 0.0, 1.0)


def test_filter_gain_needs_invertible_a():
    with pytest.raises(MatrixError, match=r"A must be invertible.*smallest singular value 0"):
        filter_gain(np.diag([1.0, 0.0]), np.ones((2, 1)))
