"""Tuned files: the best hyperparameters per env that ``lqbench tune`` writes, and how a config
uses them.

``lqbench tune CONFIG`` writes ``configs/tuned/<method key>.yaml``, one entry per env in the
rl-baselines3-zoo style, under a header that records how the values were found::

    learner: PPO                    # the method's name (a registered learner or import path)
    method: PPO                     # its key (label) in the config
    config: quick
    trials: 20                      # trials done on each tuned env (complete, pruned, failed)
    steps: 50000                    # the tuning's steps per trial and training seed (a
                                    # method with shorter runs trains as long as its runs)
    seeds: [100, 101]               # the training seeds of every trial
    objective: log10 of the median over seeds of the final relative regret ...
    studies:                        # one Optuna study per tuned env
      lqbench/DoubleIntegrator-v1:
        study: quick/PPO/lqbench/DoubleIntegrator-v1
        storage: runs/tuning/quick.db
        complete: 18
        pruned: 1
        failed: 1
        best_trial: 12
        best_value: -2.14           # the objective of the best trial
        cpu_seconds: 812.4          # CPU time of all its trials (all processes that ran them)
        wall_seconds: 845.0
        confirmed: trial 12         # with tuning.confirm: the candidate chosen at the run
        confirmation:               # budget, and the objective of each there
          config: 0.31              # the config's own values (an entry without values)
          trial 12: -1.05
        confirm_cpu_seconds: 301.2
        confirm_wall_seconds: 310.9
    confirm: 1                      # tuning.confirm: best trials retrained at the run budget
    envs:                           # every env of each tuned plant family
      lqbench/DoubleIntegrator-v1:
        tuned_on: lqbench/DoubleIntegrator-v1
        n_envs: 4
        hyperparams: {gamma: 0.99, learning_rate: 0.0003, ...}
      lqbench/DoubleIntegrator-Sat-v1:
        tuned_on: lqbench/DoubleIntegrator-v1
        ...

A method of a config uses such a file with ``tuned: tuned/PPO.yaml``, a path relative to the
config file's folder (so a config and its tuned files move together, whatever the current
folder). Loading the config (``apply_tuned_files``) reads the entry of each of the method's
envs into ``MethodSpec.tuned_overrides``, merged under the method's explicit ``overrides``
(``apply_override``: explicit overrides win, ``hyperparams`` key by key), and gives each entry
the tuning record ``{"file", "trials", "steps", "env"}``, which the resolved method keeps, so
the run hash covers the tuned values and how they were found and the report can say whether a
row was tuned (``tuning_record``). Equal tuning is enforced in two places. Loading: the tuned
files of a config all record the same trials, steps and ``confirm``, those of the config's
``tuning`` section where it has one. Running (``check_tuned_runs``, which ``run_sweep``
calls): a config that uses tuned files runs only learned methods that use one, so tuned and
untuned learners never share a run store. While ``lqbench tune`` is still at work on some
learners, the config may name the files of those it has finished: ``lqbench run`` then leaves
the others out.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from lqbench.envs import plant_family
from lqbench.experiments.specs import (
    ActionNoiseSpec,
    ConfigError,
    ExperimentConfig,
    MethodOverride,
    MethodSpec,
    RunSpec,
    build,
    read_yaml,
)
from lqbench.experiments.store import atomic_write

#: Default folder of the tuned files, relative to the current folder (``lqbench tune --out``).
TUNED_DIR = "configs/tuned"
#: The label of the config's own values (the method untuned) among a confirmation's
#: candidates, and a study's ``confirmed`` where they won.
CONFIG_VALUES = "config"


@dataclass(frozen=True)
class TunedStudy:
    """What one study (one learner on one tuned env) did; see the module for the fields."""

    study: str
    storage: str
    complete: int
    pruned: int
    failed: int
    best_trial: int
    best_value: float
    cpu_seconds: float
    wall_seconds: float
    confirmed: str = ""
    confirmation: dict[str, float] = field(default_factory=dict)
    confirm_cpu_seconds: float = 0.0
    confirm_wall_seconds: float = 0.0


@dataclass(frozen=True)
class TunedEntry:
    """The tuned values for one env: the best trial's of the study on ``tuned_on``, or those
    its confirmation chose (none: the config's own values)."""

    tuned_on: str
    n_envs: int | None = None
    action_noise: ActionNoiseSpec | None = None
    hyperparams: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class TunedFile:
    """A whole tuned file; see the module."""

    learner: str
    method: str
    config: str
    trials: int
    steps: int
    seeds: list[int]
    objective: str
    studies: dict[str, TunedStudy]
    envs: dict[str, TunedEntry]
    confirm: int = 0


def read_tuned_file(path: Path, shown: str) -> TunedFile:
    """Read and check a tuned file.

    Args:
        path: The file.
        shown: Its name in messages.

    Raises:
        ConfigError: Unreadable, not YAML, an unknown or missing key or a wrong type (naming
            the key, and the closest valid one), a budget below 1, or an entry tuned on an env
            the header has no study of.
    """
    tuned = build(TunedFile, read_yaml(path, shown, "tuned file"), "", shown)
    for key in ("trials", "steps"):
        if getattr(tuned, key) < 1:
            raise ConfigError(
                f"{shown}: {key}: expected an integer >= 1; found {getattr(tuned, key)}"
            )
    for env_id, entry in tuned.envs.items():
        if entry.tuned_on not in tuned.studies:
            raise ConfigError(
                f"{shown}: envs[{env_id!r}].tuned_on: {entry.tuned_on!r} has no study in "
                f"'studies' (found {sorted(tuned.studies)})"
            )
    return tuned


def write_tuned_file(path: Path, tuned: TunedFile) -> None:
    """Write a tuned file atomically (``read_tuned_file`` reads it back unchanged)."""
    header = (
        "# Written by `lqbench tune`: the best hyperparameters per env, found with the same\n"
        "# number of trials and steps per trial on each tuned env. A config uses them with\n"
        "# `tuned: <path of this file, relative to the config's folder>` on its method.\n"
    )
    data = dataclasses.asdict(tuned)
    data["envs"] = {  # unset entries left out, as a config would write them
        env_id: {k: v for k, v in entry.items() if v is not None}
        for env_id, entry in data["envs"].items()
    }
    body = yaml.dump(data, Dumper=_Dumper, sort_keys=False, width=100)
    atomic_write(path, header + body)


class _Dumper(yaml.SafeDumper):
    """Block style, with lists of numbers and strings on one line (``net_arch: [64, 64]``)."""


def _represent_list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    flat = all(isinstance(v, int | float | str | bool) or v is None for v in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat)


_Dumper.add_representer(list, _represent_list)


def tuning_record(resolved_method: dict[str, Any]) -> dict[str, Any] | None:
    """How a run's method was tuned, from its resolved method (``RunSpec.resolved()["method"]``,
    the ``method`` entry of a run's stored ``config.json``).

    Returns:
        ``{"file": ..., "trials": ..., "steps": ..., "env": ...}``: the tuned file as the
        config names it, the trials done and the steps per trial of its study, and the env
        it was tuned on; None for a method that was not tuned.
    """
    record = resolved_method.get("tuning")
    return dict(record) if isinstance(record, dict) else None


def confirmed_choices(cfg: ExperimentConfig, file: str | Path) -> dict[tuple[str, str], str]:
    """What the confirmation chose in each study of a config's tuned files.

    Args:
        cfg: A parsed config. file: Its path; ``tuned`` paths are relative to its folder.

    Returns:
        ``{(tuned file as the config names it, tuned env): confirmed}``, ``confirmed`` being
        ``CONFIG_VALUES`` or ``"trial N"``; the keys are those of the tuning record of a run
        (``tuning_record``: ``file``, ``env``). Studies without a confirmation are left out.
    """
    folder, choices = Path(file).parent, {}
    for i, m in enumerate(cfg.methods):
        if m.learned and m.tuned:
            tuned = read_tuned_file(folder / m.tuned, f"{file}: methods[{i}].tuned: {m.tuned}")
            studies = tuned.studies.items()
            choices.update({(m.tuned, e): s.confirmed for e, s in studies if s.confirmed})
    return choices


def apply_tuned_files(cfg: ExperimentConfig, file: str) -> ExperimentConfig:
    """The config with each method's tuned file read into its ``tuned_overrides``.

    Args:
        cfg: A parsed config.
        file: Its path; ``tuned`` paths are relative to its folder.

    Raises:
        ConfigError: A missing or malformed tuned file, one tuned for another learner or
            without an entry for one of the method's envs, or unequal tuning: tuned files
            whose trials or steps differ from each other's or from the config's ``tuning``
            section (learned methods without a tuned file beside ones with it load, and are
            refused when they run: ``check_tuned_runs``).
    """
    methods, confirms = [], {}
    for i, m in enumerate(cfg.methods):
        if m.tuned and m.learned:  # a controller with ``tuned`` is refused by check_config
            m, confirms[i] = _with_tuned(cfg, m, f"{file}: methods[{i}]", Path(file).parent)
        methods.append(m)
    _check_equal_tuning(cfg, methods, confirms, file)
    return dataclasses.replace(cfg, methods=methods)


def _with_tuned(
    cfg: ExperimentConfig, method: MethodSpec, where: str, folder: Path
) -> tuple[MethodSpec, int]:
    """The method with the entries of its tuned file for each of its envs, and the file's
    ``confirm``."""
    shown = f"{where}.tuned: {folder / method.tuned}"
    tuned = read_tuned_file(folder / method.tuned, shown)
    if tuned.learner != method.name:
        raise ConfigError(
            f"{shown}: learner: tuned for {tuned.learner!r}; the method is {method.name!r}"
        )
    entries = {}
    for env in cfg.envs:
        if method.envs and env.id not in method.envs:
            continue
        entry = tuned.envs.get(env.id.rpartition(":")[2])
        if entry is None:
            families = sorted({plant_family(e) for e in tuned.studies})
            raise ConfigError(
                f"{shown}: envs: no entry for {env.id} (of plant family "
                f"{plant_family(env.id)}; tuned families: {families}); tune on an env of its "
                f"family (tuning.envs), or leave it out of the method ('envs')"
            )
        record = {"file": method.tuned, "trials": tuned.trials, "steps": tuned.steps}
        entries[env.id] = MethodOverride(
            n_envs=entry.n_envs,
            action_noise=entry.action_noise,
            hyperparams=dict(entry.hyperparams),
            tuning={**record, "env": entry.tuned_on},
        )
    return dataclasses.replace(method, tuned_overrides=entries), tuned.confirm


def _budget(method: MethodSpec) -> tuple[int, int] | None:
    """(trials, steps) of a method's tuned entries, None without any."""
    for entry in method.tuned_overrides.values():
        if entry.tuning is not None:
            return entry.tuning["trials"], entry.tuning["steps"]
    return None


def _check_equal_tuning(
    cfg: ExperimentConfig, methods: list[MethodSpec], confirms: dict[int, int], file: str
) -> None:
    """Every tuned learned method tuned with one budget and confirmed alike (see
    ``apply_tuned_files``; ``confirms``: each tuned method's index and its file's
    ``confirm``), as the config's tuning section says, else as the first tuned method;
    learned methods without a tuned file are refused when they run (``check_tuned_runs``)."""
    if not confirms:
        return
    if cfg.tuning is not None:
        expected, confirm = (cfg.tuning.trials, cfg.tuning.steps), cfg.tuning.confirm
        against = "the config's tuning section"
    else:
        first = min(confirms)
        expected, confirm = _budget(methods[first]), confirms[first]
        against = f"methods[{first}] ({methods[first].tuned})"
    for i in sorted(confirms):
        m, budget = methods[i], _budget(methods[i])
        if budget is not None and budget != expected:
            raise ConfigError(
                f"{file}: methods[{i}].tuned: {m.tuned} was tuned with {budget[0]} trials of "
                f"{budget[1]} steps; {against} has {expected[0]} trials of {expected[1]} "
                "steps: every learned method needs the same tuning budget (rerun `lqbench "
                "tune`, which resumes its studies)"
            )
        if confirms[i] != confirm:
            raise ConfigError(
                f"{file}: methods[{i}].tuned: {m.tuned} was written with confirm: "
                f"{confirms[i]} (best trials retrained at the run budget); {against} has "
                f"confirm: {confirm}: every learned method needs the same tuning (rerun "
                "`lqbench tune`, which resumes its studies and confirms them)"
            )


def tuned_learners(cfg: ExperimentConfig) -> list[str]:
    """The keys of the config's learned methods that name a tuned file."""
    return [m.key for m in cfg.methods if m.learned and m.tuned]


def untuned_learners(cfg: ExperimentConfig) -> list[str]:
    """The keys of the learned methods without a tuned file in a config whose other learned
    methods have one (what ``check_tuned_runs`` refuses to run); [] in a config that tunes all
    or none."""
    if not tuned_learners(cfg):
        return []
    return [m.key for m in cfg.methods if m.learned and not m.tuned]


def check_tuned_runs(cfg: ExperimentConfig, runs: list[RunSpec]) -> None:
    """Refuse runs of learned methods without a tuned file in a config that uses tuned files.

    Equal tuning: once one learned method of a config runs with tuned hyperparameters, every
    learned method that runs from it must have been tuned with the same budget (which loading
    the config checks). Model-based methods are never tuned and always run.

    Raises:
        ConfigError: Names the untuned learned methods among ``runs`` and the tuned ones.
    """
    plain = untuned_learners(cfg)
    untuned = list(dict.fromkeys(r.method.key for r in runs if r.method.key in plain))
    if untuned:
        tuned = tuned_learners(cfg)
        raise ConfigError(
            f"{cfg.name}: methods: {untuned} have no 'tuned' file while {tuned} have one: equal "
            f"tuning runs a learned method only once it is tuned with the same budget (`lqbench "
            f"tune` writes its file); until then run the others (`lqbench run` without "
            f"--method leaves them out) or the tuned ones by name "
            f"({' '.join(f'--method {k}' for k in tuned)})"
        )
