"""The sparse finite-horizon quadratic program of linear MPC, its solvers, and the maximal
positively invariant set of the LQR closed loop.

The QP over ``L`` steps from the measured state ``x_0`` (stage cost ``x'Qx + u'Ru + 2x'Nu``,
terminal cost ``x_L' P_f x_L``) is kept in the states and inputs (not condensed):

.. math::
    \\min_z \\tfrac12 z'Pz + q(x_0)'z \\quad\\text{s.t.}\\quad l(x_0) \\le A_c z \\le u_c,
    \\qquad z = [u_0, x_1, s_1,\\ u_1, x_2, s_2,\\ \\dots,\\ u_{L-1}, x_L, s_L,\\ s_T]

with rows, in this order: the dynamics ``x_{j+1} - A x_j - B u_j = 0`` (``A x_0`` on the right
of the first block), the input set ``H_u u_j <= h_u`` (opposite rows merged into one two-sided
row), the state set ``H_x x_{j+1} - s_{j+1} <= h_x`` (steps 1..L), the slack bounds
``0 <= s_{j+1} <= s_max``, and the terminal set ``H_T x_L - s_T <= h_T`` with its slack
bounds. Slacks are charged ``rho`` per unit: an exact L1 penalty, and since every row has a
unit normal, ``s`` is a distance. Hard state constraints are the same QP with ``s_max = 0``;
releasing them (``s_max = inf``) changes bounds only. Only ``q`` (through ``2 N' x_0``), ``l``
and ``u`` depend on ``x_0`` or on the softness, so one factorisation serves every step.

A problem whose only constraints are on the inputs (no state or terminal set) is also kept as
a partially condensed QP (``CondensedQP``, Axehill 2015): the horizon is cut into blocks of
``k`` steps, each block's states are eliminated in favour of its start state, and only the
block start states and the inputs remain. ``k = 1`` is the sparse QP without slacks, ``k = L``
the fully condensed one over the inputs alone; ``block_length`` picks the ``k`` with the
smallest dense blocks of the KKT matrix, whose size sets the cost of every ADMM iteration.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import osqp
import scipy.sparse as sp
import scipy.sparse.linalg
from numpy.typing import NDArray

from lqbench.lq.polytope import Polytope

#: OSQP settings used by default. Tight tolerances and polishing make the returned plan the
#: solution of the KKT system of the identified active set (accurate to rounding), so that
#: MPC matches the LQR law where no constraint is active, agrees with interior-point
#: solvers, and does not depend on the warm start or on the order rows are solved in.
OSQP_SETTINGS = {
    "eps_abs": 1e-8,
    "eps_rel": 1e-8,
    "eps_prim_inf": 1e-9,
    "eps_dual_inf": 1e-9,
    "polishing": True,
    "max_iter": 4_000,
    "verbose": False,
}
#: Where OSQP stops unsolved or inaccurate (ADMM stalls on ill-conditioned horizons: a fast
#: unstable plant, L1 state slacks on millimetre-scale states) or declares the QP infeasible
#: (a certificate that these solvers confirm or refute), the same QP is solved through
#: qpsolvers by the first of these that solves it: DAQP, an exact dual active-set solver
#: (dense, fast at these sizes), then Clarabel, an interior-point solver. Each of the three
#: declares some soft, always feasible QPs infeasible that another solves (Clarabel on
#: fast unstable plants, OSQP and DAQP at some ShearBuilding-Box states). The log says so
#: (status ``"solved (fallback)"``).
FALLBACK_SOLVERS = ("daqp", "clarabel")

#: Where ``_OSQPProblem._two_stage`` is set (``CondensedQP``), ADMM stops at this looser
#: tolerance and the polished plan is kept only if it passes the KKT check at the tight
#: tolerances (``_exact``: residuals, and multipliers of the right sign on active rows
#: only); otherwise ADMM goes on from where it stopped to the tight tolerances. Polishing
#: needs only the active set, which ADMM finds long before its residuals reach 1e-8; the
#: plan is then the same (to float32 on every registered -Sat task, N = 10, 30, 100), in a
#: third to a half of the iterations. The loose stage checks termination every
#: ``LOOSE_CHECK`` iterations (OSQP's default 25 would cap the saving).
LOOSE_EPS = 1e-3
LOOSE_CHECK = 10

#: Solvers reached through qpsolvers on the same QP (a fresh solve each step, no warm start).
QPSOLVERS = ("clarabel", "daqp")


class _Discard:
    """A text stream that drops what is written to it."""

    def write(self, text: str) -> int:
        return len(text)

    def flush(self) -> None:
        pass


_DISCARD = _Discard()


class MPCError(ValueError):
    """An MPC or constrained-LQR argument is invalid; the message names it."""


@dataclass
class Solution:
    """One QP solve: ``status`` (OSQP's words, or ``"solved"`` / ``"infeasible"``), the
    primal and dual vectors, OSQP's run time (s), iterations, and the largest slack."""

    status: str
    z: NDArray[np.float64]
    y: NDArray[np.float64]
    solve_time: float
    iterations: int
    slack: float

    @property
    def solved(self) -> bool:
        return self.status in ("solved", "solved inaccurate", "solved (fallback)")


class _OSQPProblem:
    """What the two forms of the horizon QP share: the OSQP solver set up once on
    ``(P_upper, q, Ac, l, u)`` and solved for new ``q, l, u``, the fallback, and qpsolvers.

    Subclasses set ``nz``, ``Ac``, ``P_upper``, ``slack_mask`` and call ``_setup``."""

    nz: int
    Ac: sp.csc_matrix
    P_upper: sp.csc_matrix
    slack_mask: NDArray[np.bool_]
    has_slack: bool
    #: Whether OSQP solves in two stages (``LOOSE_EPS``, then the tight tolerances if needed).
    _two_stage = False

    def _setup(
        self, solver: str, settings: dict | None, q: NDArray, lower: NDArray, upper: NDArray
    ) -> None:
        self.solver = solver
        self.settings = dict(settings or {})
        if solver == "osqp":
            self.settings = {**OSQP_SETTINGS, **self.settings}
        self._osqp: osqp.OSQP | None = None
        self._tight: dict[str, float] | None = None
        if solver != "osqp":
            return
        setup = dict(self.settings)
        tight = {key: float(setup[key]) for key in ("eps_abs", "eps_rel")}
        if self._two_stage and setup["polishing"] and min(tight.values()) < LOOSE_EPS:
            self._tight = tight
            self._P_full = self.P.tocsc()
            self._equal = lower == upper  # the links; an x_0 moves their value only
            self._kkt: scipy.sparse.linalg.SuperLU | None = None
            setup.update(eps_abs=LOOSE_EPS, eps_rel=LOOSE_EPS)
            if "check_termination" not in (settings or {}):
                setup["check_termination"] = LOOSE_CHECK
        self._osqp = osqp.OSQP()
        self._osqp.setup(self.P_upper, q, self.Ac, lower, upper, **setup)

    @property
    def P(self) -> sp.csc_matrix:
        """The full symmetric Hessian."""
        U = self.P_upper
        return (U + U.T - sp.diags(U.diagonal())).tocsc()

    def _solve_data(
        self,
        q: NDArray[np.float64],
        lower: NDArray[np.float64],
        upper: NDArray[np.float64],
        warm: tuple[NDArray, NDArray | None] | None,
    ) -> Solution:
        """Solve the QP with these data, from ``warm = (z, y)`` if given."""
        if self._osqp is None:
            return self._solve_qpsolvers(q, lower, upper)
        solver = self._osqp
        solver.update(q=q, l=lower, u=upper)
        if warm is not None:
            z, y = warm
            solver.warm_start(x=z, y=np.zeros(self.Ac.shape[0]) if y is None else y)
        result = self._run()
        run_time, iterations = float(result.info.run_time), int(result.info.iter)
        if self._tight is not None and result.info.status == "solved":
            start = time.perf_counter()
            exact = self._exact(result, q, lower, upper)
            run_time += time.perf_counter() - start
            if exact is not None:
                z, y = exact
                return Solution("solved", z, y, run_time, iterations, self._slack(z))
            solver.update_settings(**self._tight)
            result = self._run()
            solver.update_settings(eps_abs=LOOSE_EPS, eps_rel=LOOSE_EPS)
            run_time += float(result.info.run_time)
            iterations += int(result.info.iter)
        status = result.info.status
        ok = status in ("solved", "solved inaccurate")
        if status != "solved":
            # stopped short (iteration limit, stalled) or declared infeasible: solved exactly
            # by the fallback, which also checks OSQP's infeasibility certificate (it can be
            # wrong on a badly scaled QP: ShearBuilding-Box's soft MPC QP, always feasible,
            # at some states); an inaccurate plan is kept only if the fallback fails too
            for name in FALLBACK_SOLVERS:
                fallback = self._solve_qpsolvers(q, lower, upper, name, {})
                run_time += fallback.solve_time
                if fallback.solved:
                    break
            fallback.solve_time = run_time
            fallback.iterations += iterations
            if fallback.solved:
                fallback.status = "solved (fallback)"
            if fallback.solved or not ok:
                return fallback
        z = result.x if ok else np.full(self.nz, np.nan)
        y = result.y if ok else np.zeros(self.Ac.shape[0])
        return Solution(status, z, y, run_time, iterations, self._slack(z))

    def _run(self) -> Any:
        """One OSQP solve. OSQP writes "Polishing not needed" to ``sys.stdout`` whenever no
        row is active, whatever ``verbose`` says: that is discarded unless ``verbose``."""
        assert self._osqp is not None
        if self.settings.get("verbose"):
            return self._osqp.solve(raise_error=False)
        with contextlib.redirect_stdout(_DISCARD):
            return self._osqp.solve(raise_error=False)

    def _exact(
        self, result: Any, q: NDArray, lower: NDArray, upper: NDArray
    ) -> tuple[NDArray, NDArray] | None:
        """The plan of a loose solve where it is exact: polished, with the polished residuals
        within the tight tolerances and nonzero multipliers only on rows at the bound their
        sign names (``y > 0`` upper, ``y < 0`` lower): the KKT conditions. Where no
        inequality row is active (OSQP does not polish then), the minimiser under the
        equality rows alone (one solve with a factorisation kept per QP) if it meets the
        other rows. None otherwise."""
        assert self._tight is not None
        eps = min(self._tight.values())  # absolute: stricter than OSQP's relative rule
        z, y, info = result.x, result.y, result.info
        inequality = y[~self._equal]
        if info.status_polish == 1 and max(info.prim_res, info.dual_res) <= eps:
            Az = self.Ac @ z
            wrong = ((y > 0) & (upper - Az > eps)) | ((y < 0) & (Az - lower > eps))
            return None if np.any(wrong) else (z, y)
        if np.any(inequality != 0):
            return None
        if self._kkt is None:
            E = self.Ac[self._equal]
            K = sp.bmat([[self._P_full, E.T], [E, None]], format="csc")
            self._kkt = scipy.sparse.linalg.splu(K)
        sol = self._kkt.solve(np.concatenate([-q, upper[self._equal]]))
        z, y = sol[: self.nz], np.zeros(self.Ac.shape[0])
        y[self._equal] = sol[self.nz :]
        Az = self.Ac @ z
        return (z, y) if np.all((Az >= lower - eps) & (Az <= upper + eps)) else None

    def _slack(self, z: NDArray[np.float64]) -> float:
        if not self.has_slack or not np.all(np.isfinite(z)):
            return 0.0
        return float(np.max(z[self.slack_mask], initial=0.0))

    def _solve_qpsolvers(
        self,
        q: NDArray,
        lower: NDArray,
        upper: NDArray,
        solver: str | None = None,
        settings: dict | None = None,
    ) -> Solution:
        import qpsolvers

        solver = self.solver if solver is None else solver
        settings = self.settings if settings is None else settings
        eq = lower == upper
        up, lo = ~eq & np.isfinite(upper), ~eq & np.isfinite(lower)
        Ac = self.Ac.tocsr()
        G = sp.vstack([Ac[up], -Ac[lo]], format="csc")
        h = np.concatenate([upper[up], -lower[lo]])
        P, Aeq = self.P, Ac[eq].tocsc()
        if solver == "daqp":
            P, G, Aeq = P.toarray(), G.toarray(), Aeq.toarray()
        start = time.perf_counter()
        problem = qpsolvers.Problem(P, q, G, h, Aeq, upper[eq])
        sol = qpsolvers.solve_problem(problem, solver=solver, **settings)
        elapsed = time.perf_counter() - start
        if not sol.found:
            nan = np.full(self.nz, np.nan)
            return Solution("infeasible", nan, np.zeros(self.Ac.shape[0]), elapsed, 0, 0.0)
        return Solution("solved", sol.x, np.zeros(self.Ac.shape[0]), elapsed, 0, self._slack(sol.x))


class HorizonQP(_OSQPProblem):
    """The ``L``-step QP of one problem, set up once and solved for many initial states.

    Args:
        A, B, Q, R, N: (n, n), (n, m), (n, n), (m, m), (n, m) plant and stage cost.
        Pf: (n, n) terminal weight.
        length: Number of steps ``L >= 1``.
        input_set: Polytope over ``u`` (or None).
        state_set: Polytope over ``x`` applied at steps 1..L (or None).
        terminal_set: Polytope over ``x_L`` (or None).
        solver: ``"osqp"`` (persistent, factorisation reused) or one of ``QPSOLVERS``.
        settings: OSQP settings (``OSQP_SETTINGS`` updated by these), or the keyword
            options of a qpsolvers solver.
    """

    def __init__(
        self,
        A: NDArray,
        B: NDArray,
        Q: NDArray,
        R: NDArray,
        N: NDArray,
        Pf: NDArray,
        length: int,
        *,
        input_set: Polytope | None,
        state_set: Polytope | None,
        terminal_set: Polytope | None,
        solver: str = "osqp",
        settings: dict | None = None,
    ):
        n, m = B.shape
        self.n, self.m, self.L, self.A, self.B = n, m, length, A, B
        Hx, HT = _rows(state_set, n), _rows(terminal_set, n)
        Hu, u_low, u_high = _two_sided(*_rows(input_set, m))
        ru, rx, rT = Hu.shape[0], Hx[0].shape[0], HT[0].shape[0]
        self.ru, self.rx, self.rT = ru, rx, rT
        b = m + n + rx
        self.block = b
        L = length
        self.nz = L * b + rT
        col_u = np.arange(L) * b
        col_x, col_s, col_T = col_u + m, col_u + m + n, L * b
        self.sections = np.cumsum([0, L * n, L * ru, L * rx, L * rx, rT, rT])
        dyn, inp, st, sl, term, term_sl = self.sections[:6]
        I_n, I_x, I_T = np.eye(n), np.eye(rx), np.eye(rT)
        Ac = _Triplets()
        Ac.add(dyn, col_x[0], I_n, step=(n, b, L))
        Ac.add(dyn, col_u[0], -B, step=(n, b, L))
        Ac.add(dyn + n, col_x[0], -A, step=(n, b, L - 1))
        Ac.add(inp, col_u[0], Hu, step=(ru, b, L))
        Ac.add(st, col_x[0], Hx[0], step=(rx, b, L))
        Ac.add(st, col_s[0], -I_x, step=(rx, b, L))
        Ac.add(sl, col_s[0], I_x, step=(rx, b, L))
        Ac.add(term, col_x[L - 1], HT[0])
        Ac.add(term, col_T, -I_T)
        Ac.add(term_sl, col_T, I_T)
        self.Ac = Ac.csc((self.sections[-1], self.nz))

        P = _Triplets()  # upper triangle: 0.5 z'Pz is the cost without x_0'Qx_0
        P.add(col_u[0], col_u[0], np.triu(2 * R), step=(b, b, L))
        P.add(col_x[0], col_x[0], np.triu(2 * Q), step=(b, b, L - 1))
        P.add(col_x[0], col_u[1] if L > 1 else 0, 2 * N, step=(b, b, L - 1))  # x_j with u_j
        # every entry of the terminal block is stored (zeros too): set_terminal rewrites them
        terminal = P.add(
            col_x[L - 1], col_x[L - 1], np.triu(2 * Pf), keep=np.triu(np.ones((n, n))) > 0
        )
        self.P_upper = P.csc((self.nz, self.nz))
        self._terminal_idx = _positions(self.P_upper, *terminal)
        self.N = N

        inf = np.inf
        self.l0 = np.concatenate(
            [np.zeros(L * n), np.tile(u_low, L), np.full(L * rx, -inf), np.zeros(L * rx),
             np.full(rT, -inf), np.zeros(rT)]
        )  # fmt: skip
        self.u_hard = np.concatenate(
            [np.zeros(L * n), np.tile(u_high, L), np.tile(Hx[1], L), np.zeros(L * rx), HT[1],
             np.zeros(rT)]
        )  # fmt: skip
        self.u_soft = self.u_hard.copy()
        self.u_soft[self.sections[3] : self.sections[4]] = inf
        self.u_soft[self.sections[5] : self.sections[6]] = inf
        slack = np.zeros(self.nz, dtype=bool)
        slack[: L * b] = np.tile(np.r_[np.zeros(m + n, bool), np.ones(rx, bool)], L)
        slack[L * b :] = True
        self.slack_mask = slack
        self._q_slack = slack.astype(np.float64)
        self.has_slack = bool(slack.any())
        self._setup(solver, settings, self.q(np.zeros(n)), self.l0, self.u_hard)
        self._maps: dict[int, tuple[NDArray[np.int64], NDArray[np.int64]]] = {}
        #: What the terminal weight stands for (set by the owner; ``set_terminal`` changes it).
        self.terminal_key: object = None

    def size(self, length: int) -> tuple[int, int]:
        """``(variables, rows)`` of this problem's QP of ``length`` steps."""
        rows = length * (self.n + self.ru + 2 * self.rx) + 2 * self.rT
        return length * self.block + self.rT, rows

    def set_terminal(self, Pf: NDArray[np.float64], key: object = None) -> None:
        """Replace the terminal weight (same sparsity: a numeric refactorisation only)."""
        rows, cols = np.triu_indices(self.n)
        values = 2 * Pf[rows, cols]
        self.P_upper.data[self._terminal_idx] = values
        if self._osqp is not None:
            self._osqp.update(Px=values, Px_idx=self._terminal_idx)
        self.terminal_key = key

    # -- data --------------------------------------------------------------------------------

    def q(self, x0: NDArray[np.float64], rho: float | None = None) -> NDArray[np.float64]:
        """The linear term: ``2 N' x_0`` on ``u_0``, ``rho`` (default 1) on every slack."""
        q = self._q_slack * (1.0 if rho is None else rho)
        q[: self.m] = 2 * self.N.T @ x0
        return q

    def bounds(self, x0: NDArray[np.float64], soft: bool) -> tuple[NDArray, NDArray]:
        """``(l, u)`` at ``x_0``: ``A x_0`` on the first dynamics block; slacks released
        when ``soft``."""
        lower, upper = self.l0.copy(), (self.u_soft if soft else self.u_hard).copy()
        lower[: self.n] = upper[: self.n] = self.A @ x0
        return lower, upper

    def inputs(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        """The planned inputs ``(L, m)``."""
        return z[: self.L * self.block].reshape(self.L, self.block)[:, : self.m]

    def states(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        """The predicted states ``x_1..x_L``, ``(L, n)``."""
        return z[: self.L * self.block].reshape(self.L, self.block)[:, self.m : self.m + self.n]

    def primal(
        self, x0: NDArray[np.float64], U: NDArray[np.float64], K: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """The primal point of an input plan ``U (j, m)``, extended by ``u = -K x`` to ``L``
        steps: states rolled out from ``x_0`` (so the dynamics hold exactly), slacks zero."""
        z = np.zeros(self.nz)
        blocks = z[: self.L * self.block].reshape(self.L, self.block)
        x = x0
        for j in range(self.L):
            u = U[j] if j < len(U) else -K @ x
            x = self.A @ x + self.B @ u
            blocks[j, : self.m], blocks[j, self.m : self.m + self.n] = u, x
        return z

    # -- solving -----------------------------------------------------------------------------

    def solve(
        self,
        x0: NDArray[np.float64],
        *,
        soft: bool,
        rho: float | None = None,
        warm: tuple[NDArray, NDArray | None] | None = None,
    ) -> Solution:
        """Solve at ``x_0`` (hard or soft state constraints), optionally from ``warm = (z, y)``."""
        lower, upper = self.bounds(x0, soft)
        return self._solve_data(self.q(x0, rho), lower, upper, warm)

    # -- warm start --------------------------------------------------------------------------

    def shifted(
        self,
        z: NDArray[np.float64],
        y: NDArray[np.float64],
        length: int,
        K: NDArray[np.float64],
        x0: NDArray[np.float64] | None = None,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """A warm start from the solution ``(z, y)`` of the same problem's ``length``-step QP
        at the previous step (``length`` is ``L`` or ``L + 1``): every per-step block moved
        one step earlier; where the old plan ends, the step after its last state follows
        the LQR law (``u = -K x``, its multipliers repeated). The shifted plan keeps its own
        predicted states, so the measured state ``x0`` is not used."""
        z_src, y_src = self._shift_maps(length)
        z_new, y_new = z[z_src], y[y_src]
        if length == self.L:
            b, m, n = self.block, self.m, self.n
            x = z[(length - 1) * b + m : (length - 1) * b + m + n]
            u = -K @ x
            last = z_new[(self.L - 1) * b : self.L * b]
            last[:m], last[m : m + n], last[m + n :] = u, self.A @ x + self.B @ u, 0.0
        return z_new, y_new

    def _shift_maps(self, length: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """Index maps old -> new of ``shifted`` (cached per old length)."""
        if length in self._maps:
            return self._maps[length]
        L, b = self.L, self.block
        source = np.minimum(np.arange(L) + 1, length - 1)  # old block of each new block
        z_src = np.concatenate(
            [(source[:, None] * b + np.arange(b)).ravel(), length * b + np.arange(self.rT)]
        )
        old = np.cumsum([0] + [length * w for w in (self.n, self.ru, self.rx, self.rx)])
        parts = [
            (old[i] + source[:, None] * w + np.arange(w)).ravel()
            for i, w in enumerate((self.n, self.ru, self.rx, self.rx))
        ]
        y_src = np.concatenate([*parts, old[4] + np.arange(2 * self.rT)])
        self._maps[length] = (z_src, y_src)
        return z_src, y_src


def block_length(length: int, n: int, m: int) -> int:
    """The block length ``k`` of the ``length``-step ``CondensedQP`` of a plant with ``n``
    states and ``m`` inputs: the one with the smallest sum of squared dense block sizes of the
    KKT matrix, a block ``b`` being its ``k_b m`` inputs, its start state (``b > 0``) and the
    link to the next block (``b < B - 1``); on ties, the smallest sum of cubed sizes (the
    polishing factorises the KKT matrix of the active set at every solve), then the largest
    ``k``. Roughly ``k = 2n/m`` on long horizons, ``k = L`` (fully condensed) on short ones."""

    def cost(k: int) -> tuple[int, int]:
        sizes = _block_sizes(length, k)
        last = len(sizes) - 1
        dims = [kb * m + n * (b > 0) + n * (b < last) for b, kb in enumerate(sizes)]
        return sum(d**2 for d in dims), sum(d**3 for d in dims)

    return min(range(length, 0, -1), key=cost)


def _block_sizes(length: int, k: int) -> list[int]:
    """Steps per block: ``k`` each, the remainder last."""
    return [k] * (length // k) + ([length % k] if length % k else [])


@dataclass(frozen=True)
class _Layout:
    """Where the variables of a ``CondensedQP`` of one length lie in ``z``: ``sizes`` (steps
    per block), ``inputs`` (``(L, m)`` indices of each ``u_t``), ``starts`` (index of each
    block's start state ``s_b``, ``b >= 1``), ``nz`` and ``links`` (rows of the link
    constraints, ``n`` per block after the first)."""

    sizes: list[int]
    inputs: NDArray[np.int64]
    starts: list[int]
    nz: int
    links: int


class CondensedQP(_OSQPProblem):
    """The ``L``-step QP of a problem constrained on its inputs only, partially condensed.

    Variables ``z = [U_0, s_1, U_1, ..., s_{B-1}, U_{B-1}]``: the inputs of each block of
    ``block_length(L, n, m)`` steps (or ``block``) and the start state ``s_b`` of each block
    after the first (the first starts at ``x_0``). Within a block ``x_{j} = A^j s_b + F_j U_b``,
    so its stage costs (and, in the last block, the terminal cost of ``x_L``) are one dense
    quadratic in ``(s_b, U_b)``. Rows: the links ``s_{b+1} = A^{k_b} s_b + F_{k_b} U_b``
    (``A^{k_0} x_0`` on the right of the first), then the input set at every step, as in
    ``HorizonQP``. Only ``q`` and the first link's bounds depend on ``x_0``. The objective is
    scaled so that the largest curvature in one input is 1 (same minimiser, multipliers
    scaled alike): OSQP's absolute tolerances then mean the same on every plant (without it,
    on ShearBuilding, ``R = 5e-9``, a 30-step plan stopped 40 % of the box from the optimum).

    Args:
        A, B, Q, R, N, Pf, length, input_set, solver, settings: As for ``HorizonQP``.
        block: The block length (default ``block_length``); 1 is the sparse QP, ``L`` the
            fully condensed one.
    """

    has_slack = False
    _two_stage = True

    def __init__(
        self,
        A: NDArray,
        B: NDArray,
        Q: NDArray,
        R: NDArray,
        N: NDArray,
        Pf: NDArray,
        length: int,
        *,
        input_set: Polytope | None,
        solver: str = "osqp",
        settings: dict | None = None,
        block: int | None = None,
    ):
        n, m = B.shape
        self.n, self.m, self.L, self.A, self.B = n, m, length, A, B
        self._block = block
        self._layouts: dict[int, _Layout] = {}
        lay = self._layout(length)
        self.layout, self.nz = lay, lay.nz
        Hu, u_low, u_high = _two_sided(*_rows(input_set, m))
        ru = self._ru = Hu.shape[0]
        self.slack_mask = np.zeros(self.nz, dtype=bool)

        Ac, P = _Triplets(), _Triplets()
        # per block: M without terminal, x_j = X_j (s_b, U_b) for j < k_b, and X_{k_b}
        self._blocks, self._states, self._map = [], [], []
        for b, kb in enumerate(lay.sizes):
            M, X = _block_cost(A, B, Q, R, N, kb)
            self._blocks.append(M)
            self._states.append(X[:-1])
            self._map.append(end := X[-1])
            first = int(lay.inputs[sum(lay.sizes[:b]), 0])
            if b < len(lay.sizes) - 1:  # s_{b+1} - A^k s_b - F_k U_b = 0
                row = b * n
                Ac.add(row, lay.starts[b + 1], np.eye(n))
                Ac.add(row, first, -end[:, n:])
                if b > 0:
                    Ac.add(row, lay.starts[b], -end[:, :n])
        last = len(lay.sizes) - 1
        self._cost = [self._with_terminal(b, Pf) for b in range(len(lay.sizes))]
        # the objective times 2c, c the inverse of the largest curvature in one input
        curvature = max(float(np.max(np.diag(M)[n:])) for M in self._cost)
        self._c2 = 1.0 / curvature
        for b, M in enumerate(self._cost):
            lo = n if b == 0 else 0  # the first block's start state is x_0, not a variable
            col = int(lay.inputs[0, 0]) if b == 0 else lay.starts[b]
            keep = np.triu(np.ones_like(M[lo:, lo:])) > 0 if b == last else None
            rows, cols = P.add(col, col, np.triu(self._c2 * M[lo:, lo:]), keep=keep)
            if b == last:
                terminal = (rows, cols)
        for t in range(length):
            Ac.add(lay.links + t * ru, int(lay.inputs[t, 0]), Hu)
        self.Ac = Ac.csc((lay.links + length * ru, self.nz))
        self.P_upper = P.csc((self.nz, self.nz))
        self._terminal_idx = _positions(self.P_upper, *terminal)
        self._qx = self._c2 * self._cost[0][n:, :n]  # q of U_0 per unit of x_0
        self.l0 = np.concatenate([np.zeros(lay.links), np.tile(u_low, length)])
        self.u0 = np.concatenate([np.zeros(lay.links), np.tile(u_high, length)])
        self._setup(solver, settings, self.q(np.zeros(n)), self.l0, self.u0)
        #: What the terminal weight stands for (set by the owner; ``set_terminal`` changes it).
        self.terminal_key: object = None

    def _layout(self, length: int) -> _Layout:
        """The layout of this problem's QP of ``length`` steps (same block rule), cached."""
        if length not in self._layouts:
            self._layouts[length] = self._new_layout(length)
        return self._layouts[length]

    def _new_layout(self, length: int) -> _Layout:
        n, m = self.n, self.m
        k = block_length(length, n, m) if self._block is None else min(self._block, length)
        sizes = _block_sizes(length, k)
        inputs, starts, at = [], [0], 0
        for b, kb in enumerate(sizes):
            if b > 0:
                starts.append(at)
                at += n
            inputs.append(at + np.arange(kb * m).reshape(kb, m))
            at += kb * m
        return _Layout(sizes, np.concatenate(inputs), starts, at, (len(sizes) - 1) * n)

    def size(self, length: int) -> tuple[int, int]:
        """``(variables, rows)`` of this problem's QP of ``length`` steps."""
        lay = self._layout(length)
        return lay.nz, lay.links + length * self._ru

    def _with_terminal(self, b: int, Pf: NDArray) -> NDArray:
        """The dense cost of block ``b`` over ``(s_b, U_b)``, with ``x_L' Pf x_L`` if last."""
        M = self._blocks[b]
        if b < len(self._blocks) - 1:
            return M
        T = self._map[b]
        return M + T.T @ Pf @ T

    def set_terminal(self, Pf: NDArray[np.float64], key: object = None) -> None:
        """Replace the terminal weight (the last block's entries: a numeric refactorisation)."""
        last = len(self._blocks) - 1
        M = self._cost[last] = self._with_terminal(last, Pf)
        lo = self.n if last == 0 else 0
        values = self._c2 * M[lo:, lo:][np.triu_indices(M.shape[0] - lo)]
        self.P_upper.data[self._terminal_idx] = values
        if last == 0:
            self._qx = self._c2 * M[self.n :, : self.n]
        if self._osqp is not None:
            self._osqp.update(Px=values, Px_idx=self._terminal_idx)
        if self._tight is not None:
            self._P_full, self._kkt = self.P.tocsc(), None
        self.terminal_key = key

    def q(self, x0: NDArray[np.float64], rho: float | None = None) -> NDArray[np.float64]:
        """The linear term: ``2 c M_{U s} x_0`` on ``U_0`` (``rho`` is unused: no slacks)."""
        q = np.zeros(self.nz)
        q[: self._qx.shape[0]] = self._qx @ x0
        return q

    def bounds(self, x0: NDArray[np.float64], soft: bool = False) -> tuple[NDArray, NDArray]:
        """``(l, u)`` at ``x_0``: ``A^{k_0} x_0`` on the first link."""
        lower, upper = self.l0.copy(), self.u0.copy()
        if self.layout.links:
            lower[: self.n] = upper[: self.n] = self._map[0][:, : self.n] @ x0
        return lower, upper

    def inputs(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        """The planned inputs ``(L, m)``."""
        return z[self.layout.inputs]

    def primal(
        self, x0: NDArray[np.float64], U: NDArray[np.float64], K: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """The primal point of an input plan ``U (j, m)``, extended by ``u = -K x`` to ``L``
        steps, with the block start states rolled out from ``x_0``."""
        z, lay, x = np.zeros(self.nz), self.layout, x0
        starts = dict(zip(np.cumsum(lay.sizes[:-1]).tolist(), lay.starts[1:], strict=True))
        for t in range(self.L):
            if t in starts:
                z[starts[t] : starts[t] + self.n] = x
            u = U[t] if t < len(U) else -K @ x
            z[lay.inputs[t]] = u
            x = self.A @ x + self.B @ u
        return z

    def solve(
        self,
        x0: NDArray[np.float64],
        *,
        soft: bool = False,
        rho: float | None = None,
        warm: tuple[NDArray, NDArray | None] | None = None,
    ) -> Solution:
        """Solve at ``x_0``, optionally from ``warm = (z, y)`` (``soft``, ``rho``: unused)."""
        lower, upper = self.bounds(x0)
        return self._solve_data(self.q(x0), lower, upper, warm)

    def shifted(
        self,
        z: NDArray[np.float64],
        y: NDArray[np.float64],
        length: int,
        K: NDArray[np.float64],
        x0: NDArray[np.float64] | None = None,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """A warm start from the solution ``(z, y)`` of the ``length``-step QP at the previous
        step: its inputs one step earlier, extended by the LQR law, the block start states
        rolled out from the measured ``x0``; the input rows' multipliers one step earlier,
        the links' zero."""
        old, lay, ru, n = self._layout(length), self.layout, self._ru, self.n
        steps = min(self.L, length - 1)
        z_new = np.zeros(self.nz)
        U = z_new[lay.inputs]
        U[:steps] = z[old.inputs[1 : steps + 1]]
        s, t = x0, 0
        for b, kb in enumerate(lay.sizes):  # one block map per block, not one step per step
            if b > 0:
                z_new[lay.starts[b] : lay.starts[b] + n] = s
            w = np.concatenate([s, U[t : t + kb].ravel()])
            if t + kb > steps:  # the old plan ends in this block: u_{L-1} = -K x_{L-1}
                U[steps] = -K @ (self._states[b][kb - 1] @ w)
                w[n + (kb - 1) * self.m :] = U[steps]
            s, t = self._map[b] @ w, t + kb
        z_new[lay.inputs] = U
        y_new = np.zeros(self.Ac.shape[0])
        y_new[lay.links : lay.links + steps * ru] = y[old.links + ru : old.links + (steps + 1) * ru]
        return z_new, y_new


def _block_cost(
    A: NDArray, B: NDArray, Q: NDArray, R: NDArray, N: NDArray, k: int
) -> tuple[NDArray, NDArray]:
    """The stage costs of ``k`` steps as one quadratic ``w' M w`` in ``w = (s, u_0..u_{k-1})``,
    and the maps ``X_j`` with ``x_j = X_j w``, ``j = 0..k``."""
    n, m = B.shape
    X = [np.hstack([np.eye(n), np.zeros((n, k * m))])]
    M = np.zeros((n + k * m, n + k * m))
    for j in range(k):
        V = np.zeros((m, n + k * m))
        V[:, n + j * m : n + (j + 1) * m] = np.eye(m)  # u_j = V w
        cross = X[j].T @ N @ V
        M += X[j].T @ Q @ X[j] + V.T @ R @ V + cross + cross.T
        X.append(A @ X[j] + B @ V)
    return M, np.array(X)


class _Triplets:
    """Sparse entries gathered block by block."""

    def __init__(self) -> None:
        self.rows: list[NDArray] = []
        self.cols: list[NDArray] = []
        self.vals: list[NDArray] = []

    def add(
        self,
        r0: int,
        c0: int,
        M: NDArray,
        keep: NDArray | None = None,
        step: tuple[int, int, int] = (0, 0, 1),
    ) -> tuple[NDArray, NDArray]:
        """Place the nonzeros of ``M`` (and the entries ``keep`` marks) at ``(r0, c0)``, and
        with ``step = (dr, dc, count)`` at ``(r0 + i dr, c0 + i dc)`` for ``i < count``;
        returns the (rows, cols) of the first copy."""
        mask = (M != 0) if keep is None else (M != 0) | keep
        r, c = np.nonzero(mask)
        dr, dc, count = step
        i = np.arange(count)[:, None]
        self.rows.append((r0 + i * dr + r).ravel())
        self.cols.append((c0 + i * dc + c).ravel())
        self.vals.append(np.tile(M[r, c], count))
        return r0 + r, c0 + c

    def csc(self, shape: tuple[int, int]) -> sp.csc_matrix:
        if not self.rows:
            return sp.csc_matrix(shape)
        cat = np.concatenate
        M = sp.csc_matrix((cat(self.vals), (cat(self.rows), cat(self.cols))), shape=shape)
        M.sort_indices()
        return M


def _positions(M: sp.csc_matrix, rows: NDArray, cols: NDArray) -> NDArray[np.int64]:
    """Indices into ``M.data`` of the stored entries ``(rows, cols)`` (sorted indices)."""
    idx = np.empty(rows.size, dtype=np.int64)
    for i, (r, c) in enumerate(zip(rows, cols, strict=True)):
        start, stop = M.indptr[c], M.indptr[c + 1]
        idx[i] = start + np.searchsorted(M.indices[start:stop], r)
        assert M.indices[idx[i]] == r, "terminal entry missing from the pattern"
    return idx


def _two_sided(H: NDArray, h: NDArray) -> tuple[NDArray, NDArray, NDArray]:
    """``(H', low, high)`` with ``low <= H' u <= high`` the same set as ``H u <= h``: each pair
    of opposite rows (a box's two sides) becomes one two-sided row, which OSQP takes as is."""
    rows, low, high, used = [], [], [], np.zeros(H.shape[0], dtype=bool)
    for i in range(H.shape[0]):
        if used[i]:
            continue
        used[i] = True
        twin = np.flatnonzero(~used & np.all(np.abs(H + H[i]) <= 1e-14, axis=1))
        rows.append(H[i])
        high.append(h[i])
        low.append(-h[twin[0]] if twin.size else -np.inf)
        if twin.size:
            used[twin[0]] = True
    return np.array(rows).reshape(-1, H.shape[1]), np.array(low), np.array(high)


def _rows(polytope: Polytope | None, dim: int) -> tuple[NDArray, NDArray]:
    """``(H, h)`` of a polytope; no rows for None (the whole space)."""
    return (np.zeros((0, dim)), np.zeros(0)) if polytope is None else (polytope.H, polytope.h)
