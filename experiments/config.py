"""Experiment configs: YAML validated strictly into dataclasses.

A config names envs, methods, seeds and the evaluation protocol::

    name: quick
    envs:
      - id: lqbench/DoubleIntegrator-v0
    methods:
      - name: LQR
      - name: PPO
        total_timesteps: 30000
        n_envs: 4
        hyperparams: {gamma: 0.99}
    seeds: [0, 1]
    evaluation: {episodes: 100, seed: 1000000}

Every unknown key, wrong type, unknown env id or method fails before any training with a
``ConfigError`` naming the file, the key path and the closest valid name.
"""

from __future__ import annotations

import dataclasses
import difflib
import inspect
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

#: SB3 algorithms by config name (imported lazily: torch is slow to import).
LEARNED_METHODS = ("PPO", "SAC", "TD3", "A2C", "DDPG")
#: Evaluation episode seeds start here; training seeds must stay below, so they never overlap.
MIN_EVAL_SEED = 1_000_000


class ConfigError(ValueError):
    """An invalid experiment config; the message names the file and the key path."""


@dataclass(frozen=True)
class EnvSpec:
    """One env of the sweep: a registered id and keyword arguments for ``gym.make``."""

    id: str
    kwargs: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class MethodSpec:
    """One method: a controller class name (``LQR``) or an SB3 algorithm (``PPO``, ...).

    Learned methods train for ``total_timesteps`` on ``n_envs`` parallel envs; ``hyperparams``
    go to the SB3 algorithm's constructor and are checked against its signature.
    """

    name: str
    total_timesteps: int = 0
    n_envs: int = 1
    policy: str = "MlpPolicy"
    hyperparams: dict[str, Any] = field(default_factory=dict)

    @property
    def learned(self) -> bool:
        """True for an SB3 algorithm, False for a model-based controller."""
        return self.name in LEARNED_METHODS


@dataclass(frozen=True)
class EvaluationSpec:
    """Final evaluation: ``episodes`` paired episodes with seeds ``seed, seed + 1, ...``."""

    episodes: int = 100
    seed: int = MIN_EVAL_SEED


