"""The SB3 learner: stable-baselines3 and sb3-contrib algorithms (PPO, SAC, TD3, A2C, DDPG,
RecurrentPPO, ARS), and SBX's JAX implementations of SAC, TD3 and DDPG (``SBX-SAC``, ...; the
optional extra ``lqbench[sbx]``), behind the ``Learner`` protocol.

Reads top to bottom: what a config entry may set (reserved keywords, schedules, action noise,
the ranges the algorithms need), the algorithm's constructor keywords from it, the training
``VecEnv`` (``VecNormalize``, ``VecFrameStack``), the policy a trained model evaluates as
(frozen normalisation, the same frame stack), and ``SB3Learner``, which checks (the memory a
run needs included: ``lqbench.experiments.sb3_memory``), resolves, trains, saves and loads.
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import os
import pickle
import sys
import types
import typing
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import sb3_contrib
import stable_baselines3
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
from stable_baselines3.common.vec_env import VecFrameStack, VecNormalize, unwrap_vec_normalize

from lqbench.experiments.learners import (
    SB3_ALGORITHMS,
    SBX_ALGORITHMS,
    EnvFactory,
    LearnCallback,
    LearnerError,
)
from lqbench.experiments.sb3_memory import estimate_memory, format_bytes, memory_limit
from lqbench.experiments.specs import (
    ActionNoiseSpec,
    ConfigError,
    MethodSpec,
    NormalizeSpec,
    apply_override,
    check_keywords,
    closest,
    linear_schedule_start,
    method_parts,
)
from lqbench.experiments.store import MODEL_FILE, NORMALIZE_FILE, TENSORBOARD_DIR, atomic_file

#: Constructor keywords that the pipeline sets itself (or a method field sets), never
#: ``hyperparams``.
RESERVED = {
    "self": "",
    "policy": "set 'policy' on the method",
    "env": "the pipeline builds the training env",
    "seed": "seeds come from the config's 'seeds'",
    "device": "training runs on the CPU",
    "verbose": "logging is set by the CLI",
    "tensorboard_log": "TensorBoard logs go to the run directory",
    "_init_setup_model": "",
    "action_noise": "set 'action_noise' on the method",
}
#: The training protocol's ``VecNormalize`` when a method sets none: the reward normalised (by
#: the running standard deviation of the discounted return) and clipped, the observation not.
DEFAULT_NORMALIZE = NormalizeSpec(norm_obs=False, norm_reward=True)
#: Hyperparameters that accept ``lin_<x>`` (SB3 takes a schedule there).
SCHEDULED = ("learning_rate", "clip_range", "clip_range_vf", "delta_std")
#: Action noise kinds of ``ActionNoiseSpec.kind``.
NOISE_KINDS = ("normal", "ornstein-uhlenbeck")
#: What the algorithms need of a hyperparameter, checked before any training (SB3 takes these
#: unchecked, then fails or learns nothing far into training: PPO with ``gamma: 2`` trains
#: until its returns overflow to NaN): hyperparameter -> (test of the value, its range). A
#: schedule ``lin_<x>`` is tested at its start ``x``.
RANGES: dict[str, tuple[Callable[[float], bool], str]] = {
    "gamma": (lambda v: 0 < v <= 1, "a discount in (0, 1]"),
    "gae_lambda": (lambda v: 0 <= v <= 1, "a number in [0, 1]"),
    "learning_rate": (lambda v: 0 < v < math.inf, "a finite number > 0"),
    "clip_range": (lambda v: 0 < v < math.inf, "a finite number > 0"),
    "tau": (lambda v: 0 < v <= 1, "a soft-update coefficient in (0, 1]"),
    "buffer_size": (lambda v: v >= 1, "an integer >= 1"),
    "batch_size": (lambda v: v >= 1, "an integer >= 1"),
    "n_steps": (lambda v: v >= 1, "an integer >= 1"),
    "n_epochs": (lambda v: v >= 1, "an integer >= 1"),
    "learning_starts": (lambda v: v >= 0, "an integer >= 0"),
    # ARS: perturbations per update, the best of them kept, their size, episodes per candidate
    "n_delta": (lambda v: v >= 1, "an integer >= 1"),
    "n_top": (lambda v: v >= 1, "an integer in [1, n_delta]"),
    "delta_std": (lambda v: 0 < v < math.inf, "a finite number > 0"),
    "n_eval_episodes": (lambda v: v >= 1, "an integer >= 1"),
}


#: ``XLA_FLAGS`` set before JAX is first imported (unless the user set them): one thread of
#: arithmetic per run, as ``torch.set_num_threads(1)`` for the torch algorithms, so parallel
#: runs do not compete for cores and a run's CPU time is its cost.
SBX_XLA_FLAGS = "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
#: ``torch.nn`` activation names (what configs and search spaces give) -> ``flax.linen``
#: functions, for the SBX algorithms.
FLAX_ACTIVATIONS = {
    "ReLU": "relu",
    "Tanh": "tanh",
    "ELU": "elu",
    "GELU": "gelu",
    "SiLU": "silu",
    "LeakyReLU": "leaky_relu",
    "Sigmoid": "sigmoid",
    "Softplus": "softplus",
}


def _sbx() -> types.ModuleType:
    """The ``sbx`` package, imported on first use (JAX is slow to import).

    Raises:
        LearnerError: sbx-rl is not installed; the message says how to install it.
    """
    if "jax" not in sys.modules:
        os.environ.setdefault("XLA_FLAGS", SBX_XLA_FLAGS)
    try:
        import sbx
    except ImportError as exc:
        raise LearnerError(
            f"the SBX algorithms {list(SBX_ALGORITHMS)} need the package sbx-rl (pip install "
            f"'lqbench[sbx]'); found: {exc}"
        ) from None
    return sbx


def algorithm_class(name: str) -> type[Any]:
    """The algorithm class of a config method name: SB3's (``PPO``, ...), sb3-contrib's
    (``RecurrentPPO``, ``ARS``) or SBX's (``SBX-SAC``: ``sbx.SAC``, ...).

    Raises:
        LearnerError: An SBX name without sbx-rl installed.
        ValueError: An unknown name.
    """
    if name in SBX_ALGORITHMS:
        return getattr(_sbx(), name.removeprefix("SBX-"))
    if name not in SB3_ALGORITHMS:
        valid = list(SB3_ALGORITHMS + SBX_ALGORITHMS)
        raise ValueError(f"unknown SB3 algorithm {name!r}; valid: {valid}")
    if name in ("RecurrentPPO", "ARS"):
        return getattr(sb3_contrib, name)
    return getattr(stable_baselines3, name)


def experience(name: str) -> str:
    """What an algorithm stores of its experience, which decides the memory a run needs
    (``lqbench.experiments.sb3_memory``): ``"rollout"`` (on-policy: PPO, A2C, RecurrentPPO),
    ``"replay"`` (off-policy: SAC, TD3, DDPG) or ``"none"`` (ARS keeps only the returns of
    its candidates)."""
    cls = algorithm_class(name)
    if issubclass(cls, OnPolicyAlgorithm):
        return "rollout"
    return "replay" if issubclass(cls, OffPolicyAlgorithm) else "none"


def algorithm_parameters(name: str) -> dict[str, inspect.Parameter]:
    """Constructor keywords an algorithm accepts from ``hyperparams``."""
    params = inspect.signature(algorithm_class(name).__init__).parameters
    return {k: p for k, p in params.items() if k not in RESERVED}


def algorithm_defaults(name: str) -> dict[str, Any]:
    """Default values of an algorithm's constructor keywords."""
    return {
        k: p.default
        for k, p in algorithm_parameters(name).items()
        if p.default is not inspect.Parameter.empty
    }


