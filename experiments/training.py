"""Training one run with its learner, with a paired-regret learning curve.

Reads top to bottom: the callbacks a learner reports to (learning curve, progress bar), the
training function, loading a trained run's policy. The learner itself (SB3 or any other) is
``lqbench.experiments.learners``' business; this module only calls the protocol.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from lqbench.experiments.evaluation import episode_costs, reference_policy
from lqbench.experiments.learners import EnvFactory, Policy, build_learner
from lqbench.experiments.specs import MethodSpec, RunSpec, curve_points


class LearningCurve:
    """Paired regret on fixed episode seeds at the steps of a schedule.

    ``points`` are the due steps (``lqbench.experiments.specs.curve_points``: the start,
    log- or linearly spaced steps, the budget). A point is evaluated at the first report at or
    after it, and the end of training (``final=True``) is always evaluated. Each point runs
    the learner's current policy (deterministic) on the seeds; the reference costs on the same
    seeds are computed once. A ``LearnCallback``.

    Args:
        make_env: Factory of a fresh evaluation env (the registered task, never the training
            protocol's).
        seeds: Episode seeds (disjoint from training and from the final evaluation).
        points: Increasing steps at which a point is due.
        on_point: Called as ``on_point(steps, episodes)`` after each point is evaluated, with
            that point's rows of ``episodes()``; it may raise to stop learning (tuning prunes
            a trial this way, ``lqbench.experiments.tuning``).
    """

    def __init__(
        self,
        make_env: EnvFactory,
        seeds: Sequence[int],
        points: Sequence[int],
        on_point: Callable[[int, pd.DataFrame], None] | None = None,
    ):
        self.make_env = make_env
        self.on_point = on_point
        self.seeds = np.asarray(seeds)
        self.points = np.asarray(points, dtype=np.int64)
        probe = make_env()
        self.J_reference = episode_costs(reference_policy(probe), make_env, self.seeds)
        probe.close()
        self.rows: list[pd.DataFrame] = []
        self.finished = False
        self._next = int(self.points[0]) if len(self.points) else 0
        self._last = -1

    def __call__(self, steps: int, policy: Policy, final: bool = False) -> None:
        """Evaluate ``policy`` if a point is due at ``steps`` (see the class)."""
        self.finished = self.finished or final
        if (steps == self._last) if final else (steps < self._next):
            return
        J = episode_costs(policy, self.make_env, self.seeds)
        self.rows.append(
            pd.DataFrame(
                {
                    "steps": steps,
                    "episode_seed": self.seeds,
                    "J": J,
                    "J_optimal": self.J_reference,
                    "regret": J - self.J_reference,
                }
            )
        )
        self._last = steps
        later = self.points[self.points > steps]
        self._next = int(later[0]) if later.size else np.iinfo(np.int64).max
        if self.on_point is not None:
            self.on_point(steps, self.rows[-1])

    def episodes(self) -> pd.DataFrame:
        """One row per (evaluation step, episode): steps, episode_seed, J, J_optimal, regret."""
        return pd.concat(self.rows, ignore_index=True)


class ProgressBar:
    """A tqdm bar of environment steps (off when stderr is not a terminal); a
    ``LearnCallback``."""

    def __init__(self, total: int, desc: str, enabled: bool = True):
        self.total, self.desc, self.enabled = total, desc, enabled
        self.bar: Any = None

    def __call__(self, steps: int, policy: Policy, final: bool = False) -> None:
        """Advance the bar to ``steps``; close it at the end."""
        if self.bar is None:
            from tqdm import tqdm

            self.bar = tqdm(
                total=self.total,
                desc=self.desc,
                unit="step",
                leave=False,
                dynamic_ncols=True,
                disable=None if self.enabled else True,
            )
        self.bar.update(steps - self.bar.n)
        if final:
            self.bar.close()


def train(
    run: RunSpec,
    directory: Path,
    progress: bool = False,
    on_point: Callable[[int, pd.DataFrame], None] | None = None,
) -> pd.DataFrame:
    """Train one run's learner on its env, save it into ``directory``.

    The learner learns on the task under the run's training protocol (``run.training``:
    state-bound termination); its learning curve evaluates the registered task.

    Seeding: the learner is seeded with the run's seed (``Learner.learn``), and nothing else
    is random in training. ``on_point`` is the learning curve's (``LearningCurve``).

    Returns:
        The learning curve's episodes (see ``LearningCurve.episodes``).

    Raises:
        RuntimeError: The learner returned without reporting the end of learning to its
            callback (``final=True``), so the curve has no final point; nothing is saved.
    """
    method, ev = run.method, run.evaluation
    factory = EnvFactory(run.env)  # evaluation: the registered task
    training = EnvFactory(run.env, state_bound=run.training.state_bound)
    points = curve_points(
        method.total_timesteps, ev.curve_spacing, ev.points_per_decade, ev.frequency
    )
    curve = LearningCurve(
        factory, np.arange(ev.curve_seed, ev.curve_seed + ev.curve_episodes), points, on_point
    )
    bar = ProgressBar(method.total_timesteps, run.name, enabled=progress)

    def report(steps: int, policy: Policy, final: bool = False) -> None:
        curve(steps, policy, final)
        bar(steps, policy, final)

    learner = build_learner(method)
    learner.learn(training, method.total_timesteps, run.seed, report, log_dir=directory)
    if not curve.finished:
        raise RuntimeError(
            f"{run.name}: {type(learner).__name__}.learn returned without calling its callback "
            "with final=True at the end of learning (see lqbench.experiments.learners.Learner)"
        )
    learner.save(directory)
    return curve.episodes()


def load_policy(method: MethodSpec, directory: Path) -> Policy:
    """The policy of a trained run: its learner loaded from the run directory."""
    learner = build_learner(method)
    learner.load(directory)
    return learner.policy()
