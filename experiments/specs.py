"""The config schema: envs, methods, evaluation and runs as frozen dataclasses.

``parse_config`` builds an ``ExperimentConfig`` from YAML data, rejecting unknown keys (with the
closest valid key) and wrong types, each with the file and the key path. The helpers below it
(``closest``, ``check_keywords``, ``value_matches``, ...) are the one place that checks a
mapping of keywords against a signature, for controllers and learners alike. What a config means
(ids, names, seeds, each learner's own options) is checked in ``lqbench.experiments.checks``;
``lqbench.experiments.config.load_config`` does both.
"""

from __future__ import annotations

import collections.abc
import dataclasses
import difflib
import inspect
import re
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import yaml

from lqbench.controllers import CONTROLLERS
from lqbench.envs.registration import task_fingerprint
from lqbench.experiments.protocol import DEFAULT_STATE_BOUND

#: Evaluation episode seeds start here; training seeds must stay below, so they never overlap.
MIN_EVAL_SEED = 1_000_000
#: The entries of a method that only learners take (controllers take ``options``).
TRAINING_FIELDS = (
    "policy", "n_envs", "total_timesteps", "normalize", "action_noise", "frame_stack",
    "hyperparams",
)  # fmt: skip

_LINEAR = re.compile(r"lin_([-+0-9.eE]+)")
#: Why a method entry may not carry a tuning budget of its own (``REFUSED_KEYS``).
_EQUAL_TUNING = (
    "the tuning budget is the same for every learned method: set it once in the config's "
    "'tuning' section (tuning.trials, tuning.steps)"
)
#: Metadata of a dataclass field that the config loader fills in and YAML may not set.
DERIVED = {"derived": True}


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
    #: The tuning record of an entry read from a tuned file (``lqbench.experiments.tuned``);
    #: never written in a config.
    tuning: dict[str, Any] | None = field(default=None, metadata=DERIVED)

    REFUSED_KEYS: ClassVar[dict[str, str]] = dict.fromkeys(
        ("trials", "n_trials", "tuning"), _EQUAL_TUNING
    )


@dataclass(frozen=True)
class MethodSpec:
    """One method: a model-based controller or a learner.

    ``name`` is a controller class name (``LQR``, ...; ``lqbench.controllers.CONTROLLERS``),
    a registered learner (``PPO``, ...; ``lqbench.experiments.learners.LEARNERS``) or a learner
    class by import path, ``package.module:Class``.

    Model-based controllers take ``options`` (keywords of the controller's constructor, passed
    to ``from_env``). Learners train for ``total_timesteps`` environment steps with
    ``hyperparams``; each learner checks its own entries. The SB3 learner trains ``policy`` on
    ``n_envs`` parallel envs, optionally under ``VecNormalize`` and observing the last
    ``frame_stack`` observations (SB3's ``VecFrameStack``, for partially observed tasks);
    ``hyperparams`` go to the algorithm's constructor (checked against its signature;
    ``lin_<x>`` is a linear schedule from ``x`` to 0 for ``learning_rate`` and ``clip_range``).
    ``overrides`` maps an env id to per-env values; ``envs`` restricts the method to some env
    ids (empty: all). ``label`` names the method in the run store and the report (default:
    ``name``, or the class name of an import path), so the same learner may appear twice with
    different settings.

    ``tuned`` names a tuned file written by ``lqbench tune`` (a path relative to the config
    file's folder). Loading the config reads it into ``tuned_overrides`` (one entry per env of
    the config), which ``apply_override`` merges under ``overrides``: explicit overrides win.
    A method resolved for one env carries the tuning record of its entry in ``tuning``
    (``lqbench.experiments.tuned.tuning_record``).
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
    tuned: str = ""
    tuned_overrides: dict[str, MethodOverride] = field(default_factory=dict, metadata=DERIVED)
    tuning: dict[str, Any] | None = field(default=None, metadata=DERIVED)

    REFUSED_KEYS: ClassVar[dict[str, str]] = MethodOverride.REFUSED_KEYS

    @property
    def learned(self) -> bool:
        """True for a learner, False for a model-based controller (a name in ``CONTROLLERS``)."""
        return self.name not in CONTROLLERS

    @property
    def key(self) -> str:
        """The method's name in the run store and the report (see ``method_key``)."""
        return method_key(self.name, self.label)


