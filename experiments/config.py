"""Experiment configs: YAML validated strictly into dataclasses.

A config names envs, methods, seeds and the evaluation protocol; learned methods carry
rl-baselines3-zoo style hyperparameters with a per-env override table::

    name: quick
    envs:
      - id: lqbench/DoubleIntegrator-v0
    methods:
      - name: LQR
      - name: PPO
        n_envs: 4
        total_timesteps: 40000
        normalize: {norm_obs: false, norm_reward: true}
        hyperparams: {gamma: 0.98, learning_rate: lin_3e-4, policy_kwargs: {net_arch: [64, 64]}}
        overrides:
          lqbench/DoubleIntegrator-v0: {total_timesteps: 50000}
    seeds: [0, 1]
    evaluation: {episodes: 100, seed: 1000000, curve_episodes: 20, frequency: 5000}

Every unknown key, wrong type, unknown env id or method name fails before any training with a
``ConfigError`` naming the file, the key path and the closest valid name (see
``lqbench.experiments.checks`` for the semantic checks).
"""

from __future__ import annotations

import dataclasses
import difflib
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

#: SB3 (and sb3-contrib) algorithms by config name (imported lazily: torch is slow to import).
LEARNED_METHODS = ("PPO", "SAC", "TD3", "A2C", "DDPG", "RecurrentPPO")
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
class NormalizeSpec:
    """``VecNormalize`` options (SB3's names). YAML ``true`` means the defaults, ``false`` off.

    ``gamma`` (the discount of the normalised return) is filled in from the algorithm's
    ``gamma`` when the method is resolved for an env.
    """

    norm_obs: bool = True
    norm_reward: bool = True
    clip_obs: float = 10.0
    clip_reward: float = 10.0
    epsilon: float = 1e-8
    gamma: float | None = None

    @property
    def enabled(self) -> bool:
        """Whether anything is normalised at all."""
        return self.norm_obs or self.norm_reward


@dataclass(frozen=True)
class ActionNoiseSpec:
    """Exploration noise of the off-policy algorithms (TD3, DDPG): ``N(0, sigma^2)`` per input
    (``kind: normal``) or an Ornstein-Uhlenbeck process (``kind: ornstein-uhlenbeck``)."""

    kind: str = "normal"
    sigma: float = 0.1


@dataclass(frozen=True)
class MethodOverride:
    """Per-env entries of a method's override table; unset entries keep the method's value.

    ``hyperparams`` and ``options`` are merged key by key over the method's own.
    """

    policy: str | None = None
    n_envs: int | None = None
    total_timesteps: int | None = None
    normalize: NormalizeSpec | None = None
    action_noise: ActionNoiseSpec | None = None
    hyperparams: dict[str, Any] = field(default_factory=dict)
    options: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class MethodSpec:
    """One method: a controller class name (``LQR``, ...) or an SB3 algorithm (``PPO``, ...).

    Model-based controllers take ``options`` (keywords of the controller's constructor, passed
    to ``from_env``). Learned methods train ``policy`` for ``total_timesteps`` environment
    steps on ``n_envs`` parallel envs, optionally under ``VecNormalize`` and observing the last
    ``frame_stack`` observations (SB3's ``VecFrameStack``, for partially observed tasks);
    ``hyperparams`` go to
    the algorithm's constructor (checked against its signature; ``lin_<x>`` is a linear
    schedule from ``x`` to 0 for ``learning_rate`` and ``clip_range``). ``overrides`` maps an
    env id to per-env values; ``envs`` restricts the method to some env ids (empty: all).
    ``label`` names the method in the run store and the report (default: ``name``), so the
    same algorithm may appear twice with different settings.
    """

    name: str
    label: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    policy: str = ""
    n_envs: int = 1
    total_timesteps: int = 0
    normalize: NormalizeSpec | None = None
    action_noise: ActionNoiseSpec | None = None
    frame_stack: int = 1
    hyperparams: dict[str, Any] = field(default_factory=dict)
    overrides: dict[str, MethodOverride] = field(default_factory=dict)
    envs: list[str] = field(default_factory=list)

    @property
    def learned(self) -> bool:
        """True for an SB3 algorithm, False for a model-based controller."""
        return self.name in LEARNED_METHODS

    @property
    def key(self) -> str:
        """The method's name in the run store and the report."""
        return self.label or self.name


@dataclass(frozen=True)
class EvaluationSpec:
    """Evaluation protocol.

    The final evaluation runs ``episodes`` paired episodes with seeds ``seed, seed + 1, ...``;
    the learning curve evaluates every ``frequency`` environment steps (and at the start and
    the end of training) on ``curve_episodes`` episodes with seeds from ``curve_seed``. Both
    ranges start at or above ``MIN_EVAL_SEED`` and do not overlap.
    """

    episodes: int = 100
    seed: int = MIN_EVAL_SEED
    curve_episodes: int = 20
    curve_seed: int = MIN_EVAL_SEED + 500_000
    frequency: int = 5_000


@dataclass(frozen=True)
class ExperimentConfig:
    """A whole sweep: every env x method x seed."""

    name: str
    envs: list[EnvSpec]
    methods: list[MethodSpec]
    seeds: list[int]
    evaluation: EvaluationSpec = field(default_factory=EvaluationSpec)


