"""Every registered task: determinism, exact paired regret, LQR cost against theory."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import scipy.stats

from lqbench.controllers import LQR, optimal_cost
from lqbench.envs import PLANTS, VARIANTS, env_id, env_ids

FULLY_OBSERVED = [i for i in env_ids() if not i.endswith("-PO-v0")]
OPTIMUM_IDS = [env_id(p, v) for p in sorted(PLANTS) for v in ("nominal", "finite")]


def test_every_plant_is_registered_in_every_variant():
    expected = {env_id(p, v) for p in PLANTS for v in VARIANTS}
    assert expected == set(env_ids())
    assert "lqbench/CartPole-Finite-v0" in expected and "lqbench/Quadrotor-Sat-v0" in expected


def _episode_costs(env_id_, seeds, policy=None):
    """J per episode (one vector env of len(seeds) envs, each reset with its own seed)."""
    venv = gym.make_vec(env_id_, num_envs=len(seeds)).unwrapped
    policy = policy or LQR.from_problem(venv.problem, time_aware=venv.time_aware)
    obs, _ = venv.reset(seed=list(seeds))
    J, state = np.zeros(len(seeds)), None
    for _ in range(venv.problem.horizon):
        a, state = policy.predict(obs, state)
        obs, _, _, _, info = venv.step(a)
        J += info["cost"]
    return J + info["terminal_cost"]


@pytest.mark.parametrize("env_id_", FULLY_OBSERVED)
def test_steps_are_deterministic_given_the_seed(env_id_):
    a, b = gym.make(env_id_), gym.make(env_id_)
    rng = np.random.default_rng(0)
    acts = rng.uniform(-1, 1, (10, *a.action_space.shape)).astype(np.float32)
    runs = []
    for env in (a, b, a):
        obs, _ = env.reset(seed=42)
        steps = [env.step(x) for x in acts]
        runs.append((np.array([obs] + [s[0] for s in steps]), [s[1] for s in steps]))
    for obs, rewards in runs[1:]:
        np.testing.assert_array_equal(obs, runs[0][0])
        assert rewards == runs[0][1]
    a.reset(seed=43)
    other = np.array([a.step(x)[0] for x in acts])
    assert not np.array_equal(other, runs[0][0][1:])


@pytest.mark.parametrize("env_id_", FULLY_OBSERVED)
def test_paired_regret_of_the_optimal_controller_is_exactly_zero(env_id_):
    seeds = list(range(1_000_000, 1_000_008))
    J_opt = _episode_costs(env_id_, seeds)
    J_again = _episode_costs(env_id_, seeds)
    np.testing.assert_array_equal(J_again - J_opt, np.zeros(len(seeds)))


@pytest.mark.parametrize("env_id_", OPTIMUM_IDS)
def test_lqr_monte_carlo_cost_matches_the_exact_optimum(env_id_):
    """E[J*] lies in the t-interval of 400 LQR episodes, at familywise level 99% (Bonferroni
    over the parametrised ids: per-id level 1 - 0.01 / len(OPTIMUM_IDS))."""
    J = _episode_costs(env_id_, list(range(2000, 2400)))
    level = 1.0 - 0.01 / len(OPTIMUM_IDS)
    half = scipy.stats.t.ppf(0.5 + level / 2, len(J) - 1) * J.std(ddof=1) / np.sqrt(len(J))
    exact = optimal_cost(gym.make(env_id_).unwrapped.problem)
    assert abs(J.mean() - exact) <= half, (J.mean(), exact, half)


PARTIALLY_OBSERVED = [i for i in env_ids() if i.endswith("-PO-v0")]


@pytest.mark.parametrize("env_id_", PARTIALLY_OBSERVED)
def test_lqg_is_the_exact_optimum_of_every_partially_observed_task(env_id_):
    """Paired regret of the LQG against itself is exactly 0, and E[J*] (closed form, LQG) lies
    in the t-interval of 400 LQG episodes at familywise level 99% (Bonferroni over the ids)."""
    from lqbench.controllers import LQG

    problem = gym.make(env_id_).unwrapped.problem
    seeds = list(range(3000, 3400))
    J = _episode_costs(env_id_, seeds, LQG.from_problem(problem, observe="output"))
    J_again = _episode_costs(env_id_, seeds, LQG.from_problem(problem, observe="output"))
    np.testing.assert_array_equal(J_again - J, np.zeros(len(seeds)))
    level = 1.0 - 0.01 / len(PARTIALLY_OBSERVED)
    half = scipy.stats.t.ppf(0.5 + level / 2, len(J) - 1) * J.std(ddof=1) / np.sqrt(len(J))
    exact = optimal_cost(problem)
    assert abs(J.mean() - exact) <= half, (J.mean(), exact, half)