@dataclass(frozen=True)
class EvaluationSpec:
    """Evaluation protocol.

    The final evaluation runs ``episodes`` paired episodes with seeds ``seed, seed + 1, ...``.
    The learning curve evaluates on ``curve_episodes`` episodes with seeds from
    ``curve_seed``, at the start and the end of training and in between at log-spaced steps
    (``curve_spacing: log``: ``points_per_decade`` points per decade from
    ``FIRST_CURVE_POINT``, see ``curve_points``) or every ``frequency`` steps
    (``curve_spacing: linear``). Both seed ranges start at or above ``MIN_EVAL_SEED`` and do
    not overlap.
    """

    episodes: int = 100
    seed: int = MIN_EVAL_SEED
    curve_episodes: int = 20
    curve_seed: int = MIN_EVAL_SEED + 500_000
    curve_spacing: str = "log"
    points_per_decade: int = 4
    frequency: int = 5_000

    def curve(self) -> dict[str, Any]:
        """The settings that decide a learning curve's points and episodes."""
        out: dict[str, Any] = {
            "episodes": self.curve_episodes,
            "seed": self.curve_seed,
            "spacing": self.curve_spacing,
        }
        if self.curve_spacing == "log":
            out["points_per_decade"] = self.points_per_decade
        else:
            out["frequency"] = self.frequency
        return out


#: Spacings of the learning curve's points (``EvaluationSpec.curve_spacing``).
CURVE_SPACINGS = ("log", "linear")
#: The first log-spaced learning-curve point after the start (environment steps).
FIRST_CURVE_POINT = 100


def curve_points(budget: int, spacing: str, points_per_decade: int, frequency: int) -> list[int]:
    """The steps at which a learning curve of a ``budget``-step run is due, start and end
    included.

    ``0``; then ``round(FIRST_CURVE_POINT * 10**(i / points_per_decade))`` for ``i = 0, 1,
    ...`` below the budget (``log``), or the multiples of ``frequency`` below it (``linear``);
    then ``budget``. A point is evaluated at the first report of the learner at or after it
    (SB3 reports after each vectorised step).
    """
    if spacing == "log":
        inner: list[int] = []
        i = 0
        while (p := round(FIRST_CURVE_POINT * 10 ** (i / points_per_decade))) < budget:
            if not inner or p > inner[-1]:
                inner.append(p)
            i += 1
    else:
        inner = list(range(frequency, budget, frequency))
    return [0, *inner, budget]


@dataclass(frozen=True)
class TrainingSpec:
    """The training protocol every learned method of a config trains under
    (``lqbench.experiments.protocol``); evaluation always runs the registered task.

    ``state_bound`` is the multiple ``c`` of the state-bound termination (an episode ends with
    the held-at-the-bound penalty when some ``|x_j|`` exceeds ``c sigma_j``); ``null`` trains
    on the registered task unchanged.
    """

    state_bound: float | None = DEFAULT_STATE_BOUND


@dataclass(frozen=True)
class TuningSpec:
    """The tuning budget of a config (``lqbench tune``), one for every learned method.

    Each learned method is tuned with ``trials`` Optuna trials on each env of ``envs`` (ids of
    the config's envs, one per plant family: the best hyperparameters found on it apply to
    every env of its family, ``lqbench.envs.plant_family``). A trial trains once per seed of
    ``seeds`` (at least two, below ``MIN_EVAL_SEED``, none of them a seed of the config's
    runs) for ``steps`` environment steps and is scored on the learning-curve episodes
    (``lqbench.experiments.tuning``). ``storage`` is the studies' database, a sqlite file
    path or ``sqlite:///`` URL relative to the current folder (default
    ``runs/tuning/<config name>.db``).

    ``confirm`` (default 0: off): after a study's trials, its ``confirm`` best complete trials
    and the config's own values of the method (the values without tuning) are trained again
    on the same seeds for the method's run budget, and the one with the best objective
    there gives the family's entry (ties: the config's own values, then the better trial).
    Trials shorter than the runs rank values by what they reach early: a learning rate that
    is best at 20k steps can leave a 100k-step run unstable. Where a trial already trains
    for the run budget, its objective is its value there and it is not retrained.
    """

    trials: int
    steps: int
    seeds: list[int]
    envs: list[str]
    storage: str = ""
    confirm: int = 0


