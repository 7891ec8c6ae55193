"""Exact zero-order-hold sampling of continuous LQ problems, and the cost of ignoring it."""

from __future__ import annotations

import control
import numpy as np
import pytest
import scipy.linalg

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


def _sampled_data_dare(dt: float):
    pb = LQProblem.from_continuous(AC, BC, QC, RC, dt, Wc=WC)
    return pb, solve_dare(pb.A, pb.B, pb.Q, pb.R, pb.N)


def test_sampled_data_riccati_solution_is_the_continuous_one_plus_the_hold_loss():
    """x0' P_d x0 is the least cost over inputs held constant on each sample interval (the cost
    sampled exactly), so P_d >= P_c, and to leading order the hold costs the mean-square
    deviation of the continuous optimal input u = -K x from its interval mean:
    integral (dt^2 / 12) udot' R udot dt along x' = A_K x, A_K = A - B K, udot = -K A_K x
    (the state deviation it causes is O(dt^2), its cost O(dt^4)). Hence
    P_d = P_c + (dt^2 / 12) Y + O(dt^3), with A_K' Y + Y A_K + A_K' K' R K A_K = 0:
    the remainder relative to the dt^2 term is O(dt) and must shrink by at least sqrt(10) per
    decade of dt (a wrong sampled cost, e.g. without its cross term N, leaves an O(dt) or
    O(dt^2) error that does not)."""
    P_c = solve_care(AC, BC, QC, RC)
    K = np.linalg.solve(RC, BC.T @ P_c)
    A_K = AC - BC @ K
    Y = scipy.linalg.solve_continuous_lyapunov(A_K.T, -A_K.T @ K.T @ RC @ K @ A_K)
    remainders = []
    for dt in (0.1, 0.01, 0.001):
        _, P_d = _sampled_data_dare(dt)
        hold = dt**2 / 12 * Y
        assert np.linalg.eigvalsh(P_d - P_c).min() >= -1e-12 * np.abs(P_c).max()
        remainders.append(np.linalg.norm(P_d - P_c - hold) / np.linalg.norm(hold))
    assert remainders[0] < 1.0  # the dt^2 term is the leading error at dt = 0.1 already
    assert remainders[1] <= remainders[0] / np.sqrt(10)
    assert remainders[2] <= remainders[1] / np.sqrt(10)


def test_discrete_optimum_per_unit_time_converges_to_continuous_at_first_order():
    """tr(P_d W_d) / dt -> tr(P_c W_c) with first-order coefficient tr(P_c A W_c): from
    P_d = P_c + O(dt^2) and W_d = integral_0^dt e^{A s} W_c e^{A's} ds
    = W_c dt + (A W_c + W_c A') dt^2 / 2 + O(dt^3). The relative error of that coefficient is
    O(dt): it must shrink by at least sqrt(10) per decade of dt."""
    P_c = solve_care(AC, BC, QC, RC)
    continuous, slope = np.trace(P_c @ WC), np.trace(P_c @ AC @ WC)
    errors = []
    for dt in (0.1, 0.01, 0.001):
        pb, P_d = _sampled_data_dare(dt)
        first_order = (np.trace(P_d @ pb.W) / dt - continuous) / dt
        errors.append(abs(first_order - slope) / abs(slope))
    assert errors[0] < 1.0
    assert errors[1] <= errors[0] / np.sqrt(10)
    assert errors[2] <= errors[1] / np.sqrt(10)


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