@dataclass(frozen=True)
class LinearSchedule:
    """``lin_<x>`` of rl-baselines3-zoo: ``progress_remaining * initial`` (x at the start, 0 at
    the end). A top-level class, so saved models unpickle without the config."""

    initial: float

    def __call__(self, progress_remaining: float) -> float:
        return progress_remaining * self.initial


def check_ranges(hyperparams: dict[str, Any], where: str) -> None:
    """Every hyperparameter of ``RANGES`` within its range (values already of the right type),
    and ARS's ``n_top`` at most its ``n_delta`` where both are given (sb3-contrib would lower
    ``n_top`` with a warning, so the run would not be the one its config says).

    Raises:
        ConfigError: Naming ``<where>.<key>``, the range and the value found.
    """
    for key, value in hyperparams.items():
        if key not in RANGES or value is None:
            continue
        start = linear_schedule_start(value)
        test, expected = RANGES[key]
        if not test(value if start is None else start):
            schedule = "" if start is None else f" (a schedule starting at {start:g})"
            raise ConfigError(f"{where}.{key}: expected {expected}; found {value!r}{schedule}")
    check_top(hyperparams, where)


def check_top(hyperparams: dict[str, Any], where: str) -> None:
    """ARS's ``n_top`` at most its ``n_delta`` where both are in ``hyperparams``.

    Raises:
        ConfigError: Naming ``<where>.n_top``, the bound and the value found.
    """
    n_top, n_delta = hyperparams.get("n_top"), hyperparams.get("n_delta")
    if n_top is not None and n_delta is not None and n_top > n_delta:
        raise ConfigError(
            f"{where}.n_top: expected at most n_delta = {n_delta} (ARS keeps the best n_top of "
            f"its n_delta perturbations); found {n_top}"
        )


