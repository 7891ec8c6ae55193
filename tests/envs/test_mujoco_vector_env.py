"""MuJoCoQuadraticVectorEnv: bitwise equal to single envs over whole episodes (lost ones and
autoresets included), Gymnasium's vector API, bad input."""

from __future__ import annotations

import copy
import dataclasses

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from gymnasium.wrappers.vector import RecordEpisodeStatistics

from lqbench.controllers import LQR
from lqbench.envs import (
    MUJOCO_PLANTS,
    MuJoCoQuadraticEnv,
    MuJoCoQuadraticVectorEnv,
    mujoco_id,
    spawn_seeds,
)
from lqbench.envs.linear_env import NOISE_BLOCK
from lqbench.envs.mujoco_env import MUJOCO_MAX_CONTROL
from lqbench.envs.mujoco_kernel import INPUTS, PHYSICS
from tests.envs.test_vector_env import _assert_same_info

PLANT_NAMES = sorted(MUJOCO_PLANTS)
#: Task options of the comparisons: nominal; partially observed, finite and time-aware (both
#: noise streams, the terminal cost in the reward); saturated from a wide spread.
OPTIONS = {
    "nominal": {},
    "po-finite": {"observe": "output", "time_aware": True, "finite_qf_factor": 0.5},
    "sat-wide": {"saturate": True, "spread": 5.0},
}


def _short(plant: str, horizon: int) -> object:
    return dataclasses.replace(MUJOCO_PLANTS[plant](), horizon=horizon)


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
@pytest.mark.parametrize("options", list(OPTIONS))
@pytest.mark.parametrize("plant", PLANT_NAMES)
def test_vector_env_equals_sync_vector_env_of_single_envs_bitwise(plant, options, mode):
    """Same observations, rewards, flags and infos (dtype too) as Gymnasium's SyncVectorEnv of
    single envs seeded with the spawned seeds, over 100 steps of 40-step episodes: the twin's
    LQR on the true state plus exploration noise, and env 0 pushed hard from its sixth step on, so
    that episodes end both lost and at the time limit, each env on its own, and autoreset."""
    spec, opts, E = _short(plant, 40), OPTIONS[options], 4
    vec = MuJoCoQuadraticVectorEnv(spec, E, autoreset_mode=mode, **opts)
    single = MuJoCoQuadraticEnv(spec, **opts)  # copies: one build (the humanoid's is slow)
    sync = SyncVectorEnv([lambda: copy.deepcopy(single) for _ in range(E)], autoreset_mode=mode)
    K = LQR.from_problem(vec.problem.replace(C=None, V=None)).K / vec.env.u_scale[:, None]
    obs_v, _ = vec.reset(seed=3)
    obs_s, _ = sync.reset(seed=spawn_seeds(3, E))
    np.testing.assert_array_equal(obs_v, obs_s)
    rng = np.random.default_rng(0)
    ends = {"lost": 0, "time limit": 0}
    for t in range(100):
        a = -vec.states @ K.T + rng.uniform(-0.05, 0.05, (E, vec.model.nu))
        if t % 40 >= 5:
            a[0] = 50.0
        out_v, out_s = vec.step(a.astype(np.float32)), sync.step(a.astype(np.float32))
        for x, y in zip(out_v[:4], out_s[:4], strict=True):
            np.testing.assert_array_equal(x, y)
            assert x.dtype == y.dtype
        _assert_same_info(out_v[4], out_s[4])
        info = out_v[4].get("final_info", out_v[4])
        ended = out_v[2] | out_v[3]
        lost = info.get("_lost", np.zeros(E, bool))
        ends["lost"] += int(np.sum(ended & lost))
        ends["time limit"] += int(np.sum(ended & ~lost))
    assert ends["lost"] > 0 and ends["time limit"] > 0, ends
    vec.close()


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
def test_partial_resets_equal_sync_vector_env_bitwise(mode):
    """``reset(options={"reset_mask": m})`` restarts only the marked envs from their own
    generators (sensor noise blocks included), also right beside envs that just autoreset."""
    spec, opts, E = _short("MuJoCoCartPole", 12), OPTIONS["po-finite"], 4
    vec = MuJoCoQuadraticVectorEnv(spec, E, autoreset_mode=mode, **opts)
    single = MuJoCoQuadraticEnv(spec, **opts)
    sync = SyncVectorEnv([lambda: copy.deepcopy(single) for _ in range(E)], autoreset_mode=mode)
    np.testing.assert_array_equal(vec.reset(seed=3)[0], sync.reset(seed=spawn_seeds(3, E))[0])
    rng = np.random.default_rng(4)
    ended, partial = np.zeros(E, dtype=bool), 0
    for t in range(60):
        mask = None
        if t % 5 == 2 and t < 30:
            mask = rng.random(E) < 0.4
            mask[t % E] = True
        elif ended.any() and not ended.all():
            mask = ~ended
        if mask is not None:
            partial += 1
            out_v, out_s = (
                vec.reset(options={"reset_mask": mask}),
                sync.reset(options={"reset_mask": mask}),
            )
            np.testing.assert_array_equal(out_v[0], out_s[0])
        a = rng.uniform(-0.3, 0.3, (E, vec.model.nu)).astype(np.float32)
        out_v, out_s = vec.step(a), sync.step(a)
        for x, y in zip(out_v[:4], out_s[:4], strict=True):
            np.testing.assert_array_equal(x, y)
        _assert_same_info(out_v[4], out_s[4])
        ended = out_v[2] | out_v[3]
    assert partial > 6
    vec.close()


