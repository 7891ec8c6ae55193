"""Random linear systems with a prescribed open-loop spectral radius (seeded)."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import check_count, sensors, with_nominal_u_scale
from lqbench.envs.problem import LQProblem, ProblemError


def random_system(
    n: int = 4,
    m: int = 2,
    *,
    spectral_radius: float = 1.05,
    seed: int = 0,
    noise: float = 0.01,
    horizon: int = 200,
    u_scale: float | None = None,
    measure_outputs: bool = False,
    output_noise: float = 0.1,
) -> LQProblem:
    r"""A random discrete-time system, ``Q = I``, ``R = I``, ``W = noise * I``, ``x0 ~ N(0, I)``.

    ``A = rho * G / max|eig(G)|`` with ``G`` standard Gaussian (n, n), so the open-loop spectral
    radius is exactly ``spectral_radius`` (rho > 1: unstable, as in the random-system experiments of
    Dean et al. 2020 and Tu & Recht, *The gap between model-based and model-free methods on the
    linear quadratic regulator*, COLT 2019); ``B`` standard Gaussian (n, m) / sqrt(n). Everything is
    drawn from ``numpy.random.default_rng(seed)``, so the system is a pure function of its
    arguments; ``dt = 1`` (discrete by definition).

    Args:
        n: Number of states (>= 1). m: Number of inputs (>= 1).
        spectral_radius: ``max |eig(A)|`` (> 0).
        seed: Seed of the system draw (not of the episodes).
        noise: Process-noise variance per state.
        horizon: Episode length in steps.
        u_scale: Input for action 1; default from ``with_nominal_u_scale``.
        measure_outputs: Observe the first ``ceil(n / 2)`` states only, with sensor noise.
        output_noise: Standard deviation of each sensor.

    Returns:
        The infinite-horizon task.

    Raises:
        ProblemError: ``n < 1``, ``m < 1``, a non-positive spectral radius, or a draw that is not
            stabilisable (measure zero; try another seed).
    """
    n = check_count("n", n, "Random")
    m = check_count("m", m, "Random")
    rho = float(spectral_radius)
    if not np.isfinite(rho) or rho <= 0:
        raise ProblemError(f"spectral_radius of Random must be finite and > 0; found {rho!r}")
    rng = np.random.default_rng(seed)
    G = rng.standard_normal((n, n))
    A = rho * G / np.max(np.abs(np.linalg.eigvals(G)))
    B = rng.standard_normal((n, m)) / np.sqrt(n)
    pb = LQProblem(
        A,
        B,
        np.eye(n),
        np.eye(m),
        W=noise * np.eye(n),
        horizon=horizon,
        dt=1.0,
        name="Random",
        **(sensors(range((n + 1) // 2), n, output_noise) if measure_outputs else {}),
    )
    return with_nominal_u_scale(pb, u_scale)
