"""Newton-Kleinman iteration for the CARE from a stabilising gain (Hewer's discrete twin is in
``lqbench.envs.dare``).

Each step evaluates the current gain exactly (a Lyapunov equation) and improves it; from a
stabilising gain every iterate stays stabilising and the cost matrices decrease monotonically
to the stabilising Riccati solution, quadratically near it.

References:
    G. Hewer, "An iterative technique for the computation of the steady state gains for the
    discrete optimal regulator", IEEE TAC 16 (1971).
    D. Kleinman, "On an iterative technique for Riccati equation computations", IEEE TAC 13
    (1968).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from lqbench.envs.dare import (
    NEWTON_MAX_ITER,
    NEWTON_RTOL,
    check_initial_gain,
    gain_cost,
    without_scipy_warnings,
)
from lqbench.envs.linalg import care_gain


def care_newton_kleinman(
    A: NDArray,
    B: NDArray,
    Q: NDArray,
    R: NDArray,
    N: NDArray,
    K0: NDArray,
    *,
    rtol: float = NEWTON_RTOL,
    max_iter: int = NEWTON_MAX_ITER,
) -> NDArray[np.float64]:
    """Newton-Kleinman: ``A_K' P_j + P_j A_K + Q_K = 0`` for ``K = K_j``, then
    ``K_{j+1} = R^{-1}(B'P_j + N')``; unverified result.

    Raises:
        RiccatiError: If ``K0`` is not stabilising.
    """
    check_initial_gain(A - B @ K0, discrete=False)
    K, P = K0, None
    for _ in range(max_iter):
        A_K = A - B @ K
        P_new = without_scipy_warnings(
            scipy.linalg.solve_continuous_lyapunov, A_K.T, -gain_cost(Q, R, N, K)
        )
        P_new = 0.5 * (P_new + P_new.T)
        K = care_gain(P_new, B, R, N)
        if P is not None and np.linalg.norm(P_new - P) <= rtol * np.linalg.norm(P_new):
            return P_new
        P = P_new
    return P
