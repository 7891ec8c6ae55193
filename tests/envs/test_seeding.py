"""Bulk episode seeding is bit-identical to episode_streams."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.envs import episode_streams
from lqbench.envs.seeding import batched_streams, batched_streams_match


def test_batched_streams_equal_episode_streams_on_random_and_edge_entropies():
    rng = np.random.default_rng(0)
    entropy = [0, 1, 2**32 - 1, 2**32, 2**63 - 2, *rng.integers(2**63 - 1, size=200).tolist()]
    fast = batched_streams(entropy, (0, 1, 2))
    for i, e in enumerate(entropy):
        for c, ref in enumerate(episode_streams(e)):
            np.testing.assert_array_equal(fast[c][i].standard_normal(5), ref.standard_normal(5))
    assert batched_streams_match()


def test_precomputed_words_serve_pcg64_only():
    (gens,) = batched_streams([5], (1,))
    with pytest.raises(ValueError, match="PCG64 only"):
        gens[0].bit_generator.seed_seq.generate_state(2)


def test_large_finite_actions_are_accepted_and_applied(di):
    """Actions whose sum overflows (the vector env's one-reduction finiteness check fails) but
    whose entries are all finite are neither rejected nor altered: each env steps exactly as the
    single env with its seed steps on that action (u_scale is tiny so that u stays finite)."""
    from lqbench.envs import LinearQuadraticEnv, LinearQuadraticVectorEnv, spawn_seeds

    pb = di.replace(u_scale=1e-300)
    actions = np.full((2, 1), 1e308)
    with np.errstate(over="ignore"):
        assert not np.isfinite(actions.sum())  # the case under test
    venv = LinearQuadraticVectorEnv(pb, 2)
    venv.reset(seed=0)
    with np.errstate(over="ignore"):
        obs, _, _, _, info = venv.step(actions)
    assert np.all(np.isfinite(venv.states)) and np.all(np.isfinite(info["cost"]))
    for i, seed in enumerate(spawn_seeds(0, 2)):
        env = LinearQuadraticEnv(pb)
        env.reset(seed=seed)
        single_obs, _, _, _, single_info = env.step(actions[i])
        np.testing.assert_array_equal(venv.states[i], env.state)
        np.testing.assert_array_equal(obs[i], single_obs)
        assert info["cost"][i] == single_info["cost"]
