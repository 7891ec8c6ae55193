"""State observers of an ``LQProblem``: the Kalman filter (time-varying and steady state) and
any filter-form linear observer, batched over episodes, with their exact error covariances.

The estimation mathematics (gains, covariance recursion, the two gain forms) is in
``lqbench.lq.kalman``; this module binds it to a problem.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lqbench.envs import LQProblem
from lqbench.lq.kalman import (
    SteadyStateKalman,
    estimation_matrices,
    kalman_gain,
    kalman_recursion,
    require_detectable,
)
from lqbench.lq.validation import as_gains


def error_covariances(
    problem: LQProblem, L: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Error covariances of a (possibly non-optimal) observer with **filter-form** gains L.

    The observer ``xhat[k|k] = xhat[k|k-1] + L[k] (y[k] - C xhat[k|k-1])``,
    ``xhat[k+1|k] = A xhat[k|k] + B u[k]``, ``xhat[0|-1] = x0_mean`` has the error
    ``e[k] = x[k] - xhat[k|k]`` with mean 0 and covariance ``Sigma_post[k]`` from the Joseph
    update, whatever the inputs (they cancel in the error): ``kalman_recursion`` with these
    gains.

    Args:
        problem: The ``LQProblem``.
        L: Stationary gain (n, p) or time-varying gains (T, n, p), filter form.

    Returns:
        ``(Sigma_prior, Sigma_post)`` of shapes (T + 1, n, n) and (T, n, n).

    Raises:
        MatrixError: If L is malformed.
    """
    pb = problem
    _, Sigma_prior, Sigma_post = kalman_recursion(
        pb.A, pb.C, pb.W, pb.V, pb.x0_cov, pb.horizon, gains=observer_gains(pb, L), context=pb.name
    )
    return Sigma_prior, Sigma_post


def observer_gains(problem: LQProblem, L: ArrayLike) -> NDArray[np.float64]:
    """Filter-form gains L (n, p) or (T, n, p) as a validated, finite (T, n, p) array."""
    pb = problem
    return as_gains("L", L, pb.horizon, (pb.n, pb.p), context=pb.name)


