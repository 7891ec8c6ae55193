"""Riccati solvers and LQR design: ``solve_dare``, ``solve_care``, ``dlqr``, ``lqr`` and the
finite-horizon recursion.

Every solution is verified before it is returned (symmetry, relative residual, closed-loop
stability); a failure raises ``RiccatiError`` saying why.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from lqbench.envs.linalg import (
    RESIDUAL_RTOL,
    STABILITY_MARGIN,
    RiccatiError,
    dare_gain,
    stabilising_dare,
    uncontrollable_unstable_modes,
)
from lqbench.envs.validation import as_matrix, check_psd, check_symmetric

DARE_METHODS = ("auto", "schur")
CARE_METHODS = ("auto", "schur")


def _lq_matrices(
    A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, N: ArrayLike | None
) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
    A = as_matrix("A", A)
    n = A.shape[0]
    A = as_matrix("A", A, (n, n))
    B = as_matrix("B", B, (n, None))
    m = B.shape[1]
    Q = check_symmetric("Q", as_matrix("Q", Q, (n, n)))
    R = check_psd("R", as_matrix("R", R, (m, m)), strict=True)
    N = np.zeros((n, m)) if N is None else as_matrix("N", N, (n, m))
    return A, B, Q, R, N


def _check_method(method: str, valid: tuple[str, ...]) -> None:
    if method not in valid:
        raise ValueError(f"method must be one of {list(valid)}; found {method!r}")


def solve_dare(
    A: ArrayLike,
    B: ArrayLike,
    Q: ArrayLike,
    R: ArrayLike,
    N: ArrayLike | None = None,
    *,
    method: str = "auto",
) -> NDArray[np.float64]:
    """Stabilising solution of the discrete algebraic Riccati equation

    ``P = A'PA - (A'PB + N)(R + B'PB)^{-1}(B'PA + N') + Q``.

    Args:
        A: (n, n). B: (n, m). Q: (n, n) symmetric. R: (m, m) positive definite.
        N: (n, m) cross weight (default 0).
        method: ``"schur"`` (SciPy's generalised Schur method) or ``"auto"``.

    Returns:
        P, shape (n, n), verified: symmetric, relative residual <= ``RESIDUAL_RTOL`` and
        ``rho(A - BK) < 1``.

    Raises:
        MatrixError: Malformed matrices (names the matrix).
        RiccatiError: Not stabilisable, no stabilising solution, or verification failed.
    """
    _check_method(method, DARE_METHODS)
    return stabilising_dare(*_lq_matrices(A, B, Q, R, N))


def dlqr(
    A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, N: ArrayLike | None = None
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Infinite-horizon discrete LQR: ``u = -K x`` minimising ``sum x'Qx + u'Ru + 2x'Nu``.

    Returns:
        ``(K, P)`` with K of shape (m, n) and P the stabilising DARE solution.
    """
    A, B, Q, R, N = _lq_matrices(A, B, Q, R, N)
    P = stabilising_dare(A, B, Q, R, N)
    return dare_gain(P, A, B, R, N), P


def care_residual(P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray) -> float:
    """Relative residual of ``A'P + PA - (PB + N) R^{-1} (B'P + N') + Q = 0``."""
    S = P @ B + N
    G = S @ np.linalg.solve(R, S.T)
    AP = A.T @ P
    res = AP + AP.T - G + Q
    scale = sum(np.linalg.norm(M) for M in (Q, AP, AP, G))
    return float(np.linalg.norm(res) / max(scale, np.finfo(float).tiny))


def solve_care(
    A: ArrayLike,
    B: ArrayLike,
    Q: ArrayLike,
    R: ArrayLike,
    N: ArrayLike | None = None,
    *,
    method: str = "auto",
) -> NDArray[np.float64]:
    """Stabilising solution of the continuous algebraic Riccati equation

    ``A'P + PA - (PB + N) R^{-1} (B'P + N') + Q = 0``.

    Args:
        A: (n, n). B: (n, m). Q: (n, n) symmetric. R: (m, m) positive definite.
        N: (n, m) cross weight (default 0).
        method: ``"schur"`` or ``"auto"``.

    Returns:
        P, shape (n, n), verified: symmetric, relative residual <= ``RESIDUAL_RTOL`` and
        every eigenvalue of ``A - BK`` in the open left half-plane.

    Raises:
        RiccatiError: Not stabilisable, no stabilising solution, or verification failed.
    """
    _check_method(method, CARE_METHODS)
    A, B, Q, R, N = _lq_matrices(A, B, Q, R, N)
    bad = uncontrollable_unstable_modes(A, B, discrete=False)
    if bad.size:
        raise RiccatiError(
            f"(A, B) is not stabilisable: uncontrollable modes with Re(lambda) >= 0 at {bad}"
        )
    try:
        P = scipy.linalg.solve_continuous_are(A, B, Q, R, s=N)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise RiccatiError(f"Schur method failed: {exc}") from None
    if not np.all(np.isfinite(P)):
        raise RiccatiError("CARE solution is not finite")
    P = 0.5 * (P + P.T)
    residual = care_residual(P, A, B, Q, R, N)
    if residual > RESIDUAL_RTOL:
        raise RiccatiError(
            f"CARE residual too large: relative residual {residual:.3g} > {RESIDUAL_RTOL:g}"
        )
    K = np.linalg.solve(R, B.T @ P + N.T)
    abscissa = float(np.max(np.linalg.eigvals(A - B @ K).real))
    if abscissa >= -STABILITY_MARGIN:
        raise RiccatiError(
            f"closed-loop spectral abscissa {abscissa:.3g} is not negative: the solution is "
            "not stabilising (closed-loop eigenvalues on or right of the imaginary axis)"
        )
    return P


def lqr(
    A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, N: ArrayLike | None = None
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Infinite-horizon continuous LQR: ``u = -K x`` minimising ``int x'Qx + u'Ru + 2x'Nu``.

    Returns:
        ``(K, P)`` with ``K = R^{-1}(B'P + N')`` of shape (m, n).
    """
    A, B, Q, R, N = _lq_matrices(A, B, Q, R, N)
    P = solve_care(A, B, Q, R, N)
    return np.linalg.solve(R, B.T @ P + N.T), P


def riccati_recursion(
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    Qf: NDArray,
    horizon: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Finite-horizon discrete Riccati recursion (time-varying LQR).

    ``P_T = Qf``, ``K_k = (R + B'P_{k+1}B)^{-1}(B'P_{k+1}A + N')``,
    ``P_k = Q + A'P_{k+1}A - (A'P_{k+1}B + N) K_k``.

    Returns:
        ``(K, P)`` with K of shape (T, m, n) (``u_k = -K[k] x_k``) and P of shape (T+1, n, n).
    """
    n, m = B.shape
    K = np.empty((horizon, m, n))
    P = np.empty((horizon + 1, n, n))
    P[horizon] = Qf
    for k in range(horizon - 1, -1, -1):
        Pn = P[k + 1]
        K[k] = dare_gain(Pn, A, B, R, N)
        Pk = Q + A.T @ Pn @ A - (A.T @ Pn @ B + N) @ K[k]
        P[k] = 0.5 * (Pk + Pk.T)
    return K, P
