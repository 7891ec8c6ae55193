"""Semantic checks of an experiment config, run before any training.

Each failure raises ``ConfigError`` naming the file, the key path, what was expected and what
was found, with the closest valid name where one applies. The checks common to every learner
(budget, training env seeds) are here; each learner checks the rest of its entry itself
(``Learner.validate``).

The tuning section's are here too (``_check_tuning``); those of the tuned files a config uses
are ``lqbench.experiments.tuned``'s, and the values read from them are checked here with the
rest of each method.
"""

from __future__ import annotations

import inspect
import re

import gymnasium as gym

from lqbench.controllers import CONTROLLERS
from lqbench.envs import env_ids, plant_family, plant_record
from lqbench.experiments.learners import LEARNERS, EnvFactory, LearnerError, learner_class
from lqbench.experiments.specs import (
    CURVE_SPACINGS,
    MIN_EVAL_SEED,
    ConfigError,
    ControllerSpec,
    ExperimentConfig,
    MethodSpec,
    OnlineSpec,
    RobustnessSpec,
    apply_override,
    check_keywords,
    closest,
    keyword_annotations,
    method_parts,
    training_keys,
)

_NAME = re.compile(r"[A-Za-z0-9_.-]+")
#: Constructor arguments of a controller that ``from_env`` fills in from the env.
_FROM_ENV = {"self", "problem", "observe", "time_aware"}


def check_config(cfg: ExperimentConfig, file: str) -> None:
    """Check everything a config's schema cannot: ids, names, signatures, seeds, evaluation.

    Each learned method's learner checks its own entry (``Learner.validate``); the SB3 learner
    also builds its agent once on each env (no training), so a bad policy name or policy
    keyword fails here rather than after other runs have trained.

    Raises:
        ConfigError: On the first problem found.
    """
    if not _NAME.fullmatch(cfg.name):
        raise ConfigError(
            f"{file}: name: expected letters, digits, '_', '.', '-'; found {cfg.name!r}"
        )
    _check_envs(cfg, file)
    _check_seeds(cfg, file)
    _check_evaluation(cfg, file)
    _check_training(cfg, file)
    _check_tuning(cfg, file)
    if cfg.online is not None:
        _check_online(cfg.online, file)
    if cfg.robustness is not None:
        _check_robustness(cfg.robustness, file)
    if not cfg.methods:
        raise ConfigError(f"{file}: methods: expected at least one method")
    for i, method in enumerate(cfg.methods):
        _check_method(cfg, method, f"{file}: methods[{i}]")
    keys = [m.key for m in cfg.methods]
    if len(set(keys)) != len(keys):
        raise ConfigError(
            f"{file}: methods: each method may appear once (give repeats distinct 'label's); "
            f"found {keys}"
        )


#: ``gym.make``'s own keywords, which it does not pass to the env.
_MAKE_OPTIONS = frozenset(inspect.signature(gym.make).parameters) - {"id", "kwargs"}


def _check_envs(cfg: ExperimentConfig, file: str) -> None:
    if not cfg.envs:
        raise ConfigError(f"{file}: envs: expected at least one env")
    for i, env in enumerate(cfg.envs):
        bare = env.id.rpartition(":")[2]  # "module:id" imports the module first
        try:
            plant_record(env.id)
        except ImportError as exc:
            raise ConfigError(
                f"{file}: envs[{i}].id: cannot import the module of {env.id!r}: {exc}"
            ) from None
        except ValueError:
            pass
        valid = env_ids(namespace=None)
        if bare not in valid:  # an unknown id, or a version no longer registered
            raise ConfigError(
                f"{file}: envs[{i}].id: unknown env id {env.id!r}{closest(bare, valid)} "
                f"(valid ids: {valid}; a plant of another module: 'package.module:namespace/"
                "Name-v0')"
            )
        made = sorted(set(env.kwargs) & _MAKE_OPTIONS)
        if made:  # gym.make takes them itself; the sweep's vector envs (gym.make_vec) do not
            raise ConfigError(
                f"{file}: envs[{i}].kwargs: {made} are options of gym.make, not of the task, "
                "and the sweep builds its envs without it; expected the task's own keywords "
                "(an episode's length is the task's 'horizon')"
            )
        try:
            gym.make(env.id, **env.kwargs).close()
        except (TypeError, ValueError) as exc:
            raise ConfigError(f"{file}: envs[{i}].kwargs: {env.id} rejects them: {exc}") from None
    specs = [(e.id, sorted(e.kwargs.items())) for e in cfg.envs]
    for i, spec in enumerate(specs):
        if spec in specs[:i]:
            raise ConfigError(f"{file}: envs[{i}]: {cfg.envs[i].id} with these kwargs is repeated")


