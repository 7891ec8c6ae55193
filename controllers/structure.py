"""Structural tests: controllability and observability ranks, stabilisability and
detectability (PBH).

Tolerances (documented in ``lqbench.envs.linalg``): a singular value ``s`` counts as zero when
``s <= PBH_RTOL * max(1, ||M||_2)`` with ``PBH_RTOL = 1e-8``, and the PBH tests examine every
eigenvalue with ``|lambda| >= 1 - PBH_RTOL`` (discrete) or ``Re(lambda) >= -PBH_RTOL``
(continuous), so marginal modes count as unstable.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from lqbench.envs.linalg import PBH_RTOL, is_detectable, is_stabilisable
from lqbench.envs.validation import as_matrix, as_square

__all__ = ["controllability_rank", "is_detectable", "is_stabilisable", "observability_rank"]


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