@dataclass(frozen=True)
class ControllerSpec:
    """A controller of a study beside the sweep (online regret, robustness): its class name,
    an optional label (default the name), its constructor's ``options`` and the study's envs
    it runs on (``envs``; empty: all)."""

    name: str
    label: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    envs: list[str] = field(default_factory=list)

    @property
    def key(self) -> str:
        """The method's name in the run store and the report."""
        return method_key(self.name, self.label)


@dataclass(frozen=True)
class OnlineSpec:
    """An online-regret study (``lqbench.experiments.online``): each method on each env (fully
    observed infinite-horizon ids) over one episode of ``horizon`` steps per seed of
    ``seeds``, paired with the optimal LQR on the same noise. A controller that reads no
    model (``model_free``) is built from the task with its model hidden, and the ``prior``
    (the env option, ``lqbench.envs.hidden.make_prior``) if one is given; the others from
    the task."""

    envs: list[str]
    methods: list[ControllerSpec]
    horizon: int
    seeds: list[int]
    prior: dict[str, Any] | None = None


@dataclass(frozen=True)
class RobustnessSpec:
    """A robustness study (``lqbench.experiments.robustness``): each controller designed on the
    nominal task, its average cost on ``draws`` perturbed plants ``A + dA`` per relative size
    of ``sizes`` (``|dA|_2 = size |A|_2``, random directions from ``seed``, the same for
    every controller)."""

    envs: list[str]
    methods: list[ControllerSpec]
    sizes: list[float]
    draws: int = 20
    seed: int = 0


@dataclass(frozen=True)
class ExperimentConfig:
    """A whole sweep: every env x method x seed; ``tuning`` is the budget of ``lqbench tune``;
    ``online`` and ``robustness`` studies run beside the sweep."""

    name: str
    envs: list[EnvSpec]
    methods: list[MethodSpec]
    seeds: list[int]
    evaluation: EvaluationSpec = field(default_factory=EvaluationSpec)
    training: TrainingSpec = field(default_factory=TrainingSpec)
    tuning: TuningSpec | None = None
    online: OnlineSpec | None = None
    robustness: RobustnessSpec | None = None


@dataclass(frozen=True)
class RunSpec:
    """One run: an env, a method resolved for that env (overrides applied), a seed, and the
    protocol a learned method trains under."""

    config: str
    env: EnvSpec
    method: MethodSpec
    seed: int
    evaluation: EvaluationSpec
    training: TrainingSpec = field(default_factory=TrainingSpec)

    @property
    def name(self) -> str:
        """``<env id>/<method>/seed<k>`` for logs."""
        return f"{self.env.id}/{self.method.key}/seed{self.seed}"

    def resolved(self) -> dict[str, Any]:
        """Everything that determines the run's results (its content hash decides reruns),
        including the task's content (``task_fingerprint``), so that a changed plant does not
        keep the results of the old one.

        Model-based methods have no learning curve and no training protocol, so those
        settings are left out of theirs. The tuning entries of a method are left out where
        they are empty (an untuned method hashes as it did before tuning existed); a tuned
        method's ``tuning`` record stays.
        """
        ev = self.evaluation
        method = to_dict(self.method)
        for key in ("tuned", "tuned_overrides", "tuning"):
            if not method[key]:
                del method[key]
        out: dict[str, Any] = {
            "config": self.config,
            "env": to_dict(self.env),
            "task": task_fingerprint(self.env.id, **self.env.kwargs),
            "method": method,
            "seed": self.seed,
            "evaluation": {"episodes": ev.episodes, "seed": ev.seed},
        }
        if self.method.learned:
            out["curve"] = ev.curve()
            out["training"] = to_dict(self.training)
        return out

    def resolved_training(self) -> dict[str, Any]:
        """The part of ``resolved()`` that determines the trained model and its learning curve:
        a changed final evaluation re-evaluates a stored model without retraining it."""
        return {k: v for k, v in self.resolved().items() if k != "evaluation"}


def method_key(name: str, label: str = "") -> str:
    """A method's name in the run store and the report: its ``label``, else its ``name``, of
    which an import path ``package.module:Class`` contributes the class name only."""
    return label or name.rpartition(":")[2]


