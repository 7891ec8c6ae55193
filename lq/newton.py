"""Newton's method for the algebraic Riccati equations: Hewer's iteration (DARE) and
Newton-Kleinman (CARE) from a stabilising gain, one iteration written once, and the Newton
correction that polishes a doubling answer.

Each step evaluates the current gain exactly (a Stein or Lyapunov equation,
``lqbench.lq.lyapunov.policy_value``) and improves it; from a stabilising gain every iterate
stays stabilising and the value matrices decrease monotonically to the stabilising Riccati
solution, quadratically near it.

References:
    G. Hewer, "An iterative technique for the computation of the steady state gains for the
    discrete optimal regulator", IEEE TAC 16 (1971).
    D. Kleinman, "On an iterative technique for Riccati equation computations", IEEE TAC 13
    (1968).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from lqbench.lq.doubling import SDA_MAX_ITER
from lqbench.lq.equations import RiccatiError, care_gain, dare_gain
from lqbench.lq.lyapunov import policy_value
from lqbench.lq.validation import all_finite

NEWTON_RTOL = 1e-13
NEWTON_MAX_ITER = 50


def optimal_gain(
    P: NDArray, A: NDArray, B: NDArray, R: NDArray, N: NDArray, *, discrete: bool
) -> NDArray[np.float64]:
    """The optimal gain of ``P``: ``dare_gain`` (discrete) or ``care_gain`` (continuous)."""
    return dare_gain(P, A, B, R, N) if discrete else care_gain(P, B, R, N)


def check_initial_gain(M: NDArray, discrete: bool) -> None:
    lam = np.linalg.eigvals(M)
    if discrete and np.max(np.abs(lam)) >= 1.0:
        raise RiccatiError(
            f"initial gain K0 is not stabilising: rho(A - B K0) = {np.max(np.abs(lam)):.6g} >= 1"
        )
    if not discrete and np.max(lam.real) >= 0.0:
        raise RiccatiError(
            f"initial gain K0 is not stabilising: max Re eig(A - B K0) = "
            f"{np.max(lam.real):.6g} >= 0"
        )


def newton_riccati(
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    K0: NDArray,
    *,
    discrete: bool,
    rtol: float = NEWTON_RTOL,
    max_iter: int = NEWTON_MAX_ITER,
) -> NDArray[np.float64]:
    """Hewer's iteration (``discrete``) or Newton-Kleinman: ``P_j`` is the value of the gain
    ``K_j`` (``P_j = A_K' P_j A_K + Q_K``, or ``A_K' P_j + P_j A_K + Q_K = 0``), then
    ``K_{j+1}`` is the optimal gain of ``P_j``; stops when
    ``||P_{j+1} - P_j||_F <= rtol ||P_{j+1}||_F``. Unverified result.

    Raises:
        RiccatiError: If ``K0`` is not stabilising.
    """
    check_initial_gain(A - B @ K0, discrete=discrete)
    K, P = K0, None
    for _ in range(max_iter):
        P_new = policy_value(A, B, Q, R, N, K, discrete=discrete)
        K = optimal_gain(P_new, A, B, R, N, discrete=discrete)
        if P is not None and np.linalg.norm(P_new - P) <= rtol * np.linalg.norm(P_new):
            return P_new
        P = P_new
    return P


def newton_step(
    P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> NDArray[np.float64]:
    """One Newton (Hewer) step from ``P``, with its Stein equation solved by squared Smith
    iteration (matrix products only).

    With ``K`` the gain of ``P`` and ``A_K = A - BK``, the correction solves
    ``D = A_K' D A_K + Res(P)`` where ``Res`` is the DARE residual, i.e.
    ``D = sum_j (A_K')^j Res A_K^j``, summed by ``D <- D + M'DM``, ``M <- M^2``. Near the
    solution this squares the error, leaving the rounding of ``Res`` itself: large problems
    then reach the residual of a backward-stable solver.
    """
    K = dare_gain(P, A, B, R, N)
    S = A.T @ P @ B + N
    D = Q + A.T @ P @ A - S @ K - P
    M = A - B @ K
    with np.errstate(all="ignore"):
        for _ in range(SDA_MAX_ITER):
            step = M.T @ D @ M
            D = D + step
            M = M @ M
            if np.vdot(step, step) <= 1e-32 * np.vdot(D, D) or not np.isfinite(D).all():
                break
        # the series sums only when the gain of P stabilises, and then M = A_K^(2^j) -> 0;
        # otherwise no correction applies and P is returned as it is, for verification to judge
        if not np.vdot(M, M) < 1.0 or not all_finite(D):
            return P
    P = P + D
    return 0.5 * (P + P.T)


def care_newton_step(
    P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> NDArray[np.float64]:
    """One Newton-Kleinman step from ``P``: the value of ``P``'s optimal gain (one Lyapunov
    solve). Near the solution this squares the error; it is what brings a doubling answer of an
    ill-conditioned CARE to the residual of a backward-stable (Schur) solver."""
    return newton_riccati(A, B, Q, R, N, care_gain(P, B, R, N), discrete=False, max_iter=1)
