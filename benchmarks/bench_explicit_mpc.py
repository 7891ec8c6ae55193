"""Explicit MPC benchmark: time per control step of the explicit law (point location) against
solving the same condensed QP online with OSQP and DAQP, side by side in one run.

The problem is the input-constrained double integrator of Bemporad et al. (2002); each
horizon's partition is computed once, then every method is timed on the same states of a
closed-loop trajectory (one state per call, as a controller runs). Prints a Markdown table
with the ratios online / explicit. Usage: ``python benchmarks/bench_explicit_mpc.py [--quick]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import osqp
import scipy.sparse

from lqbench.controllers import ExplicitMPC
from lqbench.envs import LQProblem
from lqbench.experiments.bench_rows import record_time
from lqbench.lq.polytope import Polytope


def problem() -> LQProblem:
    return LQProblem(
        np.array([[1.0, 1.0], [0.0, 1.0]]), np.array([[0.0], [1.0]]), np.diag([1.0, 0.0]),
        np.array([[0.1]]), u_scale=1.0, saturate=True,
    )  # fmt: skip


def states(mpc: ExplicitMPC, count: int) -> np.ndarray:
    """A closed-loop trajectory of the explicit law from far out, restarted when it settles or
    leaves the box |x_i| <= 15 over which the partition is computed."""
    rng = np.random.default_rng(0)
    X, x = [], rng.uniform(-10, 10, size=2)
    for _ in range(count):
        X.append(x)
        u, _ = mpc.evaluate(x)
        x = mpc.problem.A @ x + mpc.problem.B @ u[0]
        if np.linalg.norm(x) < 1e-2 or np.max(np.abs(x)) > 15:
            x = rng.uniform(-10, 10, size=2)
    return np.array(X)


def per_step(fn, X: np.ndarray, repeats: int) -> tuple[float, np.ndarray]:
    """Best over ``repeats`` of the mean time of ``fn(x)`` per state, and the inputs."""
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = np.array([fn(x) for x in X])
        best = min(best, (time.perf_counter() - start) / len(X))
    return best, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="fewer states and horizons")
    args = parser.parse_args()
    horizons, count, repeats = ([2, 4], 200, 3) if args.quick else ([2, 4, 6, 8], 1000, 5)
    box = Polytope.box([-15.0, -15.0], [15.0, 15.0])
    print("\n### Explicit vs online MPC: time per step [us], input-constrained double integrator\n")
    print("| N | regions | offline [s] | explicit | OSQP | DAQP | OSQP/explicit | DAQP/explicit "
          "| max abs(u_explicit - u_OSQP) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    for N in horizons:
        print(row(N, box, count, repeats))


def row(N: int, box: Polytope, count: int, repeats: int) -> str:
    """One table row: the partition of horizon N, then the three methods on the same states."""
    start = time.perf_counter()
    mpc = ExplicitMPC(problem(), horizon=N, parameter_set=box)
    offline = time.perf_counter() - start
    qp = mpc.qp
    X = states(mpc, count)
    solver = osqp.OSQP()
    solver.setup(
        scipy.sparse.csc_matrix(qp.H), qp.F @ X[0], scipy.sparse.csc_matrix(qp.G),
        np.full(qp.G.shape[0], -np.inf), qp.w + qp.S @ X[0], verbose=False,
        eps_abs=1e-6, eps_rel=1e-6,
    )  # fmt: skip

    def online(x: np.ndarray) -> float:
        solver.update(q=qp.F @ x, u=qp.w + qp.S @ x)
        return solver.solve().x[0]

    t_exp, u_exp = per_step(lambda x: mpc.evaluate(x)[0][0, 0], X, repeats)
    t_osqp, u_osqp = per_step(online, X, repeats)
    t_daqp, _ = per_step(lambda x: qp.solve(x, "daqp")[0], X, repeats)
    for anchor, t in (("online OSQP", t_osqp), ("online DAQP", t_daqp)):
        record_time("explicit_mpc", f"N={N}", "explicit law step", t_exp, anchor, t)
    return (
        f"| {N} | {mpc.n_regions} | {offline:.2f} | {1e6 * t_exp:.1f} | {1e6 * t_osqp:.1f} "
        f"| {1e6 * t_daqp:.1f} | {t_osqp / t_exp:.1f} | {t_daqp / t_exp:.1f} "
        f"| {np.max(np.abs(u_exp - u_osqp)):.1e} |"
    )


if __name__ == "__main__":
    main()
