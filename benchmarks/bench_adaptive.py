"""Adaptive and robust design cost: ``CertaintyEquivalentLQR``'s time per online step against
``LQR``'s, and ``sls_synthesis``'s time against the FIR length, side by side in one run.

Run: ``.venv/bin/python benchmarks/bench_adaptive.py [--quick]`` or ``lqbench bench adaptive``
(full mode: three to six minutes on a 2-core machine, most of it the ``L = 24`` synthesis;
``--quick``: under a minute).

1. Time per env-step of a closed-loop episode of ``T`` steps (``T = 10^4``; quick ``2 10^3``),
   only the ``predict`` calls on the clock (the env steps between them are not), divided by
   ``T`` and by the number of envs: so certainty equivalence's re-designs at ``k = t_0 2^j``
   (least squares, DARE, Lyapunov) are amortised over the episode. The anchor is the same
   loop under ``LQR.from_problem`` on the same task, measured in the same run; the ratio is
   CE / LQR. Also printed: the mean time of one re-design (timed inside the same episodes),
   the step time without the re-designs, and the re-designs and fallbacks per episode. Tasks:
   the graph Laplacian (``K_0 = 0.1 I`` and the default exploration, as in the tests and the
   online configs) and the 6-mass spring-damper chain (n = 12; its modes sit on the unit
   circle, so ``K_0`` is half the true LQR gain; exploration 0.1, since its ``u_scale`` is
   wide and the default 1.0 makes the exploration cost about 160 ``J*`` per step), with 1 env
   and a batch of 16, best of ``--repeats`` episodes.
2. Wall time of ``sls_synthesis`` on the graph-Laplacian task (its own ``A, B, Q, R, W``,
   ``eps_A = eps_B = --eps``) for FIR lengths ``L = 4 ... 24`` (quick ``4, 8, 12``), each call
   the whole gamma grid (cvxpy build and Clarabel solves), best of 3 calls for ``L <= 8`` and
   one call above (seconds to minutes per call; ``--repeats`` sets both); the ratio against
   ``L = 4``, the design's gamma and cost bound, and the log-log slope of time against ``L``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import gymnasium as gym
import numpy as np

import lqbench.envs  # noqa: F401  (registers the tasks)
from lqbench.controllers import LQR, CertaintyEquivalentLQR, SLSInfeasibleError, dlqr, sls_synthesis
from lqbench.envs import LinearQuadraticVectorEnv
from lqbench.experiments.bench_rows import record_time

GL = "lqbench/GraphLaplacian-v0"
LARGE = "lqbench/MassSpringDamper6-v1"
BATCH = 16
#: ``exploration`` of CertaintyEquivalentLQR per task (the module docstring says why).
EXPLORATION = {GL: 1.0, LARGE: 0.1}


def ce_options(task: str, pb) -> dict:
    """CertaintyEquivalentLQR's options on a task: the stabilising ``K_0`` (``0.1 I`` on the
    graph Laplacian, spectral radius 1.024 -> 0.924; else half the LQR gain of the true
    plant) and the exploration."""
    if task == GL:
        K0 = 0.1 * np.eye(pb.n)
    else:
        K0 = 0.5 * dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)[0]
    return {"initial_gain": K0, "exploration": EXPLORATION[task]}


def timed(method: Callable, log: list[float]) -> Callable:
    """``method`` with the wall time of each call appended to ``log``."""

    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        out = method(*args, **kwargs)
        log.append(time.perf_counter() - start)
        return out

    return wrapper


def episode_time(policy, pb, n_envs: int, steps: int, seed: int = 0) -> float:
    """Seconds spent in ``policy.predict`` over one closed-loop episode of ``steps`` steps of
    ``n_envs`` envs (the env's own steps are off the clock)."""
    venv = LinearQuadraticVectorEnv(pb.replace(horizon=steps + 1), n_envs)
    obs, _ = venv.reset(seed=seed)
    state, elapsed = None, 0.0
    for _ in range(steps):
        start = time.perf_counter()
        action, state = policy.predict(obs, state)
        elapsed += time.perf_counter() - start
        obs, *_ = venv.step(action)
    return elapsed


def time_lqr(pb, n_envs: int, steps: int, repeats: int) -> float:
    """Best seconds per env-step of ``LQR``."""
    policy = LQR.from_problem(pb)
    return min(episode_time(policy, pb, n_envs, steps) for _ in range(repeats)) / (steps * n_envs)


def time_ce(pb, options: dict, n_envs: int, steps: int, repeats: int) -> dict[str, float]:
    """Best seconds per env-step of ``CertaintyEquivalentLQR`` (re-designs included), the mean
    seconds of one re-design and the re-designs and fallbacks per episode of the best run."""
    best: dict[str, float] = {"step": np.inf}
    for _ in range(repeats):
        policy = CertaintyEquivalentLQR.from_problem(pb, **options)
        log: list[float] = []
        policy._redesign = timed(policy._redesign, log)  # shadows the method on this instance
        total = episode_time(policy, pb, n_envs, steps)
        if total / (steps * n_envs) < best["step"]:
            stats = policy.statistics()
            best = {
                "step": total / (steps * n_envs),
                "redesign": float(np.mean(log)) if log else np.nan,
                "without": (total - sum(log)) / (steps * n_envs),
                "designs": stats["designs"] / n_envs,
                "fallbacks": stats["fallbacks"] / n_envs,
            }
    return best


def online_table(steps: int, repeats: int) -> None:
    print(f"### Time per env-step over a {steps}-step episode, best of {repeats}\n")
    print(
        "| task | n, m | envs | LQR [us] | CE [us] | **CE / LQR** | CE w/o re-designs [us] | "
        "one re-design [us] | re-design / LQR call | re-designs / fallbacks per episode |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for task in (GL, LARGE):
        pb = gym.make(task).unwrapped.problem
        options = ce_options(task, pb)
        # warm-up off the clock (first calls, caches)
        episode_time(LQR.from_problem(pb), pb, 1, 20)
        episode_time(CertaintyEquivalentLQR.from_problem(pb, **options), pb, 1, 20)
        for n_envs in (1, BATCH):
            t_lqr = time_lqr(pb, n_envs, steps, repeats)
            ce = time_ce(pb, options, n_envs, steps, repeats)
            record_time(
                "adaptive", f"{task.removeprefix('lqbench/')} envs={n_envs}",
                "CertaintyEquivalentLQR step", ce["step"], "LQR step", t_lqr,
            )  # fmt: skip
            print(
                f"| {task.removeprefix('lqbench/')} | {pb.n}, {pb.m} | {n_envs} | "
                f"{t_lqr * 1e6:.3g} | {ce['step'] * 1e6:.3g} | **{ce['step'] / t_lqr:.2f}x** | "
                f"{ce['without'] * 1e6:.3g} | {ce['redesign'] * 1e6:.3g} | "
                f"{ce['redesign'] / (t_lqr * n_envs):.0f}x | "
                f"{ce['designs']:.0f} / {ce['fallbacks']:.0f} |",
                flush=True,
            )


def sls_table(lengths: list[int], eps: float, repeats: int | None) -> None:
    pb = gym.make(GL).unwrapped.problem
    W = pb.W if pb.W.any() else np.eye(pb.n)  # as RobustLQR does
    args = (pb.A, pb.B, pb.Q, pb.R, W, eps, eps)
    sls_synthesis(*args, horizon=lengths[0])  # off the clock: cvxpy's import and first build
    print(f"\n### sls_synthesis on {GL}, eps_A = eps_B = {eps:g}, whole gamma grid per call\n")
    print("| L | repeats | time [s] | **ratio to L = 4** | gamma | bound |")
    print("|---|---|---|---|---|---|")
    anchor, fit = None, []
    for L in lengths:
        r = repeats or (3 if L <= 8 else 1)
        best, design = np.inf, None
        for _ in range(r):
            start = time.perf_counter()
            try:
                design = sls_synthesis(*args, horizon=L)
            except SLSInfeasibleError:
                design = None
            best = min(best, time.perf_counter() - start)
        anchor = best if L == 4 else anchor
        ratio = f"**{best / anchor:.1f}x**" if anchor else "-"
        if design is None:
            print(f"| {L} | {r} | {best:.3g} | {ratio} | infeasible | infeasible |", flush=True)
        else:
            fit.append((L, best))
            print(
                f"| {L} | {r} | {best:.3g} | {ratio} | {design.gamma:g} | {design.bound:.4g} |",
                flush=True,
            )
    if len(fit) >= 2:
        Ls, ts = np.array(fit).T
        slope = np.polyfit(np.log(Ls), np.log(ts), 1)[0]
        print(f"\nGrowth: time ~ L^p, log-log fit over the feasible lengths: p = {slope:.2f}")
    else:
        print("\nGrowth: fewer than two feasible lengths, no exponent fitted")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="shorter episodes, fewer lengths")
    parser.add_argument("--repeats", type=int, default=None, help="repeats of every timing")
    parser.add_argument("--eps", type=float, default=0.02, help="SLS error bounds (default 0.02)")
    args = parser.parse_args()
    steps = 2_000 if args.quick else 10_000
    lengths = [4, 8, 12] if args.quick else [4, 8, 12, 16, 24]
    online_table(steps, args.repeats or (1 if args.quick else 3))
    sls_table(lengths, args.eps, args.repeats)


if __name__ == "__main__":
    main()
