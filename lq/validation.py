"""The one validation helper for matrices: every message names the argument, the expectation
and what was found, so a user never sees a traceback from deep inside numpy."""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import lapack

#: Relative tolerance for symmetry and semidefiniteness checks:
#: ``|M - M'| <= SYM_RTOL * max(1, |M|)`` and ``eig_min(M) >= -PSD_RTOL * max(1, |M|)``.
SYM_RTOL = 1e-10
PSD_RTOL = 1e-10
#: ``psd_factor`` treats a PSD matrix as singular when its smallest eigenvalue is at most this
#: times its largest. Above it the Cholesky factor moves by at most about
#: ``eps / sqrt(FACTOR_RTOL) ~ 1e-11`` (relative) under rounding of the matrix; below it the
#: eigenvalues set to zero change the covariance by at most this much, relatively.
FACTOR_RTOL = 1e-10


class MatrixError(ValueError):
    """A matrix argument has the wrong shape, is not finite, or lacks a required property."""


def as_matrix(
    name: str,
    value: ArrayLike,
    shape: tuple[int | None, int | None] | None = None,
    *,
    context: str = "",
) -> NDArray[np.float64]:
    """Convert ``value`` to a finite 2-D float64 array, optionally of a given shape.

    Args:
        name: The argument's name, used in error messages.
        value: Anything numpy can turn into a 2-D array (a scalar becomes 1x1, a vector a column).
        shape: Expected ``(rows, cols)``; ``None`` in either place accepts any size.
        context: Optional owner of the argument (e.g. the problem name) for messages.

    Returns:
        The matrix as a new float64 array.

    Raises:
        MatrixError: If the value is not numeric, empty, not finite, or not of the expected
            shape.
    """
    where = f" of {context}" if context else ""
    try:
        is_complex = np.iscomplexobj(value)
    except (TypeError, ValueError):  # a ragged sequence: the conversion below says so
        is_complex = False
    if is_complex:
        raise MatrixError(f"{name}{where} must be real; found complex entries")
    try:
        M = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise MatrixError(
            f"{name}{where} must be a numeric matrix; found {type(value).__name__}: {exc}"
        ) from None
    if M.ndim == 0:
        M = M.reshape(1, 1)
    elif M.ndim == 1:
        M = M.reshape(-1, 1)
    elif M.ndim != 2:
        raise MatrixError(f"{name}{where} must be a 2-D matrix; found an array of shape {M.shape}")
    if M.size == 0:
        raise MatrixError(f"{name}{where} must have at least one entry; found shape {M.shape}")
    if not all_finite(M):
        raise MatrixError(f"{name}{where} must be finite; found NaN or inf entries")
    if shape is not None:
        rows, cols = shape
        if (rows is not None and M.shape[0] != rows) or (cols is not None and M.shape[1] != cols):
            want = f"({'any' if rows is None else rows}, {'any' if cols is None else cols})"
            raise MatrixError(f"{name}{where} must have shape {want}; found shape {M.shape}")
    return M


def as_square(name: str, value: ArrayLike, *, context: str = "") -> NDArray[np.float64]:
    """``as_matrix`` for a square matrix: its row count fixes the size, and a non-square one
    raises the same ``MatrixError`` as ``as_matrix(name, value, (n, n))``."""
    M = as_matrix(name, value, context=context)
    if M.shape[0] != M.shape[1]:
        as_matrix(name, M, (M.shape[0], M.shape[0]), context=context)  # raises, naming (n, n)
    return M


# One small matrix at a time, LAPACK's drivers are called directly: the same routines as
# ``np.linalg`` without its per-call overhead, which dominates a whole Riccati solve at small n
# (``gesv`` costs about 1 us against 4 us for ``np.linalg.solve`` on a 4 x 4 system, ``geev``
# 3 us against 9 us, ``potrf`` 0.3 us against 3 us). Beyond ``LAPACK_MAX_N`` np.linalg is used:
# SciPy's LAPACK runs on its own OpenBLAS, whose threads then contend with numpy's (a 100-state
# DARE alternating between the two ran 6x slower).
LAPACK_MAX_N = 16


