"""The plant catalogue: each function returns a documented ``LQProblem``."""

from __future__ import annotations

from lqbench.envs.plants.double_integrator import double_integrator

#: Plant name -> factory. Registered env ids are built from this table.
PLANTS = {"DoubleIntegrator": double_integrator}

__all__ = ["PLANTS", "double_integrator"]
