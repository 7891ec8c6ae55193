"""Equal tuning: ``lqbench tune CONFIG`` gives every learned method the same Optuna budget.

A config's ``tuning`` section (``lqbench.experiments.specs.TuningSpec``) fixes the budget once
for all learned methods: ``trials`` trials of ``steps`` environment steps per training seed on
each env of ``tuning.envs`` (one per plant family), or of the method's own run budget where
that is smaller (``trial_steps``: a trial never trains longer than the runs it tunes). Each
(method, tuned env) is one Optuna study, named ``<config>/<method key>/<env id>``, in a sqlite
database (``tuning.storage``, default ``runs/tuning/<config name>.db``), sampled by TPE and
pruned by the median rule.

The objective of a trial (minimised), ``tuning_value``: train once per seed of
``tuning.seeds`` with the trial's values, take each seed's final learning-curve point (the
policy at the end of training on the config's learning-curve episodes, ``curve_seed``..., never
the final-evaluation seeds) and its relative regret ``mean_i (J_i - J_i*) / E[J*]`` over those
episodes, lost and diverged ones counted (a diverged episode has ``J = inf``, so its seed's
relative regret is ``inf``); the trial's value is ``log10`` of the median of these over the
seeds, with a median below ``REGRET_FLOOR`` counted as ``REGRET_FLOOR`` (a policy matching or
beating the reference on those episodes) and a median that is not finite mapped to
``DIVERGED_VALUE`` (309, above ``log10`` of the largest finite float, so the map stays monotone
and Optuna gets a finite number). With two seeds the median is their mean: one diverged seed
gives the trial ``DIVERGED_VALUE``.

Confirmation (``tuning.confirm`` = K > 0): trials shorter than the runs rank values by what
they reach early, and a learning rate that is best at 20k steps can leave a 100k-step run
unstable. So once a study's trials are done, the config's own values of the method (the
method untuned, ``CONFIG_VALUES``) and its K best complete trials are trained again on the
tuning seeds for the method's run budget on the tuned env, unpruned, and scored by the same
objective; the lowest gives the family's entry, a tie going to the config's values (nothing
shows a change to be better), then to the better trial. A trial that already trained for the
run budget keeps its own value. Each candidate's result is stored in the study (user
attribute ``confirmation``) with a hash of what it trained, so a killed confirmation resumes
and a changed budget or config trains again. The tuned file records the objectives and the
choice (``TunedStudy.confirmed``; an entry chosen from the config's values has no values).
The confirmation runs in the process that holds the study's lock, after the workers' trials.

Seeds and pruning: the seeds train one after the other. Every learning-curve point (the steps
of ``curve_points(steps, ...)``, the same for every trial) is reported to Optuna as the
intermediate value ``log10`` of the median over the finished seeds' final relative regrets and
the current seed's relative regret at that point, at step ``j * (steps + 1) + point`` for the
``j``-th seed; so the last report of a trial is its objective, and the median pruner compares
trials at the same seed and the same number of steps. A point that one evaluation covers
together with the next (a learner that reports once per long rollout) is reported at each of
them. Pruning starts after ``STARTUP_TRIALS`` complete trials and the first third of the first
seed.

Resuming: a study is loaded if it exists; the trials already finished (complete, pruned or
failed) count toward ``trials`` and only the missing ones run. A trial left running by a
process that was killed is marked failed with the user attribute ``interrupted`` and does not
count. The best trial is the best complete one among the first ``trials`` counted, so the file
always reflects exactly ``trials`` trials per tuned env. A study holds its lock
(``lqbench.experiments.locks``) while it runs, and records the settings its trials depend on
(the method, the env, the task, steps, seeds, the curve): resuming with other settings is
refused rather than mixing trials of different budgets. TPE is seeded from the study's name
and the number of its trials, so a study and its resumption draw reproducibly and a resumed
study does not repeat the random start-up draws of the first run.

Workers: ``lqbench tune --jobs K`` puts K workers on each study, processes of this machine or,
with ``--backend ray``, one Ray task per trial (one CPU each) on a local or running cluster.
The process that runs ``lqbench tune`` holds the study's lock, submits exactly the missing
trials, one task each, and waits for them; each worker loads the study from the shared
storage (sqlite: every worker must see the file, on a local disk or a shared file system),
asks it for a trial, trains and tells the result, so the trials, their pruning and the tuned
file are those of one study, as with one worker. Each worker's TPE sampler has its own seed,
from the study's name and the trial's place, and counts the trials still running elsewhere
as bad ones (``constant_liar``), so that workers that sample at once spread out. Which trials
are finished when a worker samples depends on timing, so the values drawn after the random
start-up trials may differ between two runs with several workers; with one worker (the
default) a study draws reproducibly, as below. A Ray worker that dies mid-trial leaves its
trial running; Ray runs the task again (a new trial), and once all tasks are done the dead
one is marked interrupted and does not count, so the budget is still exactly ``trials``.

Failures: a trial whose training raises is marked failed, with the error's first line as its
user attribute ``error``; the study goes on, and ``lqbench tune`` says how many failed.

Output: per method, a tuned file (``lqbench.experiments.tuned``) with the best values of each
tuned env (or those its confirmation chose) for every env of its plant family, and a header
with the trials, the steps, the seeds, the best objective and the CPU and wall-clock seconds
of each study's trials and confirmation.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import logging
import math
import re
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import optuna
import pandas as pd
from optuna.trial import TrialState

from lqbench.controllers import optimal_cost
from lqbench.envs import env_ids, plant_family
from lqbench.experiments.config import resolve_method
from lqbench.experiments.learners import EnvFactory, learner_class, make_env
from lqbench.experiments.locks import RunLock
from lqbench.experiments.runner import Backend, cpu_seconds, entered, first_line, worker_pool
from lqbench.experiments.search_spaces import (
    TUNABLE,
    SearchSpace,
    learning_rate_drawn,
    search_space_for,
)
from lqbench.experiments.specs import (
    MIN_EVAL_SEED,
    ConfigError,
    EnvSpec,
    ExperimentConfig,
    MethodOverride,
    MethodSpec,
    RunSpec,
    build,
    closest,
    curve_points,
)
from lqbench.experiments.store import config_hash
from lqbench.experiments.training import train
from lqbench.experiments.tuned import (
    CONFIG_VALUES,
    TunedEntry,
    TunedFile,
    TunedStudy,
    write_tuned_file,
)

log = logging.getLogger("lqbench")

#: Relative regrets below this count as it in the objective (``log10`` needs a positive number).
REGRET_FLOOR = 1e-9
#: The objective of a median relative regret that is not finite (a diverged seed): above
#: ``log10`` of any finite float (at most 308.3), so the map stays monotone.
DIVERGED_VALUE = 309.0
#: Complete trials before TPE models the space and before the median pruner prunes.
STARTUP_TRIALS = 5
#: Seconds a worker waits for another one's write lock on the studies' sqlite file.
STORAGE_TIMEOUT = 60.0
#: The objective, in words, for the tuned file's header.
OBJECTIVE = (
    "log10 of the median over the tuning seeds of the final relative regret on the "
    f"learning-curve episodes (lost and diverged episodes counted; below {REGRET_FLOOR:g} counts "
    f"as {REGRET_FLOOR:g}, not finite as 10^{DIVERGED_VALUE:g})"
)
_SAFE = re.compile(r"[^\w.-]+")


def tuning_value(relative_regret: float) -> float:
    """The objective of a (median) relative regret: monotone, always finite.

    ``log10(max(r, REGRET_FLOOR))`` for a finite ``r``; ``DIVERGED_VALUE`` for ``inf`` and
    ``nan`` (a diverged episode makes its seed's mean regret infinite).
    """
    if not math.isfinite(relative_regret):
        return DIVERGED_VALUE
    return math.log10(max(relative_regret, REGRET_FLOOR))


def relative_regret(episodes: pd.DataFrame, optimal: float) -> float:
    """Mean paired regret over a learning-curve point's episodes over ``E[J*]`` (``inf`` when
    one diverged)."""
    return float(np.mean(episodes["regret"].to_numpy())) / optimal


def study_name(config: str, method_key: str, env_id: str) -> str:
    """The study of one method on one tuned env: ``<config>/<method key>/<env id>``."""
    return f"{config}/{method_key}/{env_id}"


def default_storage(config: str) -> str:
    """The studies' database when the config names none: ``runs/tuning/<config>.db``."""
    return f"runs/tuning/{config}.db"


