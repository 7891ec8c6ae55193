"""Semantic checks of an experiment config, run before any training.

Each failure raises ``ConfigError`` naming the file, the key path, what was expected and what
was found, with the closest valid name where one applies.
"""

from __future__ import annotations

import difflib
import inspect
import re
import typing
from typing import Any

from lqbench.experiments.config import (
    LEARNED_METHODS,
    MIN_EVAL_SEED,
    ConfigError,
    ExperimentConfig,
    MethodOverride,
    MethodSpec,
    resolve_method,
)

_NAME = re.compile(r"[A-Za-z0-9_.-]+")
#: Constructor arguments of a controller that ``from_env`` fills in from the env.
_FROM_ENV = {"self", "problem", "observe", "time_aware"}


def closest(name: str, valid: list[str]) -> str:
    """``"; did you mean 'x'?"`` for the closest valid name, or an empty string."""
    close = difflib.get_close_matches(name, valid, n=1, cutoff=0.4)
    return f"; did you mean {close[0]!r}?" if close else ""


def check_config(cfg: ExperimentConfig, file: str) -> None:
    """Check everything a config's schema cannot: ids, names, signatures, seeds, evaluation.

    Learned methods are also built once on each of their envs (no training), so a bad policy
    name or policy keyword fails here rather than after other runs have trained.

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


def _check_envs(cfg: ExperimentConfig, file: str) -> None:
    import gymnasium as gym

    from lqbench.envs import env_ids

    if not cfg.envs:
        raise ConfigError(f"{file}: envs: expected at least one env")
    valid = env_ids()
    for i, env in enumerate(cfg.envs):
        if env.id not in valid:
            raise ConfigError(
                f"{file}: envs[{i}].id: unknown env id {env.id!r}{closest(env.id, valid)} "
                f"(valid ids: {valid})"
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


def _check_evaluation(cfg: ExperimentConfig, file: str) -> None:
    ev = cfg.evaluation
    for key, low in (("episodes", 2), ("curve_episodes", 2), ("frequency", 1)):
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


def _check_method(cfg: ExperimentConfig, method: MethodSpec, key: str) -> None:
    from lqbench.controllers import CONTROLLERS

    valid = sorted([*CONTROLLERS, *LEARNED_METHODS])
    if method.name not in valid:
        raise ConfigError(
            f"{key}.name: unknown method {method.name!r}{closest(method.name, valid)}"
            f" (valid methods: {valid})"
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
    parts: list[tuple[str, Any]] = [(key, method)]
    parts += [(f"{key}.overrides[{e!r}]", o) for e, o in method.overrides.items()]
    for where, part in parts:
        training = _training_keys(part)
        if training:
            raise ConfigError(
                f"{where}: {method.name} is a model-based controller; found training keys "
                f"{training} that only learned methods take (controllers take 'options')"
            )
        _check_keywords(part.options, _controller_parameters(cls), f"{where}.options", cls)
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
        missing = [n for n in required if n not in resolve_method(method, env.id).options]
        if missing:
            raise ConfigError(
                f"{key}.options: {method.name} needs {missing} (on {env.id}); found "
                f"{sorted(resolve_method(method, env.id).options)}"
            )


def _training_keys(part: MethodSpec | MethodOverride) -> list[str]:
    """The training entries a method or override sets (controllers take none)."""
    names = (
        "policy", "n_envs", "total_timesteps", "normalize", "action_noise", "frame_stack",
        "hyperparams",
    )  # fmt: skip
    if isinstance(part, MethodOverride):
        return [n for n in names if getattr(part, n, None) not in (None, {})]
    default = MethodSpec(name=part.name)
    return [n for n in names if getattr(part, n) != getattr(default, n)]


def _controller_parameters(cls: type) -> dict[str, Any]:
    """Constructor keywords of a controller beyond what ``from_env`` supplies, annotated."""
    params = inspect.signature(cls.__init__).parameters
    try:
        hints = typing.get_type_hints(cls.__init__)
    except (NameError, TypeError):
        hints = {}
    return {
        name: hints.get(name, p.annotation)
        for name, p in params.items()
        if name not in _FROM_ENV and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    }


def _check_keywords(
    values: dict[str, Any], annotations: dict[str, Any], where: str, owner: type
) -> None:
    """Every key a known keyword of ``owner`` and every value of its annotated type."""
    from lqbench.experiments.agents import describe_annotation, value_matches

    valid = sorted(annotations)
    for name, value in values.items():
        if name not in annotations:
            takes = f"valid: {valid}" if valid else f"{owner.__name__} takes none"
            raise ConfigError(
                f"{where}: unknown {owner.__name__} keyword {name!r}{closest(name, valid)} "
                f"({takes})"
            )
        if not value_matches(value, annotations[name]):
            raise ConfigError(
                f"{where}.{name}: expected {describe_annotation(annotations[name])}; "
                f"found {value!r}"
            )


def _check_learned(cfg: ExperimentConfig, method: MethodSpec, key: str) -> None:
    from lqbench.experiments.agents import (
        NOISE_KINDS,
        RESERVED,
        SCHEDULED,
        algorithm_class,
        algorithm_parameters,
    )

    cls = algorithm_class(method.name)
    params = {k: p.annotation for k, p in algorithm_parameters(method.name).items()}
    parts: list[tuple[str, Any]] = [(key, method)]
    parts += [(f"{key}.overrides[{e!r}]", o) for e, o in method.overrides.items()]
    for where, part in parts:
        if part.options:
            raise ConfigError(
                f"{where}.options: {method.name} is a learned method; found controller "
                f"options {sorted(part.options)} (learned methods take 'hyperparams')"
            )
        for hp, value in part.hyperparams.items():
            if RESERVED.get(hp):
                raise ConfigError(
                    f"{where}.hyperparams.{hp}: not a hyperparameter here: {RESERVED[hp]}"
                )
            if isinstance(value, str) and value.startswith("lin_") and hp not in SCHEDULED:
                raise ConfigError(
                    f"{where}.hyperparams.{hp}: a linear schedule {value!r} is only accepted "
                    f"for {list(SCHEDULED)}"
                )
        _check_keywords(part.hyperparams, params, f"{where}.hyperparams", cls)
        noise = part.action_noise
        if noise is not None and noise.kind not in NOISE_KINDS:
            raise ConfigError(
                f"{where}.action_noise.kind: expected one of {list(NOISE_KINDS)}; found "
                f"{noise.kind!r}{closest(noise.kind, list(NOISE_KINDS))}"
            )
        if noise is not None and "action_noise" not in inspect.signature(cls.__init__).parameters:
            raise ConfigError(f"{where}.action_noise: {method.name} takes no action noise")
    for env in cfg.envs:
        if method.envs and env.id not in method.envs:
            continue
        _check_resolved(cfg, resolve_method(method, env.id), f"{key} on {env.id}", env)


def _check_resolved(cfg: ExperimentConfig, method: MethodSpec, where: str, env: Any) -> None:
    from lqbench.experiments.agents import algorithm_class, build_agent
    from lqbench.experiments.training import make_training_env

    if method.total_timesteps < 1:
        raise ConfigError(
            f"{where}: total_timesteps: expected an integer >= 1 for learned method "
            f"{method.name}; found {method.total_timesteps}"
        )
    if method.n_envs < 1:
        raise ConfigError(f"{where}: n_envs: expected an integer >= 1; found {method.n_envs}")
    top = max(cfg.seeds) + method.n_envs - 1
    if top >= MIN_EVAL_SEED:
        raise ConfigError(
            f"{where}: n_envs: training env seeds run up to seed + n_envs - 1 = {top}; "
            f"expected them below {MIN_EVAL_SEED}, where evaluation seeds start"
        )
    aliases = sorted(getattr(algorithm_class(method.name), "policy_aliases", {}))
    if method.policy not in aliases:
        raise ConfigError(
            f"{where}: policy: unknown {method.name} policy {method.policy!r}"
            f"{closest(method.policy, aliases)} (valid: {aliases})"
        )
    if method.frame_stack < 1:
        raise ConfigError(
            f"{where}: frame_stack: expected an integer >= 1; found {method.frame_stack}"
        )
    venv = make_training_env(env, method.n_envs, 0, method.normalize, method.frame_stack)
    try:
        build_agent(method, venv, seed=0)
    except (TypeError, ValueError, AssertionError) as exc:
        raise ConfigError(f"{where}: cannot build the agent: {type(exc).__name__}: {exc}") from None
    finally:
        venv.close()