def _check_seeds(cfg: ExperimentConfig, file: str) -> None:
    if not cfg.seeds or len(set(cfg.seeds)) != len(cfg.seeds):
        raise ConfigError(
            f"{file}: seeds: expected a non-empty list of distinct integers; found {cfg.seeds}"
        )
    for i, s in enumerate(cfg.seeds):
        if not 0 <= s < MIN_EVAL_SEED:
            raise ConfigError(
                f"{file}: seeds[{i}]: expected 0 <= seed < {MIN_EVAL_SEED} (evaluation seeds "
                f"start there); found {s}"
            )


def _check_training(cfg: ExperimentConfig, file: str) -> None:
    c = cfg.training.state_bound
    if c is not None and not 0 < c < float("inf"):
        raise ConfigError(
            f"{file}: training.state_bound: expected a finite multiple > 0 of the optimal "
            f"closed loop's state size, or null for no termination; found {c!r}"
        )


def _check_evaluation(cfg: ExperimentConfig, file: str) -> None:
    ev = cfg.evaluation
    if ev.curve_spacing not in CURVE_SPACINGS:
        raise ConfigError(
            f"{file}: evaluation.curve_spacing: expected one of {list(CURVE_SPACINGS)}; "
            f"found {ev.curve_spacing!r}{closest(ev.curve_spacing, list(CURVE_SPACINGS))}"
        )
    checked = (("episodes", 2), ("curve_episodes", 2), ("frequency", 1), ("points_per_decade", 1))
    for key, low in checked:
        if getattr(ev, key) < low:
            raise ConfigError(
                f"{file}: evaluation.{key}: expected an integer >= {low}; found {getattr(ev, key)}"
            )
    for key in ("seed", "curve_seed"):
        if getattr(ev, key) < MIN_EVAL_SEED:
            raise ConfigError(
                f"{file}: evaluation.{key}: expected >= {MIN_EVAL_SEED} so evaluation never "
                f"reuses a training seed; found {getattr(ev, key)}"
            )
    final = range(ev.seed, ev.seed + ev.episodes)
    curve = range(ev.curve_seed, ev.curve_seed + ev.curve_episodes)
    if final.start < curve.stop and curve.start < final.stop:
        raise ConfigError(
            f"{file}: evaluation.curve_seed: the learning-curve seeds [{curve.start}, "
            f"{curve.stop}) overlap the final evaluation seeds [{final.start}, {final.stop})"
        )


def _check_tuning(cfg: ExperimentConfig, file: str) -> None:
    """The tuning section: budgets of at least 1, at least two training seeds apart from the
    runs' and below the evaluation seeds, tuned envs of the config (one per plant family),
    and a sqlite storage."""
    tuning = cfg.tuning
    if tuning is None:
        return
    for key in ("trials", "steps"):
        if getattr(tuning, key) < 1:
            raise ConfigError(
                f"{file}: tuning.{key}: expected an integer >= 1; found {getattr(tuning, key)}"
            )
    if not 0 <= tuning.confirm <= tuning.trials:
        raise ConfigError(
            f"{file}: tuning.confirm: expected an integer from 0 to tuning.trials "
            f"({tuning.trials}); found {tuning.confirm}"
        )
    seeds = tuning.seeds
    if len(seeds) < 2 or len(set(seeds)) != len(seeds):
        raise ConfigError(
            f"{file}: tuning.seeds: expected at least 2 distinct training seeds (the objective "
            f"is their median); found {seeds}"
        )
    for i, s in enumerate(seeds):
        if not 0 <= s < MIN_EVAL_SEED:
            raise ConfigError(
                f"{file}: tuning.seeds[{i}]: expected 0 <= seed < {MIN_EVAL_SEED} (evaluation "
                f"seeds start there); found {s}"
            )
        if s in cfg.seeds:
            raise ConfigError(
                f"{file}: tuning.seeds[{i}]: {s} is also a seed of the config's runs (seeds: "
                f"{cfg.seeds}); tuning seeds must differ, so runs are not scored on the seeds "
                "their hyperparameters were chosen on"
            )
    if not tuning.envs:
        raise ConfigError(f"{file}: tuning.envs: expected at least one env id of the config")
    ids = [e.id for e in cfg.envs]
    families: dict[str, str] = {}
    for i, env_id in enumerate(tuning.envs):
        if env_id not in ids:
            raise ConfigError(
                f"{file}: tuning.envs[{i}]: {env_id!r} is not an env of this config"
                f"{closest(env_id, sorted(set(ids)))} (envs: {sorted(set(ids))})"
            )
        if ids.count(env_id) > 1:
            raise ConfigError(
                f"{file}: tuning.envs[{i}]: {env_id} appears {ids.count(env_id)} times in envs "
                "(with different kwargs); expected an env that names one of them"
            )
        family = plant_family(env_id)
        if family in families:
            raise ConfigError(
                f"{file}: tuning.envs[{i}]: {env_id} is of plant family {family}, as "
                f"{families[family]} is; expected one env per family (its best "
                "hyperparameters apply to every env of the family)"
            )
        families[family] = env_id
    storage = tuning.storage
    if "://" in storage and not storage.startswith("sqlite:///"):
        raise ConfigError(
            f"{file}: tuning.storage: expected a sqlite file path or 'sqlite:///' URL (studies "
            f"are locked through their file); found {storage!r}"
        )


