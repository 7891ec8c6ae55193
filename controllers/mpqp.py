"""Multiparametric quadratic programming by combinatorial active-set exploration.

The mp-QP

.. math::
    U^*(x) = \\arg\\min_U \\tfrac12 U'HU + x'F'U \\quad\\text{s.t.}\\quad GU \\le w + Sx,
    \\qquad x \\in \\Theta

with ``H`` positive definite has a piecewise-affine minimiser ``U*(x) = U_i x + u_i`` on
polyhedral critical regions, one per optimal active set (Bemporad, Morari, Dua & Pistikopoulos
2002). The regions are found as in Gupta, Bhartiya & Nataraj (2011, Automatica 47(9), "A novel
approach to multiparametric quadratic programming"): candidate active sets are enumerated by
size; a set is dropped, with every superset, when its rows are linearly dependent (LICQ fails)
or when no ``(x, U)`` with ``x`` in ``Theta`` makes them active while the others hold (one
LP); a surviving set ``A`` gives, from the KKT system

.. math::
    HU + Fx + G_A'\\lambda = 0,\\qquad G_A U = w_A + S_A x,

``U(x)`` and ``lambda(x)`` affine in ``x``, and its critical region
``{x in Theta : G_I U(x) <= w_I + S_I x, lambda(x) >= 0}`` is kept when it has an interior
(Chebyshev radius above ``min_radius``). Regions of dual-degenerate sets (no interior) are
dropped, so the kept regions have disjoint interiors and cover the feasible parameters up to
such lower-dimensional sets.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np
from numpy.typing import NDArray

from lqbench.lq.polytope import Polytope, PolytopeError, highs_linprog

#: Rank tolerance of the LICQ test (relative to the largest singular value).
RANK_TOL = 1e-9


class MPQPError(ValueError):
    """The mp-QP is malformed or too large to solve explicitly."""


@dataclass(frozen=True, eq=False)
class CriticalRegion:
    """One piece of the explicit solution: on ``region``, ``U*(x) = Ux @ x + uc`` and the
    multipliers of the ``active`` rows are ``Lx @ x + lc``."""

    active: tuple[int, ...]
    region: Polytope
    Ux: NDArray[np.float64]
    uc: NDArray[np.float64]
    Lx: NDArray[np.float64]
    lc: NDArray[np.float64]


def solve_mpqp(
    H: NDArray[np.float64],
    F: NDArray[np.float64],
    G: NDArray[np.float64],
    w: NDArray[np.float64],
    S: NDArray[np.float64],
    theta: Polytope,
    *,
    min_radius: float = 1e-7,
    max_candidates: int = 200_000,
) -> list[CriticalRegion]:
    """The critical regions of the mp-QP over the parameter set ``theta``.

    Args:
        H: (d, d) positive definite Hessian.
        F: (d, n) parameter-linear term of the gradient (``x'F'U``).
        G: (q, d) constraint rows; w: (q,); S: (q, n).
        theta: Bounded parameter set in ``R^n``.
        min_radius: Smallest Chebyshev radius of a kept region (absolute, parameter units).
        max_candidates: Largest number of candidate active sets examined before giving up.

    Returns:
        The critical regions, the unconstrained one (empty active set) first where it has an
        interior.

    Raises:
        MPQPError: Shapes disagree, ``H`` is not positive definite, or the enumeration
            examines more than ``max_candidates`` sets.
    """
    d, n = F.shape
    q = G.shape[0]
    if H.shape != (d, d) or G.shape != (q, d) or w.shape != (q,) or S.shape != (q, n):
        raise MPQPError(
            f"mp-QP shapes disagree: H {H.shape}, F {F.shape}, G {G.shape}, w {w.shape}, "
            f"S {S.shape}"
        )
    if theta.dim != n:
        raise MPQPError(f"theta must have dimension {n}; found {theta.dim}")
    try:
        L = np.linalg.cholesky(0.5 * (H + H.T))
    except np.linalg.LinAlgError:
        raise MPQPError("H of the mp-QP must be positive definite") from None
    Hinv = np.linalg.solve(L.T, np.linalg.solve(L, np.eye(d)))
    regions: list[CriticalRegion] = []
    level: list[tuple[int, ...]] = [()]
    examined = 0
    while level:
        survivors = set()
        for active in level:
            examined += 1
            if examined > max_candidates:
                raise MPQPError(
                    f"the mp-QP enumeration examined more than max_candidates={max_candidates} "
                    "active sets; shorten the horizon or drop constraints"
                )
            if active and not _independent(G[list(active)]):
                continue
            if not _primal_feasible(G, w, S, theta, active):
                continue
            survivors.add(active)
            region = _critical_region(H, Hinv, F, G, w, S, theta, active, min_radius)
            if region is not None:
                regions.append(region)
        level = _next_level(survivors, q, d)
    return regions


def _next_level(survivors: set[tuple[int, ...]], q: int, d: int) -> list[tuple[int, ...]]:
    """Sets one larger whose every subset one smaller survived (at most ``d`` rows: LICQ)."""
    out = []
    for active in sorted(survivors):
        if len(active) >= d:
            continue
        start = active[-1] + 1 if active else 0
        for j in range(start, q):
            cand = (*active, j)
            if all(sub in survivors for sub in combinations(cand, len(active))):
                out.append(cand)
    return out


def _independent(G_A: NDArray[np.float64]) -> bool:
    s = np.linalg.svd(G_A, compute_uv=False)
    return bool(s[-1] > RANK_TOL * max(1.0, s[0])) and G_A.shape[0] <= G_A.shape[1]


def _primal_feasible(
    G: NDArray, w: NDArray, S: NDArray, theta: Polytope, active: tuple[int, ...]
) -> bool:
    """Whether some ``x`` in theta and ``U`` make the ``active`` rows tight and keep the rest."""
    d = G.shape[1]
    n = S.shape[1]
    A_ub = np.vstack([np.hstack([G, -S]), np.hstack([np.zeros((theta.rows, d)), theta.H])])
    b_ub = np.concatenate([w, theta.h])
    idx = list(active)
    A_eq = np.hstack([G[idx], -S[idx]]) if idx else None
    b_eq = w[idx] if idx else None
    return highs_linprog(np.zeros(d + n), A_ub, b_ub, A_eq=A_eq, b_eq=b_eq).status == 0


def _critical_region(
    H: NDArray,
    Hinv: NDArray,
    F: NDArray,
    G: NDArray,
    w: NDArray,
    S: NDArray,
    theta: Polytope,
    active: tuple[int, ...],
    min_radius: float,
) -> CriticalRegion | None:
    q, d = G.shape
    n = F.shape[1]
    idx = list(active)
    inactive = [i for i in range(q) if i not in active]
    if idx:
        G_A = G[idx]
        M = G_A @ Hinv @ G_A.T
        Lx = -np.linalg.solve(M, S[idx] + G_A @ Hinv @ F)
        lc = -np.linalg.solve(M, w[idx])
        Ux = -Hinv @ (F + G_A.T @ Lx)
        uc = -Hinv @ G_A.T @ lc
    else:
        Lx, lc = np.zeros((0, n)), np.zeros(0)
        Ux, uc = -Hinv @ F, np.zeros(d)
    rows = [G[inactive] @ Ux - S[inactive], -Lx, theta.H]
    rhs = [w[inactive] - G[inactive] @ uc, lc, theta.h]
    try:
        region = Polytope(np.vstack(rows), np.concatenate(rhs), name=f"critical region {active}")
    except PolytopeError:  # a zero row with a negative side: the region is empty
        return None
    if region.chebyshev()[1] <= min_radius:
        return None
    return CriticalRegion(active, region.minimal(), Ux, uc, Lx, lc)
