"""Exact policy cost against Monte Carlo: ``linear_policy_cost`` against estimating the same
``E[J]`` by simulation to a relative standard error of 1%, side by side in one run.

Run: ``.venv/bin/python benchmarks/bench_exact_cost.py [--quick]`` (under a minute). The policy
is a sub-optimal linear gain ``K = 0.8 K_LQR`` (its cost is not the Riccati optimum, so only
the policy-value recursion gives it). The Monte Carlo estimate is the mean ``J`` of
``episode_costs`` over episodes of the task's native vector env (the fastest simulation
lqbench has: one numpy update for all episodes): a pilot of 100 episodes gives the spread, and
the estimate runs the ``N = (s / (0.01 mean))^2`` episodes that make its standard error 1% of
the mean (at least 100; the table gives N and the relative standard error reached). The exact
cost has no sampling error at all, so the ratio, Monte Carlo time / exact time, is what the
exact number saves over the cheapest estimate that is 1% off one time in three. Times: best of
``--repeats`` for the exact cost, one run for Monte Carlo; the relative difference between the
two must be within three standard errors (printed).
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np

import lqbench.envs  # noqa: F401  (registers the tasks)
from lqbench.controllers import LQR, linear_policy_cost
from lqbench.experiments.bench_rows import record_time
from lqbench.experiments.evaluation import episode_costs
from lqbench.experiments.learners import EnvFactory
from lqbench.experiments.specs import EnvSpec

TASKS = ["lqbench/DoubleIntegrator-v1", "lqbench/CartPole-v1", "lqbench/MassSpringDamper6-v1"]
REL_SE = 0.01


def row(task: str, repeats: int, max_episodes: int) -> str:
    pb = gym.make(task).unwrapped.problem
    policy = LQR.from_problem(pb)
    K = 0.8 * policy.K
    policy.gains = np.broadcast_to(K, policy.gains.shape)  # the same law, u = -K x
    t_exact = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        exact = linear_policy_cost(pb, K)
        t_exact = min(t_exact, time.perf_counter() - start)
    factory = EnvFactory(EnvSpec(task))
    pilot = episode_costs(policy, factory, range(100))
    N = int(np.clip((np.std(pilot, ddof=1) / (REL_SE * np.mean(pilot))) ** 2, 100, max_episodes))
    start = time.perf_counter()
    J = episode_costs(policy, factory, range(10_000, 10_000 + N))
    t_mc = time.perf_counter() - start
    se = np.std(J, ddof=1) / np.sqrt(N) / np.mean(J)
    z = (np.mean(J) - exact) / (se * np.mean(J))
    record_time(
        "exact_cost", f"{task.removeprefix('lqbench/')} (n={pb.n})", "linear_policy_cost",
        t_exact, f"Monte Carlo, {se:.1%} standard error", t_mc,
    )  # fmt: skip
    return (
        f"| {task} | {pb.n} | {t_exact * 1e3:.3g} | {N} | {se:.2%} | {t_mc:.3g} | "
        f"**{t_mc / t_exact:,.0f}x** | {z:+.1f} |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="at most 2000 episodes")
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    print("### Exact expected cost against a Monte Carlo estimate at 1% standard error\n")
    print("| task | n | exact [ms] | MC episodes | MC rel. s.e. | MC [s] | MC / exact "
          "| (MC - exact) / s.e. |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for task in TASKS:
        print(row(task, args.repeats, 2000 if args.quick else 20_000), flush=True)


if __name__ == "__main__":
    main()
