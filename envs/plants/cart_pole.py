"""Cart-pole linearised about the upright equilibrium."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import sensors, with_nominal_u_scale
from lqbench.envs.problem import LQProblem


def cart_pole(
    *,
    dt: float = 0.02,
    cart_mass: float = 1.0,
    pole_mass: float = 0.1,
    half_length: float = 0.5,
    gravity: float = 9.8,
    state_weights: tuple[float, float, float, float] = (1.0, 0.1, 10.0, 0.1),
    force_weight: float = 0.01,
    force_noise: float = 0.01,
    horizon: int = 250,
    u_scale: float | None = None,
    measure_outputs: bool = False,
    position_noise: float = 0.005,
    angle_noise: float = 0.005,
) -> LQProblem:
    r"""A pole balanced upright on a cart pushed by a horizontal force, linearised analytically.

    The equations of Barto, Sutton & Anderson (1983), as corrected by Florian, *Correct
    equations for the dynamics of the cart-pole system* (2007) and used by Gymnasium's
    ``CartPole`` (same default masses, half-length and ``dt``): a uniform pole of mass m and
    half-length l on a cart of mass M, frictionless. With ``mu = l (4/3 - m / (M + m))``,
    linearising about ``theta = 0`` (upright) gives, for force F,

    .. math::
        \ddot\theta = \frac{g\,\theta - F/(M+m)}{\mu},\qquad
        \ddot x = \frac{F}{M+m} - \frac{m l}{M+m}\,\ddot\theta.

    State ``(x [m], x_dot [m/s], theta [rad], theta_dot [rad/s])``, input F [N], cost rate
    ``x' diag(state_weights) x + force_weight F^2``, white force noise of intensity
    ``force_noise`` [N^2 s]; sampled exactly under zero-order hold. ``x0 ~ N(0, diag(0.05^2))``
    (Gymnasium starts uniformly in [-0.05, 0.05]).

    Args:
        dt: Sample time [s]. cart_mass: M [kg]. pole_mass: m [kg]. half_length: l [m].
        gravity: g [m/s^2].
        state_weights: Diagonal of the state weight rate.
        force_weight: Weight of F^2 [1/(N^2 s)].
        force_noise: Intensity of the white force noise [N^2 s].
        horizon: Episode length in steps (default 250, 5 s).
        u_scale: Force [N] for action 1; default from ``with_nominal_u_scale``.
        measure_outputs: Observe cart position and pole angle only, with sensor noise.
        position_noise: Standard deviation of the position sensor [m].
        angle_noise: Standard deviation of the angle sensor [rad].

    Returns:
        The infinite-horizon task.
    """
    total = cart_mass + pole_mass
    mu = half_length * (4.0 / 3.0 - pole_mass / total)
    k = pole_mass * half_length / total
    # rows: d/dt (x, x_dot, theta, theta_dot)
    Ac = np.array(
        [
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, -k * gravity / mu, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, gravity / mu, 0.0],
        ]
    )
    Bc = np.array([[0.0], [1.0 / total + k / (total * mu)], [0.0], [-1.0 / (total * mu)]])
    pb = LQProblem.from_continuous(
        Ac,
        Bc,
        np.diag(state_weights),
        np.array([[force_weight]]),
        dt,
        Wc=force_noise * Bc @ Bc.T,
        x0_cov=np.eye(4) * 0.05**2,
        horizon=horizon,
        name="CartPole",
        **(sensors([0, 2], 4, [position_noise, angle_noise]) if measure_outputs else {}),
    )
    return with_nominal_u_scale(pb, u_scale)