@dataclass(frozen=True)
class RunSpec:
    """One run: an env, a method resolved for that env (overrides applied), a seed."""

    config: str
    env: EnvSpec
    method: MethodSpec
    seed: int
    evaluation: EvaluationSpec

    @property
    def name(self) -> str:
        """``<env id>/<method>/seed<k>`` for logs."""
        return f"{self.env.id}/{self.method.key}/seed{self.seed}"

    def resolved(self) -> dict[str, Any]:
        """Everything that determines the run's results (its content hash decides reruns).

        Model-based methods have no learning curve, so the curve settings are left out of
        theirs.
        """
        ev = self.evaluation
        out: dict[str, Any] = {
            "config": self.config,
            "env": to_dict(self.env),
            "method": to_dict(self.method),
            "seed": self.seed,
            "evaluation": {"episodes": ev.episodes, "seed": ev.seed},
        }
        if self.method.learned:
            out["curve"] = {
                "episodes": ev.curve_episodes,
                "seed": ev.curve_seed,
                "frequency": ev.frequency,
            }
        return out

    def resolved_training(self) -> dict[str, Any]:
        """The part of ``resolved()`` that determines the trained model and its learning curve:
        a changed final evaluation re-evaluates a stored model without retraining it."""
        return {k: v for k, v in self.resolved().items() if k != "evaluation"}


def resolve_method(method: MethodSpec, env_id: str) -> MethodSpec:
    """The method with its override for ``env_id`` applied and its defaults filled in.

    Fills the algorithm's default policy (``MlpLstmPolicy`` for RecurrentPPO, else
    ``MlpPolicy``) and the discount of ``VecNormalize``'s return (the algorithm's ``gamma``);
    a normalisation with nothing to normalise becomes ``None``.
    """
    o = method.overrides.get(env_id, MethodOverride())
    options = {**method.options, **o.options}
    if not method.learned:
        return MethodSpec(name=method.name, label=method.label, options=options)
    hyperparams = {**method.hyperparams, **o.hyperparams}
    policy = o.policy or method.policy or _default_policy(method.name)
    normalize = o.normalize if o.normalize is not None else method.normalize
    if normalize is not None and not normalize.enabled:
        normalize = None
    if normalize is not None and normalize.gamma is None:
        gamma = hyperparams.get("gamma", _default_gamma(method.name))
        normalize = dataclasses.replace(normalize, gamma=float(gamma))
    return MethodSpec(
        name=method.name,
        label=method.label,
        policy=policy,
        n_envs=o.n_envs if o.n_envs is not None else method.n_envs,
        total_timesteps=(
            o.total_timesteps if o.total_timesteps is not None else method.total_timesteps
        ),
        normalize=normalize,
        action_noise=o.action_noise if o.action_noise is not None else method.action_noise,
        frame_stack=method.frame_stack,
        hyperparams=hyperparams,
    )


def expand_runs(cfg: ExperimentConfig) -> list[RunSpec]:
    """Every run of a config, in config order: env, then method, then seed."""
    return [
        RunSpec(cfg.name, env, resolve_method(method, env.id), seed, cfg.evaluation)
        for env in cfg.envs
        for method in cfg.methods
        if not method.envs or env.id in method.envs
        for seed in cfg.seeds
    ]


def _default_policy(name: str) -> str:
    return "MlpLstmPolicy" if name == "RecurrentPPO" else "MlpPolicy"


def _default_gamma(name: str) -> float:
    from lqbench.experiments.agents import algorithm_defaults

    return float(algorithm_defaults(name).get("gamma", 0.99))


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def _build(tp: Any, data: Any, path: str, file: str) -> Any:
    """Convert YAML data to ``tp`` (a dataclass, list[...], dict[str, ...], X | None or a
    scalar), rejecting unknown keys and wrong types with the key path."""
    where = f"{file}: {path or '<top level>'}"
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) != 1:
            raise TypeError(f"unsupported config type {tp}")  # internal: only X | None
        return None if data is None else _build(args[0], data, path, file)
    if tp is NormalizeSpec and isinstance(data, bool):
        return NormalizeSpec() if data else NormalizeSpec(norm_obs=False, norm_reward=False)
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
            raise ConfigError(f"{where}: expected a list; found {data!r}")
        return [_build(item, v, f"{path}[{i}]", file) for i, v in enumerate(data)]
    if origin is dict:
        if not isinstance(data, dict) or not all(isinstance(k, str) for k in data):
            raise ConfigError(f"{where}: expected a mapping with string keys; found {data!r}")
        _, value_type = typing.get_args(tp)
        if value_type is Any:
            return dict(data)
        return {k: _build(value_type, v, f"{path}[{k!r}]", file) for k, v in data.items()}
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


def load_config(path: str | Path) -> ExperimentConfig:
    """Read and validate an experiment config.

    Raises:
        ConfigError: Unreadable file, invalid YAML, or any schema or semantic error.
    """
    from lqbench.experiments.checks import check_config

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
    check_config(cfg, file)
    return cfg


def to_dict(obj: Any) -> Any:
    """A plain-data (JSON/YAML-ready) copy of a config dataclass."""
    return dataclasses.asdict(obj)
