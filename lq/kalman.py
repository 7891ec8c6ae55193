"""Discrete-time Kalman filtering: the steady-state filter, the covariance recursion of any
filter-form observer (the Kalman one by default), and the two gain forms.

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

from lqbench.lq.equations import RiccatiError
from lqbench.lq.riccati import stabilising_dare
from lqbench.lq.structure import undetectable_modes
from lqbench.lq.validation import MatrixError, as_gains, as_matrix, as_square, check_psd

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


def estimation_matrices(
    A: ArrayLike,
    C: ArrayLike,
    W: ArrayLike,
    V: ArrayLike,
    context: str = "",
    *,
    kalman: bool = True,
) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Validated ``(A, C, W, V)``; V positive semidefinite, and positive definite for the
    Kalman gain (``kalman``: ``S = C Sigma C' + V`` is inverted)."""
    A = as_square("A", A, context=context)
    n = A.shape[0]
    C = as_matrix("C", C, (None, n), context=context)
    p = C.shape[0]
    W = check_psd("W", as_matrix("W", W, (n, n), context=context), context=context)
    V = as_matrix("V", V, (p, p), context=context)
    if not kalman:
        return A, C, W, check_psd("V", V, context=context)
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


def require_detectable(A: NDArray, C: NDArray, context: str) -> None:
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

    ``Sigma_prior`` the stabilising solution of the dual DARE ``(A', C', W, V)``, filter-form
    ``L = Sigma_prior C' S^-1`` with ``S = C Sigma_prior C' + V``, predictor-form ``Lp = A L``
    and the a-posteriori covariance.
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
    A, C, W, V = estimation_matrices(A, C, W, V, context)
    require_detectable(A, C, context)
    try:
        # the filter's DARE needs no cost detectability: an unstable mode the noise does not
        # excite is still estimated, and the stabilising solution is the filter's limit
        Sigma_prior = stabilising_dare(A.T, C.T, W, V)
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
    gains: ArrayLike | None = None,
    context: str = "",
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Error covariances of a filter-form observer over ``steps`` measurement updates, from
    ``Sigma_prior[0] = Sigma0``; by default the time-varying Kalman filter (the exact optimum).

    For k = 0, ..., steps-1: the gain ``L[k]`` is ``gains[k]`` or, by default, the Kalman gain
    ``Sigma_prior[k] C' (C Sigma_prior[k] C' + V)^-1`` (**filter form**); ``Sigma_post[k]`` by
    the Joseph update (valid for any gain); ``Sigma_prior[k+1] = A Sigma_post[k] A' + W``.
    The error of such an observer does not depend on the inputs, so these covariances are exact
    whatever the policy.

    Args:
        A: (n, n). C: (p, n). W: (n, n) PSD. V: (p, p) PSD, positive definite for the Kalman
            gains.
        Sigma0: (n, n) PSD covariance of ``x[0]`` (``x0_cov``).
        steps: Number of measurement updates (the horizon T).
        gains: Optional stationary (n, p) or time-varying (steps, n, p) filter-form gains.
        context: Owner named in error messages.

    Returns:
        ``(L, Sigma_prior, Sigma_post)`` of shapes (steps, n, p), (steps + 1, n, n) and
        (steps, n, n); ``L`` is the **filter-form** gain (``predictor_gain(A, L[k])`` gives the
        predictor form).

    Raises:
        MatrixError: Malformed matrices or gains, or V not positive definite for the Kalman
            gains.
    """
    A, C, W, V = estimation_matrices(A, C, W, V, context, kalman=gains is None)
    n, p = A.shape[0], C.shape[0]
    Sigma0 = check_psd(
        "x0_cov", as_matrix("x0_cov", Sigma0, (n, n), context=context), context=context
    )
    L = None if gains is None else as_gains("L", gains, steps, (n, p), context=context)
    L_out = np.empty((steps, n, p))
    Sigma_prior = np.empty((steps + 1, n, n))
    Sigma_post = np.empty((steps, n, n))
    Sigma_prior[0] = Sigma0
    for k in range(steps):
        if L is None:
            L_out[k], Sigma_post[k] = _measurement_update(Sigma_prior[k], C, V)
        else:
            L_out[k] = L[k]
            Sigma_post[k] = joseph_update(Sigma_prior[k], L[k], C, V)
        S = A @ Sigma_post[k] @ A.T + W
        Sigma_prior[k + 1] = 0.5 * (S + S.T)
    return L_out, Sigma_prior, Sigma_post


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