def apply_override(method: MethodSpec, env_id: str) -> MethodSpec:
    """The method with its tuned entry and its override for ``env_id`` merged in, before any
    learner defaults.

    Precedence, lowest first: the method's own values, its tuned entry for the env
    (``tuned_overrides``), its explicit override (``overrides``). Unset entries keep the value
    below; ``options`` and ``hyperparams`` are merged key by key. The result has no overrides
    and no env restriction left, and carries the tuned entry's record in ``tuning``. A
    controller keeps only its name, label and options (it takes no training entries).
    """
    t = method.tuned_overrides.get(env_id, MethodOverride())
    o = method.overrides.get(env_id, MethodOverride())
    options = {**method.options, **o.options}
    if not method.learned:
        return MethodSpec(name=method.name, label=method.label, options=options)

    def pick(name: str) -> Any:
        for part in (o, t):
            if getattr(part, name) is not None:
                return getattr(part, name)
        return getattr(method, name)

    return MethodSpec(
        name=method.name,
        label=method.label,
        options=options,
        policy=o.policy or t.policy or method.policy,
        n_envs=pick("n_envs"),
        total_timesteps=pick("total_timesteps"),
        normalize=pick("normalize"),
        action_noise=pick("action_noise"),
        frame_stack=method.frame_stack,
        hyperparams={**method.hyperparams, **t.hyperparams, **o.hyperparams},
        tuning=t.tuning,
    )


def method_parts(method: MethodSpec, where: str) -> list[tuple[str, MethodSpec | MethodOverride]]:
    """The method entry, each of its per-env overrides and each entry read from its tuned
    file, with their key paths, for checks that name where a bad value was written."""
    parts: list[tuple[str, MethodSpec | MethodOverride]] = [(where, method)]
    parts += [(f"{where}.overrides[{e!r}]", o) for e, o in method.overrides.items()]
    parts += [
        (f"{where}.tuned ({method.tuned}): envs[{e!r}]", t)
        for e, t in method.tuned_overrides.items()
    ]
    return parts


def training_keys(part: MethodSpec | MethodOverride) -> list[str]:
    """The training entries (``TRAINING_FIELDS``) that a method or an override sets."""
    if isinstance(part, MethodOverride):
        return [n for n in TRAINING_FIELDS if getattr(part, n, None) not in (None, {})]
    default = MethodSpec(name=part.name)
    return [n for n in TRAINING_FIELDS if getattr(part, n) != getattr(default, n)]


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def build(tp: Any, data: Any, path: str, file: str) -> Any:
    """Convert YAML data to ``tp`` (a dataclass, list[...], dict[str, ...], X | None or a
    scalar), rejecting unknown keys and wrong types with the key path."""
    where = f"{file}: {path or '<top level>'}"
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) != 1:
            raise TypeError(f"unsupported config type {tp}")  # internal: only X | None
        return None if data is None else build(args[0], data, path, file)
    if tp is NormalizeSpec and isinstance(data, bool):
        return NormalizeSpec() if data else NormalizeSpec(norm_obs=False, norm_reward=False)
    if dataclasses.is_dataclass(tp):
        if not isinstance(data, dict):
            raise ConfigError(f"{where}: expected a mapping; found {type(data).__name__}")
        hints = typing.get_type_hints(tp)
        fields = {f.name: f for f in dataclasses.fields(tp) if not f.metadata.get("derived")}
        refused = getattr(tp, "REFUSED_KEYS", {})
        for key in data:
            if key in refused:
                raise ConfigError(f"{where}: {key!r} is not accepted here: {refused[key]}")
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
                values[name] = build(hints[name], data[name], sub, file)
            elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise ConfigError(f"{file}: {sub}: required key is missing")
        return tp(**values)
    if origin is list:
        (item,) = typing.get_args(tp)
        if not isinstance(data, list):
            raise ConfigError(f"{where}: expected a list; found {data!r}")
        return [build(item, v, f"{path}[{i}]", file) for i, v in enumerate(data)]
    if origin is dict:
        if not isinstance(data, dict) or not all(isinstance(k, str) for k in data):
            raise ConfigError(f"{where}: expected a mapping with string keys; found {data!r}")
        _, value_type = typing.get_args(tp)
        if value_type is Any:
            return dict(data)
        return {k: build(value_type, v, f"{path}[{k!r}]", file) for k, v in data.items()}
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


def read_yaml(path: str | Path, shown: str, what: str) -> Any:
    """What ``yaml.safe_load`` reads from a file.

    Args:
        path: The file.
        shown: Its name in messages.
        what: What it holds, for messages (``"config"``, ``"tuned file"``).

    Raises:
        ConfigError: The file cannot be read or is not valid YAML, naming ``shown``.
    """
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise ConfigError(f"{shown}: cannot read {what}: {exc.strerror}") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{shown}: invalid YAML: {exc}") from None


