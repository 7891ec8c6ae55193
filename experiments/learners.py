"""Learners: what turns experience into a policy, named in configs or by import path.

A learned method of a config names its learner: a registered name (``PPO``, ``SAC``, ``ARS``,
...: the SB3 learner, ``lqbench.experiments.agents.SB3Learner``, which also trains SBX's JAX
implementations ``SBX-SAC``, ``SBX-TD3``, ``SBX-DDPG``; ``IdentifiedLQR``: least
squares and LQR, ``lqbench.experiments.identified``) or any class by import path,
``name: package.module:Class``, so users bring their own without touching the package. Every
learner satisfies the ``Learner`` protocol::

    Learner.validate(method, where, envs)        check its config entry before any run
    Learner.resolve(method)                      its defaults filled into a per-env method
    Learner.from_method(method)                  the learner of a resolved method
    learner.learn(env_factory, budget, seed, callback=None, log_dir=None)
    learner.policy()                             SB3's predict(obs, state, episode_start, det.)
    learner.save(directory), learner.load(directory)
    Learner.discounted(method)                   optional: True if it maximises a discounted
                                                 return with hyperparams["gamma"]

A learner that discounts and is given no ``gamma`` gets the task's default discount of the
training protocol (``lqbench.experiments.protocol.task_default_gamma``) before ``resolve``.
``BaseLearner`` implements the three class methods for a learner whose ``hyperparams`` are
its constructor's keywords; such a learner writes only ``learn``, ``policy``, ``save`` and
``load``. ``EnvFactory`` is what a learner learns on: fresh single envs of the task, or SB3's
batched vector env.
"""

from __future__ import annotations

import abc
import copy
import functools
import importlib
import inspect
from collections.abc import Sequence
from pathlib import Path
from typing import Any, ClassVar, Protocol

import gymnasium as gym
import numpy as np

import lqbench.envs  # noqa: F401  (registers the ids)
from lqbench.controllers import CONTROLLERS
from lqbench.experiments.specs import (
    ConfigError,
    EnvSpec,
    MethodSpec,
    apply_override,
    check_keywords,
    closest,
    keyword_annotations,
    method_parts,
    training_keys,
)

#: SB3 and sb3-contrib algorithms by config name; the SB3 learner trains each of them.
SB3_ALGORITHMS = ("PPO", "SAC", "TD3", "A2C", "DDPG", "RecurrentPPO", "ARS")
#: SBX (package ``sbx-rl``, the optional extra ``lqbench[sbx]``): the SB3 team's JAX
#: implementations of the off-policy algorithms, by config name; the SB3 learner trains them
#: with the same keywords, protocol and evaluation as their SB3 namesakes.
SBX_ALGORITHMS = ("SBX-SAC", "SBX-TD3", "SBX-DDPG")
#: Learner name in configs -> the learner class, or its import path ``module:Class`` (imported
#: when first used: torch is slow to import). ``register_learner`` adds to it.
LEARNERS: dict[str, str | type] = {
    **dict.fromkeys(SB3_ALGORITHMS + SBX_ALGORITHMS, "lqbench.experiments.agents:SB3Learner"),
    "IdentifiedLQR": "lqbench.experiments.identified:IdentifiedLQR",
}
#: The members every learner class has (the ``Learner`` protocol).
PROTOCOL = ("validate", "resolve", "from_method", "learn", "policy", "save", "load")


class LearnerError(ValueError):
    """A method name that does not give a learner class; the message says why."""


def make_env(env: EnvSpec) -> gym.Env:
    """A fresh env of the sweep (registered id with its kwargs)."""
    return gym.make(env.id, **env.kwargs)


