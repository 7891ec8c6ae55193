"""Dense kernels the solvers share: small LAPACK calls, spectra and stability tests.

Tolerances:
    * ``is_stable`` (used to verify a Riccati solution) accepts a closed loop whose spectral
      radius is below ``1 - STABILITY_MARGIN`` (abscissa below ``-STABILITY_MARGIN``); the
      Lyapunov certificate of large problems is checked with Cholesky, the eigenvalues only
      when it fails.
    * ``is_strictly_stable`` (used to decide whether a policy's infinite-horizon cost is
      finite) counts a mode with ``|lambda| >= 1 - MARGINAL_RTOL`` (``Re lambda >=
      -MARGINAL_RTOL``) as not strictly stable, so a marginally stable plant (an undamped
      oscillator, an integrator) is decided by its structure and not by the last bit of a
      computed eigenvalue: rounding moves an eigenvalue of a well-conditioned matrix by about
      ``1e-16``, and that of a defective one (a Jordan block) by about ``1e-8`` at most.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import NDArray
from scipy.linalg import lapack

from lqbench.lq.validation import LAPACK_MAX_N, all_finite, is_positive_definite

STABILITY_MARGIN = 1e-12

CERTIFICATE_MARGIN = 1e-8

#: A mode this close to the stability boundary counts as on it (``is_strictly_stable``).
MARGINAL_RTOL = 1e-8

#: Up to this size eigenvalues are cheaper than the Lyapunov certificate.
SMALL_N = 8

TINY = np.finfo(float).tiny

# ``solve`` and ``spectrum`` call LAPACK directly for small matrices; see ``LAPACK_MAX_N``.


def solve(A: NDArray[np.float64], B: NDArray[np.float64]) -> NDArray[np.float64]:
    """``A^{-1} B`` for one square float64 ``A`` and a 2-D ``B`` (LAPACK ``gesv`` when small).

    Raises:
        LinAlgError: If ``A`` is exactly singular.
    """
    if A.shape[0] > LAPACK_MAX_N:
        return np.linalg.solve(A, B)
    _, _, X, info = lapack.dgesv(A, B)
    if info != 0:
        raise np.linalg.LinAlgError(f"singular matrix (gesv info {info})")
    return X


def spectrum(M: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Real and imaginary parts of the eigenvalues of one square float64 ``M`` (LAPACK ``geev``
    when small).

    Raises:
        LinAlgError: If ``M`` is not finite or the QR algorithm fails.
    """
    if not all_finite(M):
        raise np.linalg.LinAlgError("eigenvalues of a non-finite matrix")
    if M.shape[0] > LAPACK_MAX_N:
        lam = np.linalg.eigvals(M)
        return lam.real, lam.imag
    wr, wi, _, _, info = lapack.dgeev(M, compute_vl=0, compute_vr=0)
    if info != 0:
        raise np.linalg.LinAlgError(f"eigenvalues did not converge (geev info {info})")
    return wr, wi


def is_stable(M: NDArray, *, discrete: bool = True, P: NDArray | None = None) -> tuple[bool, float]:
    """Whether ``M`` is Schur (discrete) or Hurwitz (continuous) stable.

    With a candidate Lyapunov matrix ``P`` and ``n > SMALL_N`` a cheap O(n^3) certificate
    (Cholesky, no eigenvalues) is tried first: if
    ``P > 0`` and ``P - M'PM >= CERTIFICATE_MARGIN * P`` (continuous:
    ``-(M'P + PM) >= CERTIFICATE_MARGIN * P``), both checked by Cholesky, every eigenvalue
    satisfies ``|lambda|^2 <= 1 - margin`` (``Re lambda <= -margin / 2``). Otherwise the
    eigenvalues are computed.

    Returns:
        ``(stable, value)`` where value is the spectral radius (abscissa), or NaN when the
        certificate decided without computing eigenvalues.
    """
    if P is not None and M.shape[0] > SMALL_N:
        MP = M.T @ P
        D = P - MP @ M if discrete else -(MP + MP.T)
        if is_positive_definite(P) and is_positive_definite(
            0.5 * (D + D.T) - CERTIFICATE_MARGIN * P
        ):
            return True, float("nan")
    # a diverged closed loop (non-finite gain) is not stable
    return is_strictly_stable(M, discrete=discrete, rtol=STABILITY_MARGIN)


def is_strictly_stable(
    M: NDArray, *, discrete: bool = True, rtol: float = MARGINAL_RTOL
) -> tuple[bool, float]:
    """Whether every eigenvalue of ``M`` lies inside the stability region with a margin:
    ``|lambda| < 1 - rtol`` (discrete) or ``Re lambda < -rtol`` (continuous).

    This decides whether a linear policy's infinite-horizon cost is finite. A marginal mode
    (``|lambda| = 1`` in exact arithmetic, e.g. an undamped oscillator) computes as
    ``1 +- 1e-16``; the margin makes the answer the same on every machine.

    Returns:
        ``(stable, value)``: the decision and the spectral radius (abscissa); ``(False, inf)``
        for a non-finite ``M``.
    """
    try:
        wr, wi = spectrum(np.ascontiguousarray(M, dtype=np.float64))
    except np.linalg.LinAlgError:  # not finite, or the QR algorithm failed
        return False, float("inf")
    if discrete:
        rho = float(np.hypot(wr, wi).max())
        return rho < 1.0 - rtol, rho
    abscissa = float(np.max(wr))
    return abscissa < -rtol, abscissa


def without_scipy_warnings(solver: Callable[..., NDArray], *args: Any, **kwargs: Any) -> NDArray:
    """``solver(*args, **kwargs)`` with SciPy's ill-conditioning warnings silenced: the
    verification that follows decides whether the answer is accepted (and a failure says why).
    Used on the SciPy fallbacks only: ``warnings.catch_warnings`` costs several microseconds,
    too much for the n = 4 doubling path."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", scipy.linalg.LinAlgWarning)
        return solver(*args, **kwargs)