def test_disabled_autoreset_leaves_ended_envs_alone_until_reset():
    """Autoreset ``DISABLED``: each env follows its single env until its episode ends; then it
    is not stepped (its physics state stays, reward 0, no flags, no info, the same
    observation) until a partial reset restarts it as the single env's ``reset()`` does."""
    spec, opts, E = _short("MuJoCoCartPole", 30), OPTIONS["po-finite"], 4
    vec = MuJoCoQuadraticVectorEnv(spec, E, autoreset_mode=AutoresetMode.DISABLED, **opts)
    singles = [MuJoCoQuadraticEnv(spec, **opts) for _ in range(E)]
    obs, _ = vec.reset(seed=5)
    last = [env.reset(seed=s)[0] for env, s in zip(singles, spawn_seeds(5, E), strict=True)]
    np.testing.assert_array_equal(obs, np.stack(last))
    rng = np.random.default_rng(2)
    over = np.zeros(E, dtype=bool)
    alone = restarted = 0
    for t in range(70):
        if t == 45 and over.any():  # restart the envs that ended
            obs, _ = vec.reset(options={"reset_mask": over.copy()})
            for i in np.flatnonzero(over):
                last[i] = singles[i].reset()[0]
                restarted += 1
            over[:] = False
            np.testing.assert_array_equal(obs, np.stack(last))
        a = rng.uniform(-1, 1, (E, vec.model.nu)).astype(np.float32)
        a[0] = 20.0  # env 0 loses the pole early
        physics = vec._physics.copy()
        obs, rewards, terminated, truncated, info = vec.step(a)
        for i, env in enumerate(singles):
            if over[i]:
                alone += 1
                np.testing.assert_array_equal(vec._physics[i], physics[i])
                np.testing.assert_array_equal(obs[i], last[i])
                assert rewards[i] == 0 and not terminated[i] and not truncated[i]
                assert not any(info[k][i] for k in info if k.startswith("_"))
                continue
            o, r, term, trunc, inf = env.step(a[i])
            np.testing.assert_array_equal(obs[i], o)
            assert (rewards[i], terminated[i], truncated[i]) == (r, term, trunc)
            assert info["cost"][i] == inf["cost"] and info["_cost"][i]
            last[i], over[i] = o, term or trunc
    assert alone > 10 and restarted > 0
    vec.close()


