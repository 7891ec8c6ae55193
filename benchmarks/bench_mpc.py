"""MPC time per step: lqbench's OSQP formulations (the default partially condensed QP, warm
and cold, and the sparse one, warm) against the same QP written in cvxpy (``cp.Parameter``
initial state, solved by OSQP through cvxpy with the same tolerances and polishing, cvxpy's
own warm start), side by side in one run. The condensed QP stops ADMM at ``LOOSE_EPS`` and
keeps the polished plan only where it meets the KKT conditions at the tight tolerances (else
ADMM goes on to them): its plan is at least as accurate as the tight single-stage solve.

Run: ``.venv/bin/python benchmarks/bench_mpc.py [--quick]`` (about a minute). Every variant
acts on the same sequence of states: a closed-loop episode of the registered task recorded once
with lqbench's MPC, then replayed in order, so warm starts see what they would in closed loop.
Times are wall time per step of the whole call (``predict`` for lqbench, ``Problem.solve`` for
cvxpy), best of ``--repeats`` passes. Also printed: mean OSQP iterations, and the largest
difference of the first input between lqbench and cvxpy (both polished: agreement to rounding).
"""

from __future__ import annotations

import argparse
import time

import cvxpy as cp
import gymnasium as gym
import numpy as np

import lqbench.envs  # noqa: F401  (registers the tasks)
from lqbench.controllers import MPC
from lqbench.controllers.mpc_qp import OSQP_SETTINGS
from lqbench.experiments.bench_rows import Target, record_time

TASK = "lqbench/Quadrotor-Sat-v1"
#: The issue's target: warm-started lqbench at least this many times faster than cvxpy.
TARGET = 10.0


def record_states(env_id: str, horizon: int, steps: int, seed: int = 0) -> np.ndarray:
    """Observations of one closed-loop episode under MPC(horizon), shape (steps, n)."""
    env = gym.make(env_id)
    policy = MPC.from_env(env, horizon=horizon)
    obs, _ = env.reset(seed=seed)
    states, state = [], None
    for _ in range(steps):
        states.append(obs)
        action, state = policy.predict(obs, state)
        obs, *_ = env.step(action)
    return np.array(states)


def time_lqbench(
    pb, states: np.ndarray, horizon: int, warm: bool, repeats: int, formulation: str = "auto"
):
    """(seconds per step, mean iterations, first inputs) of MPC on the state sequence."""
    best, inputs, iters = np.inf, None, np.nan
    for _ in range(repeats):
        policy = MPC.from_problem(pb, horizon=horizon, warm_start=warm, formulation=formulation)
        state, out = None, []
        start = time.perf_counter()
        for x in states:
            action, state = policy.predict(x, state)
            out.append(action)
        best = min(best, (time.perf_counter() - start) / len(states))
        inputs = pb.u_scale * np.array(out, dtype=np.float64)
        iters = policy.statistics()["mean_iterations"]
    return best, iters, inputs


def cvxpy_problem(pb, horizon: int) -> tuple[cp.Problem, cp.Parameter, cp.Variable]:
    """The same QP: stage cost [x; u]' [[Q, N], [N', R]] [x; u], terminal x_N' P_inf x_N,
    the input set at every step; the initial state a parameter (DPP, canonicalised once)."""
    n, m = pb.n, pb.m
    x0 = cp.Parameter(n)
    x, u = cp.Variable((horizon + 1, n)), cp.Variable((horizon, m))
    M = np.block([[pb.Q, pb.N], [pb.N.T, pb.R]])
    M = 0.5 * (M + M.T)
    cost = sum(cp.quad_form(cp.hstack([x[k], u[k]]), M, assume_PSD=True) for k in range(horizon))
    cost += cp.quad_form(x[horizon], pb.terminal_weight, assume_PSD=True)
    H, h = pb.input_set.H, pb.input_set.h
    constraints = [x[0] == x0, x[1:].T == pb.A @ x[:-1].T + pb.B @ u.T, H @ u.T <= h[:, None]]
    return cp.Problem(cp.Minimize(cost), constraints), x0, u


