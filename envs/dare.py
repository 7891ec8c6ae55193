"""The stabilising DARE solution, verified: doubling, Schur and Hewer's iteration.

This is the solver ``LQProblem`` needs for the infinite-horizon terminal value (``envs`` never
imports ``controllers``); ``lqbench.controllers.solve_dare`` is its public front end, and the
CARE family in ``lqbench.controllers`` reuses the doubling iteration and the orchestration.

References:
    E. K.-W. Chu, H.-Y. Fan, W.-W. Lin, "A structure-preserving doubling algorithm for
    periodic discrete-time algebraic Riccati equations", LAA 396 (2005).
    G. Hewer, "An iterative technique for the computation of the steady state gains for the
    discrete optimal regulator", IEEE TAC 16 (1971).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from lqbench.envs.linalg import (
    SMALL_N,
    RiccatiError,
    care_gain,
    dare_gain,
    diagnose,
    is_stable,
    solve,
    verify_dare,
)
from lqbench.envs.validation import all_finite, as_matrix, identity

DARE_METHODS = ("auto", "schur", "doubling", "newton", "eigen")
#: The eigenvector method is accepted only at this relative residual (it is cheap for small n
#: but less accurate than doubling); ``"auto"`` does not use it: at n = 4 it takes about 1.1x
#: doubling's time for a residual about 20x larger.
EIGEN_RTOL = 1e-13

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


NEWTON_RTOL = 1e-13
NEWTON_MAX_ITER = 50


def gain_cost(Q: NDArray, R: NDArray, N: NDArray, K: NDArray) -> NDArray:
    """``Q + K'RK - NK - K'N'``: the stage weight of ``u = -Kx``."""
    QK = Q + K.T @ R @ K - N @ K - K.T @ N.T
    return 0.5 * (QK + QK.T)


