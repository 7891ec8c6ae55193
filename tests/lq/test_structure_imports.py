"""The mathematics package stands alone, and no lqbench module needs another imported first."""

from __future__ import annotations

import pkgutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import lqbench.controllers
import lqbench.envs
import lqbench.experiments
import lqbench.lq
from lqbench.controllers import linear_policy_cost
from lqbench.envs import mass_spring_damper
from lqbench.lq.linalg import MARGINAL_RTOL, is_strictly_stable

PACKAGES = (lqbench.lq, lqbench.envs, lqbench.controllers, lqbench.experiments)
MODULES = sorted(
    info.name
    for package in PACKAGES
    for info in pkgutil.walk_packages(package.__path__, prefix=package.__name__ + ".")
) + [package.__name__ for package in PACKAGES]


def _import_alone(module: str) -> tuple[str, int, str]:
    result = subprocess.run(
        [sys.executable, "-c", f"import {module}"], capture_output=True, text=True, check=False
    )
    return module, result.returncode, result.stderr[-2000:]


def test_every_module_imports_alone():
    """A module that imports only because another was imported first hides a cycle. Each
    module is imported in a fresh interpreter (a few at a time)."""
    with ThreadPoolExecutor(max_workers=4) as pool:
        failed = [r for r in pool.map(_import_alone, MODULES) if r[1] != 0]
    assert not failed, failed
    assert len(MODULES) > 30  # every module of the four packages was found


def test_the_mathematics_imports_no_other_lqbench_package():
    code = (
        "import sys, lqbench.lq, pkgutil, importlib\n"
        "for m in pkgutil.walk_packages(lqbench.lq.__path__, 'lqbench.lq.'):\n"
        "    importlib.import_module(m.name)\n"
        "bad = [m for m in sys.modules if m.startswith('lqbench.')\n"
        "       and not m.startswith('lqbench.lq')]\n"
        "print(bad)\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "[]"


def test_marginal_stability_is_decided_by_structure_not_by_the_last_bit():
    """The undamped mass-spring chain has rho(A) = 1 exactly; a computed radius of 1 - 1e-16 or
    1 + 1e-16 (another machine's rounding) must give the same answer: infinite cost for u = 0
    on the infinite task. A loop stable by a clear margin keeps its finite cost."""
    pb = mass_spring_damper(damping=0.0)
    rho = np.max(np.abs(np.linalg.eigvals(pb.A)))
    assert abs(rho - 1.0) < 1e-12
    zero = np.zeros((pb.m, pb.n))
    assert linear_policy_cost(pb, zero) == np.inf
    for factor in (1 - 4e-16, 1 + 4e-16):
        assert not is_strictly_stable(factor * pb.A)[0]
    assert is_strictly_stable((1 - 100 * MARGINAL_RTOL) * pb.A)[0]
    assert np.isfinite(linear_policy_cost(pb.replace(A=(1 - 1e-4) * pb.A), zero))
