"""Linear-algebra primitives the problem object needs: PBH tests and a verified stabilising
DARE solution.

They live in ``lqbench.envs`` because ``LQProblem`` validates stabilisability and needs the
infinite-horizon terminal value ``P_inf`` (``envs`` never imports ``controllers``);
``lqbench.controllers`` builds its solver family on top of them.

Tolerances:
    * PBH rank tests treat a singular value ``s`` as zero when
      ``s <= PBH_RTOL * max(1, ||[A, B]||_2)``, and examine every eigenvalue with
      ``|lambda| >= 1 - PBH_RTOL`` (discrete) or ``Re(lambda) >= -PBH_RTOL`` (continuous), so
      marginal modes count as unstable.
    * A DARE solution is accepted when it is symmetric, the closed loop has spectral radius
      ``< 1 - STABILITY_MARGIN`` and the relative residual (below) is at most ``RESIDUAL_RTOL``.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

PBH_RTOL = 1e-8
RESIDUAL_RTOL = 1e-8
STABILITY_MARGIN = 1e-12


class RiccatiError(ValueError):
    """The Riccati equation has no (verifiable) stabilising solution; the message says why."""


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
    scale = max(1.0, float(np.linalg.norm(np.hstack([A, B]), 2)))
    bad = [
        lam
        for lam in _unstable_eigenvalues(A, discrete=discrete)
        if np.linalg.svd(np.hstack([lam * np.eye(n) - A, B]), compute_uv=False)[-1]
        <= PBH_RTOL * scale
    ]
    return np.asarray(bad, dtype=np.complex128)


def is_stabilisable(A: NDArray, B: NDArray, *, discrete: bool = True) -> bool:
    """PBH test: every mode with ``|lambda| >= 1`` (or ``Re lambda >= 0``) is controllable."""
    return uncontrollable_unstable_modes(A, B, discrete=discrete).size == 0


def is_detectable(A: NDArray, C: NDArray, *, discrete: bool = True) -> bool:
    """PBH test on the dual pair: ``(A, C)`` detectable iff ``(A', C')`` stabilisable."""
    return is_stabilisable(A.T, C.T, discrete=discrete)


def dare_residual(P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray) -> float:
    """Relative residual of the DARE
    ``P = A'PA - (A'PB + N)(R + B'PB)^{-1}(B'PA + N') + Q``.

    Returns:
        ``||res||_F / (||Q||_F + ||A'PA||_F + ||P||_F + ||G||_F)`` where ``G`` is the gain term,
        a scale-free measure that is about machine precision for a backward-stable solution.
    """
    APA = A.T @ P @ A
    S = A.T @ P @ B + N
    G = S @ np.linalg.solve(R + B.T @ P @ B, S.T)
    res = APA - G + Q - P
    scale = sum(np.linalg.norm(M) for M in (Q, APA, P, G))
    return float(np.linalg.norm(res) / max(scale, np.finfo(float).tiny))


def dare_gain(P: NDArray, A: NDArray, B: NDArray, R: NDArray, N: NDArray) -> NDArray[np.float64]:
    """The optimal gain ``K = (R + B'PB)^{-1}(B'PA + N')`` for ``u = -K x``."""
    return np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A + N.T)


def verify_dare(
    P: NDArray, A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> NDArray[np.float64]:
    """Check that ``P`` is the stabilising DARE solution and return it symmetrised.

    Raises:
        RiccatiError: If ``P`` is not finite or symmetric, the residual exceeds
            ``RESIDUAL_RTOL`` (the value is given), or the closed loop is not stable.
    """
    if not np.all(np.isfinite(P)):
        raise RiccatiError("DARE solution is not finite")
    asym = float(np.max(np.abs(P - P.T))) / max(1.0, float(np.max(np.abs(P))))
    if asym > 1e-8:
        raise RiccatiError(f"DARE solution is not symmetric (relative asymmetry {asym:.3g})")
    P = 0.5 * (P + P.T)
    residual = dare_residual(P, A, B, Q, R, N)
    if residual > RESIDUAL_RTOL:
        raise RiccatiError(
            f"DARE residual too large: relative residual {residual:.3g} > {RESIDUAL_RTOL:g}"
        )
    rho = float(np.max(np.abs(np.linalg.eigvals(A - B @ dare_gain(P, A, B, R, N)))))
    if rho >= 1.0 - STABILITY_MARGIN:
        raise RiccatiError(
            f"closed-loop spectral radius {rho:.12g} is not below 1: the solution is not "
            "stabilising (closed-loop eigenvalues on or outside the unit circle)"
        )
    return P


def stabilising_dare(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray | None = None
) -> NDArray[np.float64]:
    """Stabilising solution of the DARE by SciPy's Schur method, verified before it is returned.

    Args:
        A: (n, n). B: (n, m). Q: (n, n) symmetric. R: (m, m) positive definite.
        N: (n, m) cross term of the stage cost ``x'Qx + u'Ru + 2x'Nu`` (default 0).

    Returns:
        P, shape (n, n).

    Raises:
        RiccatiError: If ``(A, B)`` is not stabilisable, SciPy fails, or verification fails.
    """
    N = np.zeros(B.shape) if N is None else N
    bad = uncontrollable_unstable_modes(A, B, discrete=True)
    if bad.size:
        raise RiccatiError(
            f"(A, B) is not stabilisable: uncontrollable modes with |lambda| >= 1 at {bad}"
        )
    try:
        P = scipy.linalg.solve_discrete_are(A, B, Q, R, s=N)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise RiccatiError(f"Schur method failed: {exc}") from None
    return verify_dare(P, A, B, Q, R, N)