def without_scipy_warnings(solver: Callable[..., NDArray], *args: Any, **kwargs: Any) -> NDArray:
    """``solver(*args, **kwargs)`` with SciPy's ill-conditioning warnings silenced: the
    verification that follows decides whether the answer is accepted (and a failure says why).
    Used on the SciPy fallbacks only: ``warnings.catch_warnings`` costs several microseconds,
    too much for the n = 4 doubling path."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", scipy.linalg.LinAlgWarning)
        return solver(*args, **kwargs)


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


def dare_hewer(
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    K0: NDArray,
    *,
    rtol: float = NEWTON_RTOL,
    max_iter: int = NEWTON_MAX_ITER,
) -> NDArray[np.float64]:
    """Hewer's iteration: ``P_j = A_K' P_j A_K + Q_K`` (Stein equation) for ``K = K_j``, then
    ``K_{j+1} = (R + B'P_jB)^{-1}(B'P_jA + N')``; unverified result.

    Raises:
        RiccatiError: If ``K0`` is not stabilising.
    """
    check_initial_gain(A - B @ K0, discrete=True)
    K, P = K0, None
    for _ in range(max_iter):
        A_K = A - B @ K
        P_new = without_scipy_warnings(
            scipy.linalg.solve_discrete_lyapunov, A_K.T, gain_cost(Q, R, N, K)
        )
        P_new = 0.5 * (P_new + P_new.T)
        K = dare_gain(P_new, A, B, R, N)
        if P is not None and np.linalg.norm(P_new - P) <= rtol * np.linalg.norm(P_new):
            return P_new
        P = P_new
    return P


def converged_or_raise(result: tuple[NDArray, Any]) -> NDArray:
    P, converged = result
    if not converged:
        raise RiccatiError("doubling did not converge")
    return P


def solve_verified(
    method: str,
    solvers: dict[str, Callable[[], NDArray]],
    refine: Callable[[NDArray], NDArray],
    verify: Callable[[NDArray, str], NDArray],
    data: tuple[NDArray, ...],
    *,
    discrete: bool,
    auto: tuple[str, ...] = ("doubling", "schur"),
) -> NDArray[np.float64]:
    """Run the chosen solver (``auto``: the methods of ``auto`` in turn), verify
    (``verify(P, method)``), and when every attempt fails verification polish the best finite
    candidate with Newton steps from its gain before giving up with the reason."""
    # a solver or a verification that meets a diverging candidate overflows: that is decided
    # by the checks (non-finite, residual), not reported as floating-point warnings
    with np.errstate(all="ignore"):
        return _solve_verified(method, solvers, refine, verify, data, discrete, auto)


def _solve_verified(method, solvers, refine, verify, data, discrete, auto) -> NDArray:
    order = list(auto) if method == "auto" else [method]
    candidates: list[tuple[str, NDArray]] = []
    reasons: list[str] = []  # every attempt's failure, for the message when all fail
    for name in order:
        try:
            P = solvers[name]()
            candidates.append((name, P))
            return verify(P, name)
        except (np.linalg.LinAlgError, ValueError) as exc:
            reasons.append(f"{name} method failed: {exc}")
    for name, P in candidates:
        if np.isfinite(P).all():
            try:
                return verify(refine(0.5 * (P + P.T)), "newton")
            except (np.linalg.LinAlgError, ValueError) as exc:
                reasons.append(f"Newton polishing of the {name} answer failed: {exc}")
    raise failure(RiccatiError("; ".join(reasons)), *data, discrete=discrete) from None


def dare_eigen(A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray) -> NDArray[np.float64]:
    """Unverified DARE solution by the eigenvectors of the symplectic matrix (Vaughan 1970,
    Laub 1979's eigenvector variant): with ``A_1 = A - B R^-1 N'`` invertible, ``G`` and ``H`` as
    in ``reduce_cross_term`` and ``F = A_1^{-T}``,
    ``Z = [[A_1 + G F H, -G F], [-F H, F]]``; the eigenvectors ``[U1; U2]`` of its n eigenvalues
    inside the unit circle give ``P = U2 U1^{-1}``. Cheap for small n but less accurate than
    doubling on ill-conditioned problems, hence the strict residual it is accepted at.

    Raises:
        LinAlgError: ``A_1`` singular, or no split of n eigenvalues inside / n outside.
    """
    n = A.shape[0]
    A1, G, H = reduce_cross_term(A, B, Q, R, N)
    F = np.linalg.inv(A1).T
    GF = G @ F
    lam, V = np.linalg.eig(np.block([[A1 + GF @ H, -GF], [-F @ H, F]]))
    order = np.argsort(np.abs(lam))
    if not abs(lam[order[n - 1]]) < 1.0 < abs(lam[order[n]]):
        raise np.linalg.LinAlgError("eigenvalues on the unit circle: no n-dimensional stable split")
    U = V[:, order[:n]]
    P = np.linalg.solve(U[:n].T, U[n:].T).T.real
    return 0.5 * (P + P.T)


def failure(exc: Exception | None, A, B, Q, R, N, *, discrete: bool) -> RiccatiError:
    """The ``RiccatiError`` to raise: the structural reason when one applies, else ``exc``."""
    reason = diagnose(A, B, Q, R, N, discrete=discrete)
    return RiccatiError(reason or str(exc))


def initial_gain(A, B, Q, R, N, K0, *, discrete: bool, solve: Callable[[], NDArray]) -> NDArray:
    """``K0`` as given, else 0 when ``A`` is already stable, else the gain of ``solve()``
    (the doubling solution)."""
    if K0 is not None:
        return as_matrix("K0", K0, (B.shape[1], A.shape[0]))
    if is_stable(A, discrete=discrete)[0]:
        return np.zeros((B.shape[1], A.shape[0]))
    P = solve()
    if discrete:
        return dare_gain(P, A, B, R, N)
    return care_gain(P, B, R, N)


def stabilising_dare(
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray | None = None,
    *,
    method: str = "auto",
    K0: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Stabilising solution of the DARE ``P = A'PA - (A'PB + N)(R + B'PB)^{-1}(B'PA + N') + Q``,
    verified before it is returned (inputs are assumed validated).

    Args:
        A: (n, n). B: (n, m). Q: (n, n) symmetric. R: (m, m) positive definite.
        N: (n, m) cross term of the stage cost ``x'Qx + u'Ru + 2x'Nu`` (default 0).
        method: ``"auto"`` (doubling, then Schur), ``"schur"``, ``"doubling"``, ``"newton"``
            or ``"eigen"`` (held to ``EIGEN_RTOL``).
        K0: Initial gain for ``"newton"``.

    Returns:
        P, shape (n, n).

    Raises:
        RiccatiError: No verified stabilising solution; the message gives the reason.
    """
    N = np.zeros(B.shape) if N is None else N

    def doubling() -> NDArray:
        P = converged_or_raise(dare_doubling(A, B, Q, R, N))
        # beyond a few states, rounding accumulated over the doubling steps is worth one
        # Newton correction (about a third of the doubling's cost)
        return newton_step(P, A, B, Q, R, N) if A.shape[0] > SMALL_N else P

    solvers = {
        "doubling": doubling,
        "schur": lambda: without_scipy_warnings(scipy.linalg.solve_discrete_are, A, B, Q, R, s=N),
        "newton": lambda: dare_hewer(
            A, B, Q, R, N, initial_gain(A, B, Q, R, N, K0, discrete=True, solve=doubling)
        ),
        "eigen": lambda: dare_eigen(A, B, Q, R, N),
    }
    return solve_verified(
        method,
        solvers,
        lambda P: dare_hewer(A, B, Q, R, N, dare_gain(P, A, B, R, N), max_iter=8),
        lambda P, name: verify_dare(
            P, A, B, Q, R, N, **({"rtol": EIGEN_RTOL} if name == "eigen" else {})
        ),
        (A, B, Q, R, N),
        discrete=True,
    )