def storage_location(storage: str) -> tuple[str, Path]:
    """The SQLAlchemy URL and the file of a sqlite storage given as a path or a
    ``sqlite:///`` URL.

    Raises:
        ConfigError: Another kind of URL (studies are locked through their file).
    """
    if storage.startswith("sqlite:///"):
        path = Path(storage.removeprefix("sqlite:///"))
    elif "://" in storage:
        raise ConfigError(
            f"--storage: expected a sqlite file path or 'sqlite:///' URL; found {storage!r}"
        )
    else:
        path = Path(storage)
    return f"sqlite:///{path}", path


@dataclass(frozen=True)
class StudyOutcome:
    """What tuning one method on one env gave.

    Attributes:
        env: The tuned env.
        study: Its header entry (counts, best trial, objective, seconds).
        values: The best trial's values (a tuned entry's ``n_envs``, ``action_noise``,
            ``hyperparams``), or those its confirmation chose (``{}``: the config's own), or
            None when no counted trial completed.
        new_trials: Trials run by this call.
        errors: The errors of the failed trials among those counted.
    """

    env: EnvSpec
    study: TunedStudy
    values: dict[str, Any] | None
    new_trials: int
    errors: list[str]

    def summary(self, method_key: str) -> str:
        """One line for the log: trials by end, failures, the best, the seconds."""
        st = self.study
        done = st.complete + st.pruned + st.failed
        failed = f" (first: {self.errors[0]})" if self.errors else ""
        best = "no complete trial"
        if self.values is not None:
            best = f"best {st.best_value:.4g} (trial {st.best_trial})"
        confirmed = ""
        if st.confirmed:
            shown = ", ".join(f"{k} {v:.4g}" for k, v in st.confirmation.items())
            confirmed = (
                f"; at the run budget {shown}: {st.confirmed} chosen "
                f"({st.confirm_cpu_seconds:.1f} CPU s)"
            )
        return (
            f"{method_key} on {self.env.id}: {done} trials ({self.new_trials} run now): "
            f"{st.complete} complete, {st.pruned} pruned, {st.failed} failed{failed}; {best}; "
            f"{st.cpu_seconds:.1f} CPU s, {st.wall_seconds:.1f} s wall-clock{confirmed}"
        )


