"""Linear-algebra primitives the problem object needs: PBH tests and a verified stabilising
DARE solution.

They live in ``lqbench.envs`` because ``LQProblem`` validates stabilisability and needs the
infinite-horizon terminal value ``P_inf`` (``envs`` never imports ``controllers``);
``lqbench.controllers`` builds its solver family on top of them.

Tolerances:
    * PBH rank tests treat a singular value ``s`` as zero when
      ``s <= PBH_RTOL * max(1, ||[A, B]||_2)``, and examine every eigenvalue with
      ``|lambda| >= 1 - PBH_RTOL`` (discrete) or ``Re(lambda) >= -PBH_RTOL`` (continuous), so
      marginal modes count as unstable.
    * A DARE solution is accepted when it is symmetric, the closed loop has spectral radius
      ``< 1 - STABILITY_MARGIN`` and the relative residual (below) is at most ``RESIDUAL_RTOL``.
      Stability is certified by a Lyapunov inequality checked with Cholesky (``is_stable``)
      and, only when that fails, by the eigenvalues.
    * Structural reasons (``diagnose``) are computed only after a solver fails, so large
      problems do not pay for PBH tests they pass.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import lapack

from lqbench.envs.validation import (
    LAPACK_MAX_N,
    all_finite,
    as_matrix,
    as_square,
    is_positive_definite,
    psd_factor,
)

PBH_RTOL = 1e-8
RESIDUAL_RTOL = 1e-8
STABILITY_MARGIN = 1e-12
CERTIFICATE_MARGIN = 1e-8
#: Up to this size eigenvalues are cheaper than the Lyapunov certificate.
SMALL_N = 8
TINY = np.finfo(float).tiny


class RiccatiError(ValueError):
    """The Riccati equation has no (verifiable) stabilising solution; the message says why."""


# ``solve`` and ``spectrum`` call LAPACK directly for small matrices; see ``LAPACK_MAX_N``.


def solve(A: NDArray[np.float64], B: NDArray[np.float64]) -> NDArray[np.float64]:
    """``A^{-1} B`` for one square float64 ``A`` and a 2-D ``B`` (LAPACK ``gesv`` when small).

    Raises:
        LinAlgError: If ``A`` is exactly singular.
    """
    if A.shape[0] > LAPACK_MAX_N:
        return np.linalg.solve(A, B)
    _, _, X, info = lapack.dgesv(A, B)
    if info != 0:
        raise np.linalg.LinAlgError(f"singular matrix (gesv info {info})")
    return X


def spectrum(M: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Real and imaginary parts of the eigenvalues of one square float64 ``M`` (LAPACK ``geev``
    when small).

    Raises:
        LinAlgError: If ``M`` is not finite or the QR algorithm fails.
    """
    if not all_finite(M):
        raise np.linalg.LinAlgError("eigenvalues of a non-finite matrix")
    if M.shape[0] > LAPACK_MAX_N:
        lam = np.linalg.eigvals(M)
        return lam.real, lam.imag
    wr, wi, _, _, info = lapack.dgeev(M, compute_vl=0, compute_vr=0)
    if info != 0:
        raise np.linalg.LinAlgError(f"eigenvalues did not converge (geev info {info})")
    return wr, wi


def _unstable_eigenvalues(A: NDArray, *, discrete: bool) -> NDArray[np.complex128]:
    lam = np.linalg.eigvals(A)
    if discrete:
        return lam[np.abs(lam) >= 1.0 - PBH_RTOL]
    return lam[lam.real >= -PBH_RTOL]


def uncontrollable_unstable_modes(
    A: NDArray, B: NDArray, *, discrete: bool = True
) -> NDArray[np.complex128]:
    """Eigenvalues of ``A`` outside the stability region that ``B`` cannot reach (PBH test).

    A mode ``lambda`` fails when ``rank [lambda I - A, B] < n``.

    Args:
        A: State matrix, shape (n, n).
        B: Input matrix, shape (n, m).
        discrete: Stability region is the open unit disc (True) or the open left half-plane.

    Returns:
        The failing eigenvalues; empty when ``(A, B)`` is stabilisable.
    """
    n = A.shape[0]

    def deficient(A_: NDArray, B_: NDArray, lam: complex) -> bool:
        scale = max(1.0, float(np.linalg.norm(np.hstack([A_, B_]), 2)))
        M = np.hstack([lam * np.eye(n) - A_, B_])
        return np.linalg.svd(M, compute_uv=False)[-1] <= PBH_RTOL * scale

    # Also test a balanced copy (diagonal similarity, unit-norm input columns): neither changes
    # the rank of [lambda I - A, B], and a mode counts as reachable when either copy shows
    # full rank, so neither a badly scaled model nor an extreme balancing looks deficient.
    with np.errstate(all="ignore"):
        _, (d, _) = scipy.linalg.matrix_balance(A, permute=False, separate=True)
        Ab = A * (1.0 / d)[:, None] * d[None, :]
        Bb = B / d[:, None]
        Bb = Bb / np.maximum(np.linalg.norm(Bb, axis=0), np.finfo(float).tiny)
    balanced_ok = np.isfinite(Ab).all() and np.isfinite(Bb).all()
    bad = [
        lam
        for lam in _unstable_eigenvalues(A, discrete=discrete)
        if deficient(A, B, lam) and (not balanced_ok or deficient(Ab, Bb, lam))
    ]
    return np.asarray(bad, dtype=np.complex128)


def is_stabilisable(A: ArrayLike, B: ArrayLike, *, discrete: bool = True) -> bool:
    """PBH test: every mode with ``|lambda| >= 1`` (or ``Re lambda >= 0``) is controllable.

    Raises:
        MatrixError: If A is not a finite square matrix or B has a different row count.
    """
    A = as_square("A", A)
    B = as_matrix("B", B, (A.shape[0], None))
    return uncontrollable_unstable_modes(A, B, discrete=discrete).size == 0