def time_cvxpy(pb, states: np.ndarray, horizon: int, repeats: int):
    """(seconds per step, mean iterations, first inputs) of the cvxpy formulation."""
    options = {
        "eps_abs": OSQP_SETTINGS["eps_abs"],
        "eps_rel": OSQP_SETTINGS["eps_rel"],
        "polishing": True,
        "max_iter": OSQP_SETTINGS["max_iter"],
    }
    best, inputs, iters = np.inf, None, np.nan
    for _ in range(repeats):
        problem, x0, u = cvxpy_problem(pb, horizon)
        x0.value = states[0].astype(np.float64)
        problem.solve(solver=cp.OSQP, warm_start=True, **options)  # canonicalise off the clock
        out, its = [], []
        start = time.perf_counter()
        for x in states:
            x0.value = x.astype(np.float64)
            problem.solve(solver=cp.OSQP, warm_start=True, **options)
            out.append(u.value[0].copy())
            its.append(problem.solver_stats.num_iters)
        best = min(best, (time.perf_counter() - start) / len(states))
        inputs, iters = np.array(out), float(np.mean(its))
    return best, iters, inputs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer steps and repeats")
    parser.add_argument("--repeats", type=int, default=None)
    parser.add_argument("--task", default=TASK, help=f"registered task id (default {TASK})")
    args = parser.parse_args()
    steps = 40 if args.quick else 150
    repeats = args.repeats or (1 if args.quick else 3)
    task = args.task
    pb = gym.make(task).unwrapped.problem
    print(f"### MPC time per step on {task} (n = {pb.n}, m = {pb.m}), {steps} closed-loop states\n")
    print(
        "| N | lqbench warm [ms] | lqbench cold [ms] | sparse warm [ms] | cvxpy+OSQP warm [ms] | "
        "**cvxpy / lqbench warm** | cvxpy / sparse warm | cold / warm | "
        "iterations warm / cold / sparse / cvxpy | max abs du |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    worst = np.inf
    for N in (10, 30, 100):
        states = record_states(task, N, steps)
        t_warm, it_warm, u_warm = time_lqbench(pb, states, N, True, repeats)
        t_cold, it_cold, _ = time_lqbench(pb, states, N, False, repeats)
        t_sparse, it_sparse, u_sparse = time_lqbench(pb, states, N, True, repeats, "sparse")
        t_cvx, it_cvx, u_cvx = time_cvxpy(pb, states, N, repeats)
        # lqbench's actions are float32: compare beyond that rounding
        du = float(max(np.max(np.abs(u_warm - u_cvx)), np.max(np.abs(u_sparse - u_cvx))))
        ratio = t_cvx / t_warm
        record_time(
            "mpc", f"{task.removeprefix('lqbench/')} N={N}", "MPC step, warm", t_warm,
            "cvxpy + OSQP, warm", t_cvx, target=Target(">=", TARGET),
        )  # fmt: skip
        worst = min(worst, ratio)
        print(
            f"| {N} | {t_warm * 1e3:.3g} | {t_cold * 1e3:.3g} | {t_sparse * 1e3:.3g} | "
            f"{t_cvx * 1e3:.3g} | **{ratio:.1f}x** | {t_cvx / t_sparse:.1f}x | "
            f"{t_cold / t_warm:.2f}x | {it_warm:.0f} / {it_cold:.0f} / {it_sparse:.0f} / "
            f"{it_cvx:.0f} | {du:.1e} |",
            flush=True,
        )
    verdict = "met" if worst >= TARGET else "NOT met"
    print(f"\nTarget: warm-started lqbench >= {TARGET:.0f}x the cvxpy path: {verdict} "
          f"(smallest ratio {worst:.1f}x).")  # fmt: skip


if __name__ == "__main__":
    main()