class _CurveReporter:
    """The ``on_point`` hook of one seed's training in a trial: reports each learning-curve
    point to Optuna and prunes (see the module).

    Args:
        trial: The Optuna trial.
        offset: ``j * (steps + 1)`` for the ``j``-th seed.
        earlier: The final relative regrets of the seeds trained before.
        optimal: ``E[J*]`` of the env.
        points: The learning curve's due steps.
    """

    def __init__(
        self,
        trial: optuna.Trial,
        offset: int,
        earlier: Sequence[float],
        optimal: float,
        points: Sequence[int],
    ):
        self.trial, self.offset, self.earlier, self.optimal = trial, offset, earlier, optimal
        self.points = list(points)
        self._next = 0

    def __call__(self, steps: int, episodes: pd.DataFrame) -> None:
        """Report the point at ``steps`` for every due point it covers; prune if Optuna says
        so."""
        value = tuning_value(_median([*self.earlier, relative_regret(episodes, self.optimal)]))
        while self._next < len(self.points) and self.points[self._next] <= steps:
            self.trial.report(value, self.offset + self.points[self._next])
            self._next += 1
        if self.trial.should_prune():
            raise optuna.TrialPruned(f"pruned at {steps} steps (objective so far {value:.4g})")


def _median(values: Sequence[float]) -> float:
    with np.errstate(invalid="ignore"):
        return float(np.median(np.asarray(values, dtype=np.float64)))


def trial_steps(method: MethodSpec, env: EnvSpec, steps: int) -> int:
    """A trial's budget on ``env`` per training seed: the tuning's ``steps``, or the method's
    own run budget there (its override's, else its own) where that is smaller, so that a
    trial never trains longer than the runs it tunes (IdentifiedLQR's 10k steps under a
    20k-step tuning budget: values tuned at 20k steps do not transfer to 10k)."""
    return min(steps, run_budget(method, env))


def run_budget(method: MethodSpec, env: EnvSpec) -> int:
    """The steps of the method's runs on ``env``: its override's budget there, else its own."""
    override = method.overrides.get(env.id)
    if override is not None and override.total_timesteps is not None:
        return override.total_timesteps
    return method.total_timesteps


def tuning_base(method: MethodSpec, env: EnvSpec, steps: int) -> MethodSpec:
    """The method as a trial on ``env`` starts from: its own values and its explicit override
    for ``env`` (whose keys are then not tuned there), no tuned file, ``trial_steps`` steps
    of a tuning budget of ``steps``."""
    override = method.overrides.get(env.id)
    overrides = {}
    if override is not None:  # a trial's budget is the tuning's
        overrides[env.id] = dataclasses.replace(override, total_timesteps=None)
    return dataclasses.replace(
        method,
        total_timesteps=trial_steps(method, env, steps),
        overrides=overrides,
        envs=[],
        tuned="",
        tuned_overrides={},
    )


def trial_method(base: MethodSpec, env: EnvSpec, values: dict[str, Any], where: str) -> MethodSpec:
    """The method of a trial: ``base`` with a search space's ``values`` as its tuned entry for
    ``env`` (merged as a tuned file's would be), checked as a config entry is.

    Raises:
        ConfigError: The values have keys outside ``TUNABLE``, the wrong types, or values
            the learner refuses (``Learner.validate``).
    """
    unknown = sorted(set(values) - set(TUNABLE))
    if unknown:
        raise ConfigError(f"{where}: the search space set {unknown}; it may set {list(TUNABLE)}")
    override = build(MethodOverride, values, "", where)
    method = dataclasses.replace(base, tuned_overrides={env.id: override})
    learner_class(method.name).validate(method, where, [EnvFactory(env)])
    return method