def _check_method(cfg: ExperimentConfig, method: MethodSpec, key: str) -> None:
    valid = sorted([*CONTROLLERS, *LEARNERS])
    if method.name not in valid and ":" not in method.name:
        raise ConfigError(
            f"{key}.name: unknown method {method.name!r}{closest(method.name, valid)}"
            f" (valid methods: {valid}; or a learner class as 'package.module:Class')"
        )
    if method.label and not _NAME.fullmatch(method.label):
        raise ConfigError(
            f"{key}.label: expected letters, digits, '_', '.', '-'; found {method.label!r}"
        )
    env_ids = sorted({e.id for e in cfg.envs})
    for j, env_id in enumerate(method.envs):
        if env_id not in env_ids:
            raise ConfigError(
                f"{key}.envs[{j}]: {env_id!r} is not an env of this config"
                f"{closest(env_id, env_ids)} (envs: {env_ids})"
            )
    for env_id in method.overrides:
        if env_id not in env_ids:
            raise ConfigError(
                f"{key}.overrides: {env_id!r} is not an env of this config"
                f"{closest(env_id, env_ids)} (envs: {env_ids})"
            )
    if method.learned:
        _check_learned(cfg, method, key)
    else:
        _check_controller(cfg, method, CONTROLLERS[method.name], key)


def _check_controller(cfg: ExperimentConfig, method: MethodSpec, cls: type, key: str) -> None:
    if method.tuned:
        raise ConfigError(
            f"{key}.tuned: {method.name} is a model-based controller; only learned methods are "
            f"tuned (found tuned: {method.tuned!r})"
        )
    annotations = keyword_annotations(cls.__init__, exclude=_FROM_ENV)
    for where, part in method_parts(method, key):
        training = training_keys(part)
        if training:
            raise ConfigError(
                f"{where}: {method.name} is a model-based controller; found training keys "
                f"{training} that only learned methods take (controllers take 'options')"
            )
        check_keywords(part.options, annotations, f"{where}.options", cls.__name__)
    params = inspect.signature(cls.__init__).parameters
    required = [
        n
        for n, p in params.items()
        if n not in _FROM_ENV
        and p.default is p.empty
        and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]
    for env in cfg.envs:
        if method.envs and env.id not in method.envs:
            continue
        if env.kwargs.get("model") == "hidden" and not cls.model_free:
            free = sorted(name for name, c in CONTROLLERS.items() if c.model_free)
            raise ConfigError(
                f"{key}: {method.name} needs the plant model, and {env.id} hides it (kwargs "
                f"model: hidden); restrict the method with envs: [...], or run a controller "
                f"that reads no model there ({free})"
            )
        options = apply_override(method, env.id).options
        missing = [n for n in required if n not in options]
        if missing:
            raise ConfigError(
                f"{key}.options: {method.name} needs {missing} (on {env.id}); found "
                f"{sorted(options)}"
            )


def _check_learned(cfg: ExperimentConfig, method: MethodSpec, key: str) -> None:
    """What every learner needs (a class, a budget, training seeds below the evaluation
    seeds), then the learner's own checks of its entry."""
    try:
        cls = learner_class(method.name)
    except LearnerError as exc:
        raise ConfigError(f"{key}.name: {exc}") from None
    for where, part in method_parts(method, key):
        if part.options:
            raise ConfigError(
                f"{where}.options: {method.name} is a learned method; found controller "
                f"options {sorted(part.options)} (learned methods take 'hyperparams')"
            )
    envs = [e for e in cfg.envs if not method.envs or e.id in method.envs]
    for env in envs:
        merged = apply_override(method, env.id)
        where = f"{key} on {env.id}"
        if merged.total_timesteps < 1:
            raise ConfigError(
                f"{where}: total_timesteps: expected an integer >= 1 for learned method "
                f"{method.name}; found {merged.total_timesteps}"
            )
        if merged.n_envs < 1:
            raise ConfigError(f"{where}: n_envs: expected an integer >= 1; found {merged.n_envs}")
        top = max(cfg.seeds) + merged.n_envs - 1
        if top >= MIN_EVAL_SEED:
            raise ConfigError(
                f"{where}: n_envs: training env seeds run up to seed + n_envs - 1 = {top}; "
                f"expected them below {MIN_EVAL_SEED}, where evaluation seeds start"
            )
    cls.validate(method, key, [EnvFactory(e) for e in envs])