class LinearObserver:
    """A certainty-equivalence state observer with **filter-form** gains, batched over episodes.

    ``xhat[0|-1] = x0_mean``, ``xhat[k|k] = xhat[k|k-1] + L[k] (y[k] - C xhat[k|k-1])``,
    ``xhat[k+1|k] = A xhat[k|k] + B u[k]``. Its estimation error does not depend on the inputs,
    so its covariances are exact for any gains (``error_covariances``).

    Args:
        problem: The ``LQProblem``.
        L: Stationary (n, p) or time-varying (T, n, p) filter-form gains.

    Attributes:
        L: (T, n, p) **filter-form** gains used at k = 0..T-1.
        Sigma_prior: (T + 1, n, n) a-priori error covariances, ``Sigma_prior[0] = x0_cov``.
        Sigma_post: (T, n, n) a-posteriori error covariances of ``x[k] - xhat[k|k]``.
        exact_state: True on a fully observed problem, where the estimate is ``y`` itself.
    """

    def __init__(self, problem: LQProblem, L: ArrayLike) -> None:
        if not isinstance(problem, LQProblem):
            raise TypeError(f"problem must be an LQProblem; found {type(problem).__name__}")
        self.problem = problem
        self.exact_state = problem.fully_observed
        self.L = observer_gains(problem, L)
        self.Sigma_prior, self.Sigma_post = error_covariances(problem, self.L)

    def initial_estimate(self, batch: int) -> NDArray[np.float64]:
        """``xhat[0|-1] = x0_mean`` for a batch, shape (batch, n)."""
        return np.tile(self.problem.x0_mean, (batch, 1))

    def measurement_update(
        self, x_prior: NDArray[np.float64], y: NDArray[np.float64], k: NDArray[np.int64]
    ) -> NDArray[np.float64]:
        """``xhat[k|k] = xhat[k|k-1] + L[k] (y[k] - C xhat[k|k-1])`` for a batch.

        Args:
            x_prior: (batch, n) a-priori estimates. y: (batch, p) measurements.
            k: (batch,) time indices (clipped to [0, T-1]).

        Returns:
            (batch, n) a-posteriori estimates; ``y`` itself on a fully observed problem
            (there ``L = I`` and ``C = I``, and skipping the arithmetic keeps LQG == LQR exact).
        """
        if self.exact_state:
            return np.array(y, dtype=np.float64)
        L = self.L[np.clip(k, 0, self.problem.horizon - 1)]
        innovation = y - x_prior @ self.problem.C.T
        return x_prior + np.einsum("bij,bj->bi", L, innovation)

    def time_update(
        self, x_post: NDArray[np.float64], u: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """``xhat[k+1|k] = A xhat[k|k] + B u[k]`` for a batch (physical inputs u, (batch, m))."""
        return x_post @ self.problem.A.T + u @ self.problem.B.T


class KalmanFilter(LinearObserver):
    """The Kalman filter of an ``LQProblem``, batched over episodes.

    By default the **time-varying** filter started from ``(x0_mean, x0_cov)``, the exact
    conditional mean ``E[x[k] | y[0..k], u[0..k-1]]`` on every task (also on infinite-horizon
    ones, where the optimal episode still starts from ``x0_cov``). With ``steady_state=True``
    the stationary gain is used from step 0, a slightly suboptimal estimator whose error
    covariances are still exact (``error_covariances``).

    A fully observed problem (``C = I``, ``V = 0``) needs no filter: the estimate is the
    measurement itself (``L = I``, ``Sigma_post = 0``).

    Args:
        problem: The ``LQProblem``; V must be positive definite unless the problem is fully
            observed, and on an infinite-horizon task (or with ``steady_state=True``) ``(A, C)``
            must be detectable, since otherwise the error covariance grows without bound.
        steady_state: Use the stationary filter-form gain at every step.

    Attributes:
        L: (T, n, p) **filter-form** gains used at k = 0..T-1.
        Sigma_prior: (T + 1, n, n) a-priori error covariances, ``Sigma_prior[0] = x0_cov``.
        Sigma_post: (T, n, n) a-posteriori error covariances of ``x[k] - xhat[k|k]``.

    Raises:
        TypeError: If ``problem`` is not an ``LQProblem``.
        MatrixError: V not positive definite, or ``(A, C)`` not detectable where it must be.
        RiccatiError: ``steady_state=True`` and the dual DARE has no stabilising solution.
    """

    def __init__(self, problem: LQProblem, *, steady_state: bool = False) -> None:
        if not isinstance(problem, LQProblem):
            raise TypeError(f"problem must be an LQProblem; found {type(problem).__name__}")
        pb = problem
        self.steady_state = bool(steady_state)
        self._stationary: SteadyStateKalman | None = None
        ctx = pb.name or "LQProblem"
        if pb.fully_observed:
            eye = np.eye(pb.n)
            self._stationary = SteadyStateKalman(eye, pb.A.copy(), pb.W.copy(), np.zeros_like(eye))
            super().__init__(pb, eye)
            return
        estimation_matrices(pb.A, pb.C, pb.W, pb.V, ctx)  # V positive definite, named errors
        if pb.infinite_horizon or self.steady_state:
            require_detectable(pb.A, pb.C, ctx)
        self.problem = pb
        if self.steady_state:
            super().__init__(pb, self.stationary.L)
        else:
            L = kalman_recursion(pb.A, pb.C, pb.W, pb.V, pb.x0_cov, pb.horizon, context=ctx)[0]
            super().__init__(pb, L)  # its Joseph recursion repeats kalman_recursion's covariances

    @property
    def stationary(self) -> SteadyStateKalman:
        """The steady-state filter (``kalman_gain``), computed on first use.

        Raises:
            MatrixError: ``(A, C)`` not detectable.
            RiccatiError: The dual DARE has no stabilising solution.
        """
        if self._stationary is None:
            pb = self.problem
            self._stationary = kalman_gain(pb.A, pb.C, pb.W, pb.V, context=pb.name or "LQProblem")
        return self._stationary