class EnvFactory:
    """Fresh envs of one env of the sweep: what a learner learns on and evaluation runs.

    Calling the factory returns a new single env: a deep copy of one never-reset prototype
    (building a plant discretises it, which costs far more than a copy; a copy reset with a
    seed behaves exactly like a new env reset with it). ``vector_env`` returns SB3's batched
    form of the same env.

    A training factory (``state_bound`` given) makes the task under the training protocol's
    state-bound termination (``lqbench.experiments.protocol.StateBoundWrapper``), single and
    batched alike; an evaluation factory (``state_bound=None``) makes the registered task.

    Args:
        env: The env's registered id and keyword arguments.
        state_bound: The protocol's multiple ``c`` of the state bound, or None.
    """

    def __init__(self, env: EnvSpec, state_bound: float | None = None):
        self.spec = env
        self.state_bound = state_bound
        self._prototype: gym.Env | None = None
        self._bound: Any = None  # the protocol's StateBound, from the prototype's problem

    def __call__(self) -> gym.Env:
        """A fresh single env."""
        if self._prototype is None:
            self._prototype = make_env(self.spec)
        env = copy.deepcopy(self._prototype)
        return env if self.state_bound is None else self._bounded(env)

    def _bounded(self, env: gym.Env) -> gym.Env:
        from lqbench.experiments.protocol import StateBoundWrapper, state_bound

        if self._bound is None:
            self._bound = state_bound(env.unwrapped.problem, self.state_bound)
        return StateBoundWrapper(env, self._bound)

    def native_vector_env(self, num_envs: int) -> gym.vector.VectorEnv | None:
        """The task's natively batched Gymnasium vector env of ``num_envs`` envs (autoreset
        ``NEXT_STEP``, env i reset with the i-th of a list of seeds behaving exactly like a
        single env reset with it), or None where the task has none or a state bound ends
        episodes (a training factory). Evaluation steps all its episodes in it."""
        from lqbench.envs.registration import plant_record

        if self.state_bound is not None:
            return None
        try:
            record = plant_record(self.spec.id)
        except (ValueError, ImportError):
            return None
        if record.make_vector_env is None:
            return None
        return gym.make_vec(
            self.spec.id,
            num_envs=num_envs,
            vectorization_mode="vector_entry_point",
            **self.spec.kwargs,
        )

    def vector_env(self, n_envs: int, seed: int) -> Any:
        """An SB3 ``VecEnv`` of ``n_envs`` envs, env ``i`` seeded ``seed + i``: the native
        batched vector env (``lqbench.envs.sb3_adapter``) where the task's ``PlantRecord`` has
        one, under the protocol's ``StateBoundVectorWrapper`` in a training factory, else
        SB3's ``DummyVecEnv`` of single envs (``make_vec_env``, the same seeding). Either way
        env ``i`` follows bit for bit the single env ``self()`` reset with ``seed + i``.

        This is the only place that builds batched training envs, so the vector env
        implementation is chosen here alone.
        """
        from lqbench.envs.registration import plant_record

        if plant_record(self.spec.id).make_vector_env is None:
            from stable_baselines3.common.env_util import make_vec_env

            if self.state_bound is not None:  # each env ends its own episode at the bound
                return make_vec_env(self, n_envs, seed=seed)
            # a callable, not the id: SB3 would ask the env for render_mode="rgb_array"
            make = functools.partial(gym.make, self.spec.id)
            return make_vec_env(make, n_envs, seed=seed, env_kwargs=self.spec.kwargs)
        from lqbench.envs.sb3_adapter import make_sb3_vec_env  # imports torch: only when used

        wrapper = None
        if self.state_bound is not None:
            from lqbench.experiments.protocol import StateBoundVectorWrapper, state_bound

            def wrapper(venv: gym.vector.VectorEnv) -> gym.vector.VectorEnv:
                if self._bound is None:
                    self._bound = state_bound(venv.unwrapped.problem, self.state_bound)
                return StateBoundVectorWrapper(venv, self._bound)

        return make_sb3_vec_env(self.spec.id, n_envs, seed, wrapper=wrapper, **self.spec.kwargs)


class Policy(Protocol):
    """SB3's ``PolicyPredictor``: what evaluation queries, batched or single observations."""

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """Actions in the env's normalised units and the next recurrent state."""
        ...


class LearnCallback(Protocol):
    """What a learner reports its progress to (the learning curve, the progress bar)."""

    def __call__(self, steps: int, policy: Policy, final: bool = False) -> None:
        """Called with the environment steps taken so far and the current policy: once before
        the first step (``steps == 0``), as often as the learner likes during learning (SB3:
        after every vectorised step) and once at the end with ``final=True``. ``policy`` is
        valid during the call only; the callback never changes the learner's state."""
        ...


