"""Finite-horizon Riccati equations against closed forms and their infinite-horizon limits."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.controllers import care_finite_horizon, riccati_recursion, solve_care, solve_dare
from tests.problems import random_problem


def test_discrete_recursion_converges_to_the_dare():
    pb = random_problem(4)
    _, P = riccati_recursion(pb.A, pb.B, pb.Q, pb.R, pb.N, np.zeros((4, 4)), 400)
    np.testing.assert_allclose(P[0], solve_dare(pb.A, pb.B, pb.Q, pb.R, pb.N), rtol=1e-10)


def test_discrete_recursion_scalar_closed_form_step():
    """One step back from p_T: p = q + a^2 p_T - (a b p_T)^2 / (r + b^2 p_T)."""
    a, b, q, r, qf = 1.3, 0.7, 0.4, 2.0, 5.0
    K, P = riccati_recursion(*(np.array([[v]]) for v in (a, b, q, r, 0.0, qf)), 1)
    assert P[0, 0, 0] == pytest.approx(
        q + a**2 * qf - (a * b * qf) ** 2 / (r + b**2 * qf), rel=1e-14
    )
    assert K[0, 0, 0] == pytest.approx(a * b * qf / (r + b**2 * qf), rel=1e-14)


def _scalar_rde(a, b, q, r, qf, s):
    """Closed form of -dp/dt = 2ap - (b^2/r) p^2 + q at time-to-go s."""
    beta = b**2 / r
    root = np.sqrt(a**2 + beta * q)
    p_plus, p_minus = (a + root) / beta, (a - root) / beta
    rho = (qf - p_plus) / (qf - p_minus)
    decay = rho * np.exp(-2 * root * s)
    return (p_plus - p_minus * decay) / (1 - decay)


@pytest.mark.parametrize(("a", "qf"), [(0.8, 0.0), (-0.5, 10.0), (2.0, 1.0)])
def test_continuous_rde_matches_scalar_closed_form(a, qf):
    b, q, r, T = 1.5, 2.0, 0.5, 3.0
    times = np.linspace(0.0, T, 31)
    K, P = care_finite_horizon(*(np.array([[v]]) for v in (a, b, q, r, 0.0, qf)), T, times)
    exact = _scalar_rde(a, b, q, r, qf, T - times)
    np.testing.assert_allclose(P[:, 0, 0], exact, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(K[:, 0, 0], b * exact / r, rtol=1e-9, atol=1e-12)


def test_continuous_rde_converges_to_the_care():
    rng = np.random.default_rng(1)
    A, B = rng.normal(size=(3, 3)), rng.normal(size=(3, 1))
    _, P = care_finite_horizon(
        A, B, np.eye(3), np.eye(1), np.zeros((3, 1)), np.zeros((3, 3)), 30.0, [0.0]
    )
    np.testing.assert_allclose(P[0], solve_care(A, B, np.eye(3), np.eye(1)), rtol=1e-8)


def test_continuous_rde_rejects_bad_times():
    args = [np.eye(1)] * 4 + [np.zeros((1, 1)), np.eye(1)]
    with pytest.raises(ValueError, match=r"times must be non-decreasing values in \[0, T=1"):
        care_finite_horizon(*args, 1.0, [0.0, 2.0])
    with pytest.raises(ValueError, match="T must be a finite number > 0"):
        care_finite_horizon(*args, -1.0, [0.0])
