"""Experiment configs, learners, training, tuning, paired regret evaluation, the run store,
reports and the CLI."""

from __future__ import annotations

from lqbench.experiments.config import (
    ConfigError,
    EnvSpec,
    EvaluationSpec,
    ExperimentConfig,
    MethodSpec,
    RunSpec,
    expand_runs,
    load_config,
    resolve_method,
)
from lqbench.experiments.evaluation import (
    episode_costs,
    exact_cost,
    exact_regret,
    mean_interval,
    reference_policy,
    steps_to_reach,
)
from lqbench.experiments.learners import (
    LEARNERS,
    BaseLearner,
    EnvFactory,
    LearnCallback,
    Learner,
    LearnerError,
    Policy,
    learner_class,
    register_learner,
)
from lqbench.experiments.report import write_report
from lqbench.experiments.runner import RunResult, evaluate_run, execute_run, run_sweep, train_run
from lqbench.experiments.tuned import tuning_record

__all__ = [
    "LEARNERS",
    "BaseLearner",
    "ConfigError",
    "EnvFactory",
    "EnvSpec",
    "EvaluationSpec",
    "ExperimentConfig",
    "LearnCallback",
    "Learner",
    "LearnerError",
    "MethodSpec",
    "Policy",
    "RunResult",
    "RunSpec",
    "episode_costs",
    "evaluate_run",
    "exact_cost",
    "exact_regret",
    "execute_run",
    "expand_runs",
    "learner_class",
    "load_config",
    "mean_interval",
    "reference_policy",
    "register_learner",
    "resolve_method",
    "run_sweep",
    "steps_to_reach",
    "train_run",
    "tuning_record",
    "write_report",
]
