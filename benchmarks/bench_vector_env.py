"""Steps per second of LinearQuadraticVectorEnv against SyncVectorEnv, and SB3 PPO wall time.

Run: ``.venv/bin/python benchmarks/bench_vector_env.py`` (about a minute). Both envs are measured
side by side in one run on the same random systems (``random_system(n, m)``, horizon 200), with
actions generated before the clock starts, so only ``step`` is timed. The native vector env is
timed over whole episodes, autoresets included (and, in its own column, within an episode);
SyncVectorEnv only over a few steps within an episode (it is slow at 4096 envs), which favours it.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from gymnasium.vector import SyncVectorEnv

from lqbench.envs import LinearQuadraticEnv, LinearQuadraticVectorEnv, random_system
from lqbench.experiments.bench_rows import LiveTable, record_rate, record_time


def _rate(env, actions) -> float:
    """env-steps per second of ``env.step`` over the pre-generated actions (steps, E, m)."""
    env.reset(seed=0)
    start = time.perf_counter()
    for a in actions:
        env.step(a)
    return actions.shape[0] * actions.shape[1] / (time.perf_counter() - start)


def vector_table(sizes: list[int], dims: list[tuple[int, int]], quick: bool) -> list[str]:
    rows = LiveTable(
        "| n | m | envs | native, whole episodes [steps/s] | native, within episode "
        "[steps/s] | SyncVectorEnv [steps/s] | ratio |",
        "|---|---|---|---|---|---|---|",
    )
    rng = np.random.default_rng(0)
    for n, m in dims:
        pb = random_system(n, m)
        T = pb.horizon
        for E in sizes:
            episodes = 1 if quick else (2 if E >= 1024 else 5)
            acts = rng.uniform(-1, 1, (episodes * T + episodes, E, m)).astype(np.float32)
            native = LinearQuadraticVectorEnv(pb, E)
            whole = _rate(native, acts)
            within = _rate(native, acts[: T - 1])
            sync_steps = max(3, min(T - 1, 4000 // E))
            sync = SyncVectorEnv([lambda pb=pb: LinearQuadraticEnv(pb) for _ in range(E)])
            ref = _rate(sync, acts[:sync_steps])
            sync.close()
            record_rate(
                "vector_env", f"n={n} m={m} envs={E}", "LinearQuadraticVectorEnv step",
                whole, "SyncVectorEnv", ref,
            )  # fmt: skip
            rows.add(
                f"| {n} | {m} | {E} | {whole:,.0f} | {within:,.0f} | {ref:,.0f} | "
                f"{whole / ref:,.0f}x |"
            )
    return rows


def ppo_table(n_envs: int, timesteps: int) -> list[str]:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.logger import Logger

    from lqbench.envs.sb3_adapter import make_sb3_vec_env

    torch.set_num_threads(1)
    env_id = "lqbench/DoubleIntegrator-v1"
    times = {}
    for label, make in [
        ("SB3VecEnv (native)", lambda: make_sb3_vec_env(env_id, n_envs, seed=0)),
        ("DummyVecEnv", lambda: make_vec_env(env_id, n_envs, seed=0)),
    ]:
        model = PPO("MlpPolicy", make(), n_steps=256, batch_size=256, seed=0, device="cpu")
        model.set_logger(Logger(None, []))  # no log folder in $TMPDIR
        start = time.perf_counter()
        model.learn(total_timesteps=timesteps)
        times[label] = time.perf_counter() - start
    base = times["DummyVecEnv"]
    record_time(
        "vector_env", f"PPO {n_envs} envs, {timesteps} steps", "learn, native SB3VecEnv",
        times["SB3VecEnv (native)"], "DummyVecEnv", base,
    )  # fmt: skip
    rows = ["| PPO, 8 envs | wall time [s] | vs DummyVecEnv |", "|---|---|---|"]
    rows += [f"| {k} | {v:.2f} | {base / v:.2f}x |" for k, v in times.items()]
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one episode per size (smoke run)")
    args = parser.parse_args()
    vector_table([1, 64, 1024, 4096], [(4, 2), (12, 4)], args.quick)
    print()
    print("\n".join(ppo_table(8, 4096 if args.quick else 16384)))


if __name__ == "__main__":
    main()