@pytest.mark.parametrize("plant", PLANT_NAMES)
def test_env_i_follows_the_single_env_across_noise_blocks_and_an_autoreset(plant):
    """Partially observed task (process and sensor noise) under the twin's LQR on the true
    state, episodes longer than one noise block: env i's states, costs and observations are
    the single env's with the i-th spawned seed, bit for bit, through the first episode, its
    time-limit end, the NEXT_STEP reset and into the second episode."""
    spec, E = _short(plant, NOISE_BLOCK + 4), 3
    vec = MuJoCoQuadraticVectorEnv(spec, E, observe="output")
    singles = [copy.deepcopy(vec.env) for _ in range(E)]
    K = LQR.from_problem(vec.problem.replace(C=None, V=None)).K
    obs_v, _ = vec.reset(seed=11)
    for env, s in zip(singles, spawn_seeds(11, E), strict=True):
        env.reset(seed=s)
    steps = 0
    for _ in range(spec.horizon + 10):
        a = (-(vec.states @ K.T) / vec.env.u_scale).astype(np.float32)
        obs_v, *_, info = vec.step(a)
        for i, env in enumerate(singles):
            if env._k == spec.horizon:  # the vector env's NEXT_STEP reset
                obs_i, _ = env.reset()
            else:
                obs_i, _, _, _, info_i = env.step(a[i])
                assert info["cost"][i] == info_i["cost"]
                assert "_lost" not in info  # the LQR keeps every episode
                steps += 1
            np.testing.assert_array_equal(vec.states[i], env.state)
            np.testing.assert_array_equal(obs_v[i], obs_i)
    assert steps == E * (spec.horizon + 9)


@pytest.mark.filterwarnings("ignore:overflow encountered in cast:RuntimeWarning")
def test_a_step_that_mujoco_warns_about_is_recomputed_as_the_single_env_steps():
    """An input just below MuJoCo's largest control makes ``qacc`` exceed mjMAXVAL in the
    first sub-step: MuJoCo warns, and ``mujoco.rollout`` stops stepping that env (its time
    stands still), while the single env's ``mj_step`` goes on. The vector env recomputes that
    env's step, so it still equals the single env bit for bit (and the episode is lost)."""
    spec, E = MUJOCO_PLANTS["InvertedPendulum"](), 3
    vec = MuJoCoQuadraticVectorEnv(spec, E)
    sync = SyncVectorEnv([lambda: copy.deepcopy(vec.env) for _ in range(E)])
    vec.reset(seed=1)
    sync.reset(seed=spawn_seeds(1, E))
    a = np.zeros((E, 1), np.float32)
    a[1] = 0.99 * MUJOCO_MAX_CONTROL / vec.env.u_scale[0]
    # what a rollout alone does with env 1's first step
    m = vec.model
    inputs = np.zeros((1, vec.frame_skip, mujoco.mj_stateSize(m, INPUTS)))
    inputs[..., 0] = vec.env.u_scale[0] * float(a[1, 0])
    out, _ = mujoco.rollout.rollout(m, mujoco.MjData(m), vec._physics[1:2], inputs,
                                    control_spec=INPUTS)  # fmt: skip
    assert out[0, -1, 0] == out[0, 0, 0] == m.opt.timestep  # stopped after one sub-step
    for lost in ([False, True, False], None, [False, True, False]):  # lost, reset, lost
        out_v, out_s = vec.step(a), sync.step(a)
        for x, y in zip(out_v[:4], out_s[:4], strict=True):
            np.testing.assert_array_equal(x, y)
        _assert_same_info(out_v[4], out_s[4])
        assert out_v[4].get("_lost", np.zeros(E)).tolist() == (lost or [False] * E)
    assert mujoco.mj_stateSize(m, PHYSICS) == vec._physics.shape[1]