#: The shortest online-regret episode: its checkpoints start at 10 steps.
MIN_ONLINE_HORIZON = 100


def _check_online(online: OnlineSpec, file: str) -> None:
    """Ids of fully observed infinite-horizon tasks, controller names and their options, a
    horizon of at least ``MIN_ONLINE_HORIZON`` steps, distinct non-negative seeds."""
    key = f"{file}: online"
    _check_study(online.envs, online.methods, key, "online regret")
    for env_id in online.envs:
        try:
            gym.make(env_id, model="hidden", prior=online.prior).close()
        except ValueError as exc:
            raise ConfigError(f"{key}.prior: {env_id} rejects it: {exc}") from None
    if online.horizon < MIN_ONLINE_HORIZON:
        raise ConfigError(
            f"{key}.horizon: expected at least {MIN_ONLINE_HORIZON} steps; found {online.horizon}"
        )
    if not online.seeds or len(set(online.seeds)) != len(online.seeds) or min(online.seeds) < 0:
        raise ConfigError(
            f"{key}.seeds: expected a non-empty list of distinct integers >= 0; found "
            f"{online.seeds}"
        )


def _check_robustness(study: RobustnessSpec, file: str) -> None:
    """As ``_check_online`` for the envs and methods; sizes in (0, 1], at least 1 draw."""
    key = f"{file}: robustness"
    _check_study(study.envs, study.methods, key, "the robustness study")
    if not study.sizes or not all(0 < size <= 1 for size in study.sizes):
        raise ConfigError(
            f"{key}.sizes: expected relative perturbation sizes in (0, 1]; found {study.sizes}"
        )
    if study.draws < 1 or study.seed < 0:
        raise ConfigError(
            f"{key}: expected draws >= 1 and seed >= 0; found draws={study.draws}, "
            f"seed={study.seed}"
        )


def _check_study(envs: list[str], methods: list[ControllerSpec], key: str, what: str) -> None:
    """Registered fully observed infinite-horizon linear tasks; controllers by name, each
    once, with options their constructor takes."""
    if not envs or not methods:
        raise ConfigError(f"{key}: expected at least one env and one method")
    valid = env_ids(namespace=None)
    for i, env_id in enumerate(envs):
        if env_id not in valid:
            raise ConfigError(f"{key}.envs[{i}]: unknown env id {env_id!r}{closest(env_id, valid)}")
        problem = getattr(gym.make(env_id).unwrapped, "problem", None)
        if problem is None:
            raise ConfigError(f"{key}.envs[{i}]: {what} runs on linear tasks; {env_id} is not one")
        if not (problem.infinite_horizon and problem.fully_observed):
            raise ConfigError(
                f"{key}.envs[{i}]: {what} needs a fully observed infinite-horizon task; "
                f"found {env_id} (infinite_horizon={problem.infinite_horizon}, "
                f"fully_observed={problem.fully_observed})"
            )
    for i, method in enumerate(methods):
        where = f"{key}.methods[{i}]"
        if method.name not in CONTROLLERS:
            raise ConfigError(
                f"{where}.name: {what} runs model-based controllers; found "
                f"{method.name!r}{closest(method.name, sorted(CONTROLLERS))} "
                f"(valid: {sorted(CONTROLLERS)})"
            )
        if method.label and not _NAME.fullmatch(method.label):
            raise ConfigError(
                f"{where}.label: expected letters, digits, '_', '.', '-'; found {method.label!r}"
            )
        for j, env_id in enumerate(method.envs):
            if env_id not in envs:
                raise ConfigError(
                    f"{where}.envs[{j}]: {env_id!r} is not an env of this study"
                    f"{closest(env_id, envs)} (envs: {envs})"
                )
        cls = CONTROLLERS[method.name]
        check_keywords(
            method.options,
            keyword_annotations(cls.__init__, exclude=_FROM_ENV),
            f"{where}.options",
            cls.__name__,
        )
    keys = [m.key for m in methods]
    if len(set(keys)) != len(keys):
        raise ConfigError(f"{key}.methods: each method may appear once; found {keys}")
