"""Quadrotor linearised about hover."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import sensors, with_nominal_u_scale
from lqbench.envs.problem import LQProblem


def quadrotor(
    *,
    dt: float = 0.02,
    mass: float = 0.5,
    inertia: tuple[float, float, float] = (2.3e-3, 2.3e-3, 4.0e-3),
    gravity: float = 9.81,
    position_weight: float = 1.0,
    velocity_weight: float = 0.1,
    angle_weight: float = 1.0,
    rate_weight: float = 0.01,
    thrust_weight: float = 0.1,
    torque_weight: float = 100.0,
    force_noise: float = 0.01,
    torque_noise: float = 1e-6,
    horizon: int = 250,
    u_scale: float | tuple[float, float, float, float] | None = None,
    measure_outputs: bool = False,
    position_noise: float = 0.01,
    angle_noise: float = 0.005,
) -> LQProblem:
    r"""A rigid quadrotor near hover, small angles (12 states, 4 inputs).

    The standard hover linearisation (Mahony, Kumar & Corke, *Multirotor Aerial Vehicles*,
    IEEE Robotics & Automation Magazine, 2012, section "Linearised dynamics"; Beard,
    *Quadrotor Dynamics and Control*, 2008): world frame x forward, y left, z up, Z-Y-X Euler
    angles (roll phi, pitch theta, yaw psi). About hover (thrust m g, zero rates) the gyroscopic
    terms vanish to first order and

    .. math::
        \ddot p_x = g\,\theta,\quad \ddot p_y = -g\,\phi,\quad \ddot p_z = \delta T/m,\quad
        (\ddot\phi, \ddot\theta, \ddot\psi) = J^{-1}\tau.

    State ``(p [m] (3), v [m/s] (3), (phi, theta, psi) [rad], body rates [rad/s] (3))``, input
    ``(delta T [N], tau_x, tau_y, tau_z [N m])`` (thrust about hover and body torques). Default
    mass and inertia are those of a 0.5 kg, 450 mm-class frame. Cost rate with the diagonal
    weights below; white force noise of intensity ``force_noise`` [N^2 s] on each translational
    axis and ``torque_noise`` [N^2 m^2 s] on each rotational one (gusts); sampled exactly under
    zero-order hold. ``x0 ~ N(0, diag(0.1^2 (positions, velocities), 0.05^2 (angles, rates)))``.

    Args:
        dt: Sample time [s]. mass: [kg]. inertia: Principal moments ``(Jx, Jy, Jz)`` [kg m^2].
        gravity: g [m/s^2].
        position_weight, velocity_weight, angle_weight, rate_weight: State weight rates.
        thrust_weight: Weight of delta T^2 [1/(N^2 s)]. torque_weight: Weight of each torque^2.
        force_noise: Force-noise intensity [N^2 s]. torque_noise: Torque-noise intensity.
        horizon: Episode length in steps (default 250, 5 s).
        u_scale: Thrust [N] and torques [N m] for action 1; default ``with_nominal_u_scale``.
        measure_outputs: Observe position and attitude only (6 outputs), with sensor noise.
        position_noise: [m]. angle_noise: [rad]. Sensor standard deviations.

    Returns:
        The infinite-horizon task.
    """
    Z, I3 = np.zeros((3, 3)), np.eye(3)
    tilt = np.array([[0.0, gravity, 0.0], [-gravity, 0.0, 0.0], [0.0, 0.0, 0.0]])
    Ac = np.block([[Z, I3, Z, Z], [Z, Z, tilt, Z], [Z, Z, Z, I3], [Z, Z, Z, Z]])
    Bc = np.zeros((12, 4))
    Bc[5, 0] = 1.0 / mass
    Bc[9:, 1:] = np.diag(1.0 / np.asarray(inertia, dtype=np.float64))
    noise_in = np.zeros((12, 6))
    noise_in[3:6, :3] = I3 / mass
    noise_in[9:, 3:] = np.diag(1.0 / np.asarray(inertia, dtype=np.float64))
    Wc = noise_in @ np.diag([force_noise] * 3 + [torque_noise] * 3) @ noise_in.T
    weights = [position_weight] * 3 + [velocity_weight] * 3 + [angle_weight] * 3
    pb = LQProblem.from_continuous(
        Ac,
        Bc,
        np.diag(weights + [rate_weight] * 3),
        np.diag([thrust_weight] + [torque_weight] * 3),
        dt,
        Wc=Wc,
        x0_cov=np.diag([0.1**2] * 6 + [0.05**2] * 6),
        horizon=horizon,
        name="Quadrotor",
        **(
            sensors([0, 1, 2, 6, 7, 8], 12, [position_noise] * 3 + [angle_noise] * 3)
            if measure_outputs
            else {}
        ),
    )
    return with_nominal_u_scale(pb, u_scale)