@pytest.mark.parametrize("nthread", [0, 2, 3])
def test_the_episodes_do_not_depend_on_the_number_of_threads(nthread):
    """The envs' trajectories are the same bits whatever the thread count (0: the caller)."""
    runs = []
    for threads in (nthread, 1):
        vec = gym.make_vec(
            mujoco_id("MuJoCoInvertedDoublePendulum"), num_envs=5, nthread=threads
        ).unwrapped
        assert vec.nthread == (0 if threads == 1 else threads)
        obs = [vec.reset(seed=2)[0]]
        rng = np.random.default_rng(4)
        for _ in range(30):
            obs.append(vec.step(rng.uniform(-0.3, 0.3, (5, 1)).astype(np.float32))[0])
        runs.append(np.array(obs))
        vec.close()
    np.testing.assert_array_equal(runs[0], runs[1])


def test_gymnasium_vector_api_and_wrappers():
    """Observations lie in the batched space, seeded resets repeat, a seedless reset continues
    each env's generator (as the single env's), and Gymnasium's vector wrappers run on it."""
    env_id = mujoco_id("MuJoCoCartPole", "po")
    a, b = gym.make_vec(env_id, num_envs=3), gym.make_vec(env_id, num_envs=3)
    obs, info = a.reset(seed=5)
    assert obs in a.observation_space and info == {}
    np.testing.assert_array_equal(obs, b.reset(seed=5)[0])
    single = gym.make(env_id).unwrapped
    single.reset(seed=spawn_seeds(5, 3)[2])
    np.testing.assert_array_equal(a.reset()[0][2], single.reset()[0])
    stats = RecordEpisodeStatistics(a)
    stats.reset(seed=0)
    for _ in range(5):
        obs, rewards, *_ = stats.step(stats.action_space.sample())
        assert obs in a.observation_space and rewards.dtype == np.float64
    assert a.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    a.close()


@pytest.mark.parametrize(
    ("actions", "match"),
    [
        (np.full((2, 1), np.nan, np.float32), r"MuJoCoCartPole-v0: actions must be finite; "
         r"found NaN or inf in envs \[0, 1\]"),
        (np.array([[0.0], [np.inf]], np.float32), r"actions must be finite.*envs \[1\]"),
        (np.zeros((2, 2), np.float32), r"actions must have shape \(num_envs, nu\) = \(2, 1\); "
         r"found shape \(2, 2\)"),
    ],
)  # fmt: skip
def test_bad_actions_raise_value_error_naming_the_env(actions, match):
    venv = gym.make_vec(mujoco_id("MuJoCoCartPole"), num_envs=2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        venv.step(actions)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"num_envs": 0}, r"num_envs of MuJoCoCartPole must be an integer >= 1; found 0"),
        ({"nthread": -1}, r"nthread of MuJoCoCartPole must be an integer >= 0; found -1"),
        ({"autoreset_mode": "Sometimes"}, r"autoreset_mode of MuJoCoCartPole must be one of "
         r"\['NextStep', 'SameStep', 'Disabled'\]; found 'Sometimes'"),
        ({"spread": -1.0}, r"spread of MuJoCoCartPole must be a finite number > 0; found -1.0"),
    ],
)  # fmt: skip
def test_bad_constructor_arguments(kwargs, match):
    args = {"num_envs": 2} | kwargs
    with pytest.raises(ValueError, match=match):
        MuJoCoQuadraticVectorEnv(MUJOCO_PLANTS["MuJoCoCartPole"](), args.pop("num_envs"), **args)


def test_step_before_reset_and_bad_reset_arguments():
    venv = MuJoCoQuadraticVectorEnv(MUJOCO_PLANTS["MuJoCoCartPole"](), 2)
    with pytest.raises(RuntimeError, match=r"MuJoCoCartPole: call reset\(\) before step\(\)"):
        venv.step(np.zeros((2, 1), np.float32))
    with pytest.raises(ValueError, match=r"list of num_envs=2 ints; found a list of 3"):
        venv.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match=r"reset takes no options"):
        venv.reset(options={"other": np.ones(2, bool)})
    venv.reset(seed=1)
    with pytest.raises(ValueError, match=r"MuJoCoCartPole: options\['reset_mask'\] must be a bool"):
        venv.reset(options={"reset_mask": np.ones(3, bool)})
