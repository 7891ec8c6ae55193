"""Experiment configs, training, paired regret evaluation, the run store, reports and the CLI."""

from __future__ import annotations

from lqbench.experiments.config import ConfigError, ExperimentConfig, load_config
from lqbench.experiments.evaluation import episode_costs, mean_interval
from lqbench.experiments.report import write_report
from lqbench.experiments.runner import execute_run, run_sweep

__all__ = [
    "ConfigError",
    "ExperimentConfig",
    "episode_costs",
    "execute_run",
    "load_config",
    "mean_interval",
    "run_sweep",
    "write_report",
]