def parse_schedule(value: Any) -> LinearSchedule | None:
    """``LinearSchedule(x)`` for the string ``lin_<x>``, None for anything else."""
    initial = linear_schedule_start(value)
    return None if initial is None else LinearSchedule(initial)


def _policy_kwargs(policy_kwargs: dict[str, Any], name: str) -> dict[str, Any]:
    """A fresh copy (SB3 adds keys to the dict it is given) with ``activation_fn`` names such
    as ``Tanh`` or ``ReLU`` turned into ``torch.nn`` classes, or for an SBX algorithm ``name``
    into the ``flax.linen`` functions of ``FLAX_ACTIVATIONS``."""
    out = dict(policy_kwargs)
    act = out.get("activation_fn")
    if isinstance(act, str) and name in SBX_ALGORITHMS:
        import flax.linen

        if act not in FLAX_ACTIVATIONS:
            raise ValueError(
                f"policy_kwargs.activation_fn: expected one of {list(FLAX_ACTIVATIONS)} for "
                f"{name}; found {act!r}"
            )
        out["activation_fn"] = getattr(flax.linen, FLAX_ACTIVATIONS[act])
    elif isinstance(act, str):
        cls = getattr(torch.nn, act, None)
        if not (isinstance(cls, type) and issubclass(cls, torch.nn.Module)):
            raise ValueError(
                f"policy_kwargs.activation_fn: expected a torch.nn activation name such as "
                f"'Tanh' or 'ReLU'; found {act!r}"
            )
        out["activation_fn"] = cls
    return out


def make_action_noise(spec: ActionNoiseSpec, n_actions: int) -> Any:
    """SB3 action noise of standard deviation ``sigma`` on each of ``n_actions`` inputs."""
    mean, sigma = np.zeros(n_actions), spec.sigma * np.ones(n_actions)
    if spec.kind == "normal":
        return NormalActionNoise(mean, sigma)
    if spec.kind == "ornstein-uhlenbeck":
        return OrnsteinUhlenbeckActionNoise(mean, sigma)
    raise ValueError(f"action_noise.kind: expected one of {NOISE_KINDS}; found {spec.kind!r}")


def agent_kwargs(method: MethodSpec, n_actions: int) -> dict[str, Any]:
    """Constructor keywords of a resolved learned method: schedules parsed, lists that stand
    for tuples converted, policy kwargs copied, action noise built."""
    params = algorithm_parameters(method.name)
    out: dict[str, Any] = {}
    for key, value in method.hyperparams.items():
        schedule = parse_schedule(value) if key in SCHEDULED else None
        if schedule is not None:
            value = schedule
        elif key == "policy_kwargs" and isinstance(value, dict):
            value = _policy_kwargs(value, method.name)
        elif isinstance(value, list) and _wants_tuple(params[key]):
            value = tuple(value)
        out[key] = value
    if method.action_noise is not None:
        out["action_noise"] = make_action_noise(method.action_noise, n_actions)
    return out


