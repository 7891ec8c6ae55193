"""Shared fixtures: small problems with known structure."""

from __future__ import annotations

import pytest

from lqbench.envs import LQProblem, double_integrator


@pytest.fixture
def di() -> LQProblem:
    """The double integrator with its default cost and noise."""
    return double_integrator()
