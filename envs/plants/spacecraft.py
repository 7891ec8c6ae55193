"""Rigid spacecraft attitude, small angles about an inertially fixed attitude."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import sensors, with_nominal_u_scale
from lqbench.envs.problem import LQProblem


def spacecraft(
    *,
    dt: float = 0.1,
    inertia: tuple[float, float, float] = (100.0, 120.0, 80.0),
    angle_weight: float = 1.0,
    rate_weight: float = 10.0,
    torque_weight: float = 1.0,
    torque_noise: float = 1e-4,
    horizon: int = 300,
    u_scale: float | tuple[float, float, float] | None = None,
    measure_outputs: bool = False,
    angle_noise: float = 1e-3,
) -> LQProblem:
    r"""Attitude of a rigid spacecraft with three reaction torques, small angles (6 states).

    Euler's equations ``J \dot\omega + \omega \times J\omega = \tau`` with small-angle
    kinematics ``\dot\alpha = \omega`` (Wie, *Space Vehicle Dynamics and Control*, 2nd ed.,
    AIAA 2008, ch. 7; Sidi, *Spacecraft Dynamics and Control*, 1997, ch. 4), linearised about
    an inertially fixed attitude with zero body rate: the gyroscopic term is of second order,
    so each principal axis is a double integrator ``J_i \ddot\alpha_i = \tau_i``. Disturbance
    torques (gravity gradient, solar pressure) are modelled as white noise.

    State ``(alpha [rad] (3), omega [rad/s] (3))``, input torques ``tau [N m]`` (3). Cost rate
    ``angle_weight |alpha|^2 + rate_weight |omega|^2 + torque_weight |tau|^2``; white torque
    noise of intensity ``torque_noise`` [N^2 m^2 s] per axis; sampled exactly under zero-order
    hold. ``x0 ~ N(0, diag(0.05^2 (angles), 0.01^2 (rates)))``: a few degrees of pointing error.

    Args:
        dt: Sample time [s]. inertia: Principal moments [kg m^2] of a small satellite.
        angle_weight, rate_weight, torque_weight: Cost-rate weights.
        torque_noise: Disturbance-torque intensity per axis [N^2 m^2 s].
        horizon: Episode length in steps (default 300, 30 s).
        u_scale: Torque [N m] for action 1; default from ``with_nominal_u_scale``.
        measure_outputs: Observe the three angles only (a star tracker), with sensor noise.
        angle_noise: Standard deviation of each angle measurement [rad].

    Returns:
        The infinite-horizon task.
    """
    J_inv = np.diag(1.0 / np.asarray(inertia, dtype=np.float64))
    Z = np.zeros((3, 3))
    Ac = np.block([[Z, np.eye(3)], [Z, Z]])
    Bc = np.vstack([Z, J_inv])
    pb = LQProblem.from_continuous(
        Ac,
        Bc,
        np.diag([angle_weight] * 3 + [rate_weight] * 3),
        torque_weight * np.eye(3),
        dt,
        Wc=torque_noise * Bc @ Bc.T,
        x0_cov=np.diag([0.05**2] * 3 + [0.01**2] * 3),
        horizon=horizon,
        name="Spacecraft",
        **(sensors([0, 1, 2], 6, angle_noise) if measure_outputs else {}),
    )
    return with_nominal_u_scale(pb, u_scale)
