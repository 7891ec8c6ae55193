"""The training protocol: state-bound termination, its probability, the discount floor."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import scipy.stats

import lqbench.envs
from lqbench.controllers import LQR
from lqbench.envs.registration import env_ids
from lqbench.experiments.config import expand_runs, resolve_method
from lqbench.experiments.learners import EnvFactory
from lqbench.experiments.protocol import (
    DEFAULT_STATE_BOUND,
    FLOOR_TARGET,
    GAMMA_LADDER,
    MAX_BOUND_PROBABILITY,
    StateBoundVectorWrapper,
    StateBoundWrapper,
    default_gamma,
    discount_floor,
    state_bound,
    task_problem,
)
from lqbench.experiments.specs import ConfigError, EnvSpec, MethodSpec, parse_config

CARTPOLE = "lqbench/CartPole-v1"


def test_every_registered_task_keeps_the_optimum_inside_the_default_bound():
    """At the default c the optimal policy reaches the bound with probability below 1e-6 on
    every task, so training under the protocol has the evaluated task's optimum."""
    for env_id in env_ids(namespace="lqbench"):
        bound = state_bound(task_problem(env_id), DEFAULT_STATE_BOUND)
        assert bound.probability < MAX_BOUND_PROBABILITY, env_id
        assert np.all(bound.bound > 0) and bound.penalty_rate > 0, env_id


def test_zero_input_on_an_unstable_plant_ends_at_the_bound_with_the_held_at_the_bound_penalty():
    problem = task_problem(CARTPOLE)
    bound = state_bound(problem, DEFAULT_STATE_BOUND)
    env = StateBoundWrapper(gym.make(CARTPOLE), bound)
    plain = gym.make(CARTPOLE)
    env.reset(seed=3)
    plain.reset(seed=3)
    zero = np.zeros(problem.m, dtype=np.float32)
    k = 0
    while k < problem.horizon:
        k += 1
        _, reward, terminated, truncated, info = env.step(zero)
        _, plain_reward, *_, plain_info = plain.step(zero)
        assert info["cost"] == plain_info["cost"]  # the stage cost is never changed
        if terminated:
            break
        assert reward == plain_reward and "state_bound" not in info
    assert terminated and not truncated and k < problem.horizon
    x = env.unwrapped.state
    assert np.any(np.abs(x) > bound.bound)
    penalty = (problem.horizon - k) * np.sum(np.diag(problem.Q) * bound.bound**2)
    assert info["state_bound"] == pytest.approx(penalty, rel=1e-12)
    assert reward == pytest.approx(-info["cost"] - penalty, rel=1e-12)


def test_the_crossing_probability_bounds_the_simulated_rate_from_both_sides():
    """With a tight bound (c = 2.5) the optimal policy crosses often; the simulated share of
    episodes that cross lies between the largest single-step crossing probability (a lower
    bound of the union) and the union bound, each side within a 99.9% binomial interval."""
    problem = task_problem("lqbench/DoubleIntegrator-v1").replace(horizon=40)
    bound = state_bound(problem, 2.5)
    from lqbench.controllers.costs import optimal_state_moments

    mean, variance = optimal_state_moments(problem)
    s = np.sqrt(variance[1:])
    single = scipy.stats.norm.sf((bound.bound - mean[1:]) / s) + scipy.stats.norm.sf(
        (bound.bound + mean[1:]) / s
    )
    episodes = 2000
    env = lqbench.envs.LinearQuadraticVectorEnv(problem, episodes)
    policy = LQR.from_problem(problem)
    obs, _ = env.reset(seed=5)
    crossed = np.zeros(episodes, dtype=bool)
    for _ in range(problem.horizon):
        obs, *_ = env.step(policy.predict(obs)[0])
        crossed |= np.any(np.abs(env.states) > bound.bound, axis=1)
    lo, hi = scipy.stats.binomtest(int(crossed.sum()), episodes).proportion_ci(0.999)
    assert single.max() <= hi and lo <= bound.probability
    assert 0.01 < single.max() < bound.probability < 1  # the test discriminates


def test_the_optimal_policy_trains_undisturbed_under_the_default_bound():
    factory = EnvFactory(EnvSpec(CARTPOLE), state_bound=DEFAULT_STATE_BOUND)
    env = factory()
    assert isinstance(env, StateBoundWrapper)
    policy = LQR.from_env(env)
    for seed in range(20):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            obs, _, terminated, truncated, info = env.step(policy.predict(obs)[0])
            assert "state_bound" not in info
            done = terminated or truncated
        assert truncated and not terminated
    assert not isinstance(EnvFactory(EnvSpec(CARTPOLE))(), StateBoundWrapper)