def _settings(
    cfg: ExperimentConfig, base: MethodSpec, env: EnvSpec, seeds: list[int]
) -> dict[str, Any]:
    """What a study's trials depend on, besides their values: the resolved training config of
    the base method (method, env, task, curve), the steps and the seeds."""
    run = RunSpec(cfg.name, env, resolve_method(base, env), seeds[0], cfg.evaluation, cfg.training)
    settings = {k: v for k, v in run.resolved_training().items() if k != "seed"}
    extra = {"steps": base.total_timesteps, "seeds": seeds, "objective": OBJECTIVE}
    drawn = learning_rate_drawn(base)
    if drawn is not None:
        extra["learning_rate"] = drawn
    return json.loads(json.dumps({**settings, **extra}))


def _run_trial(
    trial: optuna.Trial,
    cfg: ExperimentConfig,
    base: MethodSpec,
    env: EnvSpec,
    space: SearchSpace,
    optimal: float,
) -> float:
    """One trial: draw values, train on each tuning seed in turn, return the objective."""
    tuning = cfg.tuning
    assert tuning is not None
    where = f"trial {trial.number} of {trial.study.study_name}"
    values = space(trial, resolve_method(base, env))
    trial.set_user_attr("values", values)
    method = resolve_method(trial_method(base, env, values, where), env)
    ev = cfg.evaluation
    steps = base.total_timesteps
    points = curve_points(steps, ev.curve_spacing, ev.points_per_decade, ev.frequency)
    finals: list[float] = []

    def reporter(j: int) -> _CurveReporter:
        return _CurveReporter(trial, j * (steps + 1), finals, optimal, points)

    _train_seeds(cfg, method, env, optimal, where, finals, reporter)
    return tuning_value(_median(finals))


def _train_seeds(
    cfg: ExperimentConfig,
    method: MethodSpec,
    env: EnvSpec,
    optimal: float,
    where: str,
    finals: list[float],
    reporter: Callable[[int], Callable[[int, pd.DataFrame], None]] | None = None,
) -> None:
    """Train the resolved ``method`` on ``env`` once per tuning seed, in turn, appending each
    seed's final relative regret on the learning-curve episodes to ``finals``; ``reporter(j)``
    is the ``on_point`` hook of the ``j``-th seed's training (None: no hook)."""
    assert cfg.tuning is not None
    for j, seed in enumerate(cfg.tuning.seeds):
        if seed + method.n_envs - 1 >= MIN_EVAL_SEED:
            raise ConfigError(
                f"{where}: training env seeds run up to seed + n_envs - 1 = "
                f"{seed + method.n_envs - 1}; expected them below {MIN_EVAL_SEED}"
            )
        run = RunSpec(cfg.name, env, method, seed, cfg.evaluation, cfg.training)
        hook = None if reporter is None else reporter(j)
        with tempfile.TemporaryDirectory(prefix="lqbench-tune-") as directory:
            episodes = train(run, Path(directory), on_point=hook)
        finals.append(
            relative_regret(episodes[episodes["steps"] == episodes["steps"].max()], optimal)
        )


@dataclass(frozen=True)
class Confirmation:
    """The confirmation of a study at the run budget (``TuningSpec.confirm``).

    Attributes:
        chosen: The label of the candidate that gives the entry: ``CONFIG_VALUES`` or
            ``"trial <number>"``.
        values: Its values (a tuned entry's keys; ``{}`` for the config's own).
        objectives: The objective of each candidate at the run budget, by label, in
            candidate order (the config's values first, then the trials best first).
        cpu_seconds, wall_seconds: The training it took (candidates trained by this call or
            an earlier one; a trial that trained for the run budget counts nothing).
    """

    chosen: str
    values: dict[str, Any]
    objectives: dict[str, float]
    cpu_seconds: float
    wall_seconds: float


