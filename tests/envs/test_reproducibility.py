"""The same seed gives the same episode on every machine: canonical noise factors, episodes
that do not depend on the BLAS thread count, and a committed reference of every task."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
import scipy.linalg

import lqbench.envs
from lqbench.lq.validation import FACTOR_RTOL, psd_factor
from tests.envs.episode_reference import REFERENCE_FILE, SEEDS, reference_costs

#: Relative agreement with the committed reference. The floor is float32 resolution, not float64
#: rounding: the policy sees float32 observations and returns float32 actions, so a
#: rounding-level difference between two BLAS kernels (one ulp in W or A, which come from expm,
#: or in the noise product z @ L'; the principal root of a near-singular W amplifies it by up
#: to 1 / (2 sqrt(FACTOR_RTOL))) grows with the open-loop A until, on an unstable plant, it
#: reaches float32 resolution within an episode, and from then on the two trajectories differ
#: by float32 roundings (eps32 = 2^-23 relative) of the observation and the action, which the
#: closed loop carries into J with a gain of order one (measured between the OpenBLAS Haswell
#: kernel and the default one: at most 0.8 eps32, on the double inverted pendulum's twin). What
#: this test guards against, another eigenvector basis for a noise factor or a changed seeding,
#: moves J by percent. The tolerance, 100 eps32 (about 1.2e-5), sits two decades above the
#: rounding floor, whatever a kernel's amplification, and three below the failure.
REFERENCE_RTOL = 100 * float(np.finfo(np.float32).eps)


def _psd(rng: np.random.Generator, n: int, rank: int, repeated: bool) -> np.ndarray:
    """A PSD matrix of the given rank; with ``repeated`` its nonzero eigenvalues are all 2."""
    basis = np.linalg.qr(rng.standard_normal((n, n)))[0][:, :rank]
    values = np.full(rank, 2.0) if repeated else rng.uniform(0.5, 3.0, rank)
    return (basis * values) @ basis.T


def test_a_positive_definite_factor_is_the_cholesky_factor():
    rng = np.random.default_rng(0)
    for repeated in (False, True):
        M = _psd(rng, 5, 5, repeated)
        L = psd_factor(M)
        assert np.array_equal(L, np.tril(L)) and np.all(np.diag(L) > 0)
        np.testing.assert_allclose(L, scipy.linalg.cholesky(M, lower=True), rtol=1e-12)
        np.testing.assert_allclose(L @ L.T, M, atol=1e-14 * np.abs(M).max())


def test_a_singular_factor_is_the_principal_square_root_whatever_basis_the_solver_picks():
    """For a singular M with a repeated eigenvalue, the eigenvectors are arbitrary within the
    eigenspaces; the factor must not be. A basis change simulates another LAPACK: a
    permutation similarity P M P' gives P F P' exactly (to rounding), which an eigenvector
    factor V sqrt(D) does not."""
    rng = np.random.default_rng(1)
    for rank, repeated in ((3, True), (3, False), (1, False)):
        M = _psd(rng, 6, rank, repeated)
        F = psd_factor(M)
        np.testing.assert_allclose(F, F.T, atol=1e-15)
        np.testing.assert_allclose(F @ F, M, atol=1e-13)
        with warnings.catch_warnings():  # sqrtm warns on singular input, and is then less exact
            warnings.simplefilter("ignore", scipy.linalg.LinAlgWarning)
            root = np.real(scipy.linalg.sqrtm(M))
        np.testing.assert_allclose(F, root, atol=1e-7)
        assert np.linalg.eigvalsh(F)[0] > -1e-12
        perm = rng.permutation(6)
        Pm = np.eye(6)[perm]
        np.testing.assert_allclose(psd_factor(Pm @ M @ Pm.T), Pm @ F @ Pm.T, atol=1e-13)


def test_a_coordinate_without_noise_gets_an_exactly_zero_row_in_the_factor():
    """A zero row and column of M (a state without noise) is a zero row and column of
    M^1/2; the eigenvector sum leaves rounding there, which the factor sets to exactly 0 (else
    that state would get noise of about 1e-17 of the others')."""
    rng = np.random.default_rng(3)
    inner = _psd(rng, 5, 3, False)
    M = np.zeros((8, 8))
    keep = [0, 2, 3, 6, 7]
    M[np.ix_(keep, keep)] = inner
    F = psd_factor(M)
    null = [1, 4, 5]
    assert not F[null, :].any() and not F[:, null].any()
    np.testing.assert_allclose(F @ F, M, atol=1e-13)
    np.testing.assert_allclose(F[np.ix_(keep, keep)], psd_factor(inner), atol=1e-13)


def test_the_eigenvector_factor_would_not_be_unique():
    """The defect this guards against: V sqrt(D) changes with the eigenvector basis."""
    rng = np.random.default_rng(2)
    M = _psd(rng, 4, 4, repeated=True)
    eigval, V = np.linalg.eigh(M)
    rotation = np.linalg.qr(rng.standard_normal((4, 4)))[0]  # any basis of the one eigenspace
    other = (V @ rotation) * np.sqrt(eigval)
    np.testing.assert_allclose(other @ other.T, M, atol=1e-13)
    assert not np.allclose(other, V * np.sqrt(eigval), atol=1e-3)
    np.testing.assert_allclose(psd_factor(M), np.linalg.cholesky(M), rtol=1e-12)


def test_nearly_singular_eigenvalues_are_rounded_to_zero_not_amplified():
    """Eigenvalues below FACTOR_RTOL times the largest are noise: set exactly to zero, so the
    factor does not pick up sqrt(rounding) along an arbitrary null direction."""
    M = np.diag([1.0, 1e-13, 0.0])
    F = psd_factor(M)
    np.testing.assert_array_equal(F, np.diag([1.0, 0.0, 0.0]))
    assert FACTOR_RTOL > 1e-13


_EPISODES = """
import json, sys
import gymnasium as gym
import lqbench.envs
from tests.envs.episode_reference import reference_costs
print(json.dumps({i: reference_costs(i) for i in sys.argv[1:]}))
"""


def _costs_in_subprocess(ids: list[str], threads: int) -> dict[str, list[float]]:
    env = dict(os.environ)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env[var] = str(threads)
    result = subprocess.run(
        [sys.executable, "-c", _EPISODES, *ids],
        capture_output=True,
        text=True,
        check=True,
        env=env,
        cwd=os.getcwd(),
    )
    return json.loads(result.stdout.strip().splitlines()[-1])


def _quadrotor_and_singular_w() -> list[str]:
    ids = lqbench.envs.env_ids()
    quadrotor = [i for i in ids if "Quadrotor" in i]
    singular = []
    for i in ids:
        W = gym.make(i).unwrapped.problem.W
        eigval = np.linalg.eigvalsh(W)
        if eigval[0] <= FACTOR_RTOL * eigval[-1]:
            singular.append(i)
    assert singular, "some task should have a singular process-noise covariance"
    return sorted(set(quadrotor) | {singular[0], singular[-1]})


@pytest.mark.slow
def test_episodes_do_not_depend_on_the_blas_thread_count():
    ids = _quadrotor_and_singular_w()
    one, two = _costs_in_subprocess(ids, 1), _costs_in_subprocess(ids, 2)
    for i in ids:
        np.testing.assert_allclose(one[i], two[i], rtol=1e-12, err_msg=i)


@pytest.fixture(scope="module")
def reference() -> dict:
    return json.loads(REFERENCE_FILE.read_text())


def test_the_reference_covers_every_registered_task(reference):
    assert reference["seeds"] == list(SEEDS)
    assert sorted(reference["costs"]) == lqbench.envs.env_ids()


@pytest.mark.parametrize("env_id", lqbench.envs.env_ids())
def test_episodes_match_the_committed_reference(env_id, reference):
    np.testing.assert_allclose(
        reference_costs(env_id), reference["costs"][env_id], rtol=REFERENCE_RTOL
    )
