"""Structure-preserving doubling (SDA) for the DARE, and for the CARE through a Cayley
transform; every routine works on one problem or on stacks ``(..., n, n)``.

References:
    E. K.-W. Chu, H.-Y. Fan, W.-W. Lin, "A structure-preserving doubling algorithm for
    periodic discrete-time algebraic Riccati equations", LAA 396 (2005).
    E. K.-W. Chu, H.-Y. Fan, W.-W. Lin, C.-S. Wang, "A structure-preserving doubling algorithm
    for continuous-time algebraic Riccati equations", LAA 396 (2005) 55-80.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from lqbench.lq.linalg import solve
from lqbench.lq.validation import all_finite, identity

#: Stop when the relative step ``||H_{k+1} - H_k||_F / ||H_{k+1}||_F <= SDA_RTOL`` for every
#: problem of the stack. The iteration converges quadratically (step_{k+1} ~ c step_k^2 with c
#: of order 0.1-10 on the benchmark systems), so the error left after a step of 1e-9 is about
#: 1e-18, far below rounding; the residual is then verified anyway.
SDA_RTOL = 1e-9

SDA_MAX_ITER = 60


def mT(M: NDArray) -> NDArray:
    """Transpose of the last two axes."""
    return M.mT


def _fro2(M: NDArray) -> NDArray:
    """Squared Frobenius norm over the last two axes."""
    return np.einsum("...ij,...ij->...", M, M)


def sda(
    A: NDArray, G: NDArray, H: NDArray, *, rtol: float = SDA_RTOL, max_iter: int = SDA_MAX_ITER
) -> tuple[NDArray[np.float64], NDArray[np.bool_], int]:
    """Doubling iteration for ``X = A' X (I + G X)^{-1} A + H``:

    ``W = I + G_k H_k``,
    ``A_{k+1} = A_k W^{-1} A_k``,
    ``G_{k+1} = G_k + A_k W^{-1} G_k A_k'``,
    ``H_{k+1} = H_k + A_k' H_k W^{-1} A_k``.

    ``H_k`` converges quadratically to the stabilising solution when the closed loop has no
    eigenvalue on the unit circle (the error behaves like ``rho(A_cl)^(2^k)``).

    Args:
        A, G, H: Stacks ``(..., n, n)``; G and H symmetric.

    Returns:
        ``(X, converged, iterations)`` with ``converged`` of the batch shape; X symmetrised.
    """
    if A.ndim == 2:
        with np.errstate(all="ignore"):
            return _sda_single(A, G, H, rtol=rtol, max_iter=max_iter)
    n = A.shape[-1]
    eye = np.eye(n)
    rtol2 = rtol * rtol
    converged = np.zeros(A.shape[:-2], dtype=bool)
    with np.errstate(all="ignore"):
        for k in range(1, max_iter + 1):  # noqa: B007  (k is returned)
            # W^{-1} [A, G A'] in one factorisation
            V = np.linalg.solve(eye + G @ H, np.concatenate([A, G @ A.mT], axis=-1))
            WA, WGA = V[..., :n], V[..., n:]
            step = A.mT @ H @ WA
            H = H + step
            G = G + A @ WGA
            A = A @ WA
            change, size = _fro2(step), _fro2(H)
            converged = change <= rtol2 * size
            if np.all(converged | ~np.isfinite(change)):
                break
    H = 0.5 * (H + H.mT)
    return H, converged & np.isfinite(_fro2(H)), k


def _sda_single(
    A: NDArray, G: NDArray, H: NDArray, *, rtol: float, max_iter: int
) -> tuple[NDArray[np.float64], NDArray[np.bool_], int]:
    """``sda`` for one problem with the fewest and cheapest calls (small n is dominated by call
    overhead): one solve gives ``W^{-1} [A, G]``, ``A_k`` and ``G_k`` are updated only when
    ``H_k`` has not converged, and products use ``np.dot`` (a third cheaper to call than ``@``).
    Floating-point warnings of a diverging iteration are left to the caller to silence
    (``sda`` does)."""
    n = A.shape[0]
    eye = identity(n)
    rtol2 = rtol * rtol
    converged = False
    dot = np.dot
    for k in range(1, max_iter + 1):  # noqa: B007  (k is returned)
        V = solve(eye + dot(G, H), np.concatenate((A, G), axis=1))
        WA = V[:, :n]
        step = dot(dot(A.T, H), WA)
        H = H + step
        change = np.vdot(step, step)
        converged = change <= rtol2 * np.vdot(H, H)
        if converged or not math.isfinite(change):
            break
        G = G + dot(dot(A, V[:, n:]), A.T)
        A = dot(A, WA)
    H = 0.5 * (H + H.T)
    return H, np.bool_(converged and all_finite(H)), k


def reduce_cross_term(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> tuple[NDArray, NDArray, NDArray]:
    """``(A - B R^-1 N', B R^-1 B', Q - N R^-1 N')``: the equation without cross term."""
    single = A.ndim == 2  # one problem: LAPACK directly (``linalg.solve``); stacks: np.linalg
    Rinv = None if single else np.linalg.inv(R)
    G = B @ (solve(R, B.T) if single else Rinv @ mT(B))
    G = 0.5 * (G + mT(G))
    if not N.any():
        return A, G, Q
    RiNt = solve(R, N.T) if single else Rinv @ mT(N)
    H = Q - N @ RiNt
    return A - B @ RiNt, G, 0.5 * (H + mT(H))


def dare_doubling(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Unverified DARE solution(s) by SDA with ``A_0 = A - B R^-1 N'``, ``G_0 = B R^-1 B'``,
    ``H_0 = Q - N R^-1 N'``. Arrays may be stacks ``(..., n, n)``.

    Returns:
        ``(P, converged)``.
    """
    A0, G0, H0 = reduce_cross_term(A, B, Q, R, N)
    P, converged, _ = sda(A0, G0, H0)
    return P, converged


def cayley_shift(A: NDArray) -> NDArray[np.float64] | float:
    """The Cayley parameter ``gamma > 0`` of each problem: ``1.1 ||A||_F / sqrt(n)`` (at least
    1e-3), a scale of ``A``'s eigenvalues; the factor keeps ``gamma`` off the eigenvalue of a
    scaled identity. A singular ``A - gamma I`` raises ``LinAlgError``, and callers fall back.
    A float for one problem, an array for a stack."""
    n = A.shape[-1]
    if A.ndim == 2:
        return max(1.1 * math.sqrt(np.vdot(A, A) / n), 1e-3)
    return np.maximum(1.1 * np.linalg.norm(A, axis=(-2, -1)) / np.sqrt(n), 1e-3)


def care_doubling(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Unverified CARE solution(s) ``A'X + XA - X G X + H = 0`` by SDA after a Cayley transform.

    With ``A_g = A - gamma I`` and ``W_g = A_g' + H A_g^{-1} G`` the doubling starts from
    ``A_0 = I + 2 gamma (A_g + G A_g^{-T} H)^{-1} = I + 2 gamma W_g^{-T}``,
    ``G_0 = 2 gamma A_g^{-1} G W_g^{-1}``, ``H_0 = 2 gamma W_g^{-1} H A_g^{-1}``, which maps the
    Hamiltonian's stable half-plane onto the unit disc (three solves in all).

    Floating-point warnings on ill-conditioned shifts are left to the caller to silence
    (``solve_care`` runs it under ``np.errstate(all="ignore")``).

    Returns:
        ``(P, converged)``.
    """
    single = A.ndim == 2  # one problem: LAPACK called directly (``linalg.solve``)
    lin = solve if single else np.linalg.solve
    A1, G, H = reduce_cross_term(A, B, Q, R, N)
    gamma = cayley_shift(A1)
    if not single:
        gamma = gamma[..., None, None]
    eye = identity(A.shape[-1])
    Ag = A1 - gamma * eye
    c = 2 * gamma
    AgiG = lin(Ag, G)
    AgtiH = lin(mT(Ag), H)
    Wg_inv = lin(mT(Ag) + H @ AgiG, eye)
    A0 = eye + c * mT(Wg_inv)
    G0 = c * (AgiG @ Wg_inv)
    H0 = c * (Wg_inv @ mT(AgtiH))
    P, converged, _ = sda(A0, 0.5 * (G0 + mT(G0)), 0.5 * (H0 + mT(H0)))
    return P, converged
