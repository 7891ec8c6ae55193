"""Registered MuJoCo tasks and their linear twins.

Every MuJoCo plant of ``MUJOCO_PLANTS`` is registered as ``lqbench/<Plant><suffix>-v<N>``, a
nonlinear ``MuJoCoQuadraticEnv`` with reference kind ``"linearised"`` (reference: LQR, or LQG
on ``-PO``, designed on the linear twin) and its natively batched ``MuJoCoQuadraticVectorEnv``
(``gym.make_vec``), and its twin as the linear task
``lqbench/<Plant>Twin<suffix>-v<N>`` (a ``LinearQuadraticEnv`` on ``env.linearize()``, with its
exact optimum; ``"bound"`` on ``-Sat``):

| variant     | suffix    | task                                                                 |
|-------------|-----------|----------------------------------------------------------------------|
| `"nominal"` |           | noisy, infinite horizon (episodes truncate), unsaturated, spread 1    |
| `"finite"`  | `-Finite` | ``Qf = FINITE_QF_FACTOR * P_inf`` of the twin, time-aware observation |
| `"po"`      | `-PO`     | joint-position sensors only, ``y = dq[measured] + v``                 |
| `"sat"`     | `-Sat`    | actions clipped to the ``ctrlrange`` box                             |
| `"wide"`    | `-Wide`   | initial spread ``WIDE_SPREAD[plant]``: well into the nonlinear range  |

``-Sat`` is registered only for plants whose box the LQR reaches (``MUJOCO_VARIANTS``).
"""

from __future__ import annotations

import functools
from typing import Any

from lqbench.envs.linear_env import LARGE_ACTION, LinearQuadraticEnv
from lqbench.envs.mujoco_env import MuJoCoQuadraticEnv
from lqbench.envs.mujoco_vector_env import MuJoCoQuadraticVectorEnv
from lqbench.envs.plants.mujoco_plants import MUJOCO_PLANTS
from lqbench.envs.problem import LQProblem
from lqbench.envs.registration import (
    FINITE_QF_FACTOR,
    PlantRecord,
    _choose,
    register_plant,
)
from lqbench.envs.vector_env import AutoresetMode, LinearQuadraticVectorEnv

#: Variant -> id suffix of the MuJoCo tasks.
MUJOCO_SUFFIXES = {"nominal": "", "finite": "-Finite", "po": "-PO", "sat": "-Sat", "wide": "-Wide"}
#: The variants registered per plant. The Gymnasium pendulums have no ``-Sat``: their LQR
#: inputs stay far inside the ``ctrlrange`` (RMS 0.07 of +-3 and 0.07 of +-1), so the box would
#: never bind.
MUJOCO_VARIANTS = {
    "MuJoCoCartPole": ("nominal", "finite", "po", "sat", "wide"),
    "MuJoCoInvertedPendulum": ("nominal", "finite", "po", "wide"),
    "MuJoCoInvertedDoublePendulum": ("nominal", "finite", "po", "wide"),
    "MuJoCoHumanoid": ("nominal",),
}
#: Initial-state spread of the ``-Wide`` variant, chosen by measurement (200 episodes of the
#: twin's LQR, the excess paired with the twin's linear run on the same draws): the cart-pole
#: (poles start about 0.3 rad from upright) loses no episode and costs 15% +- 9% more than on
#: its twin, one step wider (8) it loses 5 of 200; the double pendulum (0.1 rad) loses 8 of
#: 200; InvertedPendulum's region (0.2 rad, Gymnasium's termination) leaves little nonlinear
#: range: at 0.08 rad its excess is 0.8% +- 0.5%, and wider starts begin outside the region.
WIDE_SPREAD = {
    "MuJoCoCartPole": 6.0,
    "MuJoCoInvertedPendulum": 8.0,
    "MuJoCoInvertedDoublePendulum": 10.0,
}
_PLANT_OF = {
    "MuJoCoCartPole": "MuJoCoCartPole",
    "MuJoCoInvertedPendulum": "InvertedPendulum",
    "MuJoCoInvertedDoublePendulum": "InvertedDoublePendulum",
    "MuJoCoHumanoid": "Humanoid",
}


#: Version of each MuJoCo plant's ids (its tasks' and its twins'). v1 of the humanoid stands
#: at an exact equilibrium (the stance ankle solved for, every residual force zero) and is
#: anchored to the floor; v0 stood at the tutorial's pose, whose unbalanced root torques made
#: the closed loop settle away from it.
MUJOCO_VERSIONS = {
    "MuJoCoCartPole": 0,
    "MuJoCoInvertedPendulum": 0,
    "MuJoCoInvertedDoublePendulum": 0,
    "MuJoCoHumanoid": 1,
}


def mujoco_id(plant: str, variant: str = "nominal", *, twin: bool = False) -> str:
    """The registered id of a MuJoCo task (``twin``: of its linear twin)."""
    plant = _choose("MuJoCo plant", plant, sorted(MUJOCO_VARIANTS))
    variant = _choose("variant", variant, list(MUJOCO_VARIANTS[plant]))
    version = MUJOCO_VERSIONS[plant]
    return f"lqbench/{plant}{'Twin' if twin else ''}{MUJOCO_SUFFIXES[variant]}-v{version}"


def _env_options(plant: str, variant: str, spread: float | None) -> dict[str, Any]:
    return {
        "observe": "output" if variant == "po" else "state",
        "spread": (WIDE_SPREAD[plant] if variant == "wide" else 1.0) if spread is None else spread,
        "finite_qf_factor": FINITE_QF_FACTOR if variant == "finite" else None,
        "saturate": variant == "sat",
        "time_aware": variant == "finite",
    }


