"""The main job: train every (env, method, seed), evaluate it paired with the optimum, store it."""

from __future__ import annotations

import json
import logging
import shutil
import time
from pathlib import Path

import numpy as np
import pandas as pd

from lqbench.experiments.config import EnvSpec, ExperimentConfig, MethodSpec, to_dict
from lqbench.experiments.evaluation import episode_costs
from lqbench.experiments.store import (
    COMPLETE_FILE,
    CONFIG_FILE,
    EPISODES_FILE,
    MODEL_FILE,
    atomic_write,
    config_hash,
    is_complete,
    library_versions,
    run_dir,
)
from lqbench.experiments.training import make_env, train

log = logging.getLogger("lqbench")


def resolved_run_config(cfg: ExperimentConfig, env: EnvSpec, method: MethodSpec, seed: int) -> dict:
    """Everything that determines one run's results."""
    return {
        "config": cfg.name,
        "env": to_dict(env),
        "method": to_dict(method),
        "seed": seed,
        "evaluation": to_dict(cfg.evaluation),
    }


def execute_run(
    cfg: ExperimentConfig, env: EnvSpec, method: MethodSpec, seed: int, runs_root: Path
) -> Path:
    """Run one (env, method, seed) unless it already finished with the same resolved config.

    Writes ``config.json``, ``model.zip`` (learned methods), ``episodes.csv`` (per evaluation
    episode: seed, J, J of the optimal controller, regret) and last the completion marker.

    Returns:
        The run directory.
    """
    from lqbench.controllers import CONTROLLERS, LQR, optimal_cost

    directory = run_dir(runs_root, cfg.name, env, method.name, seed)
    resolved = resolved_run_config(cfg, env, method, seed)
    digest = config_hash(resolved)
    if is_complete(directory, digest):
        log.info("skip %s (finished)", directory)
        return directory
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    atomic_write(directory / CONFIG_FILE, _json(resolved))

    start = time.perf_counter()
    probe_env = make_env(env)
    problem = probe_env.unwrapped.problem
    if method.learned:
        policy = train(env, method, seed, directory / MODEL_FILE)
    else:
        policy = CONTROLLERS[method.name].from_env(probe_env)
    train_s = time.perf_counter() - start

    seeds = np.arange(cfg.evaluation.seed, cfg.evaluation.seed + cfg.evaluation.episodes)
    J = episode_costs(policy, lambda: make_env(env), seeds)
    J_opt = episode_costs(LQR.from_env(probe_env), lambda: make_env(env), seeds)
    episodes = pd.DataFrame(
        {"episode_seed": seeds, "J": J, "J_optimal": J_opt, "regret": J - J_opt}
    )
    atomic_write(directory / EPISODES_FILE, episodes.to_csv(index=False, float_format="%.17g"))
    atomic_write(
        directory / COMPLETE_FILE,
        _json(
            {
                "config_hash": digest,
                "optimal_cost": optimal_cost(problem),
                "train_seconds": train_s,
                "total_seconds": time.perf_counter() - start,
                "versions": library_versions(),
            }
        ),
    )
    log.info("done %s in %.1f s", directory, time.perf_counter() - start)
    return directory


def run_sweep(cfg: ExperimentConfig, runs_root: Path) -> Path:
    """Every env x method x seed of a config; returns ``runs_root / cfg.name``."""
    from tqdm import tqdm

    jobs = [(e, m, s) for e in cfg.envs for m in cfg.methods for s in cfg.seeds]
    for env, method, seed in tqdm(jobs, desc=f"sweep {cfg.name}", unit="run"):
        execute_run(cfg, env, method, seed, runs_root)
    return runs_root / cfg.name


def _json(obj: object) -> str:
    return json.dumps(obj, indent=2, sort_keys=True) + "\n"
