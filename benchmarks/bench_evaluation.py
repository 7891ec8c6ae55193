"""Wall time of evaluating a learned policy: ``episode_costs`` in the task's native vector env,
the same with one env per episode, and SB3's ``evaluate_policy`` on one env.

Run: ``.venv/bin/python benchmarks/bench_evaluation.py`` (about three minutes on a loaded
2-core machine: two repeats of 200 episodes; ``--quick``: one repeat of 40 episodes). The
policy is an untrained PPO ``MlpPolicy`` (64x64, one torch thread):
evaluation costs about the same whatever the weights are (the linear tasks' episodes always
run their whole horizon; on the MuJoCo task an untrained policy loses the pole and its
episodes end early, for every contender alike). Each repeat times the three contenders in turn
on the same episodes; the table gives the median over repeats and the range ``[min, max]``.
``evaluate_policy`` runs the episodes one after the other, one forward pass per step and
episode; ``episode_costs`` queries the policy once per step for all episodes.

The ceiling column is ``evaluate_policy``'s time over the time the batched run spent in the
vector env's ``step`` alone (timed inside the same runs): the ratio batching could reach if
the policy cost nothing. On the MuJoCo task the physics (``frame_skip`` ``mj_step`` calls per
env step, on the machine's cores) sets that ceiling; where it is below the target of 20x,
batching the policy's forward passes cannot meet it. There an untrained policy loses the
pole within about 50 of the 250 steps; the vector env (autoreset ``DISABLED``) leaves an
ended episode alone, so the batch pays the physics of the episodes still running only, as
``evaluate_policy`` does.
"""

from __future__ import annotations

import argparse
import statistics
import time
import warnings

import gymnasium as gym
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.evaluation import evaluate_policy

import lqbench.envs  # noqa: F401  (registers the tasks)
from lqbench.experiments.bench_rows import Target, record_time
from lqbench.experiments.config import EnvSpec
from lqbench.experiments.evaluation import episode_costs
from lqbench.experiments.learners import EnvFactory

TASKS = ["lqbench/CartPole-v1", "lqbench/Quadrotor-v1", "lqbench/MuJoCoCartPole-v0"]


def _seconds(function, *args, **kwargs) -> float:
    start = time.perf_counter()
    function(*args, **kwargs)
    return time.perf_counter() - start


class _TimedSteps:
    """An ``EnvFactory`` whose native vector envs add the wall time of their ``step`` calls
    to ``seconds``."""

    def __init__(self, factory: EnvFactory):
        self.factory, self.seconds = factory, 0.0

    def __call__(self):
        return self.factory()

    def native_vector_env(self, num_envs: int):
        venv = self.factory.native_vector_env(num_envs)
        step = venv.step

        def timed(actions):
            start = time.perf_counter()
            try:
                return step(actions)
            finally:
                self.seconds += time.perf_counter() - start

        venv.step = timed
        return venv


def evaluation_table(episodes: int, repeats: int) -> list[str]:
    rows = [
        "| task | episodes | vector env [s] | its env steps [s] | single envs [s] | "
        "evaluate_policy [s] | evaluate_policy / vector env | ceiling: evaluate_policy / "
        "env steps | single envs / vector env |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    torch.set_num_threads(1)
    for env_id in TASKS:
        model = PPO(
            "MlpPolicy", gym.make(env_id), policy_kwargs={"net_arch": [64, 64]}, seed=0,
            device="cpu",
        )  # fmt: skip
        factory = EnvFactory(EnvSpec(env_id))
        seeds = list(range(1_000_000, 1_000_000 + episodes))
        times: dict[str, list[float]] = {"vector": [], "steps": [], "single": [], "sb3": []}
        for _ in range(repeats):
            timed = _TimedSteps(factory)
            times["vector"].append(_seconds(episode_costs, model, timed, seeds))
            times["steps"].append(timed.seconds)
            # a plain callable has no native_vector_env: one env per episode
            times["single"].append(_seconds(episode_costs, model, factory.__call__, seeds))
            with warnings.catch_warnings():  # evaluate_policy asks for a Monitor wrapper
                warnings.simplefilter("ignore")
                env = gym.make(env_id)
                times["sb3"].append(_seconds(evaluate_policy, model, env, n_eval_episodes=episodes))
        med = {k: statistics.median(v) for k, v in times.items()}
        # the target is stated for 200 episodes; fewer (--quick) carry none
        target = Target(">=", 20.0) if episodes >= 200 else None
        case = f"{env_id.removeprefix('lqbench/')}, {episodes} episodes"
        record_time(
            "evaluation", case, "episode_costs, vector env", med["vector"],
            "evaluate_policy, one env", med["sb3"], target=target,
        )  # fmt: skip
        record_time(
            "evaluation", case, "ceiling: the vector env's steps alone", med["steps"],
            "evaluate_policy, one env", med["sb3"],
        )  # fmt: skip
        record_time(
            "evaluation", case, "episode_costs, vector env", med["vector"],
            "episode_costs, one env per episode", med["single"],
        )  # fmt: skip
        ratio = [s / v for s, v in zip(times["sb3"], times["vector"], strict=True)]
        single = [s / v for s, v in zip(times["single"], times["vector"], strict=True)]
        rows.append(
            f"| {env_id} | {episodes} | {med['vector']:.3f} | {med['steps']:.3f} | "
            f"{med['single']:.3f} | {med['sb3']:.3f} | {statistics.median(ratio):.1f}x "
            f"[{min(ratio):.1f}, {max(ratio):.1f}] | {med['sb3'] / med['steps']:.1f}x | "
            f"{statistics.median(single):.1f}x [{min(single):.1f}, "
            f"{max(single):.1f}] |"
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one repeat of 40 episodes")
    args = parser.parse_args()
    episodes, repeats = (40, 1) if args.quick else (200, 2)
    print("\n".join(evaluation_table(episodes, repeats)))
    print("\nTarget: the vector env at least 20x faster than evaluate_policy for 200 episodes.")


if __name__ == "__main__":
    main()
