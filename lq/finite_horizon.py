"""Finite-horizon Riccati equations: the discrete recursion and the continuous differential
equation."""

from __future__ import annotations

import numpy as np
import scipy.integrate
from numpy.typing import ArrayLike, NDArray

from lqbench.lq.equations import RiccatiError, dare_gain
from lqbench.lq.validation import as_matrix, check_symmetric, lq_matrices

#: Tolerances of the continuous Riccati differential equation integrator (DOP853).
RDE_RTOL = 1e-11
RDE_ATOL = 1e-13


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

    Args:
        A: (n, n). B: (n, m). Q: (n, n) symmetric. R: (m, m) positive semidefinite, with
            ``R + B'P_{k+1}B`` positive definite at every step. N: (n, m) or None (zero).
        Qf: (n, n) symmetric terminal weight.
        horizon: Number of steps T >= 1.

    Returns:
        ``(K, P)`` with K of shape (T, m, n) (``u_k = -K[k] x_k``) and P of shape (T+1, n, n).

    Raises:
        MatrixError: Malformed matrices (names the matrix).
        ValueError: ``horizon`` not an integer >= 1.
        RiccatiError: ``R + B'P_{k+1}B`` singular at some step (names it).
    """
    A, B, Q, R, N = lq_matrices(A, B, Q, R, N, strict_R=False)
    n, m = B.shape
    Qf = check_symmetric("Qf", as_matrix("Qf", Qf, (n, n)))
    horizon = _steps(horizon)
    K = np.empty((horizon, m, n))
    P = np.empty((horizon + 1, n, n))
    P[horizon] = Qf
    for k in range(horizon - 1, -1, -1):
        Pn = P[k + 1]
        try:
            K[k] = dare_gain(Pn, A, B, R, N)
        except np.linalg.LinAlgError:
            raise RiccatiError(
                f"R + B'P_{{k+1}}B is singular at step k = {k}: the optimal input is not unique"
            ) from None
        Pk = Q + A.T @ Pn @ A - (A.T @ Pn @ B + N) @ K[k]
        P[k] = 0.5 * (Pk + Pk.T)
    return K, P


def care_finite_horizon(
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    Qf: NDArray,
    T: float,
    times: ArrayLike,
    *,
    rtol: float = RDE_RTOL,
    atol: float = RDE_ATOL,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Continuous Riccati differential equation on ``[0, T]``:

    ``-dP/dt = A'P + PA - (PB + N) R^{-1} (B'P + N') + Q``, ``P(T) = Qf``,
    and the time-varying gain ``K(t) = R^{-1}(B'P(t) + N')`` of ``u = -K(t) x``.

    Method: the equation is integrated backward in time-to-go ``s = T - t`` with SciPy's
    DOP853 (explicit Runge-Kutta of order 8) at ``rtol``/``atol``; the solution is reported at
    ``times`` through the integrator's dense output. On the scalar problem, whose closed form
    is ``(p - p+)/(p - p-) = ((qf - p+)/(qf - p-)) exp(-gamma (T - t))``, the relative error is
    about 1e-10 (see the tests).

    Args:
        A, B, Q, R, N: Continuous-time data, shapes (n, n), (n, m), (n, n), (m, m), (n, m).
        Qf: (n, n) terminal weight.
        T: Horizon length (> 0).
        times: Increasing times in ``[0, T]`` at which to report.

    Returns:
        ``(K, P)`` of shapes ``(len(times), m, n)`` and ``(len(times), n, n)``.

    Raises:
        ValueError: If ``T`` or ``times`` are invalid, or the integration fails.
    """
    A, B, Q, R, N = lq_matrices(A, B, Q, R, N)
    Qf = check_symmetric("Qf", as_matrix("Qf", Qf, (A.shape[0], A.shape[0])))
    try:
        t = np.asarray(times, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"times must be a sequence of numbers; found {times!r}") from None
    if (
        isinstance(T, bool)
        or not isinstance(T, int | float | np.number)
        or not (np.isfinite(T) and T > 0)
    ):
        raise ValueError(f"T must be a finite number > 0; found {T!r}")
    if t.size == 0 or np.any(t < 0) or np.any(t > T) or np.any(np.diff(t) < 0):
        raise ValueError(f"times must be non-decreasing values in [0, T={T}]; found {t}")
    n = A.shape[0]
    Ri = np.linalg.inv(R)

    def rhs(_s: float, p: NDArray) -> NDArray:
        P = p.reshape(n, n)
        S = P @ B + N
        dP = A.T @ P + P @ A - S @ Ri @ S.T + Q
        return (0.5 * (dP + dP.T)).ravel()

    sol = scipy.integrate.solve_ivp(
        rhs, (0.0, T), Qf.ravel(), method="DOP853", rtol=rtol, atol=atol, dense_output=True
    )
    if not sol.success:
        raise ValueError(f"Riccati differential equation integration failed: {sol.message}")
    P = sol.sol(T - t).T.reshape(-1, n, n)
    P = 0.5 * (P + np.swapaxes(P, -1, -2))
    K = np.linalg.solve(R, np.swapaxes(P @ B + N, -1, -2))
    return K, P


def _steps(horizon: object) -> int:
    """``horizon`` as an int >= 1.

    Raises:
        ValueError: Naming the value found.
    """
    if isinstance(horizon, bool) or not isinstance(horizon, int | np.integer) or horizon < 1:
        raise ValueError(f"horizon must be an integer >= 1; found {horizon!r}")
    return int(horizon)
