"""The exact infinite-horizon constrained LQR of Scokaert and Rawlings (1998, IEEE TAC 43(8),
"Constrained linear quadratic regulation") as a policy."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from lqbench.controllers.invariant import invariant_set
from lqbench.controllers.mpc import _positive_int, _QPController
from lqbench.controllers.mpc_qp import HorizonQP, MPCError
from lqbench.envs import LQProblem
from lqbench.lq.polytope import Polytope

#: ``x_N`` is taken to lie in ``O_inf`` when no row of ``O_inf`` is exceeded by more than
#: this, relative to ``max(1, |h|)``: far above the polished QP's rounding, far below any
#: distance that changes the applied input beyond the solver tolerance.
CERTIFY_TOL = 1e-7
#: Steps of Gilbert and Tan's iteration tried before ``invariant_set`` gives up.
INVARIANT_MAX_STEPS = 500
#: ``log.status`` of a step whose state lay in ``O_inf``: the LQR input was applied, no QP
#: solved (``log.horizon`` 0).
IN_O_INF = "in O_inf: LQR"


class ConstrainedLQR(_QPController):
    """The infinite-horizon constrained optimum ``min sum_k c_k`` subject to the input set at
    every step and the state set at every step after the first, for a deterministic plant.

    At a state in ``O_inf`` (below) the LQR input ``-K x`` is the constrained optimum: the
    LQR closed loop from there meets every constraint, and it is the unconstrained optimum.
    It is applied without a QP (``log.horizon`` 0, ``log.status`` ``IN_O_INF``). At any
    other state the ``N``-step QP with terminal cost ``x_N' P_inf x_N`` and no terminal
    constraint is solved for ``N = horizon, 2 horizon, 4 horizon, ...`` up to
    ``max_horizon`` until its predicted ``x_N`` lies in ``O_inf``, the maximal positively
    invariant set of the LQR closed loop ``x+ = (A - BK) x`` under the input and state
    constraints (Gilbert and Tan 1991). From there the LQR law is admissible and optimal, so
    the first input is the infinite-horizon constrained optimum, certified (Scokaert and
    Rawlings 1998, Theorem 2). On a -Det task (W = 0) the episode cost is therefore the
    constrained optimum for that ``x_0``; on a noisy task the law is the certainty-equivalent
    one (each step optimal for the noise-free future). The ``N`` applied at each step is in
    ``log.horizon``; a step at which ``max_horizon`` did not certify applies the
    ``max_horizon`` input and is counted (``log.certified`` False,
    ``statistics()["uncertified"]``), never silently.

    On a finite-horizon task the exact optimum needs no certificate: it is the QP over the
    remaining ``T - k`` steps with terminal cost ``Qf``, solved at every step.

    Each QP is solved from the LQR rollout of the measured state (the next larger ``N`` from
    the previous plan extended by the LQR law), so the law has no memory.

    Args:
        problem: A fully observed problem.
        horizon: First ``N >= 1`` tried.
        max_horizon: Largest ``N`` tried (``>= horizon``).
        soft_state_penalty, solver, settings, observe, time_aware: As for ``MPC``.

    Raises:
        MPCError: A bad argument (named), an env observing outputs, or an ``O_inf`` that is
            not finitely determined.
    """

    def __init__(
        self,
        problem: LQProblem,
        *,
        horizon: int = 8,
        max_horizon: int = 256,
        soft_state_penalty: float | str | None = "task",
        solver: str = "osqp",
        settings: dict | None = None,
        observe: str = "state",
        time_aware: bool = False,
    ):
        self.horizon = _positive_int("ConstrainedLQR", "horizon", horizon)
        self.max_horizon = _positive_int("ConstrainedLQR", "max_horizon", max_horizon)
        if self.max_horizon < self.horizon:
            raise MPCError(
                f"max_horizon of ConstrainedLQR must be >= horizon ({self.horizon}); "
                f"found {max_horizon}"
            )
        super().__init__(
            problem, observe=observe, time_aware=time_aware, terminal_set=None,
            soft_state_penalty=soft_state_penalty, solver=solver, settings=settings,
        )  # fmt: skip
        self.horizons = []
        N = self.horizon
        while N < self.max_horizon:
            self.horizons.append(N)
            N *= 2
        self.horizons.append(self.max_horizon)
        self.O_inf = self._invariant_set() if problem.infinite_horizon else None

    def _invariant_set(self) -> Polytope | None:
        """``O_inf`` of ``u = -K x`` under the task's input and state sets
        (``invariant_set``; None: no constraints, the whole space)."""
        if not self.problem.constrained:
            return None
        return invariant_set(self.problem, K=self.K, max_steps=INVARIANT_MAX_STEPS).polytope

    def _exact_cost(self, problem: LQProblem) -> float | None:
        """``linear_policy_cost`` of the LQR gains on an unconstrained design and task (the
        law is then the LQR); None otherwise."""
        return self._law_cost(problem)

    def _invariant(self, x: NDArray[np.float64]) -> bool:
        """Whether ``x`` lies in ``O_inf`` to ``CERTIFY_TOL``."""
        if self.O_inf is None:
            return True
        tol = CERTIFY_TOL * max(1.0, float(np.abs(self.O_inf.h).max()))
        return bool(self.O_inf.violation(x) <= tol)

    def _first_key(self) -> int:
        return self.horizon if self.problem.infinite_horizon else self.problem.horizon

    def _qp(self, length: int) -> HorizonQP:
        """Infinite task: the ``length``-step QP with ``P_inf``; finite: the remaining
        ``length = T - k`` steps with ``Qf``."""
        if length not in self._qps:
            self._qps[length] = self._build(length, self.problem.terminal_weight, None)
        return self._qps[length]

    def _control(
        self, obs: NDArray[np.float64], k: NDArray[np.int64], memory: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        u = np.zeros((obs.shape[0], self.problem.m))
        for i, (x0, ki) in enumerate(zip(obs, k, strict=True)):
            u[i] = self._input(x0, int(ki))
        return u, memory

    def _input(self, x0: NDArray[np.float64], k: int) -> NDArray[np.float64]:
        pb = self.problem
        warm = self.solver == "osqp"
        if not pb.infinite_horizon:
            qp = self._qp(pb.horizon - min(max(k, 0), pb.horizon - 1))
            start = (qp.primal(x0, np.zeros((0, pb.m)), self.K), None) if warm else None
            sol, info = self._solve(qp, x0, start)
            self.log.append(horizon=qp.L, certified=True, **info)
            return qp.inputs(sol.z)[0]
        if self._invariant(x0):  # the LQR law is admissible from here on, hence optimal
            self.log.append(
                status=IN_O_INF, solve_time=0.0, iterations=0, slack=0.0, horizon=0,
                infeasible=False, penalty_raised=False, certified=True,
            )  # fmt: skip
            return -self.K @ x0
        U = np.zeros((0, pb.m))
        total = {"solve_time": 0.0, "iterations": 0}
        for N in self.horizons:
            qp = self._qp(N)
            sol, info = self._solve(qp, x0, (qp.primal(x0, U, self.K), None) if warm else None)
            total["solve_time"] += info.pop("solve_time")
            total["iterations"] += info.pop("iterations")
            x_N = qp.states(sol.z)[-1]
            certified = not info["infeasible"] and self._invariant(x_N)
            if certified or info["infeasible"]:
                break  # an infeasible N-step QP means an infeasible infinite-horizon problem
            U = qp.inputs(sol.z)
        self.log.append(horizon=qp.L, certified=certified or info["infeasible"], **info, **total)
        return qp.inputs(sol.z)[0]