def _confirm(
    cfg: ExperimentConfig,
    method: MethodSpec,
    env: EnvSpec,
    study: optuna.Study,
    counted: list[optuna.trial.FrozenTrial],
    optimal: float,
) -> Confirmation:
    """Train the config's own values and the ``tuning.confirm`` best complete trials of
    ``counted`` for the run budget on the tuning seeds, and choose by the objective there
    (``TuningSpec``). Each candidate's result is kept in the study's user attribute
    ``confirmation`` under its label, with a hash of what it trained (so an interrupted
    confirmation resumes, and a changed budget or config trains again); a trial whose steps
    were already the run budget keeps its own value."""
    tuning = cfg.tuning
    assert tuning is not None
    budget = run_budget(method, env)
    base = tuning_base(method, env, budget)
    at_budget = trial_steps(method, env, tuning.steps) == budget
    best = _ranked(counted)[: tuning.confirm]
    candidates = [(CONFIG_VALUES, {}, None)]
    candidates += [(f"trial {t.number}", t.user_attrs["values"], t) for t in best]
    stored = dict(study.user_attrs.get("confirmation") or {})
    objectives, cpu_total, wall_total = {}, 0.0, 0.0
    for label, values, trial in candidates:
        if trial is not None and at_budget:
            objectives[label] = float(trial.value)
            continue
        where = f"{label} of {study.study_name} at the run budget"
        candidate = resolve_method(trial_method(base, env, values, where), env)
        run = RunSpec(cfg.name, env, candidate, tuning.seeds[0], cfg.evaluation, cfg.training)
        training = {k: v for k, v in run.resolved_training().items() if k != "seed"}
        key = config_hash({**training, "seeds": tuning.seeds, "objective": OBJECTIVE})
        result = stored.get(label)
        if result is None or result.get("key") != key:
            start, cpu = time.perf_counter(), cpu_seconds()
            finals: list[float] = []
            _train_seeds(cfg, candidate, env, optimal, where, finals)
            result = {
                "key": key,
                "steps": budget,
                "finals": finals,
                "value": tuning_value(_median(finals)),
                "cpu_seconds": cpu_seconds() - cpu,
                "wall_seconds": time.perf_counter() - start,
            }
            stored[label] = result
            study.set_user_attr("confirmation", stored)
            log.info(
                "%s: %s at the run budget (%d steps): %.4g (%.1f CPU s)",
                study.study_name, label, budget, result["value"], result["cpu_seconds"],
            )  # fmt: skip
        objectives[label] = float(result["value"])
        cpu_total += result["cpu_seconds"]
        wall_total += result["wall_seconds"]
    order = {label: i for i, (label, _, _) in enumerate(candidates)}
    chosen = min(objectives, key=lambda label: (objectives[label], order[label]))
    values = next(v for label, v, _ in candidates if label == chosen)
    return Confirmation(chosen, dict(values), objectives, round(cpu_total, 3), round(wall_total, 3))


def _ranked(trials: list[optuna.trial.FrozenTrial]) -> list[optuna.trial.FrozenTrial]:
    """The complete trials of ``trials``, best first (ties: the earlier trial)."""
    complete = [t for t in trials if t.state == TrialState.COMPLETE]
    return sorted(complete, key=lambda t: (t.value, t.number))


def _counted(study: optuna.Study) -> list[optuna.trial.FrozenTrial]:
    """The finished trials that count toward the budget (not interrupted), in order."""
    finished = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)
    trials = study.get_trials(deepcopy=False, states=finished)
    return sorted(
        (t for t in trials if not t.user_attrs.get("interrupted")), key=lambda t: t.number
    )


def _mark_interrupted(study: optuna.Study, storage: optuna.storages.BaseStorage) -> None:
    """Mark the trials left running by a killed process (the caller holds the study's lock)
    as failed and interrupted."""
    study_id = storage.get_study_id_from_name(study.study_name)
    for t in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        trial_id = storage.get_trial_id_from_study_id_trial_number(study_id, t.number)
        storage.set_trial_user_attr(trial_id, "interrupted", True)
        storage.set_trial_state_values(trial_id, TrialState.FAIL)
        log.warning("%s: trial %d was interrupted; it does not count", study.study_name, t.number)


def _check_settings(study: optuna.Study, settings: dict, shown: str) -> None:
    """Record the study's settings, or refuse to resume it with others."""
    stored = study.user_attrs.get("settings")
    if stored is None:
        study.set_user_attr("settings", settings)
        return
    if config_hash(stored) != config_hash(settings):
        changed = sorted(k for k in {*stored, *settings} if stored.get(k) != settings.get(k))
        raise ConfigError(
            f"{shown}: study {study.study_name!r} was run with other settings (changed: "
            f"{changed}); resuming it would mix trials of different budgets: tune into another "
            "storage (--storage) or delete the study (optuna delete-study)"
        )


def _sampler_seed(name: str, n_trials: int) -> int:
    return int(hashlib.sha256(f"{name}#{n_trials}".encode()).hexdigest()[:8], 16)


