"""Mass-spring-damper chain: the procedurally generated LQR domain of the DeepMind Control Suite."""

from __future__ import annotations

import numpy as np

from lqbench.envs.plants._common import check_count, sensors, with_nominal_u_scale
from lqbench.envs.problem import LQProblem


def mass_spring_damper(
    n_masses: int = 2,
    n_actuators: int = 1,
    *,
    dt: float = 0.03,
    mass: float = 1.0,
    stiffness: float = 20.0,
    damping: float = 0.0,
    control_cost: float = 0.1,
    force_noise: float = 0.1,
    horizon: int = 200,
    u_scale: float | None = None,
    measure_outputs: bool = False,
    position_noise: float = 0.01,
) -> LQProblem:
    r"""A chain of ``n_masses`` bodies on nested slide joints, the first ``n_actuators`` driven.

    This is the LQR domain of the DeepMind Control Suite (Tassa et al., *DeepMind Control Suite*,
    2018, ``suite/lqr.py``: tasks ``lqr_2_1`` and ``lqr_6_2``), with its randomness removed:
    dm_control draws each joint stiffness uniformly from [15, 25] N/m with zero damping; here every
    joint has ``stiffness`` (default 20 N/m, the midpoint) and ``damping``. Body i moves along a
    line relative to body i-1 (joint coordinate ``q_i`` [m], so body i sits at
    ``sum_{j<=i} q_j``); with ``L`` the lower-triangular matrix of ones,

    .. math::
        L' M_b L \ddot q + c \dot q + k q = S (u + \xi),\qquad
        \text{cost rate } q'q + \dot q'\dot q + \rho\, u'u,

    ``M_b = mass * I``, ``S`` the first ``n_actuators`` columns of ``I`` (motor forces [N] on the
    first joints), ``rho = control_cost`` (dm_control's 0.1; its overall factor 1/2 is dropped)
    and white force noise ``xi`` of intensity ``force_noise`` [N^2 s] on each motor. State
    ``x = (q, q_dot)``; sampled exactly under zero-order hold (``LQProblem.from_continuous``).

    Args:
        n_masses: Number of bodies (>= 1).
        n_actuators: Number of driven joints, ``1 <= n_actuators <= n_masses``.
        dt: Sample time [s].
        mass: Mass of each body [kg].
        stiffness: Joint stiffness [N/m]. damping: Joint damping [N s/m].
        control_cost: ``rho`` [1/(N^2 s)].
        force_noise: Intensity of the white force noise on each motor [N^2 s].
        horizon: Episode length in steps (default 200, 6 s).
        u_scale: Motor force [N] for action 1; default from ``with_nominal_u_scale``.
        measure_outputs: Observe the joint positions ``q`` only, with sensor noise.
        position_noise: Standard deviation of each position sensor [m].

    Returns:
        The infinite-horizon task with ``x0 ~ N(0, I)``.

    Raises:
        ProblemError: ``n_masses < 1`` or ``n_actuators`` outside ``[1, n_masses]`` (and every
            ``LQProblem`` check, e.g. ``dt <= 0``).
    """
    name = {(2, 1): "MassSpringDamper", (6, 2): "MassSpringDamper6"}.get(
        (n_masses, n_actuators), f"MassSpringDamper({n_masses!r}, {n_actuators!r})"
    )
    n_b = check_count("n_masses", n_masses, name)
    n_a = check_count("n_actuators", n_actuators, name, high=n_b)
    L = np.tril(np.ones((n_b, n_b)))
    M = mass * L.T @ L
    Minv = np.linalg.inv(M)
    S = np.eye(n_b)[:, :n_a]
    Ac = np.block([[np.zeros((n_b, n_b)), np.eye(n_b)], [-stiffness * Minv, -damping * Minv]])
    Bc = np.vstack([np.zeros((n_b, n_a)), Minv @ S])
    Wc = force_noise * Bc @ Bc.T
    pb = LQProblem.from_continuous(
        Ac,
        Bc,
        np.eye(2 * n_b),
        control_cost * np.eye(n_a),
        dt,
        Wc=Wc,
        horizon=horizon,
        name=name,
        **(sensors(range(n_b), 2 * n_b, position_noise) if measure_outputs else {}),
    )
    return with_nominal_u_scale(pb, u_scale)


def mass_spring_damper_6(**kwargs: object) -> LQProblem:
    """``mass_spring_damper(6, 2, **kwargs)``: dm_control's ``lqr_6_2``, six bodies, two motors."""
    return mass_spring_damper(6, 2, **kwargs)  # type: ignore[arg-type]


# its keywords are mass_spring_damper's: inspect.signature follows this, so the argument checks
# (check_plant_arguments) and the help see them
mass_spring_damper_6.__wrapped__ = mass_spring_damper  # type: ignore[attr-defined]
