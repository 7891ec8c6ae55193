"""Registered tasks: one ``PlantRecord`` per env id, and the catalogue's factories behind
them (``make_task``, ``make_plant_env``, ``make_plant_vector_env``).

A record says how to build a task's problem, its env and (optionally) its natively batched
vector env, and what its reference means: ``"exact"`` (the Riccati or LQG optimum),
``"bound"`` (a constrained or saturated task: the Riccati cost is a lower bound) or
``"linearised"`` (a nonlinear plant whose reference is designed on its linearisation). The
reference policy, ``lqbench list-envs``, training and the report read the record, so a plant
defined outside the package is registered with ``register_plant(PlantRecord(...))`` and works
everywhere.

Catalogue ids are ``lqbench/<Plant><suffix>-v<k>`` for every plant of ``PLANTS`` and every
variant of ``VARIANTS`` (``k = PLANT_VERSIONS[plant]``):

| variant     | suffix    | task                                                                |
|-------------|-----------|---------------------------------------------------------------------|
| `"nominal"` |           | noisy, infinite horizon (episodes truncate), unsaturated            |
| `"finite"`  | `-Finite` | terminal weight ``FINITE_QF_FACTOR * P_inf``, time-aware observation |
| `"po"`      | `-PO`     | partially observed: ``y = C x + v`` from the plant's sensors         |
| `"sat"`     | `-Sat`    | inputs clipped to the tightest box the clipped LQR recovers from    |
| `"det"`     | `-Det`    | the `-Sat` task without process noise (W = 0)                       |
| `"box"`     | `-Box`    | the `-Sat` task with the plant's physical limit (``BOX_PLANTS``)    |

Every plant has the first five variants; ``PLANT_VARIANTS`` lists each plant's.
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import importlib
import json
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Literal

import gymnasium as gym
import numpy as np

from lqbench.envs.constrained_tasks import BOX_PLANTS, box_task, deterministic_task
from lqbench.envs.linear_env import LARGE_ACTION, LinearQuadraticEnv, Observe
from lqbench.envs.plants import PLANTS, saturated_box
from lqbench.envs.plants._common import check_plant_arguments
from lqbench.envs.problem import LQProblem
from lqbench.envs.vector_env import AutoresetMode, LinearQuadraticVectorEnv

#: Variant name -> id suffix.
VARIANTS = {
    "nominal": "",
    "finite": "-Finite",
    "po": "-PO",
    "sat": "-Sat",
    "det": "-Det",
    "box": "-Box",
}
#: Variants whose reference is only bounded by the Riccati cost (constrained or saturated).
BOUND_VARIANTS = ("sat", "det", "box")
#: Id suffixes that name a task built around a plant (``plant_family`` strips them): the
#: catalogue's ``VARIANTS`` and the initial-spread variant ``-Wide`` of the MuJoCo tasks.
FAMILY_SUFFIXES: tuple[str, ...] = (*VARIANTS.values(), "-Wide")
#: Terminal weight of the finite-horizon variant, relative to the infinite-horizon value P_inf.
FINITE_QF_FACTOR = 0.5
#: Input box of the saturated variant, in episode-RMS sizes of each optimal input
#: (``saturated_box``): the smallest of 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8 with which the clipped
#: LQR loses none of 20 000 design episodes (cost above ``SAT_LOST_FACTOR`` times the optimum's
#: mean), for the plant's default arguments; ``benchmarks/sat_boxes.py`` recomputes the table.
#: A bounded input cannot bring an unstable plant back from far out, so those need a wider box.
SAT_MULTIPLE = {
    "DoubleIntegrator": 2.5,
    "MassSpringDamper": 1.0,
    "MassSpringDamper6": 1.0,
    "GraphLaplacian": 2.5,
    "CartPole": 6.0,
    "Quadrotor": 3.0,
    "Spacecraft": 1.0,
    "ShearBuilding": 1.0,
    "Random": 4.0,
}


#: Version of each catalogue plant's ids (Gymnasium's convention: a change of episodes bumps it).
#: v1: the noise covariances are factored canonically (Cholesky, or the principal square root
#: when singular), so a seed gives the same episode on every machine; the plants whose
#: covariances are multiples of the identity kept their episodes, and their v0 ids.
PLANT_VERSIONS = {
    "DoubleIntegrator": 1,
    "MassSpringDamper": 1,
    "MassSpringDamper6": 1,
    "GraphLaplacian": 0,
    "CartPole": 1,
    "Quadrotor": 1,
    "Spacecraft": 1,
    "ShearBuilding": 1,
    "Random": 0,
}

#: The variants each catalogue plant is registered in: all but ``"box"``, which only the
#: plants with a physical limit of ``BOX_PLANTS`` have.
PLANT_VARIANTS: dict[str, tuple[str, ...]] = {
    plant: tuple(v for v in VARIANTS if v != "box" or plant in BOX_PLANTS) for plant in PLANTS
}

#: What a task's reference is (``PlantRecord.reference``).
ReferenceKind = Literal["exact", "bound", "linearised"]
REFERENCE_KINDS: tuple[str, ...] = ("exact", "bound", "linearised")
_ID = re.compile(r"^(?:(?P<module>[\w.]+):)?(?P<name>[\w.-]+/[\w.-]+?)-v(?P<version>\d+)$")


@dataclass(frozen=True)
class PlantRecord:
    """One registered task: how to build it and what its reference means.

    Attributes:
        id: The Gymnasium id, ``namespace/Name-v<k>`` (e.g. ``lqbench/CartPole-PO-v1``).
        make_env: ``make_env(**kwargs)`` -> a ``gymnasium.Env`` whose ``unwrapped.problem`` is
            the task's ``LQProblem`` (for a nonlinear plant: its linear twin); ``kwargs`` are
            ``gym.make``'s.
        reference: ``"exact"``: the Riccati/LQG optimum is the task's optimum; ``"bound"``:
            the task is constrained or saturated, its Riccati cost only a lower bound;
            ``"linearised"``: a nonlinear plant whose reference is designed on its
            linearisation.
        make_problem: ``make_problem(**kwargs)`` -> the ``LQProblem`` without building an
            env; None: ``make_env(**kwargs).unwrapped.problem``.
        make_vector_env: ``make_vector_env(num_envs=..., **kwargs)`` -> a natively batched
            ``gymnasium.vector.VectorEnv`` (a ``LinearQuadraticVectorEnv``); None: training
            steps ``n_envs`` single envs (SB3's ``DummyVecEnv``) and evaluation single envs.
        reference_policy: ``reference_policy(env)`` -> the policy regret is measured against
            (SB3's ``predict``); None: the Riccati policy of the problem (``LQR``, or ``LQG`` on
            outputs).
        description: One line for ``lqbench list-envs``.
    """

    id: str
    make_env: Callable[..., gym.Env]
    reference: ReferenceKind = "exact"
    make_problem: Callable[..., LQProblem] | None = None
    make_vector_env: Callable[..., gym.vector.VectorEnv] | None = None
    reference_policy: Callable[[gym.Env], Any] | None = None
    description: str = ""

    def __post_init__(self) -> None:
        match = _ID.match(self.id) if isinstance(self.id, str) else None
        if match is None or match["module"]:
            raise ValueError(
                f"PlantRecord id must look like 'namespace/Name-v0'; found {self.id!r}"
            )
        if self.reference not in REFERENCE_KINDS:
            raise ValueError(
                f"PlantRecord reference of {self.id} must be one of {list(REFERENCE_KINDS)}; "
                f"found {self.reference!r}"
            )
        for name in ("make_env", "make_problem", "make_vector_env", "reference_policy"):
            value = getattr(self, name)
            if value is not None and not callable(value):
                raise TypeError(
                    f"PlantRecord {name} of {self.id} must be callable; found "
                    f"{type(value).__name__}"
                )

    @property
    def name(self) -> str:
        """The id without its version, e.g. ``lqbench/CartPole-PO``."""
        return self.id.rsplit("-v", 1)[0]

    @property
    def version(self) -> int:
        """The id's version number."""
        return int(self.id.rsplit("-v", 1)[1])

    def problem(self, **kwargs: Any) -> LQProblem:
        """The task's ``LQProblem`` for ``gym.make`` keyword arguments ``kwargs``."""
        if self.make_problem is not None:
            return self.make_problem(**kwargs)
        env = self.make_env(**kwargs)
        try:
            return env.unwrapped.problem
        finally:
            env.close()


#: Every registered record by id.
RECORDS: dict[str, PlantRecord] = {}


def register_plant(record: PlantRecord, *, entry_point: str | None = None, **spec: Any) -> None:
    """Register a task with lqbench and Gymnasium.

    Registering an id again (a module imported twice) keeps Gymnasium's first entry and
    replaces the record.

    Args:
        record: The task.
        entry_point: Gymnasium entry point to register instead of ``record.make_env`` (a
            ``"module:function"`` string keeps the env spec picklable); ``spec`` holds further
            ``gymnasium.register`` arguments (``kwargs``, ``vector_entry_point``, ...).

    Raises:
        TypeError: If ``record`` is not a ``PlantRecord``.
    """
    if not isinstance(record, PlantRecord):
        raise TypeError(f"record must be a PlantRecord; found {type(record).__name__}")
    RECORDS[record.id] = record
    if record.id not in gym.registry:
        if record.make_vector_env is not None:
            spec.setdefault("vector_entry_point", record.make_vector_env)
        gym.register(id=record.id, entry_point=entry_point or record.make_env, **spec)


def plant_record(env_id: str) -> PlantRecord:
    """The record of a registered id.

    A ``module:`` prefix (Gymnasium's ``gym.make("module:id")``) imports the module first, which
    registers its plants. An id of an older version of a registered task (e.g. results stored
    before a version bump) gives the current version's record, whose reference kind still
    applies.

    Raises:
        ValueError: Unknown id, naming the closest registered one.
    """
    match = _ID.match(env_id) if isinstance(env_id, str) else None
    if match is None:
        raise ValueError(f"env id must look like 'namespace/Name-v0'; found {env_id!r}")
    if match["module"]:
        importlib.import_module(match["module"])
    bare = f"{match['name']}-v{match['version']}"
    if bare in RECORDS:
        return RECORDS[bare]
    versions = [r for r in RECORDS.values() if r.name == match["name"]]
    if versions:
        return max(versions, key=lambda r: r.version)
    close = difflib.get_close_matches(bare, list(RECORDS), n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    raise ValueError(f"no lqbench task is registered as {env_id!r}{hint}")


def env_record(env: Any) -> PlantRecord | None:
    """The record of an env made by ``gym.make`` (through wrappers), or None when it was built
    directly or its id is not an lqbench task."""
    spec = getattr(getattr(env, "unwrapped", env), "spec", None) or getattr(env, "spec", None)
    if spec is None:
        return None
    try:
        return plant_record(spec.id)
    except ValueError:
        return None


def reference_kind(env: Any) -> ReferenceKind:
    """The reference kind of an env: its record's, else ``"bound"`` for a constrained problem
    (saturated, or with input or state constraints) and ``"exact"`` otherwise."""
    record = env_record(env)
    if record is not None:
        return record.reference
    problem = getattr(getattr(env, "unwrapped", env), "problem", None)
    return "bound" if getattr(problem, "constrained", False) else "exact"


#: Significant digits of the numbers a task fingerprint hashes: coarse enough that another
#: machine's rounding (about 1e-15 relative) almost never crosses a rounding boundary (about
#: 1e-7 per number), fine enough that any real change of a plant shows.
FINGERPRINT_DIGITS = 8


def _rounded(value: Any) -> Any:
    """Numbers (arrays too) as integer multiples of one quantum per array, about
    ``FINGERPRINT_DIGITS`` significant digits of its largest entry: ``10 ** (round(log10(s))
    - FINGERPRINT_DIGITS)`` for ``s = max |x|``.

    Each entry is rounded on the scale of its array, not of itself: an entry at rounding level
    (``1e-19`` beside entries of order 1, where exact arithmetic gives 0) differs between BLAS
    kernels in every digit, so digits of its own would make the hash machine-dependent.
    ``round`` puts the quantum's decade boundary at ``s = 10 ** (k + 1/2)``, away from the
    round numbers (1, 10) that a largest entry often is up to rounding.
    """
    array = np.asarray(value, dtype=np.float64)
    finite = array[np.isfinite(array)]
    scale = float(np.max(np.abs(finite))) if finite.size else 0.0
    if scale == 0.0:
        values = [repr(float(x)) if not np.isfinite(x) else "0" for x in array.ravel()]
        return {"shape": list(array.shape), "values": values}
    exponent = round(math.log10(scale)) - FINGERPRINT_DIGITS
    steps = np.rint(np.where(np.isfinite(array), array, 0.0) / 10.0**exponent)
    values = [
        str(int(q)) if np.isfinite(x) else repr(float(x))
        for q, x in zip(steps.ravel(), array.ravel(), strict=True)
    ]
    return {"shape": list(array.shape), "quantum": f"1e{exponent}", "values": values}


def _rounded_set(P: Any) -> Any:
    """A polytope's rows ``H`` and ``h`` rounded like every other number (None: no set)."""
    return None if P is None else {"H": _rounded(P.H), "h": _rounded(P.h)}


def _rounded_prior(prior: Any) -> dict[str, Any]:
    """A hidden-model task's prior, numbers rounded (None entries stay None)."""
    return {name: None if value is None else _rounded(value) for name, value in vars(prior).items()}


@functools.lru_cache(maxsize=256)
def _fingerprint(env_id: str, kwargs_json: str) -> str:
    env = gym.make(env_id, **json.loads(kwargs_json))
    try:
        base = env.unwrapped
        pb = base.problem
        content = {
            "env": f"{type(base).__module__}.{type(base).__qualname__}",
            "reference": reference_kind(env),
            "observe": getattr(base, "observe", None),
            "time_aware": getattr(base, "time_aware", None),
            "problem": {
                name: _rounded(getattr(pb, name))
                for name in ("A", "B", "Q", "R", "N", "W", "C", "V", "x0_mean", "x0_cov")
            },
            "Qf": "infinite" if pb.infinite_horizon else _rounded(pb.Qf),
            "horizon": pb.horizon,
            "u_scale": _rounded(pb.u_scale),
            "saturate": bool(pb.saturate),
            "dt": _rounded(pb.dt),
        }
        if pb.constraints is not None:  # absent on unconstrained tasks: their hashes stay
            content["constraints"] = {
                "input_set": _rounded_set(pb.input_set),
                "state_set": _rounded_set(pb.state_set),
                "state_penalty": None if pb.state_penalty is None else _rounded(pb.state_penalty),
                "reject_inputs": bool(pb.constraints.reject_inputs),
            }
        if getattr(base, "model", "given") == "hidden":  # absent on given models: hashes stay
            content["model"] = {"hidden": True, "prior": _rounded_prior(base.task.prior)}
    finally:
        env.close()
    return hashlib.sha256(json.dumps(content, sort_keys=True).encode()).hexdigest()[:16]


def task_fingerprint(env_id: str, **kwargs: Any) -> str:
    """A content hash of the task ``gym.make(env_id, **kwargs)`` builds: its matrices, noise,
    initial distribution, horizon, terminal weight, input box and saturation, stated
    constraints (the input and state sets' rows, the state penalty and the reject flag, where
    the task has ``constraints``), a hidden model's prior (where the model is hidden),
    observation and reference kind (numbers to
    ``FINGERPRINT_DIGITS`` significant digits, so that the same task hashes the same on every
    machine). A run store keys results on it, so a changed plant
    never keeps results computed on the old one.

    Raises:
        gymnasium.error.Error, TypeError, ValueError: The env cannot be built.
    """
    return _fingerprint(env_id, json.dumps(kwargs, sort_keys=True))


def _choose(kind: str, value: Any, valid: list[str]) -> str:
    if isinstance(value, str) and value in valid:
        return value
    close = difflib.get_close_matches(str(value), valid, n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    raise ValueError(f"unknown {kind} {value!r}{hint}; valid {kind}s: {valid}")


def make_task(plant: str, variant: str = "nominal", **plant_kwargs: Any) -> LQProblem:
    """The ``LQProblem`` of a catalogue plant in one of the task variants.

    A task is built once per process for each (plant, variant, keyword arguments) whose
    arguments are hashable, and the same problem is returned after: an ``LQProblem`` is
    frozen and its arrays are read-only, so sharing it is safe (and a config that names a
    task for many methods does not redo its discretisations and Riccati solutions).

    * ``"nominal"``: the plant function's problem as it is.
    * ``"finite"``: ``Qf = FINITE_QF_FACTOR * P_inf`` (a real terminal weight, so the optimal
      gains vary near the end); episodes terminate and charge ``x_T' Qf x_T``.
    * ``"po"``: the plant's sensors (``measure_outputs=True``: ``C`` and ``V > 0`` in the plant's
      docstring); the optimum is the LQG one.
    * ``"sat"``: ``saturate=True`` with ``u_scale = saturated_box(pb, SAT_MULTIPLE[plant])``:
      the tightest box (in RMS sizes of each optimal input) from which the clipped LQR does
      not lose the plant. Stable plants get one RMS size, so the optimal unconstrained policy
      leaves the box on many steps; unstable ones a wider box. The Riccati cost
      (``optimal_cost``) is then only a lower bound on any admissible policy's cost.
    * ``"det"``: the ``"sat"`` task (same box) with ``W = 0``: deterministic dynamics from a
      random ``x0``, where a constrained optimum is computable exactly. A plant that starts
      at rest (ShearBuilding) starts from its noisy optimal closed loop's stationary
      covariance instead (``stationary_covariance``), else it would never move.
    * ``"box"`` (``BOX_PLANTS`` only): the ``"sat"`` task, noise kept, with the plant's
      physical limit. Quadrotor: the rotors only push, total thrust ``m g + delta T >= 0``,
      i.e. ``u_min = -m g`` on ``delta T`` (mass and gravity as the plant was built; inside
      the default ``-Sat`` thrust box of 0.53 N against ``m g = 4.9 N`` this row never binds),
      and the ground, ``p_z >= -z_g`` below the hover point. CartPole: the track,
      ``|p| <= p_max``; ShearBuilding: the inter-storey drifts, ``|q_i - q_{i-1}| <= d`` (a
      polytope ``G x <= g``). ``z_g``, ``p_max`` and ``d`` are
      ``BOX_MULTIPLE`` times the largest episode-RMS size of the constrained quantities under
      the optimal closed loop (``closed_loop_rms``, from ``x0`` with the noise), so the origin
      is well inside and the clipped LQR crosses the bound in about 30% of episodes. The
      state set is soft: the stage cost carries the exact penalty
      ``rho sum_i max(0, (G x - g)_i)`` with ``rho`` the optimal value's slope at the
      cheapest boundary point (``exact_penalty_scale``).

    Args:
        plant: A key of ``PLANTS``.
        variant: A key of ``VARIANTS`` (``PLANT_VARIANTS[plant]``).
        **plant_kwargs: Keyword arguments of the plant function (unknown ones raise
            ``TypeError``; invalid ones ``ValueError``).

    Raises:
        ValueError: Unknown plant or variant (listing the valid ones), or an invalid plant argument.
    """
    plant = _choose("plant", plant, sorted(PLANTS))
    variant = _choose_variant(plant, variant)
    # the type is part of the key: 1, 1.0 and True hash alike, and a plant may refuse one
    items = tuple((name, type(value), value) for name, value in sorted(plant_kwargs.items()))
    try:
        hash(items)
    except TypeError:  # an unhashable argument (a list, an array): built each time
        return _build_task(plant, variant, plant_kwargs)
    return _task(plant, variant, items)


@functools.lru_cache(maxsize=256)
def _task(plant: str, variant: str, items: tuple[tuple[str, type, Any], ...]) -> LQProblem:
    return _build_task(plant, variant, {name: value for name, _, value in items})


def _build_task(plant: str, variant: str, plant_kwargs: dict[str, Any]) -> LQProblem:
    factory = PLANTS[plant]
    check_plant_arguments(plant, factory, plant_kwargs)
    if variant == "po":
        return factory(measure_outputs=True, **plant_kwargs)
    pb = factory(**plant_kwargs)
    if variant == "finite":
        return pb.replace(Qf=FINITE_QF_FACTOR * pb.terminal_weight, name=f"{pb.name}-Finite")
    if variant in BOUND_VARIANTS:
        box = saturated_box(pb, SAT_MULTIPLE[plant])
        sat = pb.replace(saturate=True, u_scale=box, name=f"{pb.name}-Sat")
        if variant == "det":
            return deterministic_task(sat, f"{pb.name}-Det")
        if variant == "box":
            return box_task(plant, sat, factory, plant_kwargs, f"{pb.name}-Box")
        return sat
    return pb


def _choose_variant(plant: str, variant: Any) -> str:
    variant = _choose("variant", variant, list(VARIANTS))
    if variant not in PLANT_VARIANTS[plant]:
        raise ValueError(
            f"plant {plant} has no {variant!r} variant; its variants: {list(PLANT_VARIANTS[plant])}"
            f" (the 'box' variant exists for {list(BOX_PLANTS)})"
        )
    return variant


def _env_options(
    variant: str,
    observe: Observe | None,
    time_aware: bool | None,
    large_action: float | None,
    model: str,
    prior: Mapping[str, Any] | None,
) -> dict:
    return {
        "observe": observe,
        "time_aware": variant == "finite" if time_aware is None else time_aware,
        "large_action": large_action,
        "model": model,
        "prior": prior,
    }


def make_plant_env(
    plant: str,
    variant: str = "nominal",
    *,
    observe: Observe | None = None,
    time_aware: bool | None = None,
    large_action: float | None = LARGE_ACTION,
    model: str = "given",
    prior: Mapping[str, Any] | None = None,
    **plant_kwargs: Any,
) -> LinearQuadraticEnv:
    """The env of a catalogue task (the entry point of every registered id).

    Args:
        plant: A key of ``PLANTS``. variant: A key of ``VARIANTS``.
        observe: ``"state"`` or ``"output"``; default ``"output"`` on the ``"po"`` variant,
            ``"state"`` otherwise.
        time_aware: Append ``k / T`` to the observation; default True on ``"finite"`` only.
        large_action: ``|a|`` above which a step reports ``info["large_action"]`` (None: never).
        model, prior: What a controller built from the env reads (``LinearQuadraticEnv``):
            ``"given"`` the problem, ``"hidden"`` its ``HiddenModel`` with the ``prior``.
        **plant_kwargs: Keyword arguments of the plant function.

    Raises:
        ValueError: Unknown plant or variant, listing the valid choices.
    """
    problem = make_task(plant, variant, **plant_kwargs)
    options = _env_options(variant, observe, time_aware, large_action, model, prior)
    return LinearQuadraticEnv(problem, **options)


def make_plant_vector_env(
    plant: str,
    variant: str = "nominal",
    *,
    num_envs: int = 1,
    observe: Observe | None = None,
    time_aware: bool | None = None,
    autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
    large_action: float | None = LARGE_ACTION,
    model: str = "given",
    prior: Mapping[str, Any] | None = None,
    **plant_kwargs: Any,
) -> LinearQuadraticVectorEnv:
    """The natively batched vector env of a catalogue task (every id's ``vector_entry_point``).

    ``gym.make_vec(id, num_envs)`` calls it; arguments as ``make_plant_env`` plus ``num_envs``
    and ``autoreset_mode`` (``NEXT_STEP`` or ``SAME_STEP``).
    """
    problem = make_task(plant, variant, **plant_kwargs)
    return LinearQuadraticVectorEnv(
        problem,
        num_envs,
        autoreset_mode=autoreset_mode,
        **_env_options(variant, observe, time_aware, large_action, model, prior),
    )


def env_id(plant: str, variant: str = "nominal") -> str:
    """The registered id of a catalogue plant and variant, e.g. ``lqbench/CartPole-PO-v1``."""
    plant = _choose("plant", plant, sorted(PLANTS))
    suffix = VARIANTS[_choose_variant(plant, variant)]
    return f"lqbench/{plant}{suffix}-v{PLANT_VERSIONS[plant]}"


def plant_family(env_id: str) -> str:
    """The plant family of a task id: the id without its ``module:`` prefix, its variant suffix
    (``FAMILY_SUFFIXES``) and its version, e.g. ``lqbench/CartPole`` for ``lqbench/CartPole-v1``,
    ``-Sat-v1``, ``-PO-v1``, ``-Finite-v1``, ``-Det-v1`` and ``-Box-v1``.

    Tasks of one family share the plant and differ in the task built around it, so
    hyperparameters tuned on one of them transfer to the others
    (``lqbench.experiments.tuning``).

    Raises:
        ValueError: ``env_id`` does not look like ``[module:]namespace/Name-v<k>``.
    """
    match = _ID.match(env_id) if isinstance(env_id, str) else None
    if match is None:
        raise ValueError(
            f"plant_family: env_id: expected 'namespace/Name-v0' (optionally 'module:' first); "
            f"found {env_id!r}"
        )
    name = match["name"]
    for suffix in FAMILY_SUFFIXES:
        plant = name.removesuffix(suffix)
        if suffix and plant != name and not plant.endswith("/"):
            return plant
    return name


def env_ids(namespace: str | None = "lqbench") -> list[str]:
    """The registered task ids of a namespace: by default the catalogue's (``lqbench/...``);
    ``None`` for every task with a record, those of other modules included."""
    if namespace is None:
        return sorted(RECORDS)
    return sorted(i for i in RECORDS if i.startswith(f"{namespace}/"))


def register_envs() -> None:
    """Register every catalogue plant in every variant (idempotent)."""
    for plant in PLANTS:
        for variant in PLANT_VARIANTS[plant]:
            register_plant(
                PlantRecord(
                    id=env_id(plant, variant),
                    make_env=functools.partial(make_plant_env, plant, variant),
                    reference="bound" if variant in BOUND_VARIANTS else "exact",
                    make_problem=functools.partial(make_task, plant, variant),
                    make_vector_env=functools.partial(make_plant_vector_env, plant, variant),
                ),
                # string entry points with the plant as keywords: picklable specs, as before
                entry_point="lqbench.envs.registration:make_plant_env",
                vector_entry_point="lqbench.envs.registration:make_plant_vector_env",
                kwargs={"plant": plant, "variant": variant},
                disable_env_checker=False,
            )