def parse_config(data: Any, file: str) -> ExperimentConfig:
    """An ``ExperimentConfig`` from YAML data (schema only: keys and types).

    Args:
        data: What ``yaml.safe_load`` returned.
        file: The file name for messages.

    Raises:
        ConfigError: An unknown key (with the closest valid key), a missing required key or a
            value of the wrong type, naming the file and the key path.
    """
    return build(ExperimentConfig, data, "", file)


def closest(name: str, valid: list[str]) -> str:
    """``"; did you mean 'x'?"`` for the closest valid name, or an empty string."""
    close = difflib.get_close_matches(name, valid, n=1, cutoff=0.4)
    return f"; did you mean {close[0]!r}?" if close else ""


def keyword_annotations(
    function: Callable[..., Any], exclude: collections.abc.Container[str] = ()
) -> dict[str, Any]:
    """The named keywords of ``function`` (a constructor: ``self`` is left out) and their
    annotations, resolved where possible; ``*args``, ``**kwargs`` and ``exclude`` are left out.
    """
    params = inspect.signature(function).parameters
    try:
        hints = typing.get_type_hints(function)
    except (NameError, TypeError):
        hints = {}
    return {
        name: hints.get(name, p.annotation)
        for name, p in params.items()
        if name != "self"
        and name not in exclude
        and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    }


def check_keywords(
    values: dict[str, Any], annotations: dict[str, Any], where: str, owner: str
) -> None:
    """Every key a known keyword of ``owner`` and every value of its annotated type.

    Args:
        values: Keywords from the config (``options``, ``hyperparams``).
        annotations: Valid keyword -> annotation (see ``keyword_annotations``).
        where: Key path of ``values`` for the message, ``"cfg.yaml: methods[0].options"``.
        owner: Name of what takes the keywords (a class name).

    Raises:
        ConfigError: An unknown keyword (with the closest valid one) or a value of the wrong
            type, naming the key path, the expected and the found value.
    """
    valid = sorted(annotations)
    for name, value in values.items():
        if name not in annotations:
            takes = f"valid: {valid}" if valid else f"{owner} takes none"
            raise ConfigError(
                f"{where}: unknown {owner} keyword {name!r}{closest(name, valid)} ({takes})"
            )
        if not value_matches(value, annotations[name]):
            raise ConfigError(
                f"{where}.{name}: expected {describe_annotation(annotations[name])}; "
                f"found {value!r}"
            )


def linear_schedule_start(value: Any) -> float | None:
    """``x`` of the string ``lin_<x>`` (rl-baselines3-zoo's linear schedule from ``x`` to 0),
    None for anything else."""
    if not isinstance(value, str):
        return None
    match = _LINEAR.fullmatch(value)
    if match is None:
        return None
    try:
        return float(match.group(1))
    except ValueError:
        return None


def value_matches(value: Any, annotation: Any) -> bool:
    """Whether a YAML value fits a constructor annotation (lenient where it cannot tell).

    Numbers follow YAML (an int is a valid float, a bool is not a number); a ``Callable``
    (a schedule) accepts ``lin_<x>``; lists stand for tuples.
    """
    if annotation is inspect.Parameter.empty or annotation is Any:
        return True
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        return any(value_matches(value, a) for a in typing.get_args(annotation))
    if annotation is type(None):
        return value is None
    is_number = isinstance(value, int | float) and not isinstance(value, bool)
    if annotation is float:
        return is_number
    if annotation is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if annotation in (bool, str):
        return isinstance(value, annotation)
    if origin is collections.abc.Callable or annotation is collections.abc.Callable:
        return linear_schedule_start(value) is not None
    if origin is dict or annotation is dict:
        return isinstance(value, dict)
    if origin in (list, tuple) or annotation in (list, tuple):
        return isinstance(value, list)
    if origin is type:
        return False  # classes cannot come from YAML
    return not isinstance(annotation, type) or isinstance(value, annotation)


def describe_annotation(annotation: Any) -> str:
    """A short readable form of an annotation for error messages."""
    text = str(annotation) if not isinstance(annotation, type) else annotation.__name__
    return text.replace("collections.abc.Callable[[float], float]", "schedule (lin_<x>)")


def to_dict(obj: Any) -> Any:
    """A plain-data (JSON/YAML-ready) copy of a config dataclass."""
    return dataclasses.asdict(obj)
