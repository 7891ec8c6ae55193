"""Riccati solvers and LQR design: ``solve_dare``, ``solve_care``, ``dlqr``, ``lqr``, batched
DAREs and the finite-horizon equations.

Every solution is verified before it is returned: symmetry, relative residual
(``<= RESIDUAL_RTOL``) and closed-loop stability (spectral radius below 1, or abscissa below 0).
A failure raises ``RiccatiError`` saying why: not stabilisable, not detectable, closed-loop
eigenvalues on the stability boundary, or the residual (with its value).

Methods:
    ``"schur"``: SciPy's generalised Schur (QZ) method.
    ``"doubling"``: structure-preserving doubling (the CARE through a Cayley transform).
    ``"newton"``: Hewer (DARE) or Newton-Kleinman (CARE) from a stabilising gain ``K0``.
    ``"eigen"`` (DARE only): eigenvectors of the symplectic matrix.
    ``"auto"``: what ``benchmarks/bench_riccati.py`` finds fastest and accurate at every size
    from n = 4 to 500: doubling (with one Newton correction beyond 8 states, which brings the
    residual to rounding level); then the Schur method when it fails verification, and finally
    Newton polishing of the best candidate. The eigenvector method is no faster at n = 4 and
    about 20x less accurate, so ``auto`` leaves it out. Single small problems call LAPACK
    directly (``lqbench.envs.validation.LAPACK_MAX_N``): at n = 4 numpy's call overhead, not
    arithmetic, is most of the time.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from lqbench.controllers.doubling import care_doubling
from lqbench.controllers.finite_horizon import care_finite_horizon, riccati_recursion
from lqbench.controllers.newton import care_newton_kleinman
from lqbench.envs.dare import (
    DARE_METHODS,
    converged_or_raise,
    dare_doubling,
    initial_gain,
    solve_verified,
    stabilising_dare,
    without_scipy_warnings,
)
from lqbench.envs.linalg import (
    RESIDUAL_RTOL,
    TINY,
    RiccatiError,
    care_gain,
    check_solution,
    dare_gain,
    is_stable,
    solve,
)
from lqbench.envs.validation import as_matrix, as_square, check_psd, check_symmetric

Method = Literal["auto", "schur", "doubling", "newton", "eigen"]
METHODS = DARE_METHODS
CARE_METHODS = ("auto", "schur", "doubling", "newton")

__all__ = [
    "METHODS",
    "care_finite_horizon",
    "care_residual",
    "dlqr",
    "lqr",
    "riccati_recursion",
    "solve_care",
    "solve_dare",
    "solve_dare_batched",
]


def _lq_matrices(
    A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike, N: ArrayLike | None
) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
    A = as_square("A", A)
    n = A.shape[0]
    B = as_matrix("B", B, (n, None))
    m = B.shape[1]
    Q = check_symmetric("Q", as_matrix("Q", Q, (n, n)))
    R = check_psd("R", as_matrix("R", R, (m, m)), strict=True)
    N = np.zeros((n, m)) if N is None else as_matrix("N", N, (n, m))
    return A, B, Q, R, N


def _check_method(method: str, valid: tuple[str, ...] = METHODS) -> None:
    if method not in valid:
        raise ValueError(f"method must be one of {list(valid)}; found {method!r}")


def solve_dare(
    A: ArrayLike,
    B: ArrayLike,
    Q: ArrayLike,
    R: ArrayLike,
    N: ArrayLike | None = None,
    *,
    method: Method = "auto",
    K0: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Stabilising solution of the discrete algebraic Riccati equation

    ``P = A'PA - (A'PB + N)(R + B'PB)^{-1}(B'PA + N') + Q``.

    Args:
        A: (n, n). B: (n, m). Q: (n, n) symmetric (may be indefinite). R: (m, m) positive
            definite. N: (n, m) cross weight (default 0).
        method: ``"auto"``, ``"schur"``, ``"doubling"``, ``"newton"`` (Hewer) or ``"eigen"``.
        K0: Stabilising initial gain for ``"newton"`` (default: 0 if A is stable, else the
            doubling solution's gain).

    Returns:
        P, shape (n, n), verified: symmetric, relative residual <= ``RESIDUAL_RTOL`` and
        ``rho(A - BK) < 1``.

    Raises:
        MatrixError: Malformed matrices (names the matrix).
        RiccatiError: No stabilising solution (with the reason) or verification failed.
    """
    _check_method(method)
    A, B, Q, R, N = _lq_matrices(A, B, Q, R, N)
    return stabilising_dare(A, B, Q, R, N, method=method, K0=K0)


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


