"""Exact zero-order-hold sampling of continuous LQ problems, and the cost of ignoring it."""

from __future__ import annotations

import control
import numpy as np
import pytest

from lqbench.controllers import (
    ContinuousLQR,
    linear_policy_cost,
    lqr,
    optimal_cost,
    solve_care,
    solve_dare,
)
from lqbench.envs import LQProblem, ProblemError, double_integrator

AC = np.array([[0.0, 1.0], [2.0, -0.5]])  # unstable (inverted-pendulum-like)
BC = np.array([[0.0], [1.0]])
QC, RC, WC = np.diag([1.0, 0.2]), np.array([[0.1]]), np.diag([0.0, 0.5])


def test_discrete_optimum_per_unit_time_converges_to_continuous():
    """tr(P_d W_d) / dt -> tr(P_c W_c) as dt -> 0, at first order in dt."""
    continuous = np.trace(solve_care(AC, BC, QC, RC) @ WC)
    errors = []
    for dt in (0.1, 0.01, 0.001):
        pb = LQProblem.from_continuous(AC, BC, QC, RC, dt, Wc=WC)
        P = solve_dare(pb.A, pb.B, pb.Q, pb.R, pb.N)
        errors.append(abs(np.trace(P @ pb.W) / dt - continuous) / continuous)
        np.testing.assert_allclose(P, solve_care(AC, BC, QC, RC), rtol=20 * dt)
    assert errors[0] > errors[1] > errors[2]
    assert errors[1] / errors[2] == pytest.approx(10.0, rel=0.2)  # first order


@pytest.mark.parametrize("dt", [0.05, 0.2])
def test_continuous_gain_under_zoh_costs_strictly_more(dt):
    pb = LQProblem.from_continuous(AC, BC, QC, RC, dt, Wc=WC, horizon=100)
    K_c, _ = lqr(AC, BC, QC, RC)
    policy = ContinuousLQR.from_problem(pb)
    np.testing.assert_array_equal(policy.K, K_c)
    gap = linear_policy_cost(pb, K_c) - optimal_cost(pb)
    assert gap > 0
    assert gap > 1e3 * np.finfo(float).eps * optimal_cost(pb)


def test_zoh_dynamics_match_python_control():
    pb = LQProblem.from_continuous(AC, BC, QC, RC, 0.1)
    ref = control.c2d(control.ss(AC, BC, np.eye(2), np.zeros((2, 1))), 0.1, method="zoh")
    np.testing.assert_allclose(pb.A, ref.A, rtol=1e-12)
    np.testing.assert_allclose(pb.B, ref.B, rtol=1e-12)


def test_from_statespace():
    sys_c = control.ss(AC, BC, [[1.0, 0.0]], [[0.0]])
    pb = LQProblem.from_statespace(sys_c, QC, RC, dt=0.1, V=[[0.01]])
    assert pb.continuous is not None and pb.p == 1 and pb.dt == 0.1
    sys_d = control.ss(pb.A, pb.B, np.eye(2), np.zeros((2, 1)), 0.1)
    assert LQProblem.from_statespace(sys_d, np.eye(2), np.eye(1)).dt == 0.1
    with pytest.raises(ProblemError, match="dt is required"):
        LQProblem.from_statespace(sys_c, QC, RC)
    with pytest.raises(ProblemError, match=r"sys\.D must be zero"):
        LQProblem.from_statespace(control.ss(AC, BC, [[1.0, 0.0]], [[1.0]]), QC, RC, dt=0.1)


def test_continuous_model_is_kept_and_dropped():
    pb = double_integrator()
    assert pb.continuous is not None
    assert pb.replace(horizon=10).continuous is pb.continuous
    assert pb.replace(W=np.eye(2)).continuous is None
    with pytest.raises(ValueError, match="no continuous model"):
        ContinuousLQR.from_problem(pb.replace(W=np.eye(2)))
