"""The solvers refuse what they cannot answer, and say why: a cost blind to an unstable mode
(as LQProblem does), and an indefinite state weight with no stabilising solution; they solve
an indefinite weight where a stabilising solution exists."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from lqbench.controllers import RiccatiError, dlqr, kalman_gain, lqr, solve_care, solve_dare
from lqbench.envs import LQProblem, ProblemError
from lqbench.lq.equations import care_residual, dare_residual, undetected_modes
from lqbench.lq.riccati import _detectable_by_eigenvectors

EYE2 = np.eye(2)


@pytest.mark.parametrize(
    ("solver", "A"),
    [
        (solve_dare, np.diag([2.0, 0.5])),
        (dlqr, np.diag([2.0, 0.5])),
        (solve_care, np.diag([1.0, -1.0])),
        (lqr, np.diag([1.0, -1.0])),
    ],
)
def test_a_cost_blind_to_an_unstable_mode_is_refused_like_lqproblem_does(solver, A):
    """Mode 1 (2 in discrete time, +1 in continuous time) is unstable and Q does not weigh it:
    the stabilising solution exists (SciPy returns it), but it is not the optimal cost, which
    leaves that mode alone."""
    Q = np.diag([0.0, 1.0])
    with pytest.raises(
        RiccatiError, match=r"not detectable: unstable modes .* at \[[12]\.\+0\.j\]"
    ):
        solver(A, EYE2, Q, EYE2)
    if solver in (solve_dare, dlqr):
        with pytest.raises(ProblemError, match="must be detectable"):
            LQProblem(A, EYE2, Q, EYE2)


def test_a_jordan_block_is_decided_by_the_rank_test():
    """A repeated unstable eigenvalue: eigenvectors do not settle detectability, the rank test
    does. Weighing the first state sees the chain's eigenvector (1, 0); weighing only the
    second does not."""
    A = np.array([[1.1, 1.0], [0.0, 1.1]])
    B = np.array([[0.0], [1.0]])
    solve_dare(A, B, np.diag([1.0, 0.0]), np.eye(1))
    with pytest.raises(RiccatiError, match="not detectable"):
        solve_dare(A, B, np.diag([0.0, 1.0]), np.eye(1))


def test_the_eigenvector_shortcut_never_contradicts_the_rank_test():
    rng = np.random.default_rng(0)
    shortcuts = 0
    for _ in range(300):
        n = int(rng.integers(2, 6))
        A = rng.standard_normal((n, n)) * rng.uniform(0.5, 1.5)
        F = rng.standard_normal((int(rng.integers(1, n + 1)), n))
        F[:, rng.random(n) < 0.3] = 0.0  # blind to some states
        Q = F.T @ F
        if _detectable_by_eigenvectors(A, Q, discrete=True):
            shortcuts += 1
            assert (
                undetected_modes(
                    A, np.zeros((n, 1)), Q, np.eye(1), np.zeros((n, 1)), discrete=True
                ).size
                == 0
            )
    assert shortcuts > 100


def test_the_filter_dare_needs_no_cost_detectability():
    """An unstable mode the process noise does not excite is still estimated: the steady-state
    Kalman filter exists and is SciPy's stabilising dual-DARE solution."""
    A = np.diag([1.2, 0.5])
    C = np.array([[1.0, 1.0]])
    W = np.diag([0.0, 1.0])  # no noise on the unstable state
    V = np.eye(1)
    filt = kalman_gain(A, C, W, V)
    np.testing.assert_allclose(
        filt.Sigma_prior, scipy.linalg.solve_discrete_are(A.T, C.T, W, V), rtol=1e-10, atol=1e-12
    )


@pytest.mark.parametrize(
    ("Q", "a"),
    [(np.array([[-0.1]]), 0.5), (np.diag([1.0, -0.05]), None)],
)
def test_an_indefinite_weight_with_a_stabilising_solution_is_solved_and_verified(Q, a):
    n = Q.shape[0]
    A = np.array([[a]]) if a is not None else np.array([[0.9, 0.2], [0.0, 0.7]])
    B = np.eye(n)
    R = np.eye(n)
    N = np.zeros((n, n))
    P = solve_dare(A, B, Q, R)
    np.testing.assert_allclose(P, scipy.linalg.solve_discrete_are(A, B, Q, R), rtol=1e-10)
    assert dare_residual(P, A, B, Q, R, N) < 1e-14
    Ac = -np.eye(n) if a is not None else np.array([[-1.0, 0.3], [0.0, -0.5]])
    Pc = solve_care(Ac, B, Q, R)
    np.testing.assert_allclose(Pc, scipy.linalg.solve_continuous_are(Ac, B, Q, R), rtol=1e-10)
    assert care_residual(Pc, Ac, B, Q, R, N) < 1e-14


def test_an_indefinite_weight_without_a_stabilising_solution_is_refused_naming_Q():
    """q = -0.5 on x+ = 0.5 x + u: the symplectic pencil has eigenvalues on the unit circle, so
    no stabilising solution exists. SciPy returns a matrix that does not solve the equation."""
    A, B, Q, R = np.array([[0.5]]), np.eye(1), np.array([[-0.5]]), np.eye(1)
    with pytest.raises(
        RiccatiError, match=r"Q is not positive semidefinite: smallest eigenvalue -0\.5"
    ):
        solve_dare(A, B, Q, R)
    garbage = scipy.linalg.solve_discrete_are(A, B, Q, R)
    assert dare_residual(garbage, A, B, Q, R, np.zeros((1, 1))) > 1e-2
    with pytest.raises(
        RiccatiError, match=r"Q is not positive semidefinite: smallest eigenvalue -2"
    ):
        solve_care(np.array([[-1.0]]), B, np.array([[-2.0]]), R)