class Learner(Protocol):
    """A learner: built from a resolved method, learns on an env factory, gives a policy.

    Seeding: ``learn`` seeds everything random in learning (networks, exploration, the envs it
    makes) from ``seed`` alone, so a run's results do not depend on the process it runs in.
    """

    @classmethod
    def validate(cls, method: MethodSpec, where: str, envs: Sequence[EnvFactory]) -> None:
        """Check a config entry before any run.

        Args:
            method: The entry as written (overrides not applied; ``total_timesteps``,
                ``n_envs`` and the training seeds are already checked).
            where: Its key path, ``"cfg.yaml: methods[2]"``; an override's is
                ``f"{where}.overrides['<env id>']"``, a resolved method's ``f"{where} on <env
                id>"``.
            envs: The envs the method runs on.

        Raises:
            ConfigError: Naming the key path, what was expected and what was found.
        """
        ...

    @classmethod
    def resolve(cls, method: MethodSpec) -> MethodSpec:
        """The method for one env (its override merged in) with the learner's defaults filled
        in; it is what the run store hashes, so a changed default reruns the runs."""
        ...

    @classmethod
    def from_method(cls, method: MethodSpec) -> Learner:
        """The (untrained) learner of a resolved method."""
        ...

    def learn(
        self,
        env_factory: EnvFactory,
        budget: int,
        seed: int,
        callback: LearnCallback | None = None,
        log_dir: Path | None = None,
    ) -> None:
        """Learn from at most about ``budget`` environment steps of ``env_factory``'s envs
        (SB3 completes the rollout it is in), reporting progress to ``callback``; logs (e.g.
        TensorBoard) may go under ``log_dir``."""
        ...

    def policy(self) -> Policy:
        """The policy learned (or loaded), deterministic, as evaluation queries it."""
        ...

    def save(self, directory: Path) -> None:
        """Write what ``load`` needs into ``directory`` (a run directory), atomically."""
        ...

    def load(self, directory: Path) -> None:
        """Restore the learned state that ``save`` wrote into ``directory``."""
        ...


def register_learner(name: str, learner: str | type) -> None:
    """Make a learner known to configs as ``name``.

    Args:
        name: The config name (letters, digits, ``_``, ``.``, ``-``).
        learner: The class or its import path ``"package.module:Class"`` (imported when a
            config first uses it).

    Raises:
        ValueError: The name is a controller's, contains ``:``, or is registered to another
            learner.
    """
    if ":" in name or name in CONTROLLERS:
        raise ValueError(
            f"register_learner: name: expected a name that is neither a controller's nor an "
            f"import path; found {name!r}"
        )
    if name in LEARNERS and LEARNERS[name] != learner:
        raise ValueError(f"register_learner: {name!r} is already registered to {LEARNERS[name]!r}")
    LEARNERS[name] = learner


def learner_class(name: str) -> type[Learner]:
    """The learner class that a method name stands for: a registered name or an import path
    ``package.module:Class`` (the module imported on first use).

    Raises:
        LearnerError: An unknown name, a module that cannot be imported, a missing attribute,
            or an object that does not satisfy the ``Learner`` protocol; the message says
            which and what was found.
    """
    target = LEARNERS.get(name)
    if target is None:
        if ":" not in name:
            valid = sorted(LEARNERS)
            raise LearnerError(
                f"unknown learner {name!r}{closest(name, valid)} (registered: {valid}; "
                "or name a class by import path, 'package.module:Class')"
            )
        target = name
    cls = _import(target) if isinstance(target, str) else target
    _check_protocol(cls, name)
    return cls


def build_learner(method: MethodSpec) -> Learner:
    """The untrained learner of a resolved method."""
    return learner_class(method.name).from_method(method)


def _import(path: str) -> Any:
    """The object at ``package.module:Qual.Name``."""
    module_name, _, qualname = path.partition(":")
    if not all(p.isidentifier() for p in [*module_name.split("."), *qualname.split(".")]):
        raise LearnerError(f"expected an import path 'package.module:Class'; found {path!r}")
    try:
        obj = importlib.import_module(module_name)
    except ImportError as exc:
        raise LearnerError(
            f"cannot import module {module_name!r} of {path!r} ({type(exc).__name__}: {exc}; "
            "is it installed or on PYTHONPATH?)"
        ) from None
    owner = f"module {module_name!r}"
    for part in qualname.split("."):
        if not hasattr(obj, part):
            names = [n for n in dir(obj) if not n.startswith("_")]
            raise LearnerError(f"{path!r}: {owner} has no attribute {part!r}{closest(part, names)}")
        obj, owner = getattr(obj, part), f"{owner}.{part}"
    return obj


