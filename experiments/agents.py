"""SB3 algorithms from config entries: classes, signatures, schedules, action noise."""

from __future__ import annotations

import collections.abc
import inspect
import re
import types
import typing
from dataclasses import dataclass
from typing import Any

import numpy as np

from lqbench.experiments.config import LEARNED_METHODS, ActionNoiseSpec, MethodSpec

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
#: Hyperparameters that accept ``lin_<x>`` (SB3 takes a schedule there).
SCHEDULED = ("learning_rate", "clip_range", "clip_range_vf")
#: Action noise kinds of ``ActionNoiseSpec.kind``.
NOISE_KINDS = ("normal", "ornstein-uhlenbeck")

_LINEAR = re.compile(r"lin_([-+0-9.eE]+)")


def algorithm_class(name: str) -> type[Any]:
    """The SB3 (or sb3-contrib) algorithm class of a config method name (``PPO``, ...)."""
    if name not in LEARNED_METHODS:
        raise ValueError(f"unknown learned method {name!r}; valid: {list(LEARNED_METHODS)}")
    if name == "RecurrentPPO":
        import sb3_contrib

        return sb3_contrib.RecurrentPPO
    import stable_baselines3

    return getattr(stable_baselines3, name)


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


def parse_schedule(value: Any) -> LinearSchedule | None:
    """``LinearSchedule(x)`` for the string ``lin_<x>``, None for anything else."""
    if not isinstance(value, str):
        return None
    match = _LINEAR.fullmatch(value)
    if match is None:
        return None
    try:
        return LinearSchedule(float(match.group(1)))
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
        return parse_schedule(value) is not None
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


def _policy_kwargs(policy_kwargs: dict[str, Any]) -> dict[str, Any]:
    """A fresh copy (SB3 adds keys to the dict it is given) with ``activation_fn`` names such
    as ``Tanh`` or ``ReLU`` turned into ``torch.nn`` classes."""
    import torch

    out = dict(policy_kwargs)
    act = out.get("activation_fn")
    if isinstance(act, str):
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
    from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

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
            value = _policy_kwargs(value)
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