def is_detectable(A: ArrayLike, C: ArrayLike, *, discrete: bool = True) -> bool:
    """PBH test on the dual pair: ``(A, C)`` detectable iff ``(A', C')`` stabilisable.

    Raises:
        MatrixError: If A is not a finite square matrix or C has a different column count.
    """
    A = as_matrix("A", A)
    C = as_matrix("C", C, (None, A.shape[0]))
    return is_stabilisable(A.T, C.T, discrete=discrete)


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


def dare_gain(P: NDArray, A: NDArray, B: NDArray, R: NDArray, N: NDArray) -> NDArray[np.float64]:
    """The optimal gain ``K = (R + B'PB)^{-1}(B'PA + N')`` for ``u = -K x``."""
    return solve(R + B.T @ P @ B, B.T @ P @ A + N.T)


def care_gain(P: NDArray, B: NDArray, R: NDArray, N: NDArray) -> NDArray[np.float64]:
    """The continuous-time optimal gain ``K = R^{-1}(B'P + N')`` for ``u = -K x``."""
    return solve(R, np.dot(B.T, P) + N.T)


def is_stable(M: NDArray, *, discrete: bool = True, P: NDArray | None = None) -> tuple[bool, float]:
    """Whether ``M`` is Schur (discrete) or Hurwitz (continuous) stable.

    With a candidate Lyapunov matrix ``P`` and ``n > SMALL_N`` a cheap O(n^3) certificate
    (Cholesky, no eigenvalues) is tried first: if
    ``P > 0`` and ``P - M'PM >= CERTIFICATE_MARGIN * P`` (continuous:
    ``-(M'P + PM) >= CERTIFICATE_MARGIN * P``), both checked by Cholesky, every eigenvalue
    satisfies ``|lambda|^2 <= 1 - margin`` (``Re lambda <= -margin / 2``). Otherwise the
    eigenvalues are computed.

    Returns:
        ``(stable, value)`` where value is the spectral radius (abscissa), or NaN when the
        certificate decided without computing eigenvalues.
    """
    if P is not None and M.shape[0] > SMALL_N:
        MP = M.T @ P
        D = P - MP @ M if discrete else -(MP + MP.T)
        if is_positive_definite(P) and is_positive_definite(
            0.5 * (D + D.T) - CERTIFICATE_MARGIN * P
        ):
            return True, float("nan")
    try:
        wr, wi = spectrum(M)
    except np.linalg.LinAlgError:  # a diverged closed loop (non-finite gain): not stable
        return False, float("inf")
    if discrete:
        rho = float(np.hypot(wr, wi).max())
        return rho < 1.0 - STABILITY_MARGIN, rho
    abscissa = float(np.max(wr))
    return abscissa < -STABILITY_MARGIN, abscissa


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


def verify_dare(
    P: NDArray,
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    *,
    rtol: float = RESIDUAL_RTOL,
) -> NDArray[np.float64]:
    """Check that ``P`` is the stabilising DARE solution and return it symmetrised.

    Raises:
        RiccatiError: If ``P`` is not finite or symmetric, the residual exceeds ``rtol``
            (default ``RESIDUAL_RTOL``; the value is given), or the closed loop is not stable.
    """
    P = check_solution(P, "DARE")
    residual, K = _dare_residual_and_gain(P, A, B, Q, R, N)
    if not residual <= rtol:
        raise RiccatiError(f"DARE residual too large: relative residual {residual:.3g} > {rtol:g}")
    stable, rho = is_stable(A - np.dot(B, K), discrete=True, P=P)
    if not stable:
        raise RiccatiError(
            f"closed-loop spectral radius {rho:.12g} is not below 1: the solution is not "
            "stabilising (closed-loop eigenvalues on or outside the unit circle)"
        )
    return P


def diagnose(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray, *, discrete: bool
) -> str | None:
    """Why a Riccati equation has no stabilising solution, when a test can tell.

    Checks, in order: stabilisability of ``(A, B)``; detectability, on the stability boundary,
    of ``(A - B R^-1 N', (Q - N R^-1 N')^1/2)`` (PBH); eigenvalues of the symplectic pencil
    (or Hamiltonian) on the boundary. Returns None when none explains the failure.
    """
    bad = uncontrollable_unstable_modes(A, B, discrete=discrete)
    region = "|lambda| >= 1" if discrete else "Re(lambda) >= 0"
    if bad.size:
        return f"(A, B) is not stabilisable: uncontrollable modes with {region} at {bad}"
    Nt = np.linalg.solve(R, N.T)
    Q_tilde = Q - N @ Nt
    Q_tilde = 0.5 * (Q_tilde + Q_tilde.T)
    if np.linalg.eigvalsh(Q_tilde)[0] < -1e-10 * max(1.0, float(np.abs(Q_tilde).max())):
        hidden = np.zeros(0, dtype=np.complex128)  # indefinite cost: detectability is moot
    else:
        hidden = uncontrollable_unstable_modes(
            (A - B @ Nt).T, psd_factor(Q_tilde), discrete=discrete
        )
        boundary = np.abs(np.abs(hidden) - 1.0) if discrete else np.abs(hidden.real)
        hidden = hidden[boundary <= PBH_RTOL**0.5]
    where = "on the unit circle" if discrete else "on the imaginary axis"
    if hidden.size:
        return (
            f"(A - B R^-1 N', (Q - N R^-1 N')^1/2) is not detectable: modes {where} at "
            f"{hidden} are invisible to the cost"
        )
    return _boundary_eigenvalues(A - B @ Nt, B @ np.linalg.solve(R, B.T), Q_tilde, discrete)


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
