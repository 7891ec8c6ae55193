"""Peak memory of a long learned run: PPO through the whole pipeline at 10^5 and 10^6 steps.

Run: ``.venv/bin/python benchmarks/bench_memory.py`` (about 10 minutes on one core; ``--quick``
runs 10^4 and 10^5 steps). Each budget runs ``lqbench run`` on a one-run config (PPO on
``lqbench/DoubleIntegrator-v1``, 4 envs, learning curve every 10^4 steps, 100 evaluation
episodes) in its own process, and the process's peak resident set size is read from the
kernel (``os.wait4``). Flat memory means the ratio of the two peaks stays near 1 although the
budget grows tenfold.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from lqbench.experiments.bench_rows import BenchRow, record


def peak_rss_mb(budget: int, root: Path) -> tuple[float, float]:
    """``(peak RSS in MiB, wall seconds)`` of ``lqbench run`` on a one-run PPO config."""
    config = {
        "name": f"memory-{budget}",
        "envs": [{"id": "lqbench/DoubleIntegrator-v1"}],
        "methods": [
            {
                "name": "PPO",
                "n_envs": 4,
                "total_timesteps": budget,
                "hyperparams": {"gamma": 0.98, "n_steps": 512},
            }
        ],
        "seeds": [0],
        "evaluation": {
            "episodes": 100,
            "seed": 1_000_000,
            "curve_episodes": 10,
            "frequency": max(budget // 10, 1000),
        },
    }
    path = root / f"{config['name']}.yaml"
    path.write_text(yaml.safe_dump(config))
    command = [
        sys.executable,
        "-m",
        "lqbench.experiments.cli",
        "-q",
        "run",
        str(path),
        "--runs-dir",
        str(root / "runs"),
        "--report-dir",
        str(root / "report"),
    ]
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"lqbench run failed for budget {budget}")
    return usage.ru_maxrss / 1024, time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10^4 and 10^5 steps")
    args = parser.parse_args()
    budgets = (10_000, 100_000) if args.quick else (100_000, 1_000_000)
    with tempfile.TemporaryDirectory() as tmp:
        rows = [(b, *peak_rss_mb(b, Path(tmp))) for b in budgets]
    print("### Peak RSS of one PPO run through `lqbench run`\n")
    print("| steps | peak RSS [MiB] | wall [s] |\n|---|---|---|")
    for budget, rss, wall in rows:
        print(f"| {budget:,} | {rss:.0f} | {wall:.0f} |")
    record(
        BenchRow(
            "memory", f"PPO {budgets[1]:,} steps", "peak RSS", rows[1][1],
            f"the same run at {budgets[0]:,} steps", rows[0][1], "MiB",
            rows[1][1] / rows[0][1], "lqbench / anchor (flat memory: near 1)",
        )
    )  # fmt: skip
    print(
        f"\nratio of peaks ({budgets[1]:,} / {budgets[0]:,} steps): "
        f"**{rows[1][1] / rows[0][1]:.2f}x**"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