def all_finite(M: NDArray[np.float64]) -> bool:
    """Whether every entry of the float array ``M`` is finite. The sum of squares decides in one
    cheap call unless it overflows (entries beyond about 1e154), when the entries are checked."""
    return math.isfinite(np.vdot(M, M)) or bool(np.isfinite(M).all())


@functools.cache
def identity(n: int) -> NDArray[np.float64]:
    """The ``n x n`` identity, built once and read-only (``np.eye`` costs as much to call as a
    4 x 4 product)."""
    eye = np.eye(n)
    eye.setflags(write=False)
    return eye


def is_positive_definite(M: NDArray[np.float64]) -> bool:
    """Whether the symmetric float64 ``M`` has a Cholesky factorisation (LAPACK ``potrf``)."""
    if M.shape[0] > LAPACK_MAX_N:
        try:
            np.linalg.cholesky(M)
        except np.linalg.LinAlgError:
            return False
        return True
    return lapack.dpotrf(M, clean=0)[1] == 0


def check_symmetric(name: str, M: NDArray[np.float64], *, context: str = "") -> NDArray:
    """Return the symmetric part of ``M`` after checking that ``M`` is symmetric.

    Raises:
        MatrixError: If ``M`` is not square or ``|M - M'|`` exceeds ``SYM_RTOL * max(1, |M|)``.
    """
    where = f" of {context}" if context else ""
    if M.shape[0] != M.shape[1]:
        raise MatrixError(f"{name}{where} must be square; found shape {M.shape}")
    if not M.size:
        return M
    if (M == M.T).all():  # exactly symmetric (the usual case): M is its own symmetric part
        return M
    asym = float(abs(M - M.T).max())
    if asym > SYM_RTOL * max(1.0, float(abs(M).max())):
        raise MatrixError(
            f"{name}{where} must be symmetric; found max |{name} - {name}'| = {asym:.3g}"
        )
    return 0.5 * (M + M.T)


def check_psd(
    name: str, M: NDArray[np.float64], *, strict: bool = False, context: str = ""
) -> NDArray[np.float64]:
    """Check that a symmetric matrix is positive semidefinite (or definite when ``strict``).

    Returns:
        The symmetrised matrix.

    Raises:
        MatrixError: If ``M`` is not symmetric, or its smallest eigenvalue is negative beyond
            ``PSD_RTOL * max(1, |M|)`` (or not positive, when ``strict``).
    """
    where = f" of {context}" if context else ""
    M = check_symmetric(name, M, context=context)
    if M.size == 0:
        return M
    scale = max(1.0, float(abs(M).max()))
    shift = PSD_RTOL * scale * (-1.0 if strict else 1.0)
    # fast path: a Cholesky factorisation certifies the eigenvalue bound
    if is_positive_definite(M + shift * identity(M.shape[0])):
        return M
    eig_min = float(np.linalg.eigvalsh(M)[0])
    if strict and eig_min <= PSD_RTOL * scale:
        raise MatrixError(
            f"{name}{where} must be positive definite; found smallest eigenvalue {eig_min:.3g}"
        )
    if eig_min < -PSD_RTOL * scale:
        raise MatrixError(
            f"{name}{where} must be positive semidefinite; found smallest eigenvalue {eig_min:.3g}"
        )
    return M


