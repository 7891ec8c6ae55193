"""Controllability, observability, stabilisability and detectability."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.controllers import (
    controllability_rank,
    is_detectable,
    is_stabilisable,
    observability_rank,
)

A_DI = np.array([[1.0, 0.1], [0.0, 1.0]])


def test_double_integrator_ranks():
    assert controllability_rank(A_DI, [[0.005], [0.1]]) == 2
    assert controllability_rank(A_DI, [[1.0], [0.0]]) == 1  # pushing position only
    assert observability_rank(A_DI, [[1.0, 0.0]]) == 2  # position reveals velocity
    assert observability_rank(A_DI, [[0.0, 1.0]]) == 1  # velocity does not reveal position


def test_stabilisable_but_not_controllable():
    A, B = np.diag([0.5, 1.2]), np.array([[0.0], [1.0]])
    assert controllability_rank(A, B) == 1
    assert is_stabilisable(A, B)
    assert not is_stabilisable(np.diag([1.5, 1.2]), B)
    assert not is_stabilisable(np.diag([1.0, 1.2]), B)  # marginal modes count as unstable


def test_continuous_and_dual_tests():
    A, C = np.diag([-1.0, 0.5]), np.array([[0.0, 1.0]])
    assert is_detectable(A, C, discrete=False)
    assert not is_detectable(A, np.array([[1.0, 0.0]]), discrete=False)
    assert is_detectable(np.diag([0.3, 0.5]), np.zeros((1, 2)))  # stable: always detectable


def test_badly_scaled_controllable_pair_is_recognised():
    S = np.diag([1e-6, 1.0, 1e6])
    rng = np.random.default_rng(3)
    A = np.linalg.solve(S, rng.normal(size=(3, 3)) @ S) * 2.0
    B = np.linalg.solve(S, rng.normal(size=(3, 1)))
    assert is_stabilisable(A, B)


def test_shape_errors_name_the_matrix():
    with pytest.raises(ValueError, match=r"C must have shape \(any, 2\)"):
        observability_rank(A_DI, np.ones((1, 3)))
