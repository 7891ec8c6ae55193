"""Double integrator: a unit point mass pushed by a force along a line."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import sensors
from lqbench.envs.problem import LQProblem


def double_integrator(
    *,
    dt: float = 0.1,
    mass: float = 1.0,
    position_weight: float = 1.0,
    velocity_weight: float = 1.0,
    force_weight: float = 1.0,
    force_noise: float = 0.1,
    horizon: int = 200,
    u_scale: float = 5.0,
    measure_outputs: bool = False,
    position_noise: float = 0.01,
) -> LQProblem:
    r"""A point mass on a frictionless line, sampled exactly under zero-order hold.

    The textbook first example of LQR (e.g. Anderson & Moore, *Optimal Control*, 1990):
    state ``x = (position [m], velocity [m/s])``, input force ``u [N]``,

    .. math::
        \dot p = v,\qquad m \dot v = u + \xi,\qquad
        \text{cost rate } q_p p^2 + q_v v^2 + r u^2,

    with white force noise ``xi`` of intensity ``force_noise`` [N^2 s]. The discrete problem
    (cost, cross term and noise) comes from ``LQProblem.from_continuous``, so ``J`` is in
    cost-seconds and the discrete optimum is the exact sampled-data optimum.

    Args:
        dt: Sample time [s].
        mass: Mass [kg].
        position_weight: ``q_p`` [1/(m^2 s)]. velocity_weight: ``q_v``. force_weight: ``r``.
        force_noise: Intensity of the white force disturbance [N^2 s].
        horizon: Episode length in steps (default 200, i.e. 20 s at dt = 0.1 s).
        u_scale: Force [N] applied for action 1.
        measure_outputs: Observe the position only, with sensor noise.
        position_noise: Standard deviation of the position sensor [m].

    Returns:
        The infinite-horizon task with ``x0 ~ N(0, I)``.
    """
    Ac = np.array([[0.0, 1.0], [0.0, 0.0]])
    Bc = np.array([[0.0], [1.0 / mass]])
    Wc = np.diag([0.0, force_noise / mass**2])
    return LQProblem.from_continuous(
        Ac,
        Bc,
        np.diag([position_weight, velocity_weight]),
        np.array([[force_weight]]),
        dt,
        Wc=Wc,
        horizon=horizon,
        u_scale=u_scale,
        name="DoubleIntegrator",
        **(sensors([0], 2, position_noise) if measure_outputs else {}),
    )
