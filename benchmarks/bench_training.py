"""Training throughput of lqbench's SB3 learner against plain SB3, and where the wall time of
one learned run goes (env stepping, policy forward, gradient steps, curve evaluation, I/O).

Run: ``.venv/bin/python benchmarks/bench_training.py`` (about four minutes on a loaded 2-core
machine; ``--quick``: smaller budgets, about a minute and a half). One thread of torch
everywhere, one process, the contenders one after the other.

1. Throughput: environment steps per second of wall time on ``lqbench/DoubleIntegrator-v1``
   for PPO (4 envs, ``n_steps`` 512, minibatch 128, 64x64; ``configs/quick.yaml``'s PPO) and
   SAC (64x64, ``learning_starts`` 1000), each with the same budget, network and
   hyperparameters three ways: the anchor, plain SB3 (``PPO("MlpPolicy",
   make_vec_env(ENV, n_envs))`` and ``model.learn``, no callback, no log); lqbench's learner
   alone (``SB3Learner.learn``: the training protocol's state-bound termination and reward
   normalisation on the native vector env, no callback); and the run's
   whole training stage (``lqbench.experiments.training.train``: the learner with its
   callbacks, the learning curve of paired regret, TensorBoard logs and the saved model).
   The ratio is lqbench / plain SB3.
2. Profile: one PPO run through ``run_sweep`` (train, final evaluation, the run's files), in
   this process, with wall-clock timers wrapped around the pieces: the training VecEnv's
   ``reset``/``step_wait`` (env stepping: ``SB3VecEnv`` of the native vector env under the
   training protocol's ``StateBoundVectorWrapper``, what ``EnvFactory.vector_env`` builds; a
   plant without a native vector env would step ``DummyVecEnv``), the policy's
   ``forward`` and ``predict_values`` (rollout forward passes), ``PPO.train`` (gradient
   steps), the learning curve (``LearningCurve``: its reference costs and its points), the
   final evaluation's
   ``episode_costs`` and the run's I/O (``SB3Learner.save``, loading the model, SB3's logger
   dumps, the run's JSON and CSV writes). Timers are exclusive: a timed call inside another
   counts for the inner piece only. The rest ("other") is SB3's rollout bookkeeping (buffer,
   GAE, tensors), ``VecNormalize`` and the callbacks. Target: the env's share of the PPO
   training stage's wall time below 5%.
"""

from __future__ import annotations

import argparse
import functools
import tempfile
import time
import warnings
from collections import defaultdict
from pathlib import Path

import torch
import yaml
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.vec_env import DummyVecEnv

import lqbench.envs  # noqa: F401  (registers the tasks)
from lqbench.envs.sb3_adapter import SB3VecEnv
from lqbench.experiments import runner, training
from lqbench.experiments.agents import SB3Learner
from lqbench.experiments.bench_rows import BenchRow, LiveTable, Target, record, record_rate
from lqbench.experiments.config import expand_runs, load_config
from lqbench.experiments.learners import EnvFactory
from lqbench.experiments.protocol import DEFAULT_STATE_BOUND
from lqbench.experiments.specs import EnvSpec, MethodSpec

ENV = "lqbench/DoubleIntegrator-v1"
#: Algorithm -> (n_envs, hyperparameters), the same for every contender.
METHODS = {
    "PPO": (4, {"n_steps": 512, "batch_size": 128, "policy_kwargs": {"net_arch": [64, 64]}}),
    "SAC": (1, {"learning_starts": 1000, "learning_rate": 1e-3, "ent_coef": "auto_0.1",
                "policy_kwargs": {"net_arch": [64, 64]}}),
}  # fmt: skip
#: The profile's and the env-share target's bound.
ENV_SHARE_TARGET = 0.05


