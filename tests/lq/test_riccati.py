"""Riccati solvers against theory and an independent reference (python-control)."""

from __future__ import annotations

import control
import numpy as np
import pytest

from lqbench.controllers import RiccatiError, dlqr, lqr, solve_care, solve_dare
from lqbench.lq.equations import dare_residual
from tests.problems import random_problem


def test_graph_laplacian_average_cost_matches_its_closed_form():
    """The unstable graph-Laplacian system (spectral radius 1.024) of Dean, Mania, Matni,
    Recht and Tu, "On the Sample Complexity of the Linear Quadratic Regulator" (Found. Comput.
    Math. 20, 2020): A = 1.01 I + 0.01 (adjacency of the path on 3 nodes), B = R = W = I,
    Q = 1e-3 I. A is symmetric and every other matrix a multiple of I, so the DARE decouples
    along A's eigenvectors: A = U diag(a) U', P = U diag(p) U', p_k the positive root of the
    scalar DARE (b = r = 1) p^2 + (1 - a^2 - q) p - q = 0, and a_k = 1.01 + 0.02 cos(k pi / 4),
    k = 1, 2, 3 (tridiagonal Toeplitz). The average optimal cost tr(P W) = sum_k p_k; the
    figure 0.13729 is that closed form rounded to five digits."""
    A = np.array([[1.01, 0.01, 0.0], [0.01, 1.01, 0.01], [0.0, 0.01, 1.01]])
    q = 1e-3
    a = 1.01 + 0.02 * np.cos(np.arange(1, 4) * np.pi / 4)
    np.testing.assert_allclose(np.linalg.eigvalsh(A), np.sort(a), rtol=1e-15)
    c = 1.0 - a**2 - q
    p = (-c + np.sqrt(c**2 + 4.0 * q)) / 2.0
    assert np.sum(p) == pytest.approx(0.13729, abs=5e-6)  # half a unit in the last digit
    P = solve_dare(A, np.eye(3), q * np.eye(3), np.eye(3))
    # each p_k is a simple root of a well-separated quadratic (discriminant >= 4q): the answer
    # is accurate to a few rounding errors, far inside 1e-12
    assert np.trace(P) == pytest.approx(np.sum(p), rel=1e-12)
    _, U = np.linalg.eigh(A)
    np.testing.assert_allclose(U.T @ P @ U, np.diag(np.sort(p)), atol=1e-12 * p.max())


@pytest.mark.parametrize("seed", range(5))
def test_dlqr_agrees_with_python_control(seed):
    pb = random_problem(seed)
    K, P = dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)
    K_ref, P_ref, _ = control.dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)
    np.testing.assert_allclose(K, K_ref, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(P, P_ref, rtol=1e-8, atol=1e-10)
    assert dare_residual(P, pb.A, pb.B, pb.Q, pb.R, pb.N) < 1e-12
    assert np.max(np.abs(np.linalg.eigvals(pb.A - pb.B @ K))) < 1


@pytest.mark.parametrize("seed", range(3))
def test_lqr_agrees_with_python_control(seed):
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=(4, 4)), rng.normal(size=(4, 2))
    Q, R = np.eye(4), np.diag([1.0, 2.0])
    K, P = lqr(A, B, Q, R)
    K_ref, P_ref, _ = control.lqr(A, B, Q, R)
    np.testing.assert_allclose(K, K_ref, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(P, P_ref, rtol=1e-8, atol=1e-10)
    assert np.max(np.linalg.eigvals(A - B @ K).real) < 0
    np.testing.assert_allclose(solve_care(A, B, Q, R), P, rtol=1e-12)


def test_scalar_dare_closed_form():
    """a=2, b=1, q=1, r=1: p = 2 + sqrt(5) solves p = a^2 p - a^2 p^2/(r + p) + q."""
    assert solve_dare(2.0, 1.0, 1.0, 1.0)[0, 0] == pytest.approx(2 + np.sqrt(5), rel=1e-13)


def test_unstabilisable_pair_raises_riccati_error():
    with pytest.raises(RiccatiError, match="not stabilisable"):
        solve_dare(np.diag([1.5, 0.5]), np.array([[0.0], [1.0]]), np.eye(2), np.eye(1))
    with pytest.raises(RiccatiError, match="not stabilisable"):
        solve_care(np.diag([1.0, -1.0]), np.array([[0.0], [1.0]]), np.eye(2), np.eye(1))


@pytest.mark.parametrize("solver", [solve_dare, solve_care])
def test_a_diverging_solve_fails_with_its_reason_and_no_floating_point_warnings(solver):
    """No B at all: every iteration diverges; the user gets the reason, not overflow noise."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(RiccatiError, match="not stabilisable"):
            solver(2.0 * np.eye(2), np.zeros((2, 1)), np.eye(2), np.eye(1))


def test_malformed_inputs_name_the_matrix():
    with pytest.raises(ValueError, match=r"R must be positive semidefinite; found smallest eig"):
        solve_dare(np.eye(2), np.eye(2), np.eye(2), -np.eye(2))
    with pytest.raises(ValueError, match=r"R must be positive definite; found smallest eig"):
        solve_care(np.eye(2), np.eye(2), np.eye(2), np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"Q must be symmetric"):
        dlqr(np.eye(2), np.eye(2), np.array([[1.0, 1.0], [0.0, 1.0]]), np.eye(2))
    with pytest.raises(ValueError, match=r"method must be one of"):
        solve_dare(np.eye(2), np.eye(2), np.eye(2), np.eye(2), method="magic")
