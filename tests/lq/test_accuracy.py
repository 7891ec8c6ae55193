"""Riccati solutions where the plain iterations fall short: a singular input weight (DARE) and
ill-conditioned CAREs, both held to the level of a backward-stable solver (SciPy's Schur)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from lqbench.controllers import RiccatiError, dlqr, solve_care, solve_dare
from lqbench.lq.doubling import care_doubling
from lqbench.lq.equations import care_residual, dare_residual, verify_solution

#: Relative residual of a backward-stable solve of a 2-state equation is a few times n * eps;
#: SciPy's Schur solver reaches 1e-16..1e-14 on the family below.
BACKWARD_STABLE = 1e-14


def _double_integrator() -> tuple[np.ndarray, ...]:
    A = np.array([[1.0, 1.0], [0.0, 1.0]])
    B = np.array([[0.0], [1.0]])
    return A, B, np.eye(2), np.zeros((1, 1)), np.zeros((2, 1))


def test_dare_with_singular_R_is_solved_like_scipy():
    """R = 0 is well posed when R + B'PB > 0: the free-input (minimum-variance) regulator.

    For the unit double integrator with Q = I the solution is P = [[phi + 1, phi],
    [phi, phi + 1]] with phi the golden ratio: with R = 0 the gain term is
    A'PB (B'PB)^-1 B'PA, and substituting P gives a residual proportional to
    phi^2 - phi - 1 = 0.
    """
    A, B, Q, R, N = _double_integrator()
    golden = (1 + np.sqrt(5)) / 2
    expected = np.array([[golden + 1, golden], [golden, golden + 1]])
    for method in ("auto", "schur", "newton"):
        P = solve_dare(A, B, Q, R, method=method)
        np.testing.assert_allclose(P, expected, rtol=1e-12)
        assert dare_residual(P, A, B, Q, R, N) < BACKWARD_STABLE
    np.testing.assert_allclose(P, scipy.linalg.solve_discrete_are(A, B, Q, R), rtol=1e-12)
    K, _ = dlqr(A, B, Q, R)
    assert np.max(np.abs(np.linalg.eigvals(A - B @ K))) < 1.0
    # doubling needs R^-1 and says so; auto does not try it
    with pytest.raises(RiccatiError, match="doubling method failed: singular matrix"):
        solve_dare(A, B, Q, R, method="doubling")


def test_a_singular_R_plus_BPB_is_refused_by_name():
    """An input that neither costs (R_22 = 0) nor acts (B's second column is zero): the
    optimal input is not unique, and no solution may be accepted."""
    A, _, Q, _, _ = _double_integrator()
    B = np.array([[0.0, 0.0], [1.0, 0.0]])
    R = np.diag([1.0, 0.0])
    P = solve_dare(A, B[:, :1], Q, R[:1, :1])  # the same plant without the idle input
    with pytest.raises(RiccatiError, match=r"R \+ B'PB must be positive definite"):
        verify_solution(P, A, B, Q, R, np.zeros((2, 2)), discrete=True)
    with pytest.raises(RiccatiError):
        solve_dare(A, B, Q, R)


def _ill_conditioned_cares(count: int, seed: int = 0):
    """2-state CAREs with weights and time scales spread over eight decades."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        s = 10.0 ** rng.uniform(-4, 4, size=4)
        A = rng.standard_normal((2, 2)) * s[0]
        B = rng.standard_normal((2, 1))
        yield A, B, np.diag(s[1:3]), np.array([[s[3]]]), np.zeros((2, 1))


def test_an_ill_conditioned_care_reaches_the_schur_residual():
    """A case where doubling alone stops at 6e-10 (accurate to the problem's conditioning,
    cond(P) ~ 8e4) and SciPy reaches 1.5e-15."""
    A = np.array(
        [
            [-4.9907803336236654e-03, -2.4208051945356886e-03],
            [-3.5380271722281655e-05, 1.0455981552238331e-03],
        ]
    )
    B = np.array([[-0.00133810157841419], [0.6224309310089527]])
    Q = np.diag([8317.900145237205, 2612.5999022968813])
    R = np.array([[0.01260044537269985]])
    N = np.zeros((2, 1))
    P_doubling, converged = care_doubling(A, B, Q, R, N)
    assert converged and care_residual(P_doubling, A, B, Q, R, N) > 1e-11
    reference = care_residual(scipy.linalg.solve_continuous_are(A, B, Q, R), A, B, Q, R, N)
    P = solve_care(A, B, Q, R)
    assert care_residual(P, A, B, Q, R, N) <= max(10 * reference, BACKWARD_STABLE)


def test_refined_doubling_matches_schur_accuracy_across_conditioning():
    """On 400 random ill-conditioned CAREs, the auto method is never more than 10x above
    SciPy's residual (or above the backward-stable level), while doubling alone is above
    1e-11 on some of them."""
    worst_doubling = 0.0
    solved = 0
    for A, B, Q, R, N in _ill_conditioned_cares(400):
        try:
            P_ref = scipy.linalg.solve_continuous_are(A, B, Q, R)
        except (np.linalg.LinAlgError, ValueError):
            continue
        P_d, converged = care_doubling(A, B, Q, R, N)
        if converged:
            worst_doubling = max(worst_doubling, care_residual(P_d, A, B, Q, R, N))
        P = solve_care(A, B, Q, R)
        solved += 1
        reference = care_residual(P_ref, A, B, Q, R, N)
        assert care_residual(P, A, B, Q, R, N) <= max(10 * reference, BACKWARD_STABLE)
    assert solved >= 380
    assert worst_doubling > 1e-11  # the family does exercise the refinement