def _config(name: str, budget: int, root: Path) -> Path:
    """A one-run config: ``name`` on ``ENV`` with ``METHODS``' settings, seed 0, and
    ``configs/quick.yaml``'s evaluation (100 final episodes, a 20-episode curve)."""
    n_envs, hyperparams = METHODS[name]
    config = {
        "name": f"bench-{name.lower()}",
        "envs": [{"id": ENV}],
        "methods": [
            {"name": name, "n_envs": n_envs, "total_timesteps": budget, "hyperparams": hyperparams}
        ],
        "seeds": [0],
        "evaluation": {"episodes": 100, "seed": 1_000_000, "curve_episodes": 20,
                       "curve_seed": 1_500_000},
    }  # fmt: skip
    path = root / f"{config['name']}.yaml"
    path.write_text(yaml.safe_dump(config))
    return path


def _plain(name: str, budget: int) -> float:
    """Seconds of plain SB3: ``model.learn`` on ``make_vec_env(ENV)``."""
    n_envs, hyperparams = METHODS[name]
    cls = {"PPO": PPO, "SAC": SAC}[name]
    model = cls("MlpPolicy", make_vec_env(ENV, n_envs, seed=0), seed=0, device="cpu",
                **hyperparams)  # fmt: skip
    model.set_logger(Logger(None, []))
    start = time.perf_counter()
    model.learn(total_timesteps=budget)
    return time.perf_counter() - start


def _learner(name: str, budget: int) -> float:
    """Seconds of ``SB3Learner.learn`` under the training protocol, no callback."""
    n_envs, hyperparams = METHODS[name]
    method = SB3Learner.resolve(
        MethodSpec(name=name, n_envs=n_envs, total_timesteps=budget, hyperparams=hyperparams)
    )
    factory = EnvFactory(EnvSpec(ENV), state_bound=DEFAULT_STATE_BOUND)
    start = time.perf_counter()
    SB3Learner(method).learn(factory, budget, seed=0)
    return time.perf_counter() - start


def _stage(name: str, budget: int, root: Path) -> float:
    """Seconds of the run's training stage (``training.train``)."""
    (run,) = expand_runs(load_config(_config(name, budget, root)))
    directory = root / f"stage-{name}"
    directory.mkdir()
    start = time.perf_counter()
    training.train(run, directory)
    return time.perf_counter() - start


def throughput_table(budgets: dict[str, int], root: Path) -> list[str]:
    rows = LiveTable(
        "| algorithm | steps | plain SB3 [steps/s] | lqbench learner [steps/s] | "
        "learner / plain | training stage [steps/s] | stage / plain |",
        "|---|---|---|---|---|---|---|",
    )
    for name, budget in budgets.items():
        plain = budget / _plain(name, budget)
        learner = budget / _learner(name, budget)
        stage = budget / _stage(name, budget, root)
        for measured, rate in (("SB3Learner.learn", learner), ("training stage", stage)):
            record_rate("training", f"{name}, {budget} steps", measured, rate,
                        "plain SB3 model.learn", plain)  # fmt: skip
        rows.add(
            f"| {name} | {budget} | {plain:,.0f} | {learner:,.0f} | {learner / plain:.2f}x | "
            f"{stage:,.0f} | {stage / plain:.2f}x |"
        )
    return rows