def verify_care(
    P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> NDArray[np.float64]:
    """Check that ``P`` is the stabilising CARE solution and return it symmetrised.

    Raises:
        RiccatiError: Not finite/symmetric, residual above ``RESIDUAL_RTOL`` (value given), or
            a closed-loop eigenvalue on or right of the imaginary axis.
    """
    P = check_solution(P, "CARE")
    residual = care_residual(P, A, B, Q, R, N)
    if not residual <= RESIDUAL_RTOL:
        raise RiccatiError(
            f"CARE residual too large: relative residual {residual:.3g} > {RESIDUAL_RTOL:g}"
        )
    K = care_gain(P, B, R, N)
    stable, abscissa = is_stable(A - np.dot(B, K), discrete=False, P=P)
    if not stable:
        raise RiccatiError(
            f"closed-loop spectral abscissa {abscissa:.3g} is not negative: the solution is "
            "not stabilising (closed-loop eigenvalues on or right of the imaginary axis)"
        )
    return P


def solve_care(
    A: ArrayLike,
    B: ArrayLike,
    Q: ArrayLike,
    R: ArrayLike,
    N: ArrayLike | None = None,
    *,
    method: Method = "auto",
    K0: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Stabilising solution of the continuous algebraic Riccati equation

    ``A'P + PA - (PB + N) R^{-1} (B'P + N') + Q = 0``.

    Args:
        A: (n, n). B: (n, m). Q: (n, n) symmetric. R: (m, m) positive definite.
        N: (n, m) cross weight (default 0).
        method: ``"auto"``, ``"schur"``, ``"doubling"`` (Cayley + SDA) or ``"newton"``
            (Newton-Kleinman).
        K0: Stabilising initial gain for ``"newton"`` (default: 0 if A is Hurwitz, else the
            doubling solution's gain).

    Returns:
        P, shape (n, n), verified: symmetric, relative residual <= ``RESIDUAL_RTOL`` and
        every eigenvalue of ``A - BK`` in the open left half-plane.

    Raises:
        RiccatiError: No stabilising solution (with the reason) or verification failed.
    """
    _check_method(method, CARE_METHODS)
    A, B, Q, R, N = _lq_matrices(A, B, Q, R, N)

    def doubling() -> NDArray:
        return converged_or_raise(care_doubling(A, B, Q, R, N))

    solvers = {
        "doubling": doubling,
        "schur": lambda: without_scipy_warnings(scipy.linalg.solve_continuous_are, A, B, Q, R, s=N),
        "newton": lambda: care_newton_kleinman(
            A, B, Q, R, N, initial_gain(A, B, Q, R, N, K0, discrete=False, solve=doubling)
        ),
    }
    return solve_verified(
        method,
        solvers,
        lambda P: care_newton_kleinman(A, B, Q, R, N, care_gain(P, B, R, N), max_iter=8),
        lambda P, _name: verify_care(P, A, B, Q, R, N),
        (A, B, Q, R, N),
        discrete=False,
    )


def _statespace(args: tuple[Any, ...], *, discrete: bool, who: str) -> tuple[Any, ...]:
    """Accept python-control's ``f(sys, Q, R[, N])`` as well as ``f(A, B, Q, R[, N])``."""
    sys = args[0] if args else None
    if not (hasattr(sys, "A") and hasattr(sys, "B") and hasattr(sys, "dt")):
        return args
    is_discrete = sys.dt not in (0, None)
    if is_discrete != discrete:
        kind = "discrete-time" if discrete else "continuous-time"
        raise ValueError(f"{who}: sys must be a {kind} StateSpace; found dt={sys.dt!r}")
    return (np.asarray(sys.A), np.asarray(sys.B), *args[1:])


def dlqr(*args: Any, method: Method = "auto") -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Infinite-horizon discrete LQR ``u = -K x`` minimising ``sum x'Qx + u'Ru + 2x'Nu``.

    Call as ``dlqr(A, B, Q, R[, N])`` or, like python-control, ``dlqr(sys, Q, R[, N])`` with a
    discrete-time ``control.StateSpace``.

    Returns:
        ``(K, P)`` with ``K = (R + B'PB)^{-1}(B'PA + N')`` of shape (m, n) and P the verified
        stabilising DARE solution.
    """
    A, B, Q, R, *rest = _statespace(args, discrete=True, who="dlqr")
    A, B, Q, R, N = _lq_matrices(A, B, Q, R, rest[0] if rest else None)
    P = solve_dare(A, B, Q, R, N, method=method)
    return dare_gain(P, A, B, R, N), P


def lqr(*args: Any, method: Method = "auto") -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Infinite-horizon continuous LQR ``u = -K x`` minimising ``int x'Qx + u'Ru + 2x'Nu``.

    Call as ``lqr(A, B, Q, R[, N])`` or ``lqr(sys, Q, R[, N])`` with a continuous-time
    ``control.StateSpace``.

    Returns:
        ``(K, P)`` with ``K = R^{-1}(B'P + N')`` of shape (m, n).
    """
    A, B, Q, R, *rest = _statespace(args, discrete=False, who="lqr")
    A, B, Q, R, N = _lq_matrices(A, B, Q, R, rest[0] if rest else None)
    P = solve_care(A, B, Q, R, N, method=method)
    return care_gain(P, B, R, N), P


def _batched_dare_residual(P, A, B, Q, R, N) -> NDArray[np.float64]:
    T = np.swapaxes
    APA = T(A, -1, -2) @ P @ A
    S = T(A, -1, -2) @ P @ B + N
    G = S @ np.linalg.solve(R + T(B, -1, -2) @ P @ B, T(S, -1, -2))
    res = APA - G + Q - P
    norm = lambda M: np.linalg.norm(M, axis=(-2, -1))  # noqa: E731
    return norm(res) / np.maximum(norm(Q) + norm(APA) + norm(P) + norm(G), np.finfo(float).tiny)


def solve_dare_batched(
    A: ArrayLike,
    B: ArrayLike,
    Q: ArrayLike,
    R: ArrayLike,
    N: ArrayLike | None = None,
    *,
    on_error: Literal["raise", "nan"] = "raise",
) -> NDArray[np.float64]:
    """Many DAREs in one vectorised call (doubling on stacks), each verified.

    Args:
        A: (b, n, n). B: (b, n, m). Q: (b, n, n). R: (b, m, m). N: (b, n, m) or None.
            Any of them may also be a single matrix, broadcast over the batch.
        on_error: ``"raise"``: raise if any problem fails; ``"nan"``: return NaN for failed
            problems.

    Returns:
        P of shape (b, n, n). Problems that doubling cannot solve are retried one by one with
        ``solve_dare`` before they count as failed.

    Raises:
        ValueError: Inconsistent shapes or non-finite input.
        RiccatiError: If some problem has no verified stabilising solution (``on_error="raise"``),
            naming the first failing indices.
    """
    if on_error not in ("raise", "nan"):
        raise ValueError(f"on_error must be 'raise' or 'nan'; found {on_error!r}")
    arrays = [np.asarray(M, dtype=np.float64) for M in (A, B, Q, R)]
    arrays.append(np.zeros(arrays[1].shape) if N is None else np.asarray(N, dtype=np.float64))
    for name, M in zip("ABQRN", arrays, strict=True):
        if M.ndim not in (2, 3) or not np.all(np.isfinite(M)):
            raise ValueError(f"{name} must be a finite (b, ., .) stack or matrix; found {M.shape}")
    stacked = [M.shape[0] for M in arrays if M.ndim == 3]
    if not stacked:
        raise ValueError("solve_dare_batched needs at least one (b, ., .) stack; found matrices")
    batch = stacked[0]  # the first stack (usually A) sets the batch size
    n, m = arrays[1].shape[-2:]
    expected = {"A": (n, n), "B": (n, m), "Q": (n, n), "R": (m, m), "N": (n, m)}
    stacks = []
    for name, M in zip("ABQRN", arrays, strict=True):
        if M.shape[-2:] != expected[name] or (M.ndim == 3 and M.shape[0] != batch):
            raise ValueError(
                f"{name} must have shape ({batch}, {expected[name][0]}, {expected[name][1]}); "
                f"found {M.shape}"
            )
        stacks.append(np.broadcast_to(M, (batch, *expected[name])))
    A, B, Q, R, N = stacks
    P, ok = dare_doubling(A, B, Q, R, N)
    P = 0.5 * (P + np.swapaxes(P, -1, -2))
    with np.errstate(all="ignore"):
        ok &= _batched_dare_residual(P, A, B, Q, R, N) <= RESIDUAL_RTOL
        Bt = np.swapaxes(B, -1, -2)
        K = np.linalg.solve(R + Bt @ P @ B, Bt @ P @ A + np.swapaxes(N, -1, -2))
        rho = np.max(np.abs(np.linalg.eigvals(A - B @ K)), axis=-1)
    ok &= rho < 1.0
    failed = []
    for i in np.flatnonzero(~ok):
        try:
            P[i] = solve_dare(A[i], B[i], Q[i], R[i], N[i], method="schur")
        except RiccatiError as exc:
            P[i] = np.nan
            failed.append((int(i), str(exc)))
    if failed and on_error == "raise":
        first = "; ".join(f"[{i}] {why}" for i, why in failed[:3])
        raise RiccatiError(f"{len(failed)} of {batch} DAREs have no stabilising solution: {first}")
    return P
