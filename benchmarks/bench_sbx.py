"""Training throughput of SBX (JAX) against SB3 (torch): SAC, TD3 and DDPG, same task, same
hyperparameters, same network.

Run: ``.venv/bin/python benchmarks/bench_sbx.py`` (about 5 minutes; ``--quick``: one network,
fewer steps). Each pair trains through the SB3 learner, as a run of ``lqbench run`` does
(``lqbench/DoubleIntegrator-v1`` under the training protocol: state-bound termination, reward
normalisation), one after the other in one process, so both see the same machine state. The
first ``--warmup`` steps (SBX compiles its update there) are timed apart; the table shows the
steps after them: environment steps per second of wall time and of this process's CPU time
(the CPU rate is the cost on a machine that runs one job per core), and their ratios.

The regret half of the comparison (final relative regret of each, 3 seeds) is
``configs/sbx.yaml`` (``lqbench run configs/sbx.yaml && lqbench report configs/sbx.yaml``).
"""

from __future__ import annotations

import argparse
import time

from lqbench.experiments.agents import SB3Learner
from lqbench.experiments.bench_rows import LiveTable, record_rate
from lqbench.experiments.learners import EnvFactory
from lqbench.experiments.protocol import DEFAULT_STATE_BOUND
from lqbench.experiments.specs import ActionNoiseSpec, EnvSpec, MethodSpec

ENV = "lqbench/DoubleIntegrator-v1"
#: SB3 algorithm -> hyperparameters shared by both implementations (full.yaml's, with the
#: learning rate given: SB3's TD3 and DDPG default to 1e-3, SBX's to 3e-4).
HYPERPARAMS = {
    "SAC": {"learning_starts": 1000, "learning_rate": 1e-3, "ent_coef": "auto_0.1"},
    "TD3": {"learning_starts": 1000, "learning_rate": 1e-3},
    "DDPG": {"learning_starts": 1000, "learning_rate": 1e-3},
}


def _method(name: str, base: str, width: int, steps: int) -> MethodSpec:
    noise = None if base == "SAC" else ActionNoiseSpec(kind="normal", sigma=0.1)
    hyperparams = {**HYPERPARAMS[base], "policy_kwargs": {"net_arch": [width, width]}}
    return SB3Learner.resolve(
        MethodSpec(name=name, total_timesteps=steps, hyperparams=hyperparams, action_noise=noise)
    )


def _rates(name: str, base: str, width: int, warmup: int, steps: int) -> tuple[float, ...]:
    """(warm-up wall s, steps/s wall, steps/s CPU) of ``steps`` steps after ``warmup``."""
    factory = EnvFactory(EnvSpec(ENV), state_bound=DEFAULT_STATE_BOUND)
    learner = SB3Learner(_method(name, base, width, warmup))
    start = time.perf_counter()
    learner.learn(factory, warmup, seed=0)
    first = time.perf_counter() - start
    model = learner.model
    wall, cpu = time.perf_counter(), time.process_time()
    model.learn(total_timesteps=steps, reset_num_timesteps=False)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    return first, steps / wall, steps / cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="64x64 networks, fewer steps")
    parser.add_argument("--warmup", type=int, default=1500)
    parser.add_argument("--steps", type=int, default=None)
    args = parser.parse_args()
    steps = args.steps or (1000 if args.quick else 4000)
    widths = [64] if args.quick else [64, 256]
    rows = LiveTable(
        f"Training throughput on {ENV} (training protocol), {steps} steps after {args.warmup} "
        "warm-up steps, one process, one thread each.",
        "",
        "| algorithm | network | SB3 [steps/s wall] | SBX [steps/s wall] | SBX/SB3 wall | "
        "SB3 [steps/s CPU] | SBX [steps/s CPU] | SBX/SB3 CPU | warm-up SB3 / SBX [s] |",
        "|---|---|---|---|---|---|---|---|---|",
    )
    for base in HYPERPARAMS:
        for width in widths:
            w0, sb3_wall, sb3_cpu = _rates(base, base, width, args.warmup, steps)
            w1, sbx_wall, sbx_cpu = _rates(f"SBX-{base}", base, width, args.warmup, steps)
            case = f"{base} {width}x{width}"
            record_rate("sbx", case, "SBX steps/s wall", sbx_wall, f"SB3 {base}", sb3_wall)
            record_rate("sbx", case, "SBX steps/s CPU", sbx_cpu, f"SB3 {base}", sb3_cpu)
            rows.add(
                f"| {base} | {width}x{width} | {sb3_wall:,.0f} | {sbx_wall:,.0f} | "
                f"{sbx_wall / sb3_wall:.2f}x | {sb3_cpu:,.0f} | {sbx_cpu:,.0f} | "
                f"{sbx_cpu / sb3_cpu:.2f}x | {w0:.1f} / {w1:.1f} |"
            )


if __name__ == "__main__":
    main()
