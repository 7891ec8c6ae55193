"""Registered env ids ``lqbench/<Plant>-v0``: one table, one factory."""

from __future__ import annotations

import difflib
from typing import Any

import gymnasium as gym

from lqbench.envs.linear_env import LinearQuadraticEnv
from lqbench.envs.plants import PLANTS


def make_plant_env(
    plant: str, *, time_aware: bool = False, **plant_kwargs: Any
) -> LinearQuadraticEnv:
    """Build the env of a catalogue plant.

    Args:
        plant: A key of ``lqbench.envs.plants.PLANTS``.
        time_aware: Append ``k / T`` to the observation.
        **plant_kwargs: Keyword arguments of the plant function (unknown ones raise
            ``TypeError`` there).

    Raises:
        ValueError: For an unknown plant, listing the valid names.
    """
    if plant not in PLANTS:
        close = difflib.get_close_matches(plant, PLANTS, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ValueError(f"unknown plant {plant!r}{hint}; valid plants: {sorted(PLANTS)}")
    return LinearQuadraticEnv(PLANTS[plant](**plant_kwargs), time_aware=time_aware)


def env_ids() -> list[str]:
    """Every registered lqbench env id."""
    return sorted(i for i in gym.registry if i.startswith("lqbench/"))


def register_envs() -> None:
    """Register every catalogue plant (idempotent)."""
    for plant in PLANTS:
        env_id = f"lqbench/{plant}-v0"
        if env_id not in gym.registry:
            gym.register(
                id=env_id,
                entry_point="lqbench.envs.registration:make_plant_env",
                kwargs={"plant": plant},
                disable_env_checker=False,
            )
