"""LQProblem: validation and exact zero-order-hold sampling."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.envs import LQProblem, MatrixError, ProblemError, double_integrator


def _di_matrices():
    A = np.array([[1.0, 0.1], [0.0, 1.0]])
    B = np.array([[0.005], [0.1]])
    return A, B, np.eye(2), np.eye(1)


@pytest.mark.parametrize(
    ("Q", "match"),
    [
        (np.array([[1.0, 0.5], [0.0, 1.0]]), r"Q .*must be symmetric"),
        (np.eye(3), r"Q .*must have shape \(2, 2\); found shape \(3, 3\)"),
        (np.diag([1.0, -1.0]), r"Q .*must be positive semidefinite; found smallest eigenvalue -1"),
        (np.array([[1.0, np.nan], [np.nan, 1.0]]), r"Q .*must be finite"),
    ],
)
def test_bad_Q_is_rejected_with_its_name(Q, match):
    A, B, _, R = _di_matrices()
    with pytest.raises(ValueError, match=match):
        LQProblem(A, B, Q, R)


def test_bad_Q_raises_matrix_error_subclass():
    A, B, _, R = _di_matrices()
    with pytest.raises(MatrixError):
        LQProblem(A, B, np.ones((2, 3)), R)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"R": np.zeros((1, 1))}, r"R .*must be positive definite"),
        ({"B": np.ones((3, 1))}, r"B .*must have shape \(2, any\)"),
        ({"W": -np.eye(2)}, r"W .*positive semidefinite"),
        ({"x0_cov": np.array([[1.0, 2.0], [0.0, 1.0]])}, r"x0_cov .*symmetric"),
        ({"horizon": 0}, r"horizon .*integer >= 1; found 0"),
        ({"dt": -0.1}, r"dt .*> 0; found -0.1"),
        ({"u_scale": [1.0, 2.0]}, r"u_scale .*length m=1"),
        ({"Qf": "forever"}, r"Qf .*'infinite' or an \(n, n\) PSD matrix"),
        ({"N": np.array([[2.0], [0.0]])}, r"Q - N R\^-1 N' .*positive semidefinite"),
    ],
)
def test_bad_arguments_are_named(kwargs, match):
    A, B, Q, R = _di_matrices()
    args = {"A": A, "B": B, "Q": Q, "R": R} | kwargs
    with pytest.raises(ValueError, match=match):
        LQProblem(args.pop("A"), args.pop("B"), args.pop("Q"), args.pop("R"), **args)


def test_unstabilisable_pair_is_rejected():
    A = np.diag([1.2, 0.5])
    B = np.array([[0.0], [1.0]])
    with pytest.raises(ProblemError, match=r"\(A, B\) .*stabilisable.*1\.2"):
        LQProblem(A, B, np.eye(2), np.eye(1))


def test_undetectable_cost_is_rejected():
    A = np.diag([1.2, 0.5])
    with pytest.raises(ProblemError, match="detectable"):
        LQProblem(A, np.eye(2), np.diag([0.0, 1.0]), np.eye(2))


def test_stable_uncontrollable_mode_is_allowed():
    pb = LQProblem(np.diag([0.9, 1.1]), np.array([[0.0], [1.0]]), np.eye(2), np.eye(1))
    assert pb.infinite_horizon and np.all(np.linalg.eigvalsh(pb.terminal_weight) > 0)


def test_problem_is_immutable(di):
    with pytest.raises(ValueError, match="read-only"):
        di.A[0, 0] = 2.0
    with pytest.raises(AttributeError):
        di.horizon = 3


def test_zoh_of_double_integrator_matches_closed_form():
    """Exact sampling of p'' = u with cost rate p^2 + v^2 + r u^2 and force noise sigma^2."""
    h, r, s2 = 0.1, 0.7, 0.3
    pb = double_integrator(dt=h, force_weight=r, force_noise=s2)
    np.testing.assert_allclose(pb.A, [[1, h], [0, 1]], rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(pb.B, [[h**2 / 2], [h]], rtol=1e-13)
    # int_0^h Phi(t)' Qc Phi(t) dt with Phi(t) = [[1, t, t^2/2], [0, 1, t], [0, 0, 1]] on (p, v, u)
    Q = [[h, h**2 / 2], [h**2 / 2, h**3 / 3 + h]]
    N = [[h**3 / 6], [h**4 / 8 + h**2 / 2]]
    R = r * h + h**5 / 20 + h**3 / 3
    np.testing.assert_allclose(pb.Q, Q, rtol=1e-12)
    np.testing.assert_allclose(pb.N, N, rtol=1e-12)
    np.testing.assert_allclose(pb.R, [[R]], rtol=1e-12)
    np.testing.assert_allclose(
        pb.W, s2 * np.array([[h**3 / 3, h**2 / 2], [h**2 / 2, h]]), rtol=1e-12
    )