def psd_factor(M: NDArray[np.float64]) -> NDArray[np.float64]:
    """The canonical factor ``L`` with ``L @ L.T == M`` of a symmetric PSD matrix: unique given
    ``M``, so that another LAPACK or BLAS changes it only by rounding.

    * Positive definite (smallest eigenvalue above ``FACTOR_RTOL`` times the largest): the
      Cholesky factor, lower triangular with a positive diagonal, the only such factor.
    * Singular (or numerically so): the principal square root ``M^1/2 = V sqrt(D) V'``, the
      only symmetric PSD factor; eigenvalues below ``FACTOR_RTOL`` times the largest are set to
      zero exactly, so that the arbitrary basis an eigensolver picks for the null space (or any
      repeated eigenvalue) cancels out of the sum; a zero row and column of ``M`` (a
      coordinate without noise) is exactly zero in it.

    An eigendecomposition factor ``V sqrt(D)`` is *not* unique: with repeated eigenvalues (a
    noise covariance ``sigma^2 I`` on several states) every rotation of the eigenvectors is
    valid, and another machine's LAPACK picks another one, so the same standard normals give
    other noise.

    Args:
        M: (n, n) symmetric positive semidefinite (validated by the caller).

    Returns:
        (n, n) factor, float64.
    """
    M = np.asarray(M, dtype=np.float64)
    n = M.shape[0]
    if n == 0 or not M.any():
        return np.zeros_like(M)
    eigval = np.linalg.eigvalsh(M)
    if eigval[0] > FACTOR_RTOL * eigval[-1]:
        return np.linalg.cholesky(M)
    eigval, eigvec = np.linalg.eigh(M)
    root = np.where(eigval > FACTOR_RTOL * eigval[-1], np.sqrt(np.clip(eigval, 0.0, None)), 0.0)
    S = (eigvec * root) @ eigvec.T
    S = 0.5 * (S + S.T)
    # a coordinate of zero variance (a zero row and column of M) has a zero row and column in
    # M^1/2; the sum leaves rounding there (about 1e-17), which would give it noise
    null = ~M.any(axis=0)
    S[null, :] = 0.0
    S[:, null] = 0.0
    return S


def lq_matrices(
    A: ArrayLike,
    B: ArrayLike,
    Q: ArrayLike,
    R: ArrayLike,
    N: ArrayLike | None,
    *,
    strict_R: bool = True,
) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
    """Validated ``(A, B, Q, R, N)`` of a Riccati equation: A square (n, n), B (n, m), Q
    symmetric (n, n) (it may be indefinite), R (m, m) positive definite, or only semidefinite
    when not ``strict_R`` (the DARE needs ``R + B'PB`` positive definite, checked on the
    solution), N (n, m), zero when None.

    Raises:
        MatrixError: Naming the matrix, what was expected and what was found.
    """
    A = as_square("A", A)
    n = A.shape[0]
    B = as_matrix("B", B, (n, None))
    m = B.shape[1]
    Q = check_symmetric("Q", as_matrix("Q", Q, (n, n)))
    R = check_psd("R", as_matrix("R", R, (m, m)), strict=strict_R)
    N = np.zeros((n, m)) if N is None else as_matrix("N", N, (n, m))
    return A, B, Q, R, N


def real_array(value: Any, what: str) -> NDArray[np.float64]:
    """``value`` as a float64 array; complex or non-numeric input is refused, never cast.

    Raises:
        ValueError: Starting with ``what`` (the owner and the argument), saying what was found.
    """
    try:
        if np.iscomplexobj(value):
            raise ValueError(f"{what} must be real; found complex entries")
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        if str(exc).startswith(what):
            raise
        raise ValueError(f"{what} must be numeric; found {type(value).__name__}: {exc}") from None


def as_gains(
    name: str,
    value: ArrayLike,
    horizon: int,
    shape: tuple[int, int],
    *,
    context: str = "",
) -> NDArray[np.float64]:
    """A stationary gain ``(rows, cols)`` or time-varying gains ``(horizon, rows, cols)`` as a
    finite ``(horizon, rows, cols)`` array (a stationary gain is broadcast, not copied).

    Args:
        name: The argument's name (``K``, ``L``), used in error messages.
        value: The gain(s).
        horizon: Number of steps T.
        shape: ``(rows, cols)`` of one gain.
        context: Optional owner (e.g. the problem name) for messages.

    Raises:
        MatrixError: Naming the argument, the expected shape and the one found.
    """
    arr = np.asarray(value, dtype=np.float64) if not isinstance(value, np.ndarray) else value
    if np.ndim(arr) == 3:
        arr = np.asarray(arr, dtype=np.float64)
        if arr.shape != (horizon, *shape) or not np.all(np.isfinite(arr)):
            where = f" of {context}" if context else ""
            raise MatrixError(
                f"time-varying {name}{where} must be finite with shape (T, {shape[0]}, "
                f"{shape[1]}) = ({horizon}, {shape[0]}, {shape[1]}); found shape {arr.shape}"
                + ("" if arr.shape != (horizon, *shape) else " with non-finite entries")
            )
        return arr
    return np.broadcast_to(as_matrix(name, arr, shape, context=context), (horizon, *shape))
