"""The algebraic Riccati equations themselves: residuals, optimal gains, verification of a
candidate solution and the diagnosis of a failure.

Tolerances: a solution is accepted when it is symmetric, its relative residual is at most
``RESIDUAL_RTOL`` and its closed loop is stable (``lqbench.lq.linalg.is_stable``). Structural
reasons (``diagnose``) are computed only after a solver fails, so large problems do not pay
for PBH tests they pass.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from lqbench.lq.linalg import TINY, is_stable, solve
from lqbench.lq.structure import PBH_RTOL, uncontrollable_unstable_modes
from lqbench.lq.validation import all_finite, is_positive_definite, psd_factor

RESIDUAL_RTOL = 1e-8


class RiccatiError(ValueError):
    """The Riccati equation has no (verifiable) stabilising solution; the message says why."""


def dare_residual(P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray) -> float:
    """Relative residual of the DARE
    ``P = A'PA - (A'PB + N)(R + B'PB)^{-1}(B'PA + N') + Q``.

    Returns:
        ``||res||_F / (||Q||_F + ||A'PA||_F + ||P||_F + ||G||_F)`` where ``G`` is the gain term,
        a scale-free measure that is about machine precision for a backward-stable solution.
    """
    return _dare_residual_and_gain(P, A, B, Q, R, N)[0]


def _dare_residual_and_gain(
    P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> tuple[float, NDArray[np.float64]]:
    dot = np.dot  # cheaper to call than @ on small matrices
    PA, PB = dot(P, A), dot(P, B)
    APA = dot(A.T, PA)
    S = dot(A.T, PB) + N
    K = solve(R + dot(B.T, PB), S.T)
    G = dot(S, K)
    res = APA - G + Q - P
    vdot, sqrt = np.vdot, math.sqrt
    scale = sqrt(vdot(Q, Q)) + sqrt(vdot(APA, APA)) + sqrt(vdot(P, P)) + sqrt(vdot(G, G))
    return math.sqrt(np.vdot(res, res)) / max(scale, TINY), K


def care_residual(P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray) -> float:
    """Relative residual of ``A'P + PA - (PB + N) R^{-1} (B'P + N') + Q = 0``:
    ``||res||_F / (||Q||_F + 2 ||A'P||_F + ||G||_F)`` with ``G`` the quadratic term."""
    dot = np.dot  # cheaper to call than @ on small matrices
    S = dot(P, B) + N
    G = dot(S, solve(R, S.T))
    AP = dot(A.T, P)
    res = AP + AP.T - G + Q
    vdot, sqrt = np.vdot, math.sqrt
    scale = sqrt(vdot(Q, Q)) + 2 * sqrt(vdot(AP, AP)) + sqrt(vdot(G, G))
    return math.sqrt(np.vdot(res, res)) / max(scale, TINY)


def dare_gain(P: NDArray, A: NDArray, B: NDArray, R: NDArray, N: NDArray) -> NDArray[np.float64]:
    """The optimal gain ``K = (R + B'PB)^{-1}(B'PA + N')`` for ``u = -K x``."""
    return solve(R + B.T @ P @ B, B.T @ P @ A + N.T)


def care_gain(P: NDArray, B: NDArray, R: NDArray, N: NDArray) -> NDArray[np.float64]:
    """The continuous-time optimal gain ``K = R^{-1}(B'P + N')`` for ``u = -K x``."""
    return solve(R, np.dot(B.T, P) + N.T)


def check_solution(P: NDArray, equation: str) -> NDArray[np.float64]:
    """Finite and symmetric to ``1e-8`` relative; returns the symmetric part.

    Raises:
        RiccatiError: Naming the equation and what is wrong.
    """
    if not all_finite(P):
        raise RiccatiError(f"{equation} solution is not finite (the iteration diverged)")
    if (P == P.T).all():
        return P
    asym = float(abs(P - P.T).max())
    asym /= max(1.0, float(abs(P).max()))
    if asym > 1e-8:
        raise RiccatiError(f"{equation} solution is not symmetric (relative asymmetry {asym:.3g})")
    return 0.5 * (P + P.T)


def verify_solution(
    P: NDArray,
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    *,
    discrete: bool,
    rtol: float = RESIDUAL_RTOL,
) -> NDArray[np.float64]:
    """Check that ``P`` is the stabilising DARE (``discrete``) or CARE solution and return it
    symmetrised.

    The checks: ``P`` finite and symmetric; for the DARE ``R + B'PB`` positive definite (``R``
    may be only semidefinite); relative residual (``dare_residual`` / ``care_residual``) at most
    ``rtol``; the closed loop ``A - BK`` with the optimal gain stable (spectral radius
    below 1, or abscissa below 0).

    Raises:
        RiccatiError: Naming the equation and the check that failed, with its value.
    """
    equation = "DARE" if discrete else "CARE"
    P = check_solution(P, equation)
    if discrete and not is_positive_definite(R + np.dot(B.T, np.dot(P, B))):
        raise RiccatiError(
            "R + B'PB must be positive definite for the optimal input to be unique; found it "
            "singular (an input that neither costs nor acts through the solution)"
        )
    if discrete:
        residual, K = _dare_residual_and_gain(P, A, B, Q, R, N)
    else:
        residual, K = care_residual(P, A, B, Q, R, N), care_gain(P, B, R, N)
    if not residual <= rtol:
        raise RiccatiError(
            f"{equation} residual too large: relative residual {residual:.3g} > {rtol:g}"
        )
    stable, value = is_stable(A - np.dot(B, K), discrete=discrete, P=P)
    if not stable:
        if discrete:
            raise RiccatiError(
                f"closed-loop spectral radius {value:.12g} is not below 1: the solution is not "
                "stabilising (closed-loop eigenvalues on or outside the unit circle)"
            )
        raise RiccatiError(
            f"closed-loop spectral abscissa {value:.3g} is not negative: the solution is "
            "not stabilising (closed-loop eigenvalues on or right of the imaginary axis)"
        )
    return P


def undetected_modes(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray, *, discrete: bool
) -> NDArray[np.complex128]:
    """Unstable modes that the cost does not see: eigenvalues of ``A - B R^-1 N'`` with
    ``|lambda| >= 1`` (``Re lambda >= 0``) that ``(Q - N R^-1 N')^1/2`` does not observe (PBH).

    Empty when the cost weight ``Q - N R^-1 N'`` is not positive semidefinite (an indefinite
    weight, as in a game Riccati equation, has no detectability to speak of) or when ``R`` is
    singular with a cross term (no reduction exists).
    """
    regular = is_positive_definite(R)
    if not regular and N.any():
        return np.zeros(0, dtype=np.complex128)
    Nt = np.linalg.solve(R, N.T) if regular else np.zeros(N.T.shape)
    Q_tilde = Q - N @ Nt
    Q_tilde = 0.5 * (Q_tilde + Q_tilde.T)
    if np.linalg.eigvalsh(Q_tilde)[0] < -1e-10 * max(1.0, float(np.abs(Q_tilde).max())):
        return np.zeros(0, dtype=np.complex128)
    return uncontrollable_unstable_modes((A - B @ Nt).T, psd_factor(Q_tilde), discrete=discrete)


def diagnose(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray, *, discrete: bool
) -> str | None:
    """Why a Riccati equation has no stabilising solution, when a test can tell.

    Checks, in order: stabilisability of ``(A, B)``; detectability, on the stability boundary,
    of ``(A - B R^-1 N', (Q - N R^-1 N')^1/2)`` (PBH); eigenvalues of the symplectic pencil
    (or Hamiltonian) on the boundary; the last two only when ``R`` is positive definite. When
    the cost weight ``Q - N R^-1 N'`` is not positive semidefinite the reason says so: with an
    indefinite (or negative) state weight a stabilising solution may or may not exist.
    Returns None when none explains the failure.
    """
    bad = uncontrollable_unstable_modes(A, B, discrete=discrete)
    region = "|lambda| >= 1" if discrete else "Re(lambda) >= 0"
    if bad.size:
        return f"(A, B) is not stabilisable: uncontrollable modes with {region} at {bad}"
    if not is_positive_definite(R):
        return None  # a singular input weight: the tests below need R^-1
    Nt = np.linalg.solve(R, N.T)
    Q_tilde = Q - N @ Nt
    Q_tilde = 0.5 * (Q_tilde + Q_tilde.T)
    smallest = float(np.linalg.eigvalsh(Q_tilde)[0])
    indefinite = smallest < -1e-10 * max(1.0, float(np.abs(Q_tilde).max()))
    if indefinite:
        hidden = np.zeros(0, dtype=np.complex128)  # indefinite cost: detectability is moot
    else:
        hidden = undetected_modes(A, B, Q, R, N, discrete=discrete)
        boundary = np.abs(np.abs(hidden) - 1.0) if discrete else np.abs(hidden.real)
        hidden = hidden[boundary <= PBH_RTOL**0.5]
    where = "on the unit circle" if discrete else "on the imaginary axis"
    if hidden.size:
        return (
            f"(A - B R^-1 N', (Q - N R^-1 N')^1/2) is not detectable: modes {where} at "
            f"{hidden} are invisible to the cost"
        )
    reason = _boundary_eigenvalues(A - B @ Nt, B @ np.linalg.solve(R, B.T), Q_tilde, discrete)
    if reason and indefinite:
        weight = "Q - N R^-1 N'" if N.any() else "Q"
        reason += (
            f" ({weight} is not positive semidefinite: smallest eigenvalue {smallest:.3g}; with "
            "an indefinite state weight a stabilising solution may not exist, and here none does)"
        )
    return reason


def _boundary_eigenvalues(A: NDArray, G: NDArray, H: NDArray, discrete: bool) -> str | None:
    """Eigenvalues of the symplectic pencil (discrete) or Hamiltonian (continuous) on the
    stability boundary: then no stabilising solution exists."""
    n = A.shape[0]
    eye, zero = np.eye(n), np.zeros((n, n))
    if discrete:
        lam = scipy.linalg.eigvals(
            np.block([[A, zero], [-H, eye]]), np.block([[eye, G], [zero, A.T]])
        )
        lam = lam[np.isfinite(lam)]
        on = lam[np.abs(np.abs(lam) - 1.0) <= 1e-6]
        where = "on the unit circle"
    else:
        lam = np.linalg.eigvals(np.block([[A, -G], [-H, -A.T]]))
        on = lam[np.abs(lam.real) <= 1e-6 * max(1.0, float(np.abs(lam).max()))]
        where = "on the imaginary axis"
    if on.size:
        return (
            f"no stabilising solution: the {'symplectic pencil' if discrete else 'Hamiltonian'} "
            f"has eigenvalues {where} at {np.round(on, 8)}, so any solution leaves closed-loop "
            f"eigenvalues {where}"
        )
    return None


def failure(exc: Exception | None, A, B, Q, R, N, *, discrete: bool) -> RiccatiError:
    """The ``RiccatiError`` to raise: the structural reason when one applies, else ``exc``
    (also when the data overflow the structure tests themselves, e.g. entries near 1e300)."""
    try:
        with np.errstate(all="ignore"):
            reason = diagnose(A, B, Q, R, N, discrete=discrete)
    except (np.linalg.LinAlgError, ValueError):
        reason = None
    return RiccatiError(reason or str(exc))
