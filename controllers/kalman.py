"""Discrete-time Kalman filter of an ``LQProblem``: time-varying and steady state.

Model (``LQProblem``, process and sensor noise independent)::

    x[k+1] = A x[k] + B u[k] + w[k],   w ~ N(0, W)
    y[k]   = C x[k] + v[k],            v ~ N(0, V),      x[0] ~ N(x0_mean, x0_cov)

and ``y[k]`` is observed at step k before acting. Two estimates and two covariances matter:

* a-priori ``xhat[k|k-1]`` with ``Sigma_prior[k] = Cov(x[k] - xhat[k|k-1])``
  (``xhat[0|-1] = x0_mean``, ``Sigma_prior[0] = x0_cov``);
* a-posteriori ``xhat[k|k]`` (uses ``y[k]``) with ``Sigma_post[k] = Cov(x[k] - xhat[k|k])``.

A gain comes in one of two forms, and every function here says which:

* **filter form** ``L`` (measurement update, the one LQG control needs because u[k] uses y[k])::

      xhat[k|k]   = xhat[k|k-1] + L (y[k] - C xhat[k|k-1]),    L = Sigma_prior C' S^-1
      xhat[k+1|k] = A xhat[k|k] + B u[k],                       S = C Sigma_prior C' + V

* **predictor form** ``Lp = A L`` (one-step predictor; python-control's ``dlqe`` returns this one:
  ``control.dlqe(A, G, C, QN, RN)`` solves the dual DARE and gives ``Lp = A P C'(C P C' + RN)^-1``
  with ``P = Sigma_prior``)::

      xhat[k+1|k] = A xhat[k|k-1] + B u[k] + Lp (y[k] - C xhat[k|k-1])

``predictor_gain`` and ``filter_gain`` convert between them. With correlated noise
(``E[w v'] != 0``) ``Lp != A L``; ``LQProblem`` has none, so the conversion is exact here.

Covariances (Joseph form, valid for any gain, PSD in floating point)::

    Sigma_post  = (I - L C) Sigma_prior (I - L C)' + L V L'
    Sigma_prior[k+1] = A Sigma_post[k] A' + W

With the optimal ``L`` the first is ``Sigma_prior - Sigma_prior C' S^-1 C Sigma_prior``. The steady
state ``Sigma_prior`` is the stabilising solution of the dual DARE
``S = A S A' - A S C'(C S C' + V)^-1 C S A' + W``, i.e. ``solve_dare(A', C', W, V)``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lqbench.controllers.riccati import solve_dare
from lqbench.envs import LQProblem
from lqbench.envs.linalg import RiccatiError, uncontrollable_unstable_modes
from lqbench.envs.validation import MatrixError, as_matrix, as_square, check_psd

#: Relative tolerance of ``filter_gain``'s invertibility test on ``A``: ``1 / cond(A)`` below it
#: means ``A`` is numerically singular and the predictor gain does not determine ``L``.
SINGULAR_RTOL = 1e-12


class SteadyStateKalman(NamedTuple):
    """Stationary Kalman filter.

    Attributes:
        L: (n, p) **filter-form** gain, ``xhat[k|k] = xhat[k|k-1] + L (y[k] - C xhat[k|k-1])``.
        L_predictor: (n, p) **predictor-form** gain ``A L`` (what ``control.dlqe`` returns).
        Sigma_prior: (n, n) a-priori error covariance, the stabilising dual-DARE solution.
        Sigma_post: (n, n) a-posteriori error covariance
            ``Sigma_prior - Sigma_prior C'(C Sigma_prior C' + V)^-1 C Sigma_prior``.
    """

    L: NDArray[np.float64]
    L_predictor: NDArray[np.float64]
    Sigma_prior: NDArray[np.float64]
    Sigma_post: NDArray[np.float64]


def _estimation_matrices(
    A: ArrayLike, C: ArrayLike, W: ArrayLike, V: ArrayLike, context: str = ""
) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Validated ``(A, C, W, V)``; V must be positive definite (S = C Sigma C' + V inverted)."""
    A = as_matrix("A", A, context=context)
    n = A.shape[0]
    A = as_matrix("A", A, (n, n), context=context)
    C = as_matrix("C", C, (None, n), context=context)
    p = C.shape[0]
    W = check_psd("W", as_matrix("W", W, (n, n), context=context), context=context)
    V = as_matrix("V", V, (p, p), context=context)
    try:
        V = check_psd("V", V, strict=True, context=context)
    except MatrixError as exc:
        raise MatrixError(
            f"{exc} (the Kalman filter inverts C Sigma C' + V; a noise-free output needs a "
            "reduced-order observer, which lqbench does not provide)"
        ) from None
    return A, C, W, V


