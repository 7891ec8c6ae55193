"""Registered env ids and the factories behind them: ``make_task``, ``make_plant_env``.

Ids are ``lqbench/<Plant><suffix>-v0`` for every plant of ``PLANTS`` and every variant of
``VARIANTS``:

| variant     | suffix    | task                                                                |
|-------------|-----------|---------------------------------------------------------------------|
| `"nominal"` |           | noisy, infinite horizon (episodes truncate), unsaturated            |
| `"finite"`  | `-Finite` | terminal weight ``FINITE_QF_FACTOR * P_inf``, time-aware observation |
| `"po"`      | `-PO`     | partially observed: ``y = C x + v`` from the plant's sensors         |
| `"sat"`     | `-Sat`    | inputs clipped to the tightest box the clipped LQR recovers from    |
"""

from __future__ import annotations

import difflib
from typing import Any

import gymnasium as gym

from lqbench.envs.linear_env import LinearQuadraticEnv, Observe
from lqbench.envs.plants import PLANTS, saturated_box
from lqbench.envs.problem import LQProblem
from lqbench.envs.vector_env import AutoresetMode, LinearQuadraticVectorEnv

#: Variant name -> id suffix.
VARIANTS = {"nominal": "", "finite": "-Finite", "po": "-PO", "sat": "-Sat"}
#: Terminal weight of the finite-horizon variant, relative to the infinite-horizon value P_inf.
FINITE_QF_FACTOR = 0.5
#: Input box of the saturated variant, in episode-RMS sizes of each optimal input
#: (``saturated_box``): the smallest of 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8 with which the clipped
#: LQR loses none of 20 000 design episodes (cost above ``SAT_LOST_FACTOR`` times the optimum's
#: mean), for the plant's default arguments; ``benchmarks/sat_boxes.py`` recomputes the table.
#: A bounded input cannot bring an unstable plant back from far out, so those need a wider box.
SAT_MULTIPLE = {
    "DoubleIntegrator": 2.0,
    "MassSpringDamper": 1.0,
    "MassSpringDamper6": 1.0,
    "GraphLaplacian": 2.5,
    "CartPole": 8.0,
    "Quadrotor": 3.0,
    "Spacecraft": 1.0,
    "ShearBuilding": 1.0,
    "Random": 4.0,
}


def _choose(kind: str, value: Any, valid: list[str]) -> str:
    if isinstance(value, str) and value in valid:
        return value
    close = difflib.get_close_matches(str(value), valid, n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    raise ValueError(f"unknown {kind} {value!r}{hint}; valid {kind}s: {valid}")


def make_task(plant: str, variant: str = "nominal", **plant_kwargs: Any) -> LQProblem:
    """The ``LQProblem`` of a catalogue plant in one of the task variants.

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

    Args:
        plant: A key of ``PLANTS``.
        variant: A key of ``VARIANTS``.
        **plant_kwargs: Keyword arguments of the plant function (unknown ones raise
            ``TypeError``; invalid ones ``ValueError``).

    Raises:
        ValueError: Unknown plant or variant (listing the valid ones), or an invalid plant argument.
    """
    plant = _choose("plant", plant, sorted(PLANTS))
    variant = _choose("variant", variant, list(VARIANTS))
    factory = PLANTS[plant]
    if variant == "po":
        return factory(measure_outputs=True, **plant_kwargs)
    pb = factory(**plant_kwargs)
    if variant == "finite":
        return pb.replace(Qf=FINITE_QF_FACTOR * pb.terminal_weight, name=f"{pb.name}-Finite")
    if variant == "sat":
        box = saturated_box(pb, SAT_MULTIPLE[plant])
        return pb.replace(saturate=True, u_scale=box, name=f"{pb.name}-Sat")
    return pb


def _env_options(variant: str, observe: Observe | None, time_aware: bool | None) -> dict:
    return {
        "observe": observe,
        "time_aware": variant == "finite" if time_aware is None else time_aware,
    }


def make_plant_env(
    plant: str,
    variant: str = "nominal",
    *,
    observe: Observe | None = None,
    time_aware: bool | None = None,
    **plant_kwargs: Any,
) -> LinearQuadraticEnv:
    """The env of a catalogue task (the entry point of every registered id).

    Args:
        plant: A key of ``PLANTS``. variant: A key of ``VARIANTS``.
        observe: ``"state"`` or ``"output"``; default ``"output"`` on the ``"po"`` variant,
            ``"state"`` otherwise.
        time_aware: Append ``k / T`` to the observation; default True on ``"finite"`` only.
        **plant_kwargs: Keyword arguments of the plant function.

    Raises:
        ValueError: Unknown plant or variant, listing the valid choices.
    """
    problem = make_task(plant, variant, **plant_kwargs)
    return LinearQuadraticEnv(problem, **_env_options(variant, observe, time_aware))


def make_plant_vector_env(
    plant: str,
    variant: str = "nominal",
    *,
    num_envs: int = 1,
    observe: Observe | None = None,
    time_aware: bool | None = None,
    autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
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
        **_env_options(variant, observe, time_aware),
    )


def env_id(plant: str, variant: str = "nominal") -> str:
    """The registered id of a plant and variant, e.g. ``lqbench/CartPole-PO-v0``."""
    plant = _choose("plant", plant, sorted(PLANTS))
    return f"lqbench/{plant}{VARIANTS[_choose('variant', variant, list(VARIANTS))]}-v0"


def env_ids() -> list[str]:
    """Every registered lqbench env id."""
    return sorted(i for i in gym.registry if i.startswith("lqbench/"))


def register_envs() -> None:
    """Register every plant in every variant (idempotent)."""
    for plant in PLANTS:
        for variant in VARIANTS:
            name = env_id(plant, variant)
            if name not in gym.registry:
                gym.register(
                    id=name,
                    entry_point="lqbench.envs.registration:make_plant_env",
                    vector_entry_point="lqbench.envs.registration:make_plant_vector_env",
                    kwargs={"plant": plant, "variant": variant},
                    disable_env_checker=False,
                )
