"""Structure-preserving doubling for the CARE, through a Cayley transform.

Works on stacks of problems like the DARE doubling in ``lqbench.envs.dare``.

Reference:
    E. K.-W. Chu, H.-Y. Fan, W.-W. Lin, C.-S. Wang, "A structure-preserving doubling algorithm
    for continuous-time algebraic Riccati equations", LAA 396 (2005) 55-80.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from lqbench.envs.dare import mT, reduce_cross_term, sda
from lqbench.envs.linalg import solve
from lqbench.envs.validation import identity


def cayley_shift(A: NDArray) -> NDArray[np.float64] | float:
    """The Cayley parameter ``gamma > 0`` of each problem: ``1.1 ||A||_F / sqrt(n)`` (at least
    1e-3), a scale of ``A``'s eigenvalues; the factor keeps ``gamma`` off the eigenvalue of a
    scaled identity. A singular ``A - gamma I`` raises ``LinAlgError``, and callers fall back.
    A float for one problem, an array for a stack."""
    n = A.shape[-1]
    if A.ndim == 2:
        return max(1.1 * math.sqrt(np.vdot(A, A) / n), 1e-3)
    return np.maximum(1.1 * np.linalg.norm(A, axis=(-2, -1)) / np.sqrt(n), 1e-3)


def care_doubling(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Unverified CARE solution(s) ``A'X + XA - X G X + H = 0`` by SDA after a Cayley transform.

    With ``A_g = A - gamma I`` and ``W_g = A_g' + H A_g^{-1} G`` the doubling starts from
    ``A_0 = I + 2 gamma (A_g + G A_g^{-T} H)^{-1} = I + 2 gamma W_g^{-T}``,
    ``G_0 = 2 gamma A_g^{-1} G W_g^{-1}``, ``H_0 = 2 gamma W_g^{-1} H A_g^{-1}``, which maps the
    Hamiltonian's stable half-plane onto the unit disc (three solves in all).

    Floating-point warnings on ill-conditioned shifts are left to the caller to silence
    (``solve_care`` runs it under ``np.errstate(all="ignore")``).

    Returns:
        ``(P, converged)``.
    """
    single = A.ndim == 2  # one problem: LAPACK called directly (``linalg.solve``)
    lin = solve if single else np.linalg.solve
    A1, G, H = reduce_cross_term(A, B, Q, R, N)
    gamma = cayley_shift(A1)
    if not single:
        gamma = gamma[..., None, None]
    eye = identity(A.shape[-1])
    Ag = A1 - gamma * eye
    c = 2 * gamma
    AgiG = lin(Ag, G)
    AgtiH = lin(mT(Ag), H)
    Wg_inv = lin(mT(Ag) + H @ AgiG, eye)
    A0 = eye + c * mT(Wg_inv)
    G0 = c * (AgiG @ Wg_inv)
    H0 = c * (Wg_inv @ mT(AgtiH))
    P, converged, _ = sda(A0, 0.5 * (G0 + mT(G0)), 0.5 * (H0 + mT(H0)))
    return P, converged