def test_batched_training_envs_end_their_episodes_one_by_one():
    venv = EnvFactory(EnvSpec(CARTPOLE), state_bound=DEFAULT_STATE_BOUND).vector_env(3, 0)
    venv.reset()
    rng = np.random.default_rng(0)
    ended = np.zeros(3, dtype=int)
    for _ in range(250):
        _, _, dones, infos = venv.step(rng.uniform(-1, 1, (3, 1)).astype(np.float32))
        ended += dones
        assert all(("state_bound" in i) == d for i, d in zip(infos, dones, strict=True))
    assert np.all(ended >= 1)  # random inputs lose the pole in every env
    venv.close()


@pytest.mark.parametrize(
    ("env_id", "multiple"),
    [
        (CARTPOLE, DEFAULT_STATE_BOUND),  # unstable: random inputs lose the pole
        ("lqbench/CartPole-PO-v1", DEFAULT_STATE_BOUND),  # output noise, true-state bound
        ("lqbench/DoubleIntegrator-Finite-v1", 1.5),  # terminal cost beside the bound
        ("lqbench/ShearBuilding-Box-v1", 2.0),  # a state penalty and state_violation
        ("lqbench/MuJoCoInvertedPendulum-v0", 1.0),  # lost (the region) beside the bound
    ],
)
def test_batched_training_envs_are_dummy_vec_env_of_bounded_single_envs_bitwise(env_id, multiple):
    """A training factory's batched env is the native vector env under
    ``StateBoundVectorWrapper``, and env i is exactly ``DummyVecEnv``'s of bounded single
    envs: observations, rewards (penalties included), dones and each info entry, as the
    episodes end at the bound and at their ends apart and restart."""
    from stable_baselines3.common.env_util import make_vec_env

    from lqbench.envs.sb3_adapter import SB3VecEnv

    kwargs = {} if "MuJoCo" in env_id else {"horizon": 30}
    factory = EnvFactory(EnvSpec(env_id, kwargs), state_bound=multiple)
    E = 4
    ours, ref = factory.vector_env(E, 11), make_vec_env(factory, E, seed=11)
    assert isinstance(ours, SB3VecEnv) and isinstance(ours.venv, StateBoundVectorWrapper)
    np.testing.assert_array_equal(ours.reset(), ref.reset())
    rng = np.random.default_rng(3)
    bounded, apart = 0, 0
    for _ in range(120):
        act = rng.uniform(-1, 1, (E, *ours.action_space.shape)).astype(np.float32)
        (o1, r1, d1, i1), (o2, r2, d2, i2) = ours.step(act), ref.step(act)
        for x, y in [(o1, o2), (r1, r2), (d1, d2)]:
            np.testing.assert_array_equal(x, y)
            assert x.dtype == y.dtype
        apart += int(0 < d1.sum() < E)
        for a, b in zip(i1, i2, strict=True):
            plain = ("episode", "terminal_observation")
            assert {k: v for k, v in a.items() if k not in plain} == {
                k: v for k, v in b.items() if k not in plain
            }
            bounded += "state_bound" in a
            assert ("episode" in a) == ("episode" in b)
            if "episode" in b:
                assert (a["episode"]["r"], a["episode"]["l"]) == (
                    b["episode"]["r"],
                    b["episode"]["l"],
                )
                np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])
    assert bounded > 0 and apart > 0
    ours.close()


def test_the_vector_state_bound_equals_sync_vector_env_of_bounded_single_envs_bitwise():
    """At Gymnasium's level: ``StateBoundVectorWrapper`` of the native env returns what
    ``SyncVectorEnv`` (SAME_STEP) of ``StateBoundWrapper`` single envs returns, infos whole
    (``final_obs``, ``final_info`` with ``state_bound`` and the stage cost, masks, dtypes)."""
    from gymnasium.vector import AutoresetMode, SyncVectorEnv

    from lqbench.envs import LinearQuadraticEnv, LinearQuadraticVectorEnv, spawn_seeds
    from tests.envs.test_vector_env import _assert_same_info

    problem = task_problem("lqbench/Quadrotor-Finite-v1").replace(horizon=25)
    bound = state_bound(problem, 1.5)
    E, mode = 4, AutoresetMode.SAME_STEP
    native = LinearQuadraticVectorEnv(problem, E, autoreset_mode=mode, time_aware=True)
    ours = StateBoundVectorWrapper(native, bound)
    sync = SyncVectorEnv(
        [
            lambda: StateBoundWrapper(LinearQuadraticEnv(problem, time_aware=True), bound)
            for _ in range(E)
        ],
        autoreset_mode=mode,
    )
    np.testing.assert_array_equal(ours.reset(seed=2)[0], sync.reset(seed=spawn_seeds(2, E))[0])
    rng = np.random.default_rng(0)
    crossed = 0
    for _ in range(80):
        a = rng.uniform(-1, 1, (E, problem.m)).astype(np.float32)
        out_v, out_s = ours.step(a), sync.step(a)
        for x, y in zip(out_v[:4], out_s[:4], strict=True):
            np.testing.assert_array_equal(x, y)
            assert x.dtype == y.dtype
        _assert_same_info(out_v[4], out_s[4])
        crossed += int(out_v[4].get("final_info", {}).get("_state_bound", np.zeros(E)).sum())
    assert crossed > 5


