"""Random test problems (seeded)."""

from __future__ import annotations

import numpy as np

from lqbench.envs import LQProblem


def random_problem(seed: int, n: int = 4, m: int = 2, **kwargs) -> LQProblem:
    """A random stabilisable problem with a cross term and noise (seeded)."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) / np.sqrt(n) * 1.1
    B = rng.normal(size=(n, m))
    F = rng.normal(size=(n + m, n + m))
    M = F @ F.T + 0.1 * np.eye(n + m)
    G = rng.normal(size=(n, n))
    return LQProblem(
        A,
        B,
        M[:n, :n],
        M[n:, n:],
        N=M[:n, n:],
        W=0.1 * G @ G.T,
        x0_mean=rng.normal(size=n),
        x0_cov=np.eye(n) * 0.5,
        **kwargs,
    )