def _check_protocol(cls: Any, name: str) -> None:
    """``cls`` is a concrete class with every ``Learner`` member and a ``learn`` that takes
    ``(env_factory, budget, seed, callback, log_dir=...)``."""
    if not isinstance(cls, type):
        raise LearnerError(f"{name!r}: expected a learner class; found {type(cls).__name__}")
    missing = [m for m in PROTOCOL if not callable(getattr(cls, m, None))]
    if missing:
        raise LearnerError(
            f"{name!r}: {cls.__qualname__} does not satisfy the Learner protocol: it lacks "
            f"{missing} (a learner has {list(PROTOCOL)}; see lqbench.experiments.learners)"
        )
    if inspect.isabstract(cls):
        raise LearnerError(
            f"{name!r}: {cls.__qualname__} is abstract: it does not implement "
            f"{sorted(cls.__abstractmethods__)}"
        )
    learn = inspect.signature(cls.learn)
    try:
        learn.bind(None, None, 0, 0, None, log_dir=None)
    except TypeError:
        raise LearnerError(
            f"{name!r}: {cls.__qualname__}.learn must accept (self, env_factory, budget, seed, "
            f"callback, log_dir=None); found learn{learn}"
        ) from None


class BaseLearner(abc.ABC):
    """A base for learners whose ``hyperparams`` are their constructor's keywords.

    It implements the protocol's class methods: ``validate`` accepts the method entries in
    ``fields`` (others are rejected) and checks ``hyperparams`` against the constructor's
    signature and annotations, then builds the learner on each env; ``resolve`` adds no
    defaults; ``from_method`` calls the constructor with the ``hyperparams``. Subclasses
    implement ``learn``, ``policy``, ``save`` and ``load``.
    """

    #: The method entries the learner reads (``TRAINING_FIELDS`` names).
    fields: ClassVar[tuple[str, ...]] = ("total_timesteps", "hyperparams")

    @classmethod
    def validate(cls, method: MethodSpec, where: str, envs: Sequence[EnvFactory]) -> None:
        """Check the method entry and its overrides, then build the learner on each env.

        Raises:
            ConfigError: An entry outside ``fields``, an unknown constructor keyword or a
                value of the wrong type, or a constructor that rejects the values.
        """
        annotations = keyword_annotations(cls.__init__)
        for part_where, part in method_parts(method, where):
            extra = [k for k in training_keys(part) if k not in cls.fields]
            if extra:
                raise ConfigError(
                    f"{part_where}: {cls.__name__} takes the entries {list(cls.fields)}; "
                    f"found {extra}"
                )
            check_keywords(part.hyperparams, annotations, f"{part_where}.hyperparams", cls.__name__)
        for factory in envs:
            try:
                cls.from_method(cls.resolve(apply_override(method, factory.spec.id)))
            except (TypeError, ValueError) as exc:
                raise ConfigError(
                    f"{where} on {factory.spec.id}: cannot build the learner: "
                    f"{type(exc).__name__}: {exc}"
                ) from None

    @classmethod
    def resolve(cls, method: MethodSpec) -> MethodSpec:
        """The method unchanged: a ``BaseLearner`` has no defaults outside its constructor."""
        return method

    @classmethod
    def from_method(cls, method: MethodSpec) -> BaseLearner:
        """``cls(**method.hyperparams)``."""
        return cls(**method.hyperparams)

    @abc.abstractmethod
    def learn(
        self,
        env_factory: EnvFactory,
        budget: int,
        seed: int,
        callback: LearnCallback | None = None,
        log_dir: Path | None = None,
    ) -> None:
        """See ``Learner.learn``."""

    @abc.abstractmethod
    def policy(self) -> Policy:
        """See ``Learner.policy``."""

    @abc.abstractmethod
    def save(self, directory: Path) -> None:
        """See ``Learner.save``."""

    @abc.abstractmethod
    def load(self, directory: Path) -> None:
        """See ``Learner.load``."""
