"""The unstable graph-Laplacian system of the LQR sample-complexity literature."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import sensors, with_nominal_u_scale
from lqbench.envs.problem import LQProblem


def graph_laplacian(
    *,
    state_weight: float = 1e-3,
    noise: float = 1.0,
    horizon: int = 200,
    u_scale: float | None = None,
    measure_outputs: bool = False,
    output_noise: float = 0.1,
) -> LQProblem:
    r"""Three coupled, slightly unstable nodes with one input each; discrete by definition.

    Dean, Mania, Matni, Recht & Tu, *On the Sample Complexity of the Linear Quadratic
    Regulator* (Foundations of Computational Mathematics, 2020), section 6, also Recht,
    *A Tour of Reinforcement Learning* (2019): a graph with three nodes on a line whose
    dynamics are marginally unstable, each node driven by its own input,

    .. math::
        A = \begin{bmatrix}1.01 & 0.01 & 0\\ 0.01 & 1.01 & 0.01\\ 0 & 0.01 & 1.01\end{bmatrix},
        \quad B = I,\quad Q = 10^{-3} I,\quad R = I,\quad W = I,

    ``dt = 1`` (one step; the model has no physical time unit), ``x0 ~ N(0, I)``. The small
    state weight makes the optimal controller cheap and slow, which is what makes the problem hard
    to learn.

    Args:
        state_weight: The ``10^-3`` in Q.
        noise: Process-noise variance of each node (``W = noise * I``).
        horizon: Episode length in steps.
        u_scale: Input for action 1; default from ``with_nominal_u_scale``.
        measure_outputs: Observe the two end nodes (``C = [e1, e3]'``) with sensor noise.
        output_noise: Standard deviation of each sensor.

    Returns:
        The infinite-horizon task.
    """
    A = np.array([[1.01, 0.01, 0.0], [0.01, 1.01, 0.01], [0.0, 0.01, 1.01]])
    pb = LQProblem(
        A,
        np.eye(3),
        state_weight * np.eye(3),
        np.eye(3),
        W=noise * np.eye(3),
        horizon=horizon,
        dt=1.0,
        name="GraphLaplacian",
        **(sensors([0, 2], 3, output_noise) if measure_outputs else {}),
    )
    return with_nominal_u_scale(pb, u_scale)