def _measurement_update(
    Sigma_prior: NDArray, C: NDArray, V: NDArray
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Filter-form gain ``L = Sigma_prior C' (C Sigma_prior C' + V)^-1`` and ``Sigma_post``."""
    S = C @ Sigma_prior @ C.T + V
    L = np.linalg.solve(S, C @ Sigma_prior).T
    return L, joseph_update(Sigma_prior, L, C, V)


def joseph_update(Sigma_prior: NDArray, L: NDArray, C: NDArray, V: NDArray) -> NDArray[np.float64]:
    """A-posteriori error covariance of the update with **filter-form** gain L (any L).

    ``Sigma_post = (I - L C) Sigma_prior (I - L C)' + L V L'``, symmetrised.
    """
    IKC = np.eye(Sigma_prior.shape[0]) - L @ C
    S = IKC @ Sigma_prior @ IKC.T + L @ V @ L.T
    return 0.5 * (S + S.T)


def undetectable_modes(A: NDArray, C: NDArray) -> NDArray[np.complex128]:
    """Eigenvalues of ``A`` with ``|lambda| >= 1`` that ``C`` does not see (PBH on ``(A', C')``)."""
    return uncontrollable_unstable_modes(A.T, C.T, discrete=True)


def _require_detectable(A: NDArray, C: NDArray, context: str) -> None:
    bad = undetectable_modes(A, C)
    if bad.size:
        where = f" of {context}" if context else ""
        raise MatrixError(
            f"(A, C){where} must be detectable for a steady-state Kalman filter; found "
            f"unobservable modes with |lambda| >= 1 at {np.round(bad, 6)} (measure them in C)"
        )


def kalman_gain(
    A: ArrayLike, C: ArrayLike, W: ArrayLike, V: ArrayLike, *, context: str = ""
) -> SteadyStateKalman:
    """Steady-state Kalman filter through the DARE of the dual problem.

    ``Sigma_prior = solve_dare(A', C', W, V)``, filter-form ``L = Sigma_prior C' S^-1`` with
    ``S = C Sigma_prior C' + V``, predictor-form ``Lp = A L`` and the a-posteriori covariance.
    ``A - Lp C`` (equivalently ``(I - L C) A``) is stable.

    Args:
        A: (n, n) state matrix. C: (p, n) output matrix.
        W: (n, n) PSD process-noise covariance. V: (p, p) positive definite sensor covariance.
        context: Owner named in error messages (e.g. the problem name).

    Returns:
        ``SteadyStateKalman(L, L_predictor, Sigma_prior, Sigma_post)``; ``L`` is the
        **filter-form** gain, ``L_predictor`` the **predictor-form** one (``control.dlqe``'s).

    Raises:
        MatrixError: Malformed matrices, V not positive definite, or ``(A, C)`` not detectable.
        RiccatiError: The dual DARE has no stabilising solution (e.g. ``W = 0`` with a mode
            on the unit circle: the covariance then tends to 0 but no stationary filter exists).
    """
    A, C, W, V = _estimation_matrices(A, C, W, V, context)
    _require_detectable(A, C, context)
    try:
        Sigma_prior = solve_dare(A.T, C.T, W, V)
    except RiccatiError as exc:
        where = f" of {context}" if context else ""
        raise RiccatiError(
            f"steady-state Kalman filter{where}: the dual DARE (A', C', W, V) has no "
            f"stabilising solution: {exc}"
        ) from None
    L, Sigma_post = _measurement_update(Sigma_prior, C, V)
    return SteadyStateKalman(L, A @ L, Sigma_prior, Sigma_post)


def kalman_recursion(
    A: ArrayLike,
    C: ArrayLike,
    W: ArrayLike,
    V: ArrayLike,
    Sigma0: ArrayLike,
    steps: int,
    *,
    context: str = "",
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Time-varying Kalman filter from ``Sigma_prior[0] = Sigma0`` (the exact optimum).

    For k = 0, ..., steps-1: ``L[k] = Sigma_prior[k] C' (C Sigma_prior[k] C' + V)^-1``
    (**filter form**), ``Sigma_post[k]`` by the Joseph update, and
    ``Sigma_prior[k+1] = A Sigma_post[k] A' + W``.

    Args:
        A: (n, n). C: (p, n). W: (n, n) PSD. V: (p, p) positive definite.
        Sigma0: (n, n) PSD covariance of ``x[0]`` (``x0_cov``).
        steps: Number of measurement updates (the horizon T).
        context: Owner named in error messages.

    Returns:
        ``(L, Sigma_prior, Sigma_post)`` of shapes (steps, n, p), (steps + 1, n, n) and
        (steps, n, n); ``L`` is the **filter-form** gain (``predictor_gain(A, L[k])`` gives the
        predictor form).

    Raises:
        MatrixError: Malformed matrices or V not positive definite.
    """
    A, C, W, V = _estimation_matrices(A, C, W, V, context)
    n, p = A.shape[0], C.shape[0]
    Sigma0 = check_psd("x0_cov", as_matrix("x0_cov", Sigma0, (n, n), context=context))
    L = np.empty((steps, n, p))
    Sigma_prior = np.empty((steps + 1, n, n))
    Sigma_post = np.empty((steps, n, n))
    Sigma_prior[0] = Sigma0
    for k in range(steps):
        L[k], Sigma_post[k] = _measurement_update(Sigma_prior[k], C, V)
        S = A @ Sigma_post[k] @ A.T + W
        Sigma_prior[k + 1] = 0.5 * (S + S.T)
    return L, Sigma_prior, Sigma_post


def error_covariances(
    problem: LQProblem, L: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Error covariances of a (possibly non-optimal) observer with **filter-form** gains L.

    The observer ``xhat[k|k] = xhat[k|k-1] + L[k] (y[k] - C xhat[k|k-1])``,
    ``xhat[k+1|k] = A xhat[k|k] + B u[k]``, ``xhat[0|-1] = x0_mean`` has the error
    ``e[k] = x[k] - xhat[k|k]`` with mean 0 and covariance ``Sigma_post[k]`` from the Joseph
    update, whatever the inputs (they cancel in the error).

    Args:
        problem: The ``LQProblem``.
        L: Stationary gain (n, p) or time-varying gains (T, n, p), filter form.

    Returns:
        ``(Sigma_prior, Sigma_post)`` of shapes (T + 1, n, n) and (T, n, n).

    Raises:
        MatrixError: If L is malformed.
    """
    pb = problem
    gains = observer_gains(pb, L)
    Sigma_prior = np.empty((pb.horizon + 1, pb.n, pb.n))
    Sigma_post = np.empty((pb.horizon, pb.n, pb.n))
    Sigma_prior[0] = pb.x0_cov
    for k in range(pb.horizon):
        Sigma_post[k] = joseph_update(Sigma_prior[k], gains[k], pb.C, pb.V)
        S = pb.A @ Sigma_post[k] @ pb.A.T + pb.W
        Sigma_prior[k + 1] = 0.5 * (S + S.T)
    return Sigma_prior, Sigma_post


def observer_gains(problem: LQProblem, L: ArrayLike) -> NDArray[np.float64]:
    """Filter-form gains L (n, p) or (T, n, p) as a validated, finite (T, n, p) array."""
    pb = problem
    L_arr = np.asarray(L, dtype=np.float64)
    if L_arr.ndim == 3:
        if L_arr.shape != (pb.horizon, pb.n, pb.p) or not np.all(np.isfinite(L_arr)):
            raise MatrixError(
                f"time-varying L must be finite with shape (T, n, p) = "
                f"({pb.horizon}, {pb.n}, {pb.p}); found shape {L_arr.shape}"
            )
        return L_arr
    L_arr = as_matrix("L", L_arr, (pb.n, pb.p), context=pb.name)
    return np.broadcast_to(L_arr, (pb.horizon, pb.n, pb.p))


def predictor_gain(A: ArrayLike, L: ArrayLike) -> NDArray[np.float64]:
    """Convert a **filter-form** gain to the **predictor form**: ``Lp = A L``.

    Exact when process and sensor noise are independent (as in ``LQProblem``).

    Args:
        A: (n, n) state matrix. L: (n, p) filter-form gain.

    Returns:
        (n, p) predictor-form gain, as returned by ``control.dlqe``.
    """
    A = as_square("A", A)
    return A @ as_matrix("L", L, (A.shape[0], None))


def filter_gain(A: ArrayLike, L_predictor: ArrayLike) -> NDArray[np.float64]:
    """Convert a **predictor-form** gain (e.g. ``control.dlqe``'s) to the **filter form**.

    ``L = A^-1 Lp``. When A is singular the predictor gain does not determine L; compute it
    from the a-priori covariance instead, ``L = P C' (C P C' + V)^-1`` (P: ``dlqe``'s second
    output).

    Args:
        A: (n, n) invertible state matrix. L_predictor: (n, p) predictor-form gain.

    Returns:
        (n, p) filter-form gain.

    Raises:
        MatrixError: If A is (numerically) singular or the shapes do not match.
    """
    A = as_square("A", A)
    Lp = as_matrix("L_predictor", L_predictor, (A.shape[0], None))
    s = np.linalg.svd(A, compute_uv=False)
    if s[-1] <= SINGULAR_RTOL * max(s[0], np.finfo(float).tiny):
        raise MatrixError(
            f"A must be invertible to convert a predictor-form gain to the filter form; found "
            f"smallest singular value {s[-1]:.3g} (use L = P C' (C P C' + V)^-1 instead)"
        )
    return np.linalg.solve(A, Lp)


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
        _estimation_matrices(pb.A, pb.C, pb.W, pb.V, ctx)  # V positive definite, named errors
        if pb.infinite_horizon or self.steady_state:
            _require_detectable(pb.A, pb.C, ctx)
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