def _one_trial(study: optuna.Study, run: Callable[[optuna.Trial], float]) -> None:
    """Ask for a trial, run it, tell its end: complete, pruned or failed (the error's first
    line in the user attribute ``error``); an interrupt marks it interrupted and propagates.
    Its CPU and wall-clock seconds go into user attributes either way."""
    trial = study.ask()
    start, cpu = time.perf_counter(), cpu_seconds()
    value, state = None, TrialState.FAIL

    def timed() -> None:
        trial.set_user_attr("cpu_seconds", cpu_seconds() - cpu)
        trial.set_user_attr("wall_seconds", time.perf_counter() - start)

    try:
        value, state = run(trial), TrialState.COMPLETE
    except optuna.TrialPruned:
        state = TrialState.PRUNED
    except Exception as exc:
        trial.set_user_attr("error", first_line(f"{type(exc).__name__}: {exc}"))
    except BaseException:
        timed()
        trial.set_user_attr("interrupted", True)
        study.tell(trial, state=TrialState.FAIL)
        raise
    timed()
    study.tell(trial, value, state=state)
    log.info("%s: trial %d %s", study.study_name, trial.number, _describe(study, trial.number))


def _describe(study: optuna.Study, number: int) -> str:
    t = study.trials[number]
    state = {TrialState.COMPLETE: "complete", TrialState.PRUNED: "pruned"}.get(t.state, "failed")
    value = "" if t.value is None else f" {t.value:.4g}"
    error = f": {t.user_attrs['error']}" if "error" in t.user_attrs else ""
    return f"{state}{value} ({t.user_attrs.get('cpu_seconds', 0):.1f} CPU s){error}"


def tune_study(
    cfg: ExperimentConfig,
    method: MethodSpec,
    env: EnvSpec,
    trials: int,
    storage: str,
    pool: Any = None,
    completed: Callable[[Iterable[Any]], Iterator[Any]] | None = None,
) -> StudyOutcome:
    """Tune one learned method on one env of the config's tuning section until ``trials``
    trials count (see the module): in this process, or with an entered ``pool`` of workers
    (``lqbench.experiments.runner.worker_pool``) one task per trial, ``completed`` its
    ``as_completed``.

    Raises:
        ConfigError: The method has no search space, or the stored study has other settings.
        LockedRunError: Another process is tuning this study.
    """
    tuning = cfg.tuning
    assert tuning is not None
    space = search_space_for(method, f"method {method.key}")
    base = tuning_base(method, env, tuning.steps)
    url, path = storage_location(storage)
    path.parent.mkdir(parents=True, exist_ok=True)
    name = study_name(cfg.name, method.key, env.id)
    probe = make_env(env)
    optimal = optimal_cost(probe.unwrapped.problem)
    probe.close()
    with RunLock(path.with_name(f"{path.name}.{_SAFE.sub('_', name)}")):
        rdb = _storage(url)
        study = optuna.create_study(
            storage=rdb,
            study_name=name,
            direction="minimize",
            pruner=_pruner(base.total_timesteps),
            load_if_exists=True,
        )
        _check_settings(study, _settings(cfg, base, env, tuning.seeds), str(path))
        _mark_interrupted(study, rdb)
        missing = max(trials - len(_counted(study)), 0)
        if pool is None:
            study.sampler = optuna.samplers.TPESampler(
                n_startup_trials=STARTUP_TRIALS, seed=_sampler_seed(name, len(study.trials))
            )
            for _ in range(missing):
                _one_trial(study, lambda t: _run_trial(t, cfg, base, env, space, optimal))
        else:
            first = len(study.trials)
            futures = [
                pool.submit(
                    run_trial_task,
                    TrialTask(cfg, base, env, url, name, optimal, _sampler_seed(name, first + i)),
                )
                for i in range(missing)
            ]
            for future in completed(futures):
                future.result()
            _mark_interrupted(study, rdb)  # the trials of workers that died (their task reran)
        counted = _counted(study)[:trials]
        confirmation = None
        if tuning.confirm and _ranked(counted):
            confirmation = _confirm(cfg, method, env, study, counted, optimal)
    return _outcome(env, name, storage, counted, missing, confirmation)


@dataclass(frozen=True)
class TrialTask:
    """One trial of a study, as a worker runs it (``run_trial_task``; picklable).

    Attributes:
        cfg: The config. base: The method as its trials start from (``tuning_base``).
        env: The tuned env. url: The studies' storage (SQLAlchemy URL). name: The study.
        optimal: ``E[J*]`` of the env. seed: The seed of the worker's TPE sampler.
    """

    cfg: ExperimentConfig
    base: MethodSpec
    env: EnvSpec
    url: str
    name: str
    optimal: float
    seed: int


