"""Stability decided with a stated margin, the same on every machine."""

from __future__ import annotations

import numpy as np

from lqbench.controllers import linear_policy_cost
from lqbench.envs import mass_spring_damper
from lqbench.lq.linalg import MARGINAL_RTOL, is_strictly_stable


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
