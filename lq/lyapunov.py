"""Lyapunov and Stein equations of a linear policy: its stage weight, its exact cost-to-go
over a horizon, and its stationary value.

For ``u = -K x`` on ``x[k+1] = A x[k] + B u[k] + w[k]`` with stage cost
``x'Qx + u'Ru + 2x'Nu``, the closed loop is ``A_K = A - BK`` and the stage weight
``Q_K = Q + K'RK - NK - K'N'``; the cost-to-go matrices satisfy the Stein recursion
``P_k = Q_K + A_K' P_{k+1} A_K`` and, stationary, the Stein equation ``P = A_K' P A_K + Q_K``
(continuous time: the Lyapunov equation ``A_K' P + P A_K + Q_K = 0``).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from lqbench.lq.linalg import without_scipy_warnings


def gain_cost(Q: NDArray, R: NDArray, N: NDArray, K: NDArray) -> NDArray[np.float64]:
    """``Q + K'RK - NK - K'N'``: the stage weight of ``u = -Kx``, symmetrised."""
    QK = Q + K.T @ R @ K - N @ K - K.T @ N.T
    return 0.5 * (QK + QK.T)


def policy_value(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray, K: NDArray, *, discrete: bool
) -> NDArray[np.float64]:
    """Stationary value matrix of ``u = -K x`` (``K`` assumed stabilising): the solution of
    ``P = A_K' P A_K + Q_K`` (discrete) or ``A_K' P + P A_K + Q_K = 0`` (continuous), by
    SciPy's Bartels-Stewart solvers, symmetrised. Unverified: the Newton iterations that use it
    check their own convergence."""
    A_K = A - B @ K
    if discrete:
        P = without_scipy_warnings(
            scipy.linalg.solve_discrete_lyapunov, A_K.T, gain_cost(Q, R, N, K)
        )
    else:
        P = without_scipy_warnings(
            scipy.linalg.solve_continuous_lyapunov, A_K.T, -gain_cost(Q, R, N, K)
        )
    return 0.5 * (P + P.T)


def policy_value_recursion(
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    gains: NDArray,
    Qf: NDArray,
) -> NDArray[np.float64]:
    """Cost-to-go matrices of the time-varying policy ``u_k = -K_k x_k`` over ``T`` steps:
    ``P_T = Qf``, ``P_k = Q_{K_k} + A_{K_k}' P_{k+1} A_{K_k}``.

    Args:
        A: (n, n). B: (n, m). Q: (n, n). R: (m, m). N: (n, m).
        gains: (T, m, n) gains ``K_k``.
        Qf: (n, n) terminal weight.

    Returns:
        P of shape (T + 1, n, n); entries overflow to inf (not NaN-checked) when the gains are
        violently unstable over the horizon.
    """
    horizon = gains.shape[0]
    P = np.empty((horizon + 1, A.shape[0], A.shape[0]))
    P[horizon] = Qf
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(horizon - 1, -1, -1):
            Kk = gains[k]
            A_K = A - B @ Kk
            Pk = gain_cost(Q, R, N, Kk) + A_K.T @ P[k + 1] @ A_K
            P[k] = 0.5 * (Pk + Pk.T)
    return P