class Timers:
    """Wall-clock totals of wrapped callables by piece: ``exclusive`` (a timed call inside
    another counts for the inner piece only) and ``inclusive``."""

    def __init__(self) -> None:
        self.exclusive: dict[str, float] = defaultdict(float)
        self.inclusive: dict[str, float] = defaultdict(float)
        self._stack: list[float] = []

    def wrap(self, owner: object, attribute: str, piece: str) -> None:
        """Replace ``owner.attribute`` by a timed call counted for ``piece``."""
        original = getattr(owner, attribute)

        @functools.wraps(original)
        def timed(*args, **kwargs):
            start = time.perf_counter()
            self._stack.append(0.0)
            try:
                return original(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - start
                self.exclusive[piece] += elapsed - self._stack.pop()
                self.inclusive[piece] += elapsed
                if self._stack:
                    self._stack[-1] += elapsed

        setattr(owner, attribute, timed)


#: The training stage's pieces, then the rest of the run's.
TRAIN_PIECES = ("env stepping", "policy forward (rollouts)", "gradient steps",
                "learning-curve evaluation")  # fmt: skip
RUN_PIECES = ("final evaluation", "I/O")


def profile_table(budget: int, root: Path) -> list[str]:
    timers = Timers()
    for owner, attribute, piece in [
        (SB3VecEnv, "reset", "env stepping"),
        (SB3VecEnv, "step_wait", "env stepping"),
        (DummyVecEnv, "reset", "env stepping"),
        (DummyVecEnv, "step_wait", "env stepping"),
        (ActorCriticPolicy, "forward", "policy forward (rollouts)"),
        (ActorCriticPolicy, "predict_values", "policy forward (rollouts)"),
        (PPO, "train", "gradient steps"),
        (training.LearningCurve, "__init__", "learning-curve evaluation"),
        (training.LearningCurve, "__call__", "learning-curve evaluation"),
        (runner, "episode_costs", "final evaluation"),
        (SB3Learner, "save", "I/O"),
        (runner, "load_policy", "I/O"),
        (Logger, "dump", "I/O"),
        (runner, "atomic_write", "I/O"),
        (runner, "write_json", "I/O"),
        (runner, "train", "training stage"),  # its exclusive time: "other"
        (runner, "run_sweep", "whole run"),  # its exclusive time: "other"
    ]:
        timers.wrap(owner, attribute, piece)
    cfg = load_config(_config("PPO", budget, root))
    (result,) = runner.run_sweep(cfg, root / "runs", jobs=1)
    assert result.action not in runner.FAILED_ACTIONS, result
    t, total = timers.exclusive, timers.inclusive["whole run"]
    stage = timers.inclusive["training stage"]
    t["other"] = t["training stage"] + t["whole run"]
    rows = [
        f"PPO on {ENV}, {budget} steps, 4 envs, one run through run_sweep: {total:.1f} s wall, "
        f"of which the training stage (training.train) {stage:.1f} s; exclusive wall-clock "
        "timers",
        "",
        "| piece | wall [s] | share of the run | share of the training stage |",
        "|---|---|---|---|",
    ]
    for piece in [*TRAIN_PIECES, *RUN_PIECES, "other"]:
        seconds = t.get(piece, 0.0)
        in_stage = f"{seconds / stage:.1%}" if piece in TRAIN_PIECES else ""
        rows.append(f"| {piece} | {seconds:.2f} | {seconds / total:.1%} | {in_stage} |")
        record(
            BenchRow(
                "training", f"profile: PPO run, {budget} steps", piece, seconds,
                "the run's wall time", total, "share", seconds / total,
                "share of the run's wall time",
            )
        )  # fmt: skip
    env = t.get("env stepping", 0.0)
    record(
        BenchRow(
            "training", f"profile: PPO run, {budget} steps", "env stepping", env,
            "the training stage's wall time", stage, "share", env / stage,
            "share of the training stage", Target("<", ENV_SHARE_TARGET),
        )
    )  # fmt: skip
    verdict = "met" if env / stage < ENV_SHARE_TARGET else "NOT met"
    rows.append(
        f"\nTarget: env stepping below {ENV_SHARE_TARGET:.0%} of the PPO training stage's "
        f"wall time: {env / stage:.1%}, {verdict}. (Other: SB3's rollout bookkeeping, "
        "VecNormalize, the callbacks; I/O inside the training stage is counted in I/O.) "
        "The training env is the native vector env under the state bound (SB3VecEnv of "
        "StateBoundVectorWrapper)."
    )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller budgets")
    args = parser.parse_args()
    torch.set_num_threads(1)
    warnings.filterwarnings("ignore", category=UserWarning)  # SB3's CPU/GPU advice
    budgets = {"PPO": 8192, "SAC": 1500} if args.quick else {"PPO": 20480, "SAC": 3000}
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        print("### Training throughput against plain SB3")
        throughput_table(budgets, root)
        print("\n### Profile of one learned run\n")
        print("\n".join(profile_table(8192 if args.quick else 40_000, root)))


if __name__ == "__main__":
    main()