@dataclass(frozen=True)
class ExperimentConfig:
    """A whole sweep: every env x method x seed."""

    name: str
    envs: list[EnvSpec]
    methods: list[MethodSpec]
    seeds: list[int]
    evaluation: EvaluationSpec = field(default_factory=EvaluationSpec)


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def _build(tp: Any, data: Any, path: str, file: str) -> Any:
    """Convert YAML data to ``tp`` (a dataclass, list[...], dict[str, Any] or a scalar)."""
    where = f"{file}: {path or '<top level>'}"
    origin = typing.get_origin(tp)
    if dataclasses.is_dataclass(tp):
        if not isinstance(data, dict):
            raise ConfigError(f"{where}: expected a mapping; found {type(data).__name__}")
        hints = typing.get_type_hints(tp)
        fields = {f.name: f for f in dataclasses.fields(tp)}
        for key in data:
            if key not in fields:
                close = difflib.get_close_matches(str(key), fields, n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                raise ConfigError(
                    f"{where}: unknown key {key!r}{hint} (valid keys: {sorted(fields)})"
                )
        values = {}
        for name, f in fields.items():
            sub = f"{path}.{name}" if path else name
            if name in data:
                values[name] = _build(hints[name], data[name], sub, file)
            elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise ConfigError(f"{file}: {sub}: required key is missing")
        return tp(**values)
    if origin is list:
        (item,) = typing.get_args(tp)
        if not isinstance(data, list):
            raise ConfigError(f"{where}: expected a list; found {type(data).__name__}")
        return [_build(item, v, f"{path}[{i}]", file) for i, v in enumerate(data)]
    if origin is dict:
        if not isinstance(data, dict) or not all(isinstance(k, str) for k in data):
            raise ConfigError(f"{where}: expected a mapping with string keys; found {data!r}")
        return dict(data)
    if origin in (typing.Union, types.UnionType):
        raise TypeError(f"unsupported config type {tp}")  # internal: no unions in the schema
    is_int = isinstance(data, int) and not isinstance(data, bool)
    if tp is float:
        ok = is_int or isinstance(data, float)
    elif tp is int:
        ok = is_int
    else:
        ok = isinstance(data, tp)
    if not ok:
        raise ConfigError(f"{where}: expected {_type_name(tp)}; found {data!r}")
    return float(data) if tp is float else data


def _closest(name: str, valid: list[str]) -> str:
    close = difflib.get_close_matches(name, valid, n=1, cutoff=0.4)
    return f"; did you mean {close[0]!r}?" if close else ""


def _check_semantics(cfg: ExperimentConfig, file: str) -> None:
    import gymnasium as gym

    import lqbench.envs  # noqa: F401  (registers the ids)
    from lqbench.controllers import CONTROLLERS

    if not re.fullmatch(r"[A-Za-z0-9_.-]+", cfg.name):
        raise ConfigError(
            f"{file}: name: expected letters, digits, '_', '.', '-'; found {cfg.name!r}"
        )
    if not cfg.envs:
        raise ConfigError(f"{file}: envs: expected at least one env")
    env_ids = sorted(i for i in gym.registry if i.startswith("lqbench/"))
    for i, env in enumerate(cfg.envs):
        if env.id not in gym.registry:
            raise ConfigError(
                f"{file}: envs[{i}].id: unknown env id {env.id!r}{_closest(env.id, env_ids)} "
                f"(valid ids: {env_ids})"
            )
    if not cfg.methods:
        raise ConfigError(f"{file}: methods: expected at least one method")
    valid_methods = sorted([*CONTROLLERS, *LEARNED_METHODS])
    for i, method in enumerate(cfg.methods):
        key = f"{file}: methods[{i}]"
        if method.name not in valid_methods:
            raise ConfigError(
                f"{key}.name: unknown method {method.name!r}{_closest(method.name, valid_methods)}"
                f" (valid methods: {valid_methods})"
            )
        if method.learned:
            if method.total_timesteps < 1:
                raise ConfigError(
                    f"{key}.total_timesteps: expected an integer >= 1 for learned method "
                    f"{method.name}; found {method.total_timesteps}"
                )
            if method.n_envs < 1:
                raise ConfigError(f"{key}.n_envs: expected an integer >= 1; found {method.n_envs}")
            valid = sorted(_algorithm_parameters(method.name))
            for hp in method.hyperparams:
                if hp not in valid:
                    raise ConfigError(
                        f"{key}.hyperparams: unknown {method.name} hyperparameter {hp!r}"
                        f"{_closest(hp, valid)} (valid: {valid})"
                    )
        elif method.total_timesteps or method.hyperparams or method.n_envs != 1:
            raise ConfigError(
                f"{key}: {method.name} is a model-based controller; found training keys "
                "(total_timesteps, n_envs, hyperparams) that only learned methods take"
            )
    names = [m.name for m in cfg.methods]
    if len(set(names)) != len(names):
        raise ConfigError(f"{file}: methods: each method may appear once; found {names}")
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
    ev = cfg.evaluation
    if ev.episodes < 2:
        raise ConfigError(
            f"{file}: evaluation.episodes: expected an integer >= 2; found {ev.episodes}"
        )
    if ev.seed < MIN_EVAL_SEED:
        raise ConfigError(
            f"{file}: evaluation.seed: expected >= {MIN_EVAL_SEED} so evaluation never reuses a "
            f"training seed; found {ev.seed}"
        )


def _algorithm_parameters(name: str) -> set[str]:
    """Constructor keywords an SB3 algorithm accepts from ``hyperparams``."""
    from lqbench.experiments.training import algorithm_class

    params = set(inspect.signature(algorithm_class(name).__init__).parameters)
    return params - {"self", "policy", "env", "seed", "device", "_init_setup_model", "verbose"}


def load_config(path: str | Path) -> ExperimentConfig:
    """Read and validate an experiment config.

    Raises:
        ConfigError: Unreadable file, invalid YAML, or any schema or semantic error.
    """
    file = str(path)
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise ConfigError(f"{file}: cannot read config: {exc.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{file}: invalid YAML: {exc}") from None
    cfg = _build(ExperimentConfig, data, "", file)
    _check_semantics(cfg, file)
    return cfg


def to_dict(obj: Any) -> Any:
    """A plain-data (JSON/YAML-ready) copy of a config dataclass."""
    return dataclasses.asdict(obj)