def run_trial_task(task: TrialTask) -> None:
    """A worker's trial: load the study from its storage, with a TPE sampler of the task's
    seed that counts the trials other workers are running as bad ones (``constant_liar``)
    and the study's pruner, and run one trial of it (``_one_trial``)."""
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sampler = optuna.samplers.TPESampler(
        n_startup_trials=STARTUP_TRIALS, seed=task.seed, constant_liar=True
    )
    study = optuna.load_study(
        study_name=task.name,
        storage=_storage(task.url),
        sampler=sampler,
        pruner=_pruner(task.base.total_timesteps),
    )
    space = search_space_for(task.base, f"method {task.base.key}")
    _one_trial(study, lambda t: _run_trial(t, task.cfg, task.base, task.env, space, task.optimal))


def _storage(url: str) -> optuna.storages.RDBStorage:
    """The studies' storage; a writer waits up to ``STORAGE_TIMEOUT`` seconds for another
    one's lock on the sqlite file (several workers tell their trials to one study).

    Opening a storage creates its tables if they are missing, and two processes opening a new
    file at once both create them (one fails: "table studies already exists"); so the opening
    holds a lock beside the file (``<file>.schema.lock``, waited for).
    """
    _, path = storage_location(url)
    with RunLock(path.with_name(f"{path.name}.schema"), wait=True, poll=0.05):
        return optuna.storages.RDBStorage(
            url, engine_kwargs={"connect_args": {"timeout": STORAGE_TIMEOUT}}
        )


