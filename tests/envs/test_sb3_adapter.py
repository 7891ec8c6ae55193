"""SB3VecEnv: DummyVecEnv semantics on the native vector env; SB3 agents train on it."""

from __future__ import annotations

import numpy as np
import pytest
from stable_baselines3 import PPO, SAC, TD3
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from lqbench.controllers import LQR, env_setup
from lqbench.envs.sb3_adapter import SB3VecEnv, make_sb3_vec_env


@pytest.mark.parametrize(
    "env_id",
    ["lqbench/DoubleIntegrator-v1", "lqbench/Quadrotor-Finite-v1", "lqbench/CartPole-PO-v1"],
)
def test_adapter_reproduces_dummy_vec_env_exactly(env_id):
    """Same observations, rewards, dones and infos as make_vec_env's DummyVecEnv of Monitors."""
    ours = make_sb3_vec_env(env_id, 3, seed=5, horizon=6)
    ref = make_vec_env(env_id, 3, seed=5, env_kwargs={"horizon": 6})
    assert isinstance(ours, VecEnv)
    np.testing.assert_array_equal(ours.reset(), ref.reset())
    rng = np.random.default_rng(1)
    dones = 0
    for _ in range(15):
        act = rng.uniform(-1, 1, (3, *ours.action_space.shape)).astype(np.float32)
        (o1, r1, d1, i1), (o2, r2, d2, i2) = ours.step(act), ref.step(act)
        for x, y in [(o1, o2), (r1, r2), (d1, d2)]:
            np.testing.assert_array_equal(x, y)
            assert x.dtype == y.dtype
        for a, b in zip(i1, i2, strict=True):
            assert a["cost"] == b["cost"]
            assert a["TimeLimit.truncated"] == b["TimeLimit.truncated"]
            assert ("terminal_observation" in a) == ("terminal_observation" in b)
            if "terminal_observation" in b:
                dones += 1
                np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])
                assert a["terminal_cost"] == b["terminal_cost"]
                assert (a["episode"]["r"], a["episode"]["l"]) == (
                    b["episode"]["r"],
                    b["episode"]["l"],
                )
    assert dones == 6  # two episode ends of three envs


def test_adapter_reproduces_dummy_vec_env_on_a_mujoco_task_whose_envs_end_apart():
    """A MuJoCo task's envs end their episodes on their own (lost, here under random actions):
    each env's observations, rewards, dones and info (``lost`` included) are DummyVecEnv's."""
    env_id = "lqbench/MuJoCoInvertedPendulum-v0"
    ours = make_sb3_vec_env(env_id, 3, seed=5)
    ref = make_vec_env(env_id, 3, seed=5)
    np.testing.assert_array_equal(ours.reset(), ref.reset())
    rng = np.random.default_rng(1)
    apart = 0
    for _ in range(40):
        act = rng.uniform(-1, 1, (3, 1)).astype(np.float32)
        (o1, r1, d1, i1), (o2, r2, d2, i2) = ours.step(act), ref.step(act)
        for x, y in [(o1, o2), (r1, r2), (d1, d2)]:
            np.testing.assert_array_equal(x, y)
            assert x.dtype == y.dtype
        apart += int(0 < d1.sum() < 3)
        for a, b in zip(i1, i2, strict=True):
            plain = ("episode", "terminal_observation")
            assert {k: v for k, v in a.items() if k not in plain} == {
                k: v for k, v in b.items() if k not in plain
            }
            assert ("episode" in a) == ("episode" in b)
            if "episode" in b:
                assert (a["episode"]["r"], a["episode"]["l"]) == (
                    b["episode"]["r"],
                    b["episode"]["l"],
                )
                np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])
    assert apart > 0  # some steps end some envs' episodes and not the others'


def test_truncation_flag_and_attributes_for_controllers():
    env = make_sb3_vec_env("lqbench/DoubleIntegrator-v1", 2, seed=0, horizon=2)
    env.reset()
    zeros = np.zeros((2, 1), np.float32)
    _, _, done, infos = env.step(zeros)
    assert not done.any() and not infos[0]["TimeLimit.truncated"]
    _, _, done, infos = env.step(zeros)
    assert done.all() and all(i["TimeLimit.truncated"] for i in infos)
    problem, observe, time_aware = env_setup(env)
    assert problem is env.venv.problem and observe == "state" and time_aware is False
    assert env.get_attr("observe", indices=[1]) == ["state"]
    assert env.get_attr("state", indices=0)[0].shape == (2,)
    assert env.env_method("__repr__")[0] == repr(env.venv)
    assert env.env_is_wrapped(Monitor) == [True, True]
    with pytest.raises(ValueError, match="set_attr sets 'time_aware' for all envs"):
        env.set_attr("time_aware", True, indices=[0])
    with pytest.raises(TypeError, match="LinearQuadraticVectorEnv or a MuJoCoQuadraticVectorEnv"):
        SB3VecEnv("not a vector env")


def test_lqr_evaluates_on_the_adapter_and_vecnormalize_wraps_it():
    env = make_sb3_vec_env("lqbench/CartPole-v1", 4, seed=3)
    mean, _ = evaluate_policy(LQR.from_env(env), env, n_eval_episodes=4)
    assert np.isfinite(mean) and mean < 0
    norm = VecNormalize(env)
    assert norm.reset().shape == (4, 4)


@pytest.mark.slow
@pytest.mark.parametrize("algo", [PPO, SAC, TD3])
def test_sb3_agents_train_on_the_adapter(algo):
    env = make_sb3_vec_env("lqbench/DoubleIntegrator-v1", 2 if algo is PPO else 1, seed=0)
    small = {"policy_kwargs": {"net_arch": [32, 32]}, "batch_size": 32}
    kwargs = {"n_steps": 64} if algo is PPO else {"learning_starts": 200}
    model = algo("MlpPolicy", env, seed=0, device="cpu", **small, **kwargs)
    model.set_logger(Logger(None, []))  # SB3's default logger would make a folder in $TMPDIR
    model.learn(total_timesteps=300)
    assert model.num_timesteps >= 300
    action, _ = model.predict(env.reset(), deterministic=True)
    assert action.shape == (env.num_envs, 1)
