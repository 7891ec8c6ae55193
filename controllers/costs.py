"""Exact expected episode costs of linear policies and of the optimal policy.

For a policy ``u_k = -K_k x_k`` on ``x_{k+1} = A x_k + B u_k + w_k``:
``Q_K = Q + K'RK - NK - K'N'``, ``A_K = A - BK``, ``P_T = Qf``,
``P_k = Q_K + A_K' P_{k+1} A_K`` and

``E[J] = tr(P_0 (Sigma_0 + mu_0 mu_0')) + sum_{k=1}^{T} tr(P_k W)``.

The optimal cost uses the same expectation with the Riccati recursion's ``P_k``.

Partial observation. For *any* policy, completing the square in the cost-to-go gives

``E[J] = E[J*_full] + sum_{k<T} E[(u_k + K_k x_k)' G_k (u_k + K_k x_k)]``,
``G_k = R + B'P_{k+1}B``, ``K_k = G_k^-1 (B'P_{k+1}A + N')``,

with ``E[J*_full]`` the full-information optimum above. Certainty equivalence
``u_k = -K_k xhat[k|k]`` makes the bracket ``K_k e_k`` with the estimation error
``e_k = x_k - xhat[k|k]``, whose covariance ``Sigma_post[k]`` does not depend on the inputs, so

``E[J] = E[J*_full] + sum_{k<T} tr(Sigma_post[k] K_k' G_k K_k)``

for every filter-form observer (``certainty_equivalence_cost``); the time-varying Kalman filter
from ``x0_cov`` minimises each ``Sigma_post[k]`` and gives ``E[J*]`` (``optimal_cost``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lqbench.controllers.kalman import KalmanFilter, error_covariances, observer_gains
from lqbench.envs import LQProblem
from lqbench.lq.finite_horizon import riccati_recursion
from lqbench.lq.kalman import kalman_gain
from lqbench.lq.linalg import is_strictly_stable
from lqbench.lq.lyapunov import policy_value_recursion
from lqbench.lq.riccati import dlqr
from lqbench.lq.validation import as_gains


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


def _estimation_penalty(problem: LQProblem, K: NDArray, P: NDArray, Sigma_post: NDArray) -> float:
    """``sum_{k<T} tr(Sigma_post[k] K_k' (R + B'P_{k+1}B) K_k)``."""
    pb = problem
    G = pb.R + np.einsum("ji,kjl,lm->kim", pb.B, P[1:], pb.B)  # (T, m, m)
    KGK = np.einsum("kji,kjl,klm->kim", K, G, K)
    return float(np.einsum("kij,kji->", Sigma_post, KGK))


def _no_saturation(problem: LQProblem, what: str) -> None:
    if problem.saturate:
        raise ValueError(
            f"{what} of {problem.name or 'the problem'} needs an unsaturated task; "
            "found saturate=True (the clipped cost has no closed form)"
        )


def optimal_cost(problem: LQProblem) -> float:
    """Exact expected optimal episode cost ``E[J*]``, fully or partially observed.

    Fully observed: ``tr(P_0 (Sigma_0 + mu mu')) + sum_{k=1}^{T} tr(P_k W)``; on an
    infinite-horizon task ``P_k = P_inf``. Partially observed (LQG, u[k] uses y[k]): the same
    plus ``sum_{k<T} tr(Sigma_post[k] K_k' (R + B'P_{k+1}B) K_k)`` with ``Sigma_post`` from the
    time-varying Kalman filter started at ``x0_cov`` (also on infinite-horizon tasks, where the
    control gain is stationary). On a saturated task this is the unconstrained value, a lower
    bound on any admissible policy's cost.

    Raises:
        MatrixError: Partially observed with V not positive definite, or ``(A, C)`` not
            detectable on an infinite-horizon task.
    """
    pb = problem
    K, P = riccati_recursion(pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, pb.horizon)
    full = _expected_cost(pb, P)
    if pb.fully_observed:
        return full
    return full + _estimation_penalty(pb, K, P, KalmanFilter(pb).Sigma_post)


def optimal_average_cost(problem: LQProblem) -> float:
    """Infinite-horizon optimal average stage cost ``lim E[J*] / T``.

    ``tr(P W)`` fully observed, ``tr(P W) + tr(Sigma K'(R + B'PB) K)`` partially observed, with
    P the stabilising DARE solution, K the stationary LQR gain and Sigma the steady-state
    *a-posteriori* Kalman covariance. It ignores ``Qf`` and ``x0``: it is the rate of the
    infinite-horizon version of the task.

    Raises:
        MatrixError: V not positive definite, or ``(A, C)`` not detectable.
        RiccatiError: The dual DARE has no stabilising solution.
    """
    pb = problem
    K, P = dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)
    average = float(np.trace(P @ pb.W))
    if pb.fully_observed:
        return average
    Sigma = kalman_gain(pb.A, pb.C, pb.W, pb.V, context=pb.name or "LQProblem").Sigma_post
    return average + float(np.trace(Sigma @ K.T @ (pb.R + pb.B.T @ P @ pb.B) @ K))


def certainty_equivalence_cost(problem: LQProblem, L: ArrayLike) -> float:
    """Exact expected episode cost of ``u_k = -K_k xhat[k|k]`` with any filter-form observer.

    K_k are the LQ-optimal gains (those of ``LQR`` / ``LQG``); the observer is
    ``xhat[k|k] = xhat[k|k-1] + L_k (y_k - C xhat[k|k-1])``, ``xhat[k+1|k] = A xhat[k|k] + B u_k``,
    ``xhat[0|-1] = x0_mean``. Then
    ``E[J] = optimal full-information cost + sum_k tr(Sigma_post[k] K_k' G_k K_k)`` with the
    observer's error covariances (``error_covariances``). The time-varying Kalman gains give
    ``optimal_cost``; the regret of any other observer is
    ``sum_k tr((Sigma_post[k] - Sigma_kalman[k]) K_k' G_k K_k) >= 0``.

    Args:
        problem: An unsaturated ``LQProblem``.
        L: Stationary (n, p) or time-varying (T, n, p) **filter-form** observer gains.

    Returns:
        ``E[J]``; ``inf`` on an infinite-horizon task when a stationary L does not give a
        strictly stable error (``rho((I - L C) A) >= 1 - MARGINAL_RTOL``), since the cost of
        the infinite task diverges.

    Raises:
        ValueError: Malformed L or a saturated task.
    """
    pb = problem
    _no_saturation(pb, "certainty_equivalence_cost")
    gains = observer_gains(pb, L)
    if pb.infinite_horizon and np.ndim(L) == 2:
        if not is_strictly_stable((np.eye(pb.n) - gains[0] @ pb.C) @ pb.A)[0]:
            return float("inf")
    K, P = riccati_recursion(pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, pb.horizon)
    Sigma_post = error_covariances(pb, gains)[1]
    return _expected_cost(pb, P) + _estimation_penalty(pb, K, P, Sigma_post)


def linear_policy_cost(problem: LQProblem, K: ArrayLike) -> float:
    """Exact expected episode cost ``E[J]`` of the linear policy ``u = -K x``.

    Args:
        problem: A fully observed, unsaturated ``LQProblem``.
        K: Stationary gain (m, n) or time-varying gains (T, m, n), in physical input units.

    Returns:
        ``E[J]``; ``inf`` on an infinite-horizon task when a stationary K does not stabilise
        the plant strictly (``rho(A - BK) >= 1 - MARGINAL_RTOL``), since its cost over the
        infinite task diverges (or, for a marginally stable loop, grows without bound
        with the noise); the margin decides a marginal plant from its structure, the same way
        on every machine.

    Raises:
        ValueError: Malformed K, a partially observed problem, or a saturated task (where the
            env clips the input and a linear policy's cost has no closed form).
    """
    pb = problem
    _require_fully_observed(pb, "linear_policy_cost")
    _no_saturation(pb, "linear_policy_cost")
    gains = as_gains("K", K, pb.horizon, (pb.m, pb.n), context=pb.name)
    if pb.infinite_horizon and np.ndim(K) != 3:
        if not is_strictly_stable(pb.A - pb.B @ gains[0])[0]:
            return float("inf")
    P = policy_value_recursion(pb.A, pb.B, pb.Q, pb.R, pb.N, gains, pb.terminal_weight)
    with np.errstate(over="ignore", invalid="ignore"):
        cost = _expected_cost(pb, P)
    # a cost recursion that overflows (gains violently unstable over the episode) is an
    # infinite expected cost, not a NaN
    return cost if np.isfinite(cost) else float("inf")


def optimal_state_moments(problem: LQProblem) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Mean and variance of every state at steps ``k = 0..T`` under the optimal policy.

    The optimal policy is the one ``optimal_cost`` scores (the clipping of a saturated task
    ignored): ``u_k = -K_k x_k`` on a fully observed task, ``u_k = -K_k xhat[k|k]`` with the
    time-varying Kalman filter from ``(x0_mean, x0_cov)`` otherwise. With the prior error
    ``e_k = x_k - xhat[k|k-1]`` (``xhat[0|-1] = x0_mean``, so ``e_0 = x_0 - x0_mean``) and the
    filter-form gain ``L_k``, the pair ``(x_k, e_k)`` is linear Gaussian:

    ``x_{k+1} = A_K x_k + B K_k (I - L_k C) e_k - B K_k L_k v_k + w_k``,
    ``e_{k+1} = A (I - L_k C) e_k - A L_k v_k + w_k``,

    ``A_K = A - B K_k``; its mean is ``(A_K mu_k, 0)`` and its covariance follows the
    Lyapunov recursion of these matrices from ``[[Sigma_0, Sigma_0], [Sigma_0, Sigma_0]]``.
    On a fully observed task ``e = 0`` and it reduces to ``S_{k+1} = A_K S_k A_K' + W``.

    Returns:
        ``(mean, variance)``, each (T + 1, n): ``E[x_k]`` and ``Var[x_k]`` per state.
    """
    pb = problem
    n, T = pb.n, pb.horizon
    # the optimal gains, as optimal_cost takes them (stationary on an infinite task: Qf = P_inf)
    gains = riccati_recursion(pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, T)[0]
    mean, variance = np.empty((T + 1, n)), np.empty((T + 1, n))
    mu = pb.x0_mean.copy()
    if pb.fully_observed:
        S = pb.x0_cov.copy()
        for k in range(T):
            mean[k], variance[k] = mu, np.diag(S)
            A_K = pb.A - pb.B @ gains[k]
            mu = A_K @ mu
            S = A_K @ S @ A_K.T + pb.W
            S = 0.5 * (S + S.T)
    else:
        L = KalmanFilter(pb).L
        eye = np.eye(n)
        noise = np.block(
            [[pb.W, np.zeros((n, pb.p))], [np.zeros((pb.p, n)), pb.V]]
        )  # covariance of (w_k, v_k)
        S = np.block([[pb.x0_cov, pb.x0_cov], [pb.x0_cov, pb.x0_cov]])
        for k in range(T):
            mean[k], variance[k] = mu, np.diag(S)[:n]
            BK, update = pb.B @ gains[k], eye - L[k] @ pb.C
            F = np.block([[pb.A - BK, BK @ update], [np.zeros((n, n)), pb.A @ update]])
            G = np.block([[eye, -BK @ L[k]], [eye, -pb.A @ L[k]]])
            mu = (pb.A - BK) @ mu
            S = F @ S @ F.T + G @ noise @ G.T
            S = 0.5 * (S + S.T)
    mean[T], variance[T] = mu, np.diag(S)[:n]
    return mean, np.maximum(variance, 0.0)