def _pruner(steps: int) -> optuna.pruners.MedianPruner:
    """The median rule, after ``STARTUP_TRIALS`` complete trials and a third of a seed."""
    return optuna.pruners.MedianPruner(n_startup_trials=STARTUP_TRIALS, n_warmup_steps=steps // 3)


def _outcome(
    env: EnvSpec,
    name: str,
    storage: str,
    counted: list[optuna.trial.FrozenTrial],
    new: int,
    confirmation: Confirmation | None = None,
) -> StudyOutcome:
    """The outcome of a study from the trials that count, and its confirmation at the run
    budget (None: the best trial's values)."""
    states = [t.state for t in counted]
    ranked = _ranked(counted)
    best = ranked[0] if ranked else None
    study = TunedStudy(
        study=name,
        storage=storage,
        complete=states.count(TrialState.COMPLETE),
        pruned=states.count(TrialState.PRUNED),
        failed=states.count(TrialState.FAIL),
        best_trial=-1 if best is None else best.number,
        best_value=math.nan if best is None else float(best.value),
        cpu_seconds=round(sum(t.user_attrs.get("cpu_seconds", 0.0) for t in counted), 3),
        wall_seconds=round(sum(t.user_attrs.get("wall_seconds", 0.0) for t in counted), 3),
    )
    if confirmation is not None:
        study = dataclasses.replace(
            study,
            confirmed=confirmation.chosen,
            confirmation=confirmation.objectives,
            confirm_cpu_seconds=confirmation.cpu_seconds,
            confirm_wall_seconds=confirmation.wall_seconds,
        )
    errors = [
        t.user_attrs.get("error", "no error recorded")
        for t in counted
        if t.state == TrialState.FAIL
    ]
    values = None if best is None else best.user_attrs["values"]
    if confirmation is not None:
        values = confirmation.values
    return StudyOutcome(env, study, values, new, errors)


def family_env_ids(cfg: ExperimentConfig, env_id: str) -> list[str]:
    """Every env of ``env_id``'s plant family: those registered and those of the config (ids
    without a ``module:`` prefix), sorted."""
    family = plant_family(env_id)
    ids = {i for i in env_ids(namespace=None) if plant_family(i) == family}
    ids |= {e.id.rpartition(":")[2] for e in cfg.envs if plant_family(e.id) == family}
    return sorted(ids)


def tuned_file(
    cfg: ExperimentConfig, method: MethodSpec, outcomes: list[StudyOutcome], trials: int
) -> TunedFile:
    """The tuned file of a method from its studies' outcomes (each with a best trial): the
    best values of each tuned env for every env of its family."""
    tuning = cfg.tuning
    assert tuning is not None
    envs = {}
    for o in outcomes:
        assert o.values is not None
        entry = {"tuned_on": o.env.id, **o.values}
        for env_id in family_env_ids(cfg, o.env.id):
            envs[env_id] = build(TunedEntry, entry, "", f"the best values of {o.study.study}")
    return TunedFile(
        learner=method.name,
        method=method.key,
        config=cfg.name,
        trials=trials,
        steps=tuning.steps,
        seeds=list(tuning.seeds),
        objective=OBJECTIVE,
        confirm=tuning.confirm,
        studies={o.env.id: o.study for o in outcomes},
        envs=envs,
    )


@dataclass(frozen=True)
class TuneResult:
    """What ``tune_config`` did for one method: its studies and its tuned file (None when a
    study had no complete trial among those counted, so no file was written)."""

    method: MethodSpec
    outcomes: list[StudyOutcome]
    path: Path | None


def tuned_methods(
    cfg: ExperimentConfig, file: str, learners: Sequence[str] = ()
) -> list[tuple[MethodSpec, list[EnvSpec]]]:
    """The learned methods to tune, with the tuned envs of each, all checked before any
    training: ``learners`` (method keys; empty: every learned method) must name learned
    methods of the config, each with a search space. A method is tuned on each env of
    ``tuning.envs`` of whose plant family it runs on an env (that env itself or another
    variant: its values transfer), and must run on at least one such family.

    Returns:
        ``[(method, [EnvSpec, ...]), ...]`` in config order.

    Raises:
        ConfigError: No tuning section, an unknown or model-based ``learners`` key, a learner
            without a search space, or a method that runs on no family of ``tuning.envs``.
    """
    if cfg.tuning is None:
        raise ConfigError(
            f"{file}: tuning: the config has no tuning section (expected e.g. tuning: "
            "{trials: 20, steps: 50000, seeds: [100, 101], envs: [lqbench/DoubleIntegrator-v1]})"
        )
    keys = [m.key for m in cfg.methods]
    learned = [m.key for m in cfg.methods if m.learned]
    for key in learners:
        if key not in learned:
            kind = "a model-based controller: nothing to tune" if key in keys else "not a method"
            raise ConfigError(
                f"{file}: --learner {key!r} is {kind} of the config{closest(key, learned)} "
                f"(learned methods: {learned})"
            )
    chosen = []
    for i, method in enumerate(cfg.methods):
        if not method.learned or (learners and method.key not in learners):
            continue
        search_space_for(method, f"{file}: methods[{i}]")
        families = {plant_family(e.id) for e in cfg.envs if not method.envs or e.id in method.envs}
        envs = [
            next(e for e in cfg.envs if e.id == env_id)
            for env_id in cfg.tuning.envs
            if plant_family(env_id) in families
        ]
        if not envs:
            raise ConfigError(
                f"{file}: methods[{i}].envs: {method.key} runs on no plant family of "
                f"tuning.envs {cfg.tuning.envs}; expected at least one to tune it on"
            )
        chosen.append((method, envs))
    return chosen


def tune_config(
    cfg: ExperimentConfig,
    file: str,
    learners: Sequence[str] = (),
    trials: int | None = None,
    storage: str | None = None,
    out: Path | None = None,
    jobs: int = 1,
    backend: Backend = "local",
    address: str | None = None,
) -> list[TuneResult]:
    """Tune the learned methods of a config, each with the same budget, and write their tuned
    files (see the module); ``jobs`` workers run each study's trials (``worker_pool``).

    Args:
        cfg: The config (loaded without its tuned files: ``load_config(path, tuned=False)``).
        file: Its path.
        learners: Method keys to tune; empty: every learned method.
        trials: Trials per study (default ``tuning.trials``).
        storage: The studies' database (default ``tuning.storage``, else
            ``default_storage``).
        out: Folder of the tuned files ``<method key>.yaml`` (default: ``tuned/`` beside the
            config file).
        jobs: Workers on each study: processes of this machine, or the CPUs of a local Ray
            cluster; 1 with the local backend: the trials run one after the other in this
            process.
        backend: ``"local"`` or ``"ray"`` (one Ray task per trial).
        address: The Ray cluster's address (``backend="ray"`` only); None starts a local one.

    Raises:
        ConfigError: See ``tuned_methods``, ``tune_study``; ``trials`` below 1.
        LockedRunError: Another process is tuning one of the studies.
        ValueError: See ``worker_pool``.
        RayNotInstalledError: ``backend="ray"`` without the ray extra.
    """
    chosen = tuned_methods(cfg, file, learners)
    assert cfg.tuning is not None
    trials = cfg.tuning.trials if trials is None else trials
    if trials < 1:
        raise ConfigError(f"--trials: expected an integer >= 1; found {trials}")
    storage = storage or cfg.tuning.storage or default_storage(cfg.name)
    storage_location(storage)
    out = Path(file).parent / "tuned" if out is None else out
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    pool, completed = worker_pool(jobs, backend, address)
    results = []
    with entered(pool) if pool is not None else contextlib.nullcontext():
        for method, envs in chosen:
            outcomes = [
                tune_study(cfg, method, env, trials, storage, pool, completed) for env in envs
            ]
            path = None
            if all(o.values is not None for o in outcomes):
                path = out / f"{method.key}.yaml"
                write_tuned_file(path, tuned_file(cfg, method, outcomes, trials))
            results.append(TuneResult(method, outcomes, path))
    return results
