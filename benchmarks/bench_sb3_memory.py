"""How close the SB3 memory estimate is to what training takes: estimate against the growth
of a training process's peak resident memory, in the same run.

Run: ``.venv/bin/python benchmarks/bench_sb3_memory.py`` (under a minute). Two PPO runs on
``lqbench/DoubleIntegrator-v1``, one dominated by the rollout buffer (2000 envs x 512 steps),
one by the envs (50 000 envs x 8 steps), each in a fresh interpreter. The estimate
(``lqbench.experiments.sb3_memory``) leaves out the networks, the optimiser and the
minibatches, so the ratio measured / estimate is at least 1; the refusal limit is set on the
estimate, so a ratio well above 1 means the limit lets through more than it says.
"""

from __future__ import annotations

import json
import subprocess
import sys

from lqbench.experiments.bench_rows import BenchRow, record

_MEASURE = """
import json, resource, sys
import torch
from lqbench.experiments.agents import SB3Learner, algorithm_defaults
from lqbench.experiments.learners import EnvFactory
from lqbench.experiments.sb3_memory import estimate_memory
from lqbench.experiments.specs import EnvSpec, MethodSpec

n_envs, n_steps = int(sys.argv[1]), int(sys.argv[2])
hyperparams = {"n_steps": n_steps, "batch_size": 4096, "n_epochs": 1,
               "policy_kwargs": {"net_arch": [8]}}
method = SB3Learner.resolve(MethodSpec("PPO", n_envs=n_envs, total_timesteps=n_envs * n_steps,
                                       hyperparams=hyperparams))
factory = EnvFactory(EnvSpec("lqbench/DoubleIntegrator-v1"))
settings = {**algorithm_defaults("PPO"), **hyperparams}
estimate = estimate_memory("rollout", settings, n_envs, method.total_timesteps, factory).total
with open("/proc/self/statm") as f:
    before = int(f.read().split()[1]) * resource.getpagesize()
SB3Learner(method).learn(factory, method.total_timesteps, 0)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"estimate": estimate, "growth": peak - before}))
"""


def main() -> int:
    print("### SB3 memory estimate against measured peak growth\n")
    print("| case | estimate [MiB] | measured growth [MiB] | ratio measured / estimate |")
    print("|---|---|---|---|")
    for name, n_envs, n_steps in (("rollout buffer", 2000, 512), ("envs", 50_000, 8)):
        out = subprocess.run(
            [sys.executable, "-c", _MEASURE, str(n_envs), str(n_steps)],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        m = json.loads(out.splitlines()[-1])
        record(
            BenchRow(
                "sb3_memory", f"{name} ({n_envs} x {n_steps})", "measured peak growth",
                m["growth"] / 2**20, "estimate_memory", m["estimate"] / 2**20, "MiB",
                m["growth"] / m["estimate"], "measured / estimate (>= 1: the estimate is low)",
            )
        )  # fmt: skip
        print(
            f"| {name} ({n_envs} x {n_steps}) | {m['estimate'] / 2**20:.0f} | "
            f"{m['growth'] / 2**20:.0f} | **{m['growth'] / m['estimate']:.2f}x** |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