def make_mujoco_env(
    plant: str,
    variant: str = "nominal",
    *,
    spread: float | None = None,
    large_action: float | None = LARGE_ACTION,
    frame_skip: int | None = None,
    timestep: float | None = None,
    integrator: str | None = None,
) -> MuJoCoQuadraticEnv:
    """The env of a MuJoCo task (the entry point of its registered id).

    Args:
        plant: A key of ``MUJOCO_VARIANTS``. variant: One of its variants.
        spread: Initial-state spread (multiple of the plant's ``x0_std``); default 1, or
            ``WIDE_SPREAD[plant]`` on ``-Wide``.
        large_action, frame_skip, timestep, integrator: As ``MuJoCoQuadraticEnv``.

    Raises:
        ValueError: Unknown plant or variant (listing the valid ones), or a bad argument.
    """
    name = mujoco_id(plant, variant).removeprefix("lqbench/").rsplit("-v", 1)[0]
    return MuJoCoQuadraticEnv(
        MUJOCO_PLANTS[_PLANT_OF[plant]](),
        **_env_options(plant, variant, spread),
        large_action=large_action,
        frame_skip=frame_skip,
        timestep=timestep,
        integrator=integrator,
        task_name=name,
    )


def make_mujoco_vector_env(
    plant: str,
    variant: str = "nominal",
    *,
    num_envs: int = 1,
    spread: float | None = None,
    autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
    nthread: int | None = None,
    large_action: float | None = LARGE_ACTION,
    frame_skip: int | None = None,
    timestep: float | None = None,
    integrator: str | None = None,
) -> MuJoCoQuadraticVectorEnv:
    """The natively batched vector env of a MuJoCo task (its ``vector_entry_point``):
    ``num_envs`` envs of ``make_mujoco_env(plant, variant, ...)`` stepped by one
    ``mujoco.rollout`` call on ``nthread`` threads (``MuJoCoQuadraticVectorEnv``).

    Raises:
        ValueError: Unknown plant or variant (listing the valid ones), or a bad argument.
    """
    name = mujoco_id(plant, variant).removeprefix("lqbench/").rsplit("-v", 1)[0]
    return MuJoCoQuadraticVectorEnv(
        MUJOCO_PLANTS[_PLANT_OF[plant]](),
        num_envs,
        autoreset_mode=autoreset_mode,
        nthread=nthread,
        **_env_options(plant, variant, spread),
        large_action=large_action,
        frame_skip=frame_skip,
        timestep=timestep,
        integrator=integrator,
        task_name=name,
    )


@functools.lru_cache(maxsize=64)
def _twin(plant: str, variant: str, spread: float | None) -> LQProblem:
    return make_mujoco_env(plant, variant, spread=spread).problem


def twin_problem(plant: str, variant: str = "nominal", *, spread: float | None = None) -> LQProblem:
    """The linear twin of a MuJoCo task (``env.unwrapped.linearize()``, cached)."""
    return _twin(plant, variant, spread)


def make_twin_env(
    plant: str,
    variant: str = "nominal",
    *,
    spread: float | None = None,
    large_action: float | None = LARGE_ACTION,
) -> LinearQuadraticEnv:
    """The linear task of a MuJoCo task's twin, observed as the MuJoCo task is."""
    options = _env_options(plant, variant, spread)
    return LinearQuadraticEnv(
        twin_problem(plant, variant, spread=spread),
        observe=options["observe"],
        time_aware=options["time_aware"],
        large_action=large_action,
    )


def make_twin_vector_env(
    plant: str,
    variant: str = "nominal",
    *,
    num_envs: int = 1,
    spread: float | None = None,
    autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
    large_action: float | None = LARGE_ACTION,
) -> LinearQuadraticVectorEnv:
    """The natively batched vector env of a twin task."""
    options = _env_options(plant, variant, spread)
    return LinearQuadraticVectorEnv(
        twin_problem(plant, variant, spread=spread),
        num_envs,
        autoreset_mode=autoreset_mode,
        observe=options["observe"],
        time_aware=options["time_aware"],
        large_action=large_action,
    )


def register_mujoco_envs() -> None:
    """Register every MuJoCo task and its twin (idempotent)."""
    module = "lqbench.envs.mujoco_registration"
    for plant, variants in MUJOCO_VARIANTS.items():
        for variant in variants:
            problem = functools.partial(twin_problem, plant, variant)
            register_plant(
                PlantRecord(
                    id=mujoco_id(plant, variant),
                    make_env=functools.partial(make_mujoco_env, plant, variant),
                    reference="linearised",
                    make_problem=problem,
                    make_vector_env=functools.partial(make_mujoco_vector_env, plant, variant),
                    description=f"{plant} (MuJoCo), {variant}; reference: LQ design on its twin",
                ),
                entry_point=f"{module}:make_mujoco_env",
                vector_entry_point=f"{module}:make_mujoco_vector_env",
                kwargs={"plant": plant, "variant": variant},
                disable_env_checker=False,
            )
            register_plant(
                PlantRecord(
                    id=mujoco_id(plant, variant, twin=True),
                    make_env=functools.partial(make_twin_env, plant, variant),
                    reference="bound" if variant == "sat" else "exact",
                    make_problem=problem,
                    make_vector_env=functools.partial(make_twin_vector_env, plant, variant),
                    description=f"linear twin of {mujoco_id(plant, variant)}",
                ),
                entry_point=f"{module}:make_twin_env",
                vector_entry_point=f"{module}:make_twin_vector_env",
                kwargs={"plant": plant, "variant": variant},
                disable_env_checker=False,
            )
