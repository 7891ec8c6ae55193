"""Multi-storey shear building with an active tendon (vibration suppression)."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import check_count, sensors, with_nominal_u_scale
from lqbench.envs.problem import LQProblem


def shear_building(
    storeys: int = 3,
    *,
    dt: float = 0.005,
    floor_mass: float = 1000.0,
    stiffness: float = 1.0e6,
    damping_ratio: float = 0.02,
    drift_weight: float = 1.0e4,
    velocity_weight: float = 1.0,
    force_weight: float = 1.0e-6,
    ground_noise: float = 0.01,
    horizon: int = 400,
    u_scale: float | None = None,
    measure_outputs: bool = False,
    displacement_noise: float = 1e-4,
) -> LQProblem:
    r"""A shear building of ``storeys`` floors under random ground shaking, one actuator.

    The lumped shear-building model (Chopra, *Dynamics of Structures*, 5th ed., 2017, ch. 9):
    floor i of mass ``m`` is joined to floor i-1 (or the ground) by a storey of lateral
    stiffness k; with floor displacements ``q`` relative to the ground,

    .. math::
        M \ddot q + C \dot q + K q = b\,u - M \mathbf 1\, \ddot x_g,

    ``K`` the tridiagonal stiffness matrix, ``C = (2 zeta / omega_1) K`` stiffness-proportional
    damping with ratio ``zeta`` in the first mode, and an active tendon pulling the first floor
    against the ground (``b = e_1``; the active-tendon system of Chung, Reinhorn & Soong,
    *Experiments on active control of seismic structures*, J. Eng. Mech. 1988). The ground
    acceleration ``x_g''`` is white noise of intensity ``ground_noise`` [m^2/s^3] (a Kanai-Tajimi
    filter would colour it; white keeps the problem in LQProblem form).

    State ``(q [m] (storeys), q_dot [m/s] (storeys))``, input tendon force u [N]. Cost rate
    ``drift_weight sum_i (q_i - q_{i-1})^2 + velocity_weight |q_dot|^2 + force_weight u^2``
    (inter-storey drift is what damages a building); sampled exactly under zero-order hold,
    ``x0 = 0`` (at rest when the shaking starts). Defaults: a laboratory-scale frame with floors of
    1 t and storeys of 1 MN/m (first mode about 2 Hz for three storeys).

    Args:
        storeys: Number of floors (>= 1).
        dt: Sample time [s]. floor_mass: [kg]. stiffness: Storey stiffness [N/m].
        damping_ratio: Modal damping ratio of the first mode.
        drift_weight: [1/(m^2 s)]. velocity_weight: [s/m^2]. force_weight: [1/(N^2 s)].
        ground_noise: Intensity of the white ground acceleration [m^2/s^3].
        horizon: Episode length in steps (default 400, 2 s).
        u_scale: Tendon force [N] for action 1; default from ``with_nominal_u_scale``.
        measure_outputs: Observe floor displacements only, with sensor noise.
        displacement_noise: Standard deviation of each displacement sensor [m].

    Returns:
        The infinite-horizon task.

    Raises:
        ProblemError: ``storeys < 1`` (and every ``LQProblem`` check).
    """
    s = check_count("storeys", storeys, "ShearBuilding")
    D = np.eye(s) - np.eye(s, k=-1)  # drifts q_i - q_{i-1}
    K = stiffness * D.T @ D
    M = floor_mass * np.eye(s)
    omega_1 = np.sqrt(np.min(np.linalg.eigvalsh(np.linalg.solve(M, K))))
    C = (2.0 * damping_ratio / omega_1) * K
    M_inv = np.linalg.inv(M)
    Z = np.zeros((s, s))
    Ac = np.block([[Z, np.eye(s)], [-M_inv @ K, -M_inv @ C]])
    Bc = np.vstack([np.zeros((s, 1)), M_inv[:, :1]])
    ground = np.concatenate([np.zeros(s), -np.ones(s)])[:, None]  # -M 1 x_g'' / M
    Qc = np.block([[drift_weight * D.T @ D, Z], [Z, velocity_weight * np.eye(s)]])
    pb = LQProblem.from_continuous(
        Ac,
        Bc,
        Qc,
        np.array([[force_weight]]),
        dt,
        Wc=ground_noise * ground @ ground.T,
        x0_cov=np.zeros((2 * s, 2 * s)),
        horizon=horizon,
        name="ShearBuilding",
        **(sensors(range(s), 2 * s, displacement_noise) if measure_outputs else {}),
    )
    return with_nominal_u_scale(pb, u_scale)
