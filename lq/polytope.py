"""Polyhedra ``{z : H z <= h}``: validation, emptiness, membership, boxes, intersection and
redundancy removal by linear programming.

Every constrained baseline works on these: the input and state sets of a problem, the maximal
positively invariant set of a closed loop, the regions of an explicit MPC law.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize
from numpy.typing import ArrayLike, NDArray

from lqbench.lq.validation import MatrixError, as_matrix

#: Rows whose normal has a norm below this are degenerate (``0 z <= h``): feasible when
#: ``h >= 0`` and dropped, infeasible otherwise.
ZERO_ROW = 1e-12
#: Feasibility tolerance of the linear programs, relative to ``max(1, |h|)``.
LP_TOL = 1e-9


class PolytopeError(MatrixError):
    """A polyhedron is malformed (shape, non-finite entries) or empty where it must not be."""


@dataclass(frozen=True, eq=False)
class Polytope:
    """The polyhedron ``{z in R^d : H z <= h}`` (bounded or not), rows scaled to unit normals.

    Args:
        H: (r, d) constraint normals (any finite values; each row is scaled to norm 1).
        h: (r,) right-hand sides, finite.
        name: What the set is (``"input set of CartPole"``), used in messages.

    Raises:
        PolytopeError: Shapes disagree, an entry is not finite, or a zero row has ``h < 0``.
    """

    H: NDArray[np.float64]
    h: NDArray[np.float64]
    name: str = "polytope"

    def __post_init__(self) -> None:
        raw = np.asarray(self.H, dtype=np.float64)
        # no rows at all: the whole space R^d (as_matrix refuses empty matrices)
        H = raw.reshape(0, raw.shape[1]) if raw.ndim == 2 and raw.shape[0] == 0 else None
        if H is None:
            H = as_matrix("H", self.H, context=self.name)
        r, d = H.shape
        try:
            h = np.asarray(self.h, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise PolytopeError(f"h of {self.name} must be numeric; found {self.h!r}") from None
        if h.shape != (r,):
            raise PolytopeError(
                f"h of {self.name} must have one entry per row of H ({r}); found shape {h.shape}"
            )
        if not np.all(np.isfinite(h)):
            raise PolytopeError(f"h of {self.name} must be finite; found {h}")
        norms = np.linalg.norm(H, axis=1)
        zero = norms <= ZERO_ROW
        if np.any(h[zero] < 0):
            rows = np.flatnonzero(zero & (h < 0)).tolist()
            raise PolytopeError(
                f"{self.name} is empty: row(s) {rows} of H are zero with h < 0 (0 <= h fails)"
            )
        H, h = H[~zero] / norms[~zero, None], h[~zero] / norms[~zero]
        H.setflags(write=False)
        h.setflags(write=False)
        object.__setattr__(self, "H", H)
        object.__setattr__(self, "h", h)
        object.__setattr__(self, "_dim", d)

    # -- construction -----------------------------------------------------------------------

    @classmethod
    def box(cls, lower: ArrayLike, upper: ArrayLike, *, name: str = "box") -> Polytope:
        """``{z : lower <= z <= upper}``; ``-inf`` / ``+inf`` leave a side open.

        Raises:
            PolytopeError: The bounds differ in length, are NaN, or some ``lower > upper``.
        """
        lo = np.asarray(lower, dtype=np.float64).reshape(-1)
        hi = np.asarray(upper, dtype=np.float64).reshape(-1)
        if lo.shape != hi.shape:
            raise PolytopeError(
                f"bounds of {name} must have the same length; found {lo.size} and {hi.size}"
            )
        if np.any(np.isnan(lo)) or np.any(np.isnan(hi)):
            raise PolytopeError(f"bounds of {name} must not be NaN; found {lo} and {hi}")
        if np.any(lo > hi):
            bad = np.flatnonzero(lo > hi).tolist()
            raise PolytopeError(
                f"{name} is empty: lower > upper at coordinate(s) {bad} "
                f"(lower {lo[bad]}, upper {hi[bad]})"
            )
        d = lo.size
        eye = np.eye(d)
        H = np.vstack([eye[np.isfinite(hi)], -eye[np.isfinite(lo)]]).reshape(-1, d)
        h = np.concatenate([hi[np.isfinite(hi)], -lo[np.isfinite(lo)]])
        return cls(H, h, name=name)

    @classmethod
    def whole(cls, dim: int, *, name: str = "R^d") -> Polytope:
        """The whole space ``R^dim`` (no rows)."""
        return cls(np.zeros((0, dim)), np.zeros(0), name=name)

    def intersect(self, other: Polytope, *, name: str | None = None) -> Polytope:
        """The intersection (rows stacked; redundancy kept, see ``minimal``).

        Raises:
            PolytopeError: The dimensions differ.
        """
        if other.dim != self.dim:
            raise PolytopeError(
                f"cannot intersect {self.name} (dimension {self.dim}) with {other.name} "
                f"(dimension {other.dim})"
            )
        return Polytope(
            np.vstack([self.H, other.H]),
            np.concatenate([self.h, other.h]),
            name=name or f"{self.name} and {other.name}",
        )

    def affine_preimage(self, M: ArrayLike, *, name: str | None = None) -> Polytope:
        """``{x : M x in self}`` = ``{x : H M x <= h}`` for an ``(dim, k)`` matrix ``M``."""
        M = as_matrix("M", M, (self.dim, None), context=self.name)
        return Polytope(self.H @ M, self.h, name=name or f"preimage of {self.name}")

    # -- queries ----------------------------------------------------------------------------

    @property
    def dim(self) -> int:
        """Dimension ``d`` of the ambient space."""
        return self._dim  # type: ignore[attr-defined]

    @property
    def rows(self) -> int:
        """Number of inequalities."""
        return self.H.shape[0]

    def contains(self, z: ArrayLike, tol: float = 0.0) -> NDArray[np.bool_] | bool:
        """Whether ``H z <= h + tol``: a bool for one point ``(d,)``, an array for ``(k, d)``."""
        Z = np.asarray(z, dtype=np.float64)
        viol = self.violation(Z)
        return bool(viol <= tol) if Z.ndim == 1 else viol <= tol

    def violation(self, z: ArrayLike) -> NDArray[np.float64] | float:
        """``max(0, max_i (H z - h)_i)``, the largest violation (0 inside), per point."""
        Z = np.asarray(z, dtype=np.float64)
        if Z.shape[-1] != self.dim:
            raise PolytopeError(
                f"point(s) for {self.name} must have {self.dim} coordinates; found shape {Z.shape}"
            )
        if self.rows == 0:
            return 0.0 if Z.ndim == 1 else np.zeros(Z.shape[:-1])
        excess = Z @ self.H.T - self.h
        worst = np.maximum(excess.max(axis=-1), 0.0)
        return float(worst) if Z.ndim == 1 else worst

    def chebyshev(self) -> tuple[NDArray[np.float64], float]:
        """``(centre, radius)`` of the largest ball inside (radius ``inf`` if unbounded,
        negative if empty, by the LP ``max r : H c + r <= h``)."""
        d = self.dim
        if self.rows == 0:
            return np.zeros(d), float("inf")
        c = np.zeros(d + 1)
        c[-1] = -1.0
        A = np.hstack([self.H, np.ones((self.rows, 1))])
        res = highs_linprog(c, A, self.h, [(None, None)] * d + [(None, 1e12)])
        if res.status != 0:
            return np.zeros(d), -float("inf")
        radius = float(res.x[-1])
        return res.x[:d], float("inf") if radius >= 1e12 * (1 - 1e-9) else radius

    def is_empty(self) -> bool:
        """True when no point satisfies every row (to ``LP_TOL``)."""
        return self.chebyshev()[1] < -LP_TOL * max(1.0, float(np.abs(self.h).max(initial=0)))

    def check_nonempty(self) -> Polytope:
        """``self``, after checking it has a point.

        Raises:
            PolytopeError: It is empty, naming the set.
        """
        if self.is_empty():
            raise PolytopeError(f"{self.name} is empty: no point satisfies H z <= h")
        return self

    def support(self, direction: ArrayLike) -> float:
        """``max_{z in self} direction' z`` (``inf`` when unbounded in that direction).

        Raises:
            PolytopeError: The set is empty.
        """
        a = np.asarray(direction, dtype=np.float64).reshape(-1)
        res = highs_linprog(-a, self.H, self.h)
        if res.status == 3:
            return float("inf")
        if res.status == 2 and not self.is_empty():
            # HiGHS's presolve can report "infeasible or unbounded" as infeasible; the set
            # has a point, so the LP is unbounded
            return float("inf")
        if res.status != 0:
            raise PolytopeError(f"{self.name} is empty (support LP status {res.status})")
        return float(-res.fun)

    def minimal(self) -> Polytope:
        """The same set with redundant rows removed: row i stays when ``max H_i z`` over the
        other rows (and ``H_i z <= h_i + 1``, so the LP stays bounded) exceeds ``h_i``.

        Raises:
            PolytopeError: The set is empty.
        """
        self.check_nonempty()
        keep = np.ones(self.rows, dtype=bool)
        # duplicate rows first: cheap, and the LP test below cannot tell twins apart
        _, first = np.unique(np.round(np.column_stack([self.H, self.h]), 12), axis=0,
                             return_index=True)  # fmt: skip
        keep[:] = False
        keep[np.sort(first)] = True
        for i in np.flatnonzero(keep):
            others = keep.copy()
            others[i] = False
            A = np.vstack([self.H[others], self.H[i]])
            b = np.concatenate([self.h[others], [self.h[i] + 1.0]])
            res = highs_linprog(-self.H[i], A, b)
            if res.status == 0 and -res.fun <= self.h[i] + LP_TOL * max(1.0, abs(self.h[i])):
                keep[i] = False
        return Polytope(self.H[keep], self.h[keep], name=self.name)

    def __repr__(self) -> str:
        return f"Polytope({self.name!r}, dim={self.dim}, rows={self.rows})"


def highs_linprog(
    c: NDArray[np.float64],
    A_ub: NDArray[np.float64],
    b_ub: NDArray[np.float64],
    bounds: list[tuple[float | None, float | None]] | None = None,
    A_eq: NDArray[np.float64] | None = None,
    b_eq: NDArray[np.float64] | None = None,
) -> scipy.optimize.OptimizeResult:
    """``min c' z`` subject to ``A_ub z <= b_ub``, ``A_eq z = b_eq`` and ``bounds`` (default:
    ``z`` free), by HiGHS; when its presolve reports numerical difficulties (status 4: it
    does on sets that are bounded but nearly unbounded, such as a box seen through a nearly
    singular map: MassSpringDamper6-Det's constraint set), solved again without presolve,
    which HiGHS then solves to optimality."""
    bounds = [(None, None)] * c.shape[0] if bounds is None else bounds
    problem = {"A_ub": A_ub, "b_ub": b_ub, "A_eq": A_eq, "b_eq": b_eq, "bounds": bounds}
    res = scipy.optimize.linprog(c, **problem, method="highs")
    if res.status == 4:
        res = scipy.optimize.linprog(c, **problem, method="highs", options={"presolve": False})
    return res
