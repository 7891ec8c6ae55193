"""Which registered tasks a cross-task test applies to."""

from __future__ import annotations

import pytest

from lqbench.envs import plant_record


def is_mujoco(env_id: str) -> bool:
    """Whether ``env_id`` is a nonlinear MuJoCo task (reference kind ``"linearised"``)."""
    return plant_record(env_id).reference == "linearised"


def skip_mujoco(env_id: str, reason: str) -> None:
    """Skip the running test on a MuJoCo task, saying why it does not apply there."""
    if is_mujoco(env_id):
        pytest.skip(f"{env_id} is a nonlinear MuJoCo task: {reason}")