def _wants_tuple(param: inspect.Parameter) -> bool:
    """Whether an annotation takes a tuple but not a list (YAML has lists only)."""
    ann = param.annotation
    members = (
        typing.get_args(ann)
        if typing.get_origin(ann) in (typing.Union, types.UnionType)
        else (ann,)
    )
    kinds = {typing.get_origin(a) or a for a in members}
    return tuple in kinds and list not in kinds


def build_agent(
    method: MethodSpec, venv: Any, seed: int, tensorboard_log: str | None = None
) -> Any:
    """The SB3 model of a resolved learned method on a training VecEnv, seeded with ``seed``."""
    kwargs = agent_kwargs(method, int(np.prod(venv.action_space.shape)))
    return algorithm_class(method.name)(
        method.policy,
        venv,
        seed=seed,
        device="cpu",
        verbose=0,
        tensorboard_log=tensorboard_log,
        **kwargs,
    )


def make_training_env(
    env_factory: EnvFactory,
    n_envs: int,
    seed: int,
    normalize: NormalizeSpec | None,
    frame_stack: int = 1,
) -> Any:
    """The SB3 ``VecEnv`` an agent trains on: ``n_envs`` envs of ``env_factory.vector_env``,
    env ``i`` seeded ``seed + i``, under ``VecNormalize`` (training mode) when ``normalize``
    is given, then ``VecFrameStack`` of ``frame_stack`` observations when it exceeds 1."""
    venv = env_factory.vector_env(n_envs, seed)
    if normalize is not None and normalize.enabled:
        venv = VecNormalize(
            venv,
            norm_obs=normalize.norm_obs,
            norm_reward=normalize.norm_reward,
            clip_obs=normalize.clip_obs,
            clip_reward=normalize.clip_reward,
            gamma=0.99 if normalize.gamma is None else normalize.gamma,
            epsilon=normalize.epsilon,
        )
    if frame_stack > 1:
        venv = VecFrameStack(venv, frame_stack)
    return venv


class NormalizedPolicy:
    """A trained model behind frozen ``VecNormalize`` observation statistics and, when it was
    trained on stacked frames, the same frame stack.

    ``predict`` normalises raw env observations as training did, stacks the last
    ``frame_stack`` of them as SB3's ``VecFrameStack`` does (zeros before the episode's first
    observation; a row restarts where ``episode_start`` is True) and queries the model
    deterministically; rewards are never involved, so evaluation scores ``J`` from the env's
    ``info`` exactly as for any other policy.

    Args:
        model: An SB3 model.
        normalizer: The ``VecNormalize`` whose ``obs_rms`` the model trained under, or None.
        frame_stack: Number of stacked observations the model expects (1: none).
    """

    def __init__(self, model: Any, normalizer: Any = None, frame_stack: int = 1):
        self.model = model
        self.normalizer = normalizer
        self.frame_stack = frame_stack
        self._frames: np.ndarray | None = None

    def _stack(self, observation: np.ndarray, episode_start: np.ndarray | None) -> np.ndarray:
        obs = np.atleast_2d(observation)
        d = obs.shape[-1]
        if self._frames is None or self._frames.shape[0] != obs.shape[0]:
            self._frames = np.zeros((obs.shape[0], d * self.frame_stack), dtype=obs.dtype)
        elif episode_start is not None:
            self._frames[np.asarray(episode_start, dtype=bool).reshape(-1)] = 0
        self._frames = np.roll(self._frames, -d, axis=-1)
        self._frames[:, -d:] = obs
        stacked = self._frames.copy()
        return stacked[0] if np.ndim(observation) == 1 else stacked

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3's ``predict`` on raw observations."""
        if self.normalizer is not None:
            observation = self.normalizer.normalize_obs(observation)
        if self.frame_stack > 1:
            if state is None and episode_start is None:
                self._frames = None  # a new batch of episodes
            observation = self._stack(observation, episode_start)
        return self.model.predict(
            observation, state=state, episode_start=episode_start, deterministic=deterministic
        )