def test_the_vector_state_bound_refuses_an_env_it_cannot_bound():
    from lqbench.envs import LinearQuadraticVectorEnv

    problem = task_problem(CARTPOLE)
    bound = state_bound(problem, DEFAULT_STATE_BOUND)
    with pytest.raises(ValueError, match=r"CartPole.*needs autoreset mode SAME_STEP; found"):
        StateBoundVectorWrapper(LinearQuadraticVectorEnv(problem, 2), bound)


def test_cartpole_discount_floors_are_the_published_ones():
    """9.8 % at gamma 0.98, 0.48 % at 0.995, 0.018 % at 0.999 (to the digits given); gamma = 1
    is the LQR (floor 0 to rounding)."""
    problem = task_problem(CARTPOLE)
    assert discount_floor(problem, 0.98) == pytest.approx(0.098, abs=5e-4)
    assert discount_floor(problem, 0.995) == pytest.approx(0.0048, abs=5e-5)
    assert discount_floor(problem, 0.999) == pytest.approx(0.00018, abs=5e-6)
    assert abs(discount_floor(problem, 1.0)) < 1e-9
    assert default_gamma(problem) == 0.995


def test_default_gamma_is_the_first_rung_of_the_ladder_under_the_target():
    for env_id in ("lqbench/DoubleIntegrator-v1", "lqbench/Spacecraft-v1", "lqbench/Random-v0"):
        problem = task_problem(env_id)
        gamma = default_gamma(problem)
        floors = [discount_floor(problem, g) for g in GAMMA_LADDER]
        i = GAMMA_LADDER.index(gamma)
        assert floors[i] <= FLOOR_TARGET or i == len(GAMMA_LADDER) - 1
        assert all(f > FLOOR_TARGET for f in floors[:i])


def test_a_discounting_learner_gets_the_task_gamma_unless_the_config_fixes_it():
    env = EnvSpec(CARTPOLE)
    assert resolve_method(MethodSpec(name="PPO"), env).hyperparams["gamma"] == 0.995
    fixed = MethodSpec(name="PPO", hyperparams={"gamma": 0.9})
    resolved = resolve_method(fixed, env)
    assert resolved.hyperparams["gamma"] == 0.9 and resolved.normalize.gamma == 0.9
    # the protocol's normalisation: rewards, clipped, at the learner's discount
    default = resolve_method(MethodSpec(name="SAC"), env).normalize
    assert default.norm_reward and not default.norm_obs and default.gamma == 0.995
    assert resolve_method(MethodSpec(name="LQR"), env).hyperparams == {}


def test_the_protocol_is_part_of_a_learned_run_hash_only():
    data = {
        "name": "t",
        "envs": [{"id": CARTPOLE}],
        "methods": [{"name": "LQR"}, {"name": "PPO", "total_timesteps": 256}],
        "seeds": [0],
    }
    lqr, ppo = expand_runs(parse_config(data, "t.yaml"))
    assert "training" not in lqr.resolved()
    assert ppo.resolved()["training"] == {"state_bound": DEFAULT_STATE_BOUND}
    off = expand_runs(parse_config({**data, "training": {"state_bound": None}}, "t.yaml"))[1]
    assert off.resolved()["training"] == {"state_bound": None}


@pytest.mark.parametrize("value", [0, -1.0, float("inf")])
def test_a_bad_state_bound_is_named(value, tmp_path):
    from lqbench.experiments.config import load_config

    path = tmp_path / "c.yaml"
    path.write_text(
        f"name: t\nenvs: [{{id: {CARTPOLE}}}]\nmethods: [{{name: LQR}}]\nseeds: [0]\n"
        f"training: {{state_bound: {value}}}\n".replace("inf", ".inf")
    )
    with pytest.raises(ConfigError, match=r"training.state_bound: expected a finite multiple > 0"):
        load_config(path)
