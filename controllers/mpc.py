"""Online linear MPC and the exact constrained LQR (Scokaert and Rawlings 1998) as policies.

Both solve the sparse finite-horizon QP of ``lqbench.controllers.mpc_qp`` at every step, with
the problem's input set (saturation box and input constraints, physical units) at every step
and its state set at steps 1..N, and record every solve (``log``, ``statistics()``).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from lqbench.controllers.mpc_qp import (
    QPSOLVERS,
    CondensedQP,
    HorizonQP,
    MPCError,
    Solution,
)
from lqbench.controllers.policy import Controller
from lqbench.envs import LQProblem
from lqbench.lq import dlqr, riccati_recursion
from lqbench.lq.polytope import Polytope

#: A slack above this (a distance, in the state's units) counts as used: 100 times OSQP's
#: absolute tolerance, the size of a primal residual an unpolished solution may keep.
SLACK_TOL = 1e-6
#: The default L1 weight is this many times ``2 ||P_f|| d`` (see ``_QPController``).
RHO_FACTOR = 10.0
#: MPC's QP forms: ``"sparse"`` (``HorizonQP``), ``"condensed"`` (``CondensedQP``, inputs-only
#: constraints) and ``"auto"``: condensed where it applies and OSQP solves it, else sparse.
FORMULATIONS = ("auto", "sparse", "condensed")


class SolveLog:
    """Per-step record of a QP controller: one entry per state it acted on.

    Fields (lists, one item per step): ``status`` (the solver's status of the solve whose
    input was applied), ``solve_time`` (seconds in the solver, all solves of the step),
    ``iterations`` (ADMM iterations, all solves; 0 for qpsolvers' solvers), ``slack``
    (largest slack of the applied plan), ``horizon`` (steps of the applied QP; 0 where
    ConstrainedLQR applied the LQR input in ``O_inf``, no QP), ``infeasible``
    (the hard QP had no solution; the soft one was applied), ``penalty_raised`` (the soft
    QP used slack although the hard one was feasible: the L1 weight was raised above the
    hard QP's multipliers and the hard solution applied), ``certified`` (ConstrainedLQR: the
    predicted ``x_N`` lay in ``O_inf``; MPC: always True).
    """

    FIELDS = (
        "status", "solve_time", "iterations", "slack", "horizon", "infeasible",
        "penalty_raised", "certified",
    )  # fmt: skip

    def __init__(self) -> None:
        for name in self.FIELDS:
            setattr(self, name, [])

    def append(self, **entry: Any) -> None:
        for name in self.FIELDS:
            getattr(self, name).append(entry[name])

    def __len__(self) -> int:
        return len(self.status)

    def statistics(self) -> dict[str, Any]:
        """Counts and times: ``steps``, ``status`` (count per status), ``infeasible``,
        ``penalty_raised``, ``slack_steps``, ``uncertified``, ``mean_solve_time`` /
        ``max_solve_time`` [s], ``mean_iterations`` / ``max_iterations``, ``mean_horizon`` /
        ``max_horizon``."""
        steps = len(self)
        statuses, counts = np.unique(np.array(self.status, dtype=str), return_counts=True)
        t = np.array(self.solve_time, dtype=float)
        it = np.array(self.iterations, dtype=float)
        N = np.array(self.horizon, dtype=float)

        def stat(f, a: NDArray) -> float:
            return float(f(a)) if a.size else float("nan")

        return {
            "steps": steps,
            "status": dict(zip(statuses.tolist(), counts.tolist(), strict=True)),
            "infeasible": int(np.sum(self.infeasible)),
            "penalty_raised": int(np.sum(self.penalty_raised)),
            "slack_steps": int(np.sum(np.array(self.slack) > SLACK_TOL)),
            "uncertified": int(steps - np.sum(self.certified)),
            "mean_solve_time": stat(np.mean, t),
            "max_solve_time": stat(np.max, t),
            "mean_iterations": stat(np.mean, it),
            "max_iterations": stat(np.max, it),
            "mean_horizon": stat(np.mean, N),
            "max_horizon": stat(np.max, N),
        }


def _positive_int(owner: str, name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
        raise MPCError(f"{name} of {owner} must be an integer >= 1; found {value!r}")
    return int(value)


class _QPController(Controller):
    """What MPC and ConstrainedLQR share: validation, the LQR data, the cache of QPs, the
    hard/soft solve with its exactness check, and the log.

    The L1 weight of the state slacks at a state ``x_0``: ``soft_state_penalty`` when a
    number; for ``"auto"`` (and for the fallback of hard constraints)
    ``rho(x_0) = RHO_FACTOR * 2 ||P_f|| max(d, |x_0|)``, with ``d`` the largest distance of a
    state (or terminal) constraint plane from the origin. ``2 ||P_f|| r`` is the largest
    gradient of the unconstrained value ``x'P_f x`` on the ball of radius ``r``: the size
    the multiplier of a (unit-normal) state constraint takes when the input bounds are not
    what makes it bind. The L1 penalty is exact when the weight exceeds the largest
    multiplier of the hard QP, which no bound from the data guarantees near the edge of the
    feasible set (the multipliers grow without bound there), so every step that uses slack
    checks it: if the hard QP is feasible its solution is applied and the weight's floor
    ``rho`` is raised to twice the hard QP's largest multiplier (``penalty_raised`` in the
    log). Slack is therefore only ever applied when the hard QP is infeasible
    (``infeasible``).
    """

    #: Whether the QPs are ``CondensedQP`` (MPC's ``formulation``); otherwise ``HorizonQP``.
    _condensed = False

    def __init__(
        self,
        problem: LQProblem,
        *,
        observe: str,
        time_aware: bool,
        terminal_set: Polytope | None,
        soft_state_penalty: float | str | None,
        solver: str,
        settings: dict | None,
    ):
        owner = type(self).__name__
        if observe != "state":
            raise MPCError(
                f"{owner} needs the full state (observe='state'); found observe={observe!r} "
                "(a partially observed task needs an estimator)"
            )
        if terminal_set is not None and (
            not isinstance(terminal_set, Polytope) or terminal_set.dim != problem.n
        ):
            found = (
                f"a Polytope of dimension {terminal_set.dim}"
                if isinstance(terminal_set, Polytope)
                else type(terminal_set).__name__
            )
            raise MPCError(
                f"terminal_set of {owner} must be a Polytope over the state (dimension "
                f"{problem.n}) or None; found {found}"
            )
        soft = soft_state_penalty
        #: True when the slack weight is the task's own state penalty: the QP's objective is
        #: then the task's cost, and no exactness check replaces a soft plan by a hard one.
        self._task_penalty = soft == "task" and bool(problem.state_penalty)
        if soft == "task":  # a zero penalty charges nothing: constraints are kept hard
            soft = problem.state_penalty or None
        if soft is not None and soft != "auto":
            ok = isinstance(soft, int | float) and not isinstance(soft, bool)
            if not ok or not np.isfinite(soft) or soft <= 0:
                raise MPCError(
                    f"soft_state_penalty of {owner} must be 'task', None (hard), 'auto' or a "
                    f"number > 0; found {soft_state_penalty!r}"
                )
        if solver != "osqp" and solver not in QPSOLVERS:
            raise MPCError(
                f"solver of {owner} must be 'osqp' or one of {list(QPSOLVERS)}; found {solver!r}"
            )
        if settings is not None and not isinstance(settings, dict):
            raise MPCError(f"settings of {owner} must be a dict of OSQP settings or None")
        super().__init__(problem, observe=observe, time_aware=time_aware)
        pb = problem
        self.terminal_set = terminal_set
        self.soft = soft is not None
        self.solver, self.settings = solver, dict(settings or {})
        self.K, self.P = dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)
        if not pb.infinite_horizon:
            self.gains, self.P_k = riccati_recursion(
                pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, pb.horizon
            )
        planes = [s.h for s in (pb.state_set, terminal_set) if s is not None]
        self._distance = max((float(h.max(initial=0.0)) for h in planes), default=1.0)
        self._gradient = RHO_FACTOR * 2 * float(np.linalg.norm(pb.terminal_weight, 2))
        #: Floor of the L1 weight: the stated penalty, or 0 for "auto" (raised by the check).
        self.rho = float(soft) if isinstance(soft, int | float) else 0.0
        self._auto = not isinstance(soft, int | float)
        self._qps: dict[Any, HorizonQP | CondensedQP] = {}
        self.log = SolveLog()
        self._qp(self._first_key())  # builds one QP: bad settings fail here, not mid-episode

    def _first_key(self) -> Any:
        raise NotImplementedError

    def _build(
        self, length: int, Pf: NDArray, terminal_set: Polytope | None
    ) -> HorizonQP | CondensedQP:
        pb = self.problem
        try:
            if self._condensed:
                return CondensedQP(
                    pb.A, pb.B, pb.Q, pb.R, pb.N, Pf, length, input_set=pb.input_set,
                    solver=self.solver, settings=self._solver_settings(),
                )  # fmt: skip
            return HorizonQP(
                pb.A, pb.B, pb.Q, pb.R, pb.N, Pf, length, input_set=pb.input_set,
                state_set=pb.state_set, terminal_set=terminal_set,
                solver=self.solver, settings=self._solver_settings(),
            )  # fmt: skip
        except ValueError as exc:
            if "settings" in str(exc).lower():
                raise MPCError(f"settings of {type(self).__name__}: {exc}") from None
            raise

    def _solver_settings(self) -> dict:
        return self.settings

    def _qp(self, key: Any) -> HorizonQP:
        raise NotImplementedError

    def statistics(self) -> dict[str, Any]:
        """``log.statistics()``: counts of statuses, infeasible steps, raised penalties,
        steps with slack, uncertified steps; mean and max solve time and iterations."""
        return self.log.statistics()

    def reset_log(self) -> None:
        """Start a fresh ``log``."""
        self.log = SolveLog()

    def penalty(self, x0: NDArray[np.float64]) -> float:
        """The L1 weight of the state slacks at ``x0`` (see the class docstring)."""
        if not self._auto:
            return self.rho
        return max(self.rho, self._gradient * max(self._distance, float(np.linalg.norm(x0))))

    def _solve(self, qp: HorizonQP, x0: NDArray, warm: tuple | None) -> tuple[Solution, dict]:
        """The applied solution at ``x0`` and its log fields (hard/soft logic above)."""
        info = {"infeasible": False, "penalty_raised": False}
        rho = self.penalty(x0)
        sol = qp.solve(x0, soft=self.soft, rho=rho, warm=warm)
        solves = [sol]
        if not self.soft and not sol.solved and qp.has_slack:
            info["infeasible"] = True
            sol = qp.solve(x0, soft=True, rho=rho, warm=warm)
            solves.append(sol)
        elif self.soft and not self._task_penalty and sol.solved and sol.slack > SLACK_TOL:
            hard = qp.solve(x0, soft=False, rho=rho, warm=(sol.z * ~qp.slack_mask, None))
            solves.append(hard)
            if hard.solved:
                s = qp.sections
                multipliers = np.abs(hard.y[np.r_[s[2] : s[3], s[4] : s[5]]])
                self.rho = max(self.rho, 2 * float(multipliers.max(initial=0.0)))
                info["penalty_raised"], sol = True, hard
            else:
                info["infeasible"] = True
        spent = sum(s.solve_time for s in solves)
        iters = sum(s.iterations for s in solves)
        if not sol.solved:
            raise RuntimeError(
                f"{type(self).__name__}: the QP at x0 = {x0} was not solved "
                f"(solver {self.solver}: {sol.status})"
            )
        info.update(status=sol.status, solve_time=spent, iterations=iters, slack=sol.slack)
        return sol, info

    def _law_cost(self, problem: LQProblem) -> float | None:
        """Without constraints (in the design and the task) and without a terminal set the
        QP's solution is the LQR law (finite tasks: its time-varying gains), whose cost is
        ``linear_policy_cost``; None otherwise."""
        if self.problem.constrained or problem.constrained or self.terminal_set is not None:
            return None
        if (problem.n, problem.m) != (self.problem.n, self.problem.m):
            return None
        gains = self.K if self.problem.infinite_horizon else self.gains
        return self._state_feedback_cost(problem, gains)


class MPC(_QPController):
    """Linear model predictive control: at each state the ``N``-step QP, apply its first input.

    Stage cost ``x'Qx + u'Ru + 2x'Nu``; terminal cost ``x_N' P_f x_N`` with ``P_f = P_inf``
    (``problem.terminal_weight``) on an infinite-horizon task. On a finite-horizon task the
    horizon shrinks to the remaining steps, ``min(N, T - k)``, and ``P_f = P_{k+N}`` of the
    Riccati recursion from ``Qf`` (``Qf`` itself once ``k + N >= T``): the unconstrained
    cost-to-go, so that with inactive constraints the law is exactly the time-varying LQR.
    Input set at every step, state set at steps 1..N, optional terminal set on ``x_N``.

    Each QP is set up once and reused: only ``q``, ``l``, ``u`` change with the state, so the
    factorisation is reused at every step (one QP on an infinite task; on a finite task one
    N-step QP whose terminal block is rewritten at each step, a numeric refactorisation on
    the same pattern, and one per shorter length of the last N - 1 steps).
    With ``warm_start`` the memory of each env holds its last plan and multipliers, and the
    next solve starts from them shifted one step (inputs extended by ``-K x``, states rolled
    out from the measured state); an episode starts from the LQR rollout. Without it OSQP
    starts cold (``warm_starting=False``).

    Args:
        problem: A fully observed problem.
        horizon: ``N >= 1`` steps.
        terminal_set: A Polytope over ``x_N`` (e.g. an invariant set), or None.
        soft_state_penalty: ``"task"`` (default): on a task whose state set carries an
            exact penalty in its cost (``problem.state_penalty``), the QP charges that same
            L1 penalty, so MPC plans with the task's own stage cost and slack is part of
            the plan, not an infeasibility; on a task without one, hard constraints. None:
            hard state (and terminal) constraints; a step whose QP is infeasible is counted
            and solved soft with the default weight. ``"auto"`` or a number ``rho > 0``:
            soft from the start, L1 weight ``rho`` (see the exactness check of
            ``_QPController``).
        warm_start: Start each solve from the previous plan shifted (see above).
        solver: ``"osqp"`` (default), or ``"clarabel"`` / ``"daqp"`` through qpsolvers (a
            fresh solve each step, for cross-checks).
        settings: OSQP settings overriding ``OSQP_SETTINGS`` (``eps_abs = eps_rel = 1e-8``
            with polishing).
        formulation: ``"auto"`` (default): the partially condensed QP (``CondensedQP``,
            cheaper ADMM iterations) on a problem constrained on its inputs only and solved
            by OSQP, the sparse QP (``HorizonQP``) otherwise; or ``"sparse"`` /
            ``"condensed"`` to choose. Both have the same solution.
        observe: Must be ``"state"``.
        time_aware: Whether observations carry the time feature.

    Attributes:
        log: The ``SolveLog`` of every step acted on (status, solve time, iterations, slack,
            horizon, infeasible and penalty-raised flags); ``statistics()`` summarises it
            (counts, mean and max solve time) and ``reset_log()`` starts a new one.

    Raises:
        MPCError: A bad argument, named (horizon, terminal_set, soft_state_penalty, solver,
            settings), or an env observing outputs.
    """

    def __init__(
        self,
        problem: LQProblem,
        *,
        horizon: int = 10,
        terminal_set: Polytope | None = None,
        soft_state_penalty: float | str | None = "task",
        warm_start: bool = True,
        solver: str = "osqp",
        settings: dict | None = None,
        formulation: str = "auto",
        observe: str = "state",
        time_aware: bool = False,
    ):
        self.horizon = _positive_int("MPC", "horizon", horizon)
        if not isinstance(warm_start, bool):
            raise MPCError(f"warm_start of MPC must be True or False; found {warm_start!r}")
        self.warm_start = warm_start and solver == "osqp"
        inputs_only = problem.state_set is None and terminal_set is None
        if formulation not in FORMULATIONS:
            raise MPCError(
                f"formulation of MPC must be one of {list(FORMULATIONS)}; found {formulation!r}"
            )
        if formulation == "condensed" and not inputs_only:
            raise MPCError(
                "formulation='condensed' of MPC needs constraints on the inputs only; found "
                + ("a state set" if problem.state_set is not None else "a terminal set")
            )
        self.formulation = formulation
        self._condensed = formulation == "condensed" or (
            formulation == "auto" and inputs_only and solver == "osqp"
        )
        super().__init__(
            problem, observe=observe, time_aware=time_aware, terminal_set=terminal_set,
            soft_state_penalty=soft_state_penalty, solver=solver, settings=settings,
        )  # fmt: skip
        qp = self._qps[self._first_key()]
        # the memory row is [z | y | started], each part of the largest QP's size
        lengths = {self._key(k)[0] for k in range(self.problem.horizon or 1)}
        sizes = np.array([qp.size(length) for length in lengths])
        self._nz = int(sizes[:, 0].max())
        self.memory_dim = self._nz + int(sizes[:, 1].max()) + 1 if self.warm_start else 0

    def _solver_settings(self) -> dict:
        if self.solver != "osqp":
            return self.settings
        return {"warm_starting": self.warm_start, **self.settings}

    def _key(self, k: int) -> tuple[int, int]:
        """(length, time of the terminal weight) of the QP at time ``k``; ``-1``: ``P_inf``;
        ``-2``: the full-length QP of a finite task, whose terminal weight moves with ``k``."""
        pb = self.problem
        if pb.infinite_horizon:
            return self.horizon, -1
        k = min(max(k, 0), pb.horizon - 1)
        length = min(self.horizon, pb.horizon - k)
        return (length, -2) if k + length < pb.horizon else (length, pb.horizon)

    def _first_key(self) -> tuple[int, int]:
        return self._key(0)

    def _qp(self, key: tuple[int, int]) -> HorizonQP:
        if key not in self._qps:
            length, end = key
            Pf = self.problem.terminal_weight if end != -2 else self.P_k[length]
            self._qps[key] = self._build(length, Pf, self.terminal_set)
            self._qps[key].terminal_key = length if end == -2 else end
        return self._qps[key]

    def _qp_at(self, k: int) -> HorizonQP:
        """The QP at time ``k``, its terminal weight ``P_{k+N}`` set on a finite task."""
        qp = self._qp(self._key(k))
        if self._key(k)[1] == -2:
            end = min(max(k, 0), self.problem.horizon - 1) + qp.L
            if qp.terminal_key != end:
                qp.set_terminal(self.P_k[end], end)
        return qp

    def _control(
        self, obs: NDArray[np.float64], k: NDArray[np.int64], memory: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        u = np.zeros((obs.shape[0], self.problem.m))
        next_memory = np.zeros_like(memory)
        for i, (x0, ki) in enumerate(zip(obs, k, strict=True)):
            qp = self._qp_at(int(ki))
            warm = self._warm(qp, x0, int(ki), memory[i]) if self.warm_start else None
            sol, info = self._solve(qp, x0, warm)
            self.log.append(horizon=qp.L, certified=True, **info)
            u[i] = sol.z[: self.problem.m]
            if self.warm_start:
                next_memory[i] = self._remember(qp, sol.z, sol.y)
        return u, next_memory

    def _warm(self, qp: HorizonQP, x0: NDArray, k: int, row: NDArray) -> tuple:
        """The previous solution shifted one step (the LQR rollout at an episode start)."""
        if row[-1] == 0:
            return qp.primal(x0, np.zeros((0, self.problem.m)), self.K), None
        return qp.shifted(row[: self._nz], row[self._nz : -1], self._key(k - 1)[0], self.K, x0)

    def _exact_cost(self, problem: LQProblem) -> float | None:
        """``linear_policy_cost`` of the LQR gains on an unconstrained design and task without
        a terminal set (the QP's solution is then the LQR law); None otherwise."""
        return self._law_cost(problem)

    def _remember(self, qp: HorizonQP, z: NDArray, y: NDArray) -> NDArray:
        """The memory row ``[z | y | 1]``, each padded to the full-length QP's size."""
        row = np.zeros(self.memory_dim)
        row[: z.size], row[self._nz : self._nz + y.size], row[-1] = z, y, 1.0
        return row
