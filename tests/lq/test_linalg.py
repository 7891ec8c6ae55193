"""The one-matrix linear-algebra primitives: direct LAPACK calls for small matrices and
np.linalg beyond ``LAPACK_MAX_N`` must give the same answers and the same failures."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.lq.linalg import is_stable, solve, spectrum
from lqbench.lq.validation import (
    LAPACK_MAX_N,
    MatrixError,
    check_psd,
    check_symmetric,
    is_positive_definite,
)

SIZES = [1, 4, LAPACK_MAX_N, LAPACK_MAX_N + 1, 40]


@pytest.mark.parametrize("n", SIZES)
def test_solve_matches_numpy(n):
    rng = np.random.default_rng(n)
    A = rng.normal(size=(n, n)) + n * np.eye(n)
    B = rng.normal(size=(n, 3))
    X = solve(A, B)
    np.testing.assert_allclose(A @ X, B, rtol=0, atol=1e-12 * np.abs(B).max() * n)


@pytest.mark.parametrize("n", SIZES)
def test_solve_singular_raises(n):
    A = np.ones((n, n)) if n > 1 else np.zeros((1, 1))
    with pytest.raises(np.linalg.LinAlgError):
        solve(A, np.ones((n, 1)))


@pytest.mark.parametrize("n", SIZES)
def test_spectrum_matches_numpy(n):
    M = np.random.default_rng(n).normal(size=(n, n))
    wr, wi = spectrum(M)
    ours = np.sort_complex(wr + 1j * wi)
    ref = np.sort_complex(np.linalg.eigvals(M))
    np.testing.assert_allclose(ours, ref, atol=1e-10)


@pytest.mark.parametrize("n", [4, LAPACK_MAX_N + 1])
def test_non_finite_closed_loop_is_unstable(n):
    M = np.eye(n) * 0.5
    M[0, -1] = np.inf
    with pytest.raises(np.linalg.LinAlgError, match="non-finite"):
        spectrum(M)
    assert is_stable(M) == (False, float("inf"))


@pytest.mark.parametrize("n", SIZES)
def test_positive_definite_by_cholesky(n):
    rng = np.random.default_rng(n)
    X = rng.normal(size=(n, n))
    assert is_positive_definite(X @ X.T + np.eye(n))
    v = rng.normal(size=(n, 1))
    assert is_positive_definite(v @ v.T) == (n == 1)  # rank one: singular beyond n = 1
    assert not is_positive_definite(-np.eye(n))


def test_symmetric_input_is_returned_as_is_and_near_symmetric_is_symmetrised():
    M = np.array([[2.0, 1.0], [1.0, 3.0]])
    assert check_symmetric("M", M) is M
    near = M + np.array([[0.0, 1e-13], [0.0, 0.0]])
    out = check_symmetric("M", near)
    np.testing.assert_array_equal(out, out.T)
    with pytest.raises(MatrixError, match="M must be symmetric"):
        check_symmetric("M", M + np.array([[0.0, 1e-3], [0.0, 0.0]]))


@pytest.mark.parametrize("n", [3, LAPACK_MAX_N + 4])
def test_check_psd_small_and_large_agree_on_the_boundary(n):
    d = np.ones(n)
    d[0] = 0.0  # singular: semidefinite, not definite
    M = np.diag(d)
    np.testing.assert_array_equal(check_psd("M", M), M)
    with pytest.raises(MatrixError, match="positive definite"):
        check_psd("M", M, strict=True)
    d[0] = -1e-3
    with pytest.raises(MatrixError, match="positive semidefinite"):
        check_psd("M", np.diag(d))
