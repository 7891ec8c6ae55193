"""Structural tests: controllability and observability ranks, stabilisability and
detectability (PBH).

Tolerances: a singular value ``s`` counts as zero when ``s <= PBH_RTOL * max(1, ||M||_2)`` with
``PBH_RTOL = 1e-8``, and the PBH tests examine every eigenvalue with ``|lambda| >= 1 - PBH_RTOL``
(discrete) or ``Re(lambda) >= -PBH_RTOL`` (continuous), so marginal modes count as unstable.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from lqbench.lq.validation import as_matrix, as_square

PBH_RTOL = 1e-8


def _unstable_eigenvalues(A: NDArray, *, discrete: bool) -> NDArray[np.complex128]:
    lam = np.linalg.eigvals(A)
    if discrete:
        return lam[np.abs(lam) >= 1.0 - PBH_RTOL]
    return lam[lam.real >= -PBH_RTOL]


def uncontrollable_unstable_modes(
    A: NDArray, B: NDArray, *, discrete: bool = True
) -> NDArray[np.complex128]:
    """Eigenvalues of ``A`` outside the stability region that ``B`` cannot reach (PBH test).

    A mode ``lambda`` fails when ``rank [lambda I - A, B] < n``.

    Args:
        A: State matrix, shape (n, n).
        B: Input matrix, shape (n, m).
        discrete: Stability region is the open unit disc (True) or the open left half-plane.

    Returns:
        The failing eigenvalues; empty when ``(A, B)`` is stabilisable.
    """
    n = A.shape[0]

    def deficient(A_: NDArray, B_: NDArray, lam: complex) -> bool:
        scale = max(1.0, float(np.linalg.norm(np.hstack([A_, B_]), 2)))
        M = np.hstack([lam * np.eye(n) - A_, B_])
        return np.linalg.svd(M, compute_uv=False)[-1] <= PBH_RTOL * scale

    # Also test a balanced copy (diagonal similarity, unit-norm input columns): neither changes
    # the rank of [lambda I - A, B], and a mode counts as reachable when either copy shows
    # full rank, so neither a badly scaled model nor an extreme balancing looks deficient.
    with np.errstate(all="ignore"):
        _, (d, _) = scipy.linalg.matrix_balance(A, permute=False, separate=True)
        Ab = A * (1.0 / d)[:, None] * d[None, :]
        Bb = B / d[:, None]
        Bb = Bb / np.maximum(np.linalg.norm(Bb, axis=0), np.finfo(float).tiny)
    balanced_ok = np.isfinite(Ab).all() and np.isfinite(Bb).all()
    bad = [
        lam
        for lam in _unstable_eigenvalues(A, discrete=discrete)
        if deficient(A, B, lam) and (not balanced_ok or deficient(Ab, Bb, lam))
    ]
    return np.asarray(bad, dtype=np.complex128)


def is_stabilisable(A: ArrayLike, B: ArrayLike, *, discrete: bool = True) -> bool:
    """PBH test: every mode with ``|lambda| >= 1`` (or ``Re lambda >= 0``) is controllable.

    Raises:
        MatrixError: If A is not a finite square matrix or B has a different row count.
    """
    A = as_square("A", A)
    B = as_matrix("B", B, (A.shape[0], None))
    return uncontrollable_unstable_modes(A, B, discrete=discrete).size == 0


def is_detectable(A: ArrayLike, C: ArrayLike, *, discrete: bool = True) -> bool:
    """PBH test on the dual pair: ``(A, C)`` detectable iff ``(A', C')`` stabilisable.

    Raises:
        MatrixError: If A is not a finite square matrix or C has a different column count.
    """
    A = as_matrix("A", A)
    C = as_matrix("C", C, (None, A.shape[0]))
    return is_stabilisable(A.T, C.T, discrete=discrete)


def undetectable_modes(A: NDArray, C: NDArray) -> NDArray[np.complex128]:
    """Eigenvalues of ``A`` with ``|lambda| >= 1`` that ``C`` does not see (PBH on ``(A', C')``)."""
    return uncontrollable_unstable_modes(A.T, C.T, discrete=True)


def _pair(A: ArrayLike, B: ArrayLike, names: str = "AB") -> tuple[np.ndarray, np.ndarray]:
    A = as_square(names[0], A)
    return A, as_matrix(names[1], B, (A.shape[0], None))


def controllability_rank(A: ArrayLike, B: ArrayLike) -> int:
    """Numerical rank of ``[B, AB, ..., A^{n-1}B]`` (scaled column blocks, SVD threshold
    ``PBH_RTOL * max(1, sigma_max)``). Equals n iff ``(A, B)`` is controllable."""
    A, B = _pair(A, B)
    n = A.shape[0]
    blocks, block = [], B
    for _ in range(n):
        norm = np.linalg.norm(block, 2)
        blocks.append(block / norm if norm > 0 else block)
        block = A @ block
    s = np.linalg.svd(np.hstack(blocks), compute_uv=False)
    return int(np.sum(s > PBH_RTOL * max(1.0, s[0] if s.size else 0.0)))


def observability_rank(A: ArrayLike, C: ArrayLike) -> int:
    """Numerical rank of ``[C; CA; ...; CA^{n-1}]``; equals n iff ``(A, C)`` is observable."""
    A = as_matrix("A", A)
    C = as_matrix("C", C, (None, A.shape[0]))
    return controllability_rank(A.T, C.T)
