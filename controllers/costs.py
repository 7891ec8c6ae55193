"""Exact expected episode costs of linear policies and of the optimal policy.

For a policy ``u_k = -K_k x_k`` on ``x_{k+1} = A x_k + B u_k + w_k``:
``Q_K = Q + K'RK - NK - K'N'``, ``A_K = A - BK``, ``P_T = Qf``,
``P_k = Q_K + A_K' P_{k+1} A_K`` and

``E[J] = tr(P_0 (Sigma_0 + mu_0 mu_0')) + sum_{k=1}^{T} tr(P_k W)``.

The optimal cost uses the same expectation with the Riccati recursion's ``P_k``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lqbench.controllers.riccati import riccati_recursion
from lqbench.envs import LQProblem
from lqbench.envs.validation import as_matrix


def _expected_cost(problem: LQProblem, P: NDArray[np.float64]) -> float:
    """``tr(P_0 (Sigma_0 + mu mu')) + sum_{k>=1} tr(P_k W)`` for P of shape (T+1, n, n)."""
    mu = problem.x0_mean
    second_moment = problem.x0_cov + np.outer(mu, mu)
    tail = np.einsum("kij,ji->", P[1:], problem.W)
    return float(np.trace(P[0] @ second_moment) + tail)


def _require_fully_observed(problem: LQProblem, what: str) -> None:
    if not problem.fully_observed:
        raise ValueError(
            f"{what} of {problem.name or 'the problem'} needs a fully observed problem "
            "(C = I, V = 0); found a partially observed one"
        )


def optimal_cost(problem: LQProblem) -> float:
    """Exact expected optimal episode cost ``E[J*]`` of a fully observed problem.

    On an infinite-horizon task ``P_k = P_inf`` for every k, so
    ``E[J*] = tr(P_inf (Sigma_0 + mu mu')) + T tr(P_inf W)``. On a saturated task this is the
    unconstrained Riccati value, a lower bound on any admissible policy's cost.

    Raises:
        ValueError: If the problem is partially observed.
    """
    _require_fully_observed(problem, "optimal_cost")
    pb = problem
    _, P = riccati_recursion(pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, pb.horizon)
    return _expected_cost(pb, P)


def linear_policy_cost(problem: LQProblem, K: ArrayLike) -> float:
    """Exact expected episode cost ``E[J]`` of the linear policy ``u = -K x``.

    Args:
        problem: A fully observed, unsaturated ``LQProblem``.
        K: Stationary gain (m, n) or time-varying gains (T, m, n), in physical input units.

    Returns:
        ``E[J]``; ``inf`` on an infinite-horizon task when a stationary K does not stabilise
        the plant (``rho(A - BK) >= 1``), since its cost over the infinite task diverges.

    Raises:
        ValueError: Malformed K, a partially observed problem, or a saturated task (where the
            env clips the input and a linear policy's cost has no closed form).
    """
    pb = problem
    _require_fully_observed(pb, "linear_policy_cost")
    if pb.saturate:
        raise ValueError(
            f"linear_policy_cost of {pb.name or 'the problem'} needs an unsaturated task; "
            "found saturate=True (the clipped cost has no closed form)"
        )
    K_arr = np.asarray(K, dtype=np.float64)
    if K_arr.ndim == 3:
        if K_arr.shape != (pb.horizon, pb.m, pb.n) or not np.all(np.isfinite(K_arr)):
            raise ValueError(
                f"time-varying K must be finite with shape (T, m, n) = "
                f"({pb.horizon}, {pb.m}, {pb.n}); found shape {K_arr.shape}"
            )
        gains = K_arr
    else:
        K_arr = as_matrix("K", K_arr, (pb.m, pb.n))
        if pb.infinite_horizon:
            rho = np.max(np.abs(np.linalg.eigvals(pb.A - pb.B @ K_arr)))
            if rho >= 1.0:
                return float("inf")
        gains = np.broadcast_to(K_arr, (pb.horizon, pb.m, pb.n))
    P = np.empty((pb.horizon + 1, pb.n, pb.n))
    P[pb.horizon] = pb.terminal_weight
    for k in range(pb.horizon - 1, -1, -1):
        Kk = gains[k]
        A_K = pb.A - pb.B @ Kk
        Q_K = pb.Q + Kk.T @ pb.R @ Kk - pb.N @ Kk - Kk.T @ pb.N.T
        Pk = Q_K + A_K.T @ P[k + 1] @ A_K
        P[k] = 0.5 * (Pk + Pk.T)
    return _expected_cost(pb, P)