class _Reporter(BaseCallback):
    """Reports SB3's progress to a ``LearnCallback``: at the start, after every vectorised
    step and at the end, with the current model behind the current normalisation statistics
    (which evaluation does not update). ARS steps its env inside SB3's ``evaluate_policy``,
    which calls ``on_step`` after every step of a candidate's episodes; the model it reports is
    the current mean of the candidates (``ARS.policy``), not the candidate being evaluated."""

    def __init__(self, callback: LearnCallback, frame_stack: int):
        super().__init__()
        self.callback, self.frame_stack = callback, frame_stack

    def _policy(self) -> NormalizedPolicy:
        normalizer = unwrap_vec_normalize(self.training_env)
        return NormalizedPolicy(self.model, normalizer, self.frame_stack)

    def _on_training_start(self) -> None:
        self.callback(self.num_timesteps, self._policy())

    def _on_step(self) -> bool:
        self.callback(self.num_timesteps, self._policy())
        return True

    def _on_training_end(self) -> None:
        self.callback(self.num_timesteps, self._policy(), final=True)


def _default_policy(name: str) -> str:
    return {"RecurrentPPO": "MlpLstmPolicy", "ARS": "LinearPolicy"}.get(name, "MlpPolicy")


class SB3Learner:
    """An SB3 or sb3-contrib algorithm as a learner: the config names the algorithm.

    The SBX algorithms (``SBX-SAC``, ``SBX-TD3``, ``SBX-DDPG``) subclass SB3's off-policy
    algorithm and take the same keywords (SBX's own too, such as ``qf_learning_rate``; an
    activation is named as for torch, ``ReLU``), so they train, save, load and evaluate here
    exactly as their SB3 namesakes.

    ``hyperparams`` are the algorithm's constructor keywords (checked against its signature);
    the method's ``policy``, ``n_envs``, ``normalize`` (``VecNormalize``, saved with the model
    and frozen at evaluation), ``frame_stack`` (``VecFrameStack``) and ``action_noise`` set up
    the rest. A run directory holds ``model.zip`` and, when normalised, ``vecnormalize.pkl``;
    TensorBoard logs go to ``<log_dir>/tensorboard``.

    Args:
        method: A resolved method whose name is one of ``SB3_ALGORITHMS`` or
            ``SBX_ALGORITHMS``.
    """

    def __init__(self, method: MethodSpec):
        self.method = method
        self.model: Any = None
        self.normalizer: VecNormalize | None = None

    @classmethod
    def validate(cls, method: MethodSpec, where: str, envs: Sequence[EnvFactory]) -> None:
        """Check the entry and its overrides (reserved keywords, schedules, the algorithm's
        keywords and their types, action noise), then, on each env, the policy name and the
        frame stack, and build the agent once (no training), so a bad policy name or policy
        keyword fails here rather than after other runs have trained.

        Raises:
            ConfigError: Naming the key path, the expected and the found value.
        """
        try:
            algorithm = algorithm_class(method.name)
        except LearnerError as exc:
            raise ConfigError(f"{where}.name: {exc}") from None
        params = {k: p.annotation for k, p in algorithm_parameters(method.name).items()}
        for part_where, part in method_parts(method, where):
            for hp, value in part.hyperparams.items():
                if RESERVED.get(hp):
                    raise ConfigError(
                        f"{part_where}.hyperparams.{hp}: not a hyperparameter here: {RESERVED[hp]}"
                    )
                if isinstance(value, str) and value.startswith("lin_") and hp not in SCHEDULED:
                    raise ConfigError(
                        f"{part_where}.hyperparams.{hp}: a linear schedule {value!r} is only "
                        f"accepted for {list(SCHEDULED)}"
                    )
            check_keywords(
                part.hyperparams, params, f"{part_where}.hyperparams", algorithm.__name__
            )
            check_ranges(part.hyperparams, f"{part_where}.hyperparams")
            if part.normalize is not None and part.normalize.gamma is not None:
                check_ranges({"gamma": part.normalize.gamma}, f"{part_where}.normalize")
            noise = part.action_noise
            if noise is not None and noise.kind not in NOISE_KINDS:
                raise ConfigError(
                    f"{part_where}.action_noise.kind: expected one of {list(NOISE_KINDS)}; "
                    f"found {noise.kind!r}{closest(noise.kind, list(NOISE_KINDS))}"
                )
            if noise is not None and "action_noise" not in inspect.signature(algorithm).parameters:
                raise ConfigError(f"{part_where}.action_noise: {method.name} takes no action noise")
        for factory in envs:
            resolved = cls.resolve(apply_override(method, factory.spec.id))
            cls._check_resolved(resolved, f"{where} on {factory.spec.id}", factory)

    @classmethod
    def _check_resolved(cls, method: MethodSpec, where: str, factory: EnvFactory) -> None:
        """The checks of a method resolved for one env: policy name, frame stack, the
        rollout's minibatch, the memory the run needs, then the agent built once."""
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
        settings = {**algorithm_defaults(method.name), **method.hyperparams}
        check_top(settings, f"{where}: hyperparams")  # an override's n_top, the default n_delta
        kind = experience(method.name)
        if kind == "none" and method.n_envs != 1:
            raise ConfigError(
                f"{where}: n_envs: expected 1 for {method.name} (its single-process evaluation "
                f"of the candidates counts the steps of several envs n_envs times over); found "
                f"{method.n_envs}"
            )
        if kind == "rollout" and "batch_size" in settings:  # PPO, RecurrentPPO (A2C: whole)
            n_steps, batch_size = settings["n_steps"], settings["batch_size"]
            if batch_size > n_steps * method.n_envs:
                raise ConfigError(
                    f"{where}: hyperparams.batch_size: expected at most n_steps x n_envs = "
                    f"{n_steps} x {method.n_envs} = {n_steps * method.n_envs} (the rollout "
                    f"{method.name} splits into minibatches); found {batch_size}"
                )
        cls._check_memory(method, kind, settings, where, factory)
        venv = make_training_env(factory, method.n_envs, 0, method.normalize, method.frame_stack)
        threads = torch.get_num_threads()
        torch.set_num_threads(1)  # as in training: small nets initialise several times faster
        try:
            build_agent(method, venv, seed=0)
        except (TypeError, ValueError, AssertionError) as exc:
            raise ConfigError(
                f"{where}: cannot build the agent: {type(exc).__name__}: {exc}"
            ) from None
        finally:
            torch.set_num_threads(threads)
            venv.close()

    @classmethod
    def _check_memory(
        cls,
        method: MethodSpec,
        kind: str,
        settings: dict[str, Any],
        where: str,
        factory: EnvFactory,
    ) -> None:
        """Refuse a run whose estimated memory (``lqbench.experiments.sb3_memory``: rollout or
        replay buffer, and the envs) is above ``memory_limit()``, before its training env is
        built. ``kind`` is the algorithm's ``experience``."""
        limit = memory_limit()
        if limit is None:
            return
        policy = algorithm_class(method.name).policy_aliases[method.policy]
        defaults = inspect.signature(policy.__init__).parameters
        lstm = None
        if "lstm_hidden_size" in defaults:
            given = settings.get("policy_kwargs") or {}
            kwargs = {**{k: p.default for k, p in defaults.items()}, **given}
            lstm = (int(kwargs["n_lstm_layers"]), int(kwargs["lstm_hidden_size"]))
        estimate = estimate_memory(
            kind,
            settings,
            method.n_envs,
            method.total_timesteps,
            factory,
            method.frame_stack,
            lstm,
        )
        if estimate.total > limit[0]:
            key, lower = {
                "rollout": ("n_envs", "n_envs or n_steps"),
                "replay": ("buffer_size", "buffer_size or n_envs"),
            }.get(kind, ("n_envs", "n_envs"))
            raise ConfigError(
                f"{where}: {key}: {method.name} would need at least "
                f"{format_bytes(estimate.total)} of memory to train ({estimate.breakdown}), "
                f"above the limit of {format_bytes(limit[0])} ({limit[1]}); lower {lower}"
            )

    @classmethod
    def resolve(cls, method: MethodSpec) -> MethodSpec:
        """Fills the algorithm's default policy (``MlpLstmPolicy`` for RecurrentPPO,
        ``LinearPolicy`` for ARS, else ``MlpPolicy``), the training protocol's normalisation
        when none is given (``DEFAULT_NORMALIZE``: rewards normalised and clipped,
        observations not) and the discount of ``VecNormalize``'s return (the algorithm's
        ``gamma``). ``normalize: false`` stays a normalisation that normalises nothing
        (off)."""
        normalize = DEFAULT_NORMALIZE if method.normalize is None else method.normalize
        if not normalize.enabled:
            normalize = NormalizeSpec(norm_obs=False, norm_reward=False)
        elif normalize.gamma is None:
            default = float(algorithm_defaults(method.name).get("gamma", 0.99))
            gamma = method.hyperparams.get("gamma", default)
            normalize = dataclasses.replace(normalize, gamma=float(gamma))
        return dataclasses.replace(
            method, policy=method.policy or _default_policy(method.name), normalize=normalize
        )

    @classmethod
    def discounted(cls, method: MethodSpec) -> bool:
        """Whether the algorithm maximises a discounted return (it takes ``gamma``)."""
        return "gamma" in algorithm_parameters(method.name)

    @classmethod
    def from_method(cls, method: MethodSpec) -> SB3Learner:
        """The learner of a resolved method."""
        return cls(method)

    def learn(
        self,
        env_factory: EnvFactory,
        budget: int,
        seed: int,
        callback: LearnCallback | None = None,
        log_dir: Path | None = None,
    ) -> None:
        """Train for ``budget`` environment steps (SB3 completes the rollout it is in).

        Seeding: the algorithm (torch, exploration, action noise) and the training envs
        (``seed + i`` for env ``i`` of ``n_envs``) are seeded from ``seed`` here and nowhere
        else.
        """
        torch.set_num_threads(1)  # small MLPs: one thread is fastest and keeps runs reproducible
        method = self.method
        venv = make_training_env(
            env_factory, method.n_envs, seed, method.normalize, method.frame_stack
        )
        logs = None if log_dir is None else str(log_dir / TENSORBOARD_DIR)
        model = build_agent(method, venv, seed, tensorboard_log=logs)
        callbacks = [] if callback is None else [_Reporter(callback, method.frame_stack)]
        model.learn(total_timesteps=budget, callback=callbacks, tb_log_name="run")
        venv.close()
        self.model, self.normalizer = model, unwrap_vec_normalize(venv)

    def policy(self) -> NormalizedPolicy:
        """The model behind its normalisation statistics and frame stack."""
        if self.model is None:
            raise RuntimeError(f"{self.method.key}: no model yet (call learn or load first)")
        return NormalizedPolicy(self.model, self.normalizer, self.method.frame_stack)

    def save(self, directory: Path) -> None:
        """``model.zip`` and, when normalised, ``vecnormalize.pkl``, each written atomically."""
        with atomic_file(directory / MODEL_FILE) as tmp:
            self.model.save(tmp)
        if self.normalizer is not None:
            with atomic_file(directory / NORMALIZE_FILE) as tmp:
                self.normalizer.save(tmp)

    def load(self, directory: Path) -> None:
        """The model and its normalisation statistics, frozen (neither observation nor reward
        statistics change at evaluation)."""
        torch.set_num_threads(1)  # as in training: the same arithmetic in every process
        self.model = algorithm_class(self.method.name).load(directory / MODEL_FILE, device="cpu")
        self.normalizer = None
        if (directory / NORMALIZE_FILE).exists():
            with open(directory / NORMALIZE_FILE, "rb") as f:
                self.normalizer = pickle.load(f)
            self.normalizer.training = False
            self.normalizer.norm_reward = False
