"""LinearQuadraticVectorEnv: bitwise equal to single envs, Gymnasium's vector API, bad input."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import SyncVectorEnv

from lqbench.envs import (
    AutoresetMode,
    LinearQuadraticEnv,
    LinearQuadraticVectorEnv,
    MuJoCoQuadraticVectorEnv,
    env_ids,
    make_task,
    spawn_seeds,
)
from lqbench.envs.linear_env import NOISE_BLOCK
from tests.envs.task_kinds import is_mujoco

VARIANT_ENVS = [
    ("DoubleIntegrator", "nominal"),
    ("Quadrotor", "po"),
    ("MassSpringDamper6", "finite"),
    ("GraphLaplacian", "sat"),
    ("ShearBuilding", "box"),  # a state set with its penalty and state_violation info
]


def _assert_same_info(a, b):
    assert a.keys() == b.keys()
    for key in a:
        if isinstance(a[key], dict):
            _assert_same_info(a[key], b[key])
        elif a[key].dtype == object:
            assert all(np.array_equal(x, y) for x, y in zip(a[key], b[key], strict=True))
        else:
            np.testing.assert_array_equal(a[key], b[key])
            assert a[key].dtype == b[key].dtype


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
@pytest.mark.parametrize(("plant", "variant"), VARIANT_ENVS)
def test_vector_env_equals_sync_vector_env_of_single_envs_bitwise(plant, variant, mode):
    """Same observations, rewards, flags and infos (dtype too), across three autoresets."""
    pb = make_task(plant, variant, horizon=6)
    kwargs = {"time_aware": variant == "finite"}
    E = 4
    vec = LinearQuadraticVectorEnv(pb, E, autoreset_mode=mode, **kwargs)
    sync = SyncVectorEnv(
        [lambda: LinearQuadraticEnv(pb, **kwargs) for _ in range(E)], autoreset_mode=mode
    )
    obs_v, _ = vec.reset(seed=7)
    obs_s, _ = sync.reset(seed=spawn_seeds(7, E))
    np.testing.assert_array_equal(obs_v, obs_s)
    rng = np.random.default_rng(0)
    for _ in range(20):
        a = rng.uniform(-2, 2, (E, pb.m)).astype(np.float32)
        out_v, out_s = vec.step(a), sync.step(a)
        for x, y in zip(out_v[:4], out_s[:4], strict=True):
            np.testing.assert_array_equal(x, y)
            assert x.dtype == y.dtype
        _assert_same_info(out_v[4], out_s[4])


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
@pytest.mark.parametrize(("plant", "variant"), [*VARIANT_ENVS, ("CartPole", "po")])
def test_partial_resets_equal_sync_vector_env_bitwise_as_episodes_drift_apart(plant, variant, mode):
    """``reset(options={"reset_mask": m})`` restarts only the marked envs, each from its own
    generator: the envs' episodes then end at different steps, across noise blocks, and every
    step is still SyncVectorEnv's of single envs (observations, rewards, flags, infos)."""
    horizon = NOISE_BLOCK + 7 if variant == "po" else 9
    pb = make_task(plant, variant, horizon=horizon)
    kwargs = {"time_aware": variant == "finite"}
    E = 4
    vec = LinearQuadraticVectorEnv(pb, E, autoreset_mode=mode, **kwargs)
    sync = SyncVectorEnv(
        [lambda: LinearQuadraticEnv(pb, **kwargs) for _ in range(E)], autoreset_mode=mode
    )
    np.testing.assert_array_equal(vec.reset(seed=3)[0], sync.reset(seed=spawn_seeds(3, E))[0])
    rng = np.random.default_rng(2)
    apart, ended = 0, np.zeros(E, dtype=bool)
    for step in range(3 * horizon):
        mask = None
        if step % 4 == 1 and step < horizon:  # then the episodes run to their ends apart
            mask = rng.random(E) < 0.4
            mask[step % E] = True
        elif ended.any() and not ended.all():  # the others, beside envs that just autoreset
            mask = ~ended
        if mask is not None:
            out_v, out_s = (
                vec.reset(options={"reset_mask": mask}),
                sync.reset(options={"reset_mask": mask}),
            )
            np.testing.assert_array_equal(out_v[0], out_s[0])
            assert out_v[1] == out_s[1] == {}
        a = rng.uniform(-1, 1, (E, pb.m)).astype(np.float32)
        out_v, out_s = vec.step(a), sync.step(a)
        for x, y in zip(out_v[:4], out_s[:4], strict=True):
            np.testing.assert_array_equal(x, y)
            assert x.dtype == y.dtype
        _assert_same_info(out_v[4], out_s[4])
        ended = out_v[2] | out_v[3]
        apart += int(ended.any() and not ended.all())
    assert apart > 0  # some steps end some episodes and not the others


def test_env_i_follows_the_single_env_with_the_ith_spawned_seed_over_noise_blocks():
    """Bitwise states and costs over an episode longer than one noise block, then a reset."""
    pb = make_task("Random", horizon=NOISE_BLOCK + 5)
    E, seeds = 3, spawn_seeds(123, 3)
    vec = LinearQuadraticVectorEnv(pb, E)
    singles = [LinearQuadraticEnv(pb) for _ in range(E)]
    vec.reset(seed=123)
    for env, s in zip(singles, seeds, strict=True):
        env.reset(seed=s)
    rng = np.random.default_rng(1)
    for _ in range(2 * pb.horizon + 1):
        a = rng.uniform(-1, 1, (E, pb.m)).astype(np.float32)
        *_, info = vec.step(a)
        for i, env in enumerate(singles):
            if env._k == pb.horizon:  # the vector env's NEXT_STEP reset
                env.reset()
                np.testing.assert_array_equal(vec.states[i], env.state)
                continue
            *_, info_i = env.step(a[i])
            assert info["cost"][i] == info_i["cost"]
            np.testing.assert_array_equal(vec.states[i], env.state)


def test_spawn_seeds_are_the_documented_function_of_the_seed():
    seeds = spawn_seeds(5, 3)
    children = np.random.SeedSequence(5).spawn(3)
    assert seeds == [int(c.generate_state(1, np.uint64)[0]) >> 1 for c in children]
    assert len(set(spawn_seeds(0, 1000))) == 1000 and all(0 <= s < 2**63 for s in seeds)


def test_make_vec_uses_the_native_vector_env_for_every_id():
    """Every task has a native vector env: the linear ones a ``LinearQuadraticVectorEnv``, the
    MuJoCo ones a ``MuJoCoQuadraticVectorEnv``, with the single env's spaces and options."""
    assert any(is_mujoco(i) for i in env_ids())
    for env_id in env_ids():
        venv = gym.make_vec(env_id, num_envs=3, vectorization_mode="vector_entry_point")
        native = MuJoCoQuadraticVectorEnv if is_mujoco(env_id) else LinearQuadraticVectorEnv
        assert isinstance(venv, native)
        assert venv.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
        modes = set(venv.metadata["autoreset_modes"])
        both = {AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP}
        # the MuJoCo envs also leave an ended episode alone until reset (their episodes end apart)
        assert modes == (both | {AutoresetMode.DISABLED} if is_mujoco(env_id) else both)
        single = gym.make(env_id).unwrapped
        assert venv.single_observation_space == single.observation_space
        assert venv.single_action_space == single.action_space
        assert venv.time_aware == single.time_aware and venv.observe == single.observe
        venv.close()
    venv = gym.make_vec("lqbench/CartPole-v1", num_envs=2)  # the default mode picks it too
    assert isinstance(venv, LinearQuadraticVectorEnv)
    same = gym.make_vec("lqbench/CartPole-v1", num_envs=2, autoreset_mode="SameStep")
    assert same.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP


def test_reset_is_deterministic_and_seedless_reset_continues():
    pb = make_task("CartPole", horizon=3)
    a, b = LinearQuadraticVectorEnv(pb, 4), LinearQuadraticVectorEnv(pb, 4)
    np.testing.assert_array_equal(a.reset(seed=1)[0], b.reset(seed=1)[0])
    assert not np.array_equal(a.reset()[0], b.reset(seed=1)[0])
    single = LinearQuadraticEnv(pb)
    single.reset(seed=spawn_seeds(1, 4)[2])
    single.reset()
    np.testing.assert_array_equal(b.reset()[0][2], single._observation())


@pytest.mark.parametrize(
    ("actions", "match"),
    [
        (np.full((2, 1), np.nan, np.float32), r"Quad: actions must be finite; found NaN or inf"),
        (np.array([[0.0], [np.inf]], np.float32), r"actions must be finite.*envs \[1\]"),
        (np.zeros((2, 2), np.float32), r"Quad: actions must have shape \(num_envs, m\) = "
         r"\(2, 1\); found shape \(2, 2\)"),
        (np.zeros(2, np.float32), r"found shape \(2,\)"),
    ],
)  # fmt: skip
def test_bad_actions_raise_value_error_naming_the_env(di, actions, match):
    venv = LinearQuadraticVectorEnv(di.replace(name="Quad"), 2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        venv.step(actions)


def test_bad_actions_name_the_registered_id():
    venv = gym.make_vec("lqbench/Spacecraft-v1", num_envs=2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"lqbench/Spacecraft-v1: actions must be finite"):
        venv.step(np.full((2, 3), np.nan, np.float32))


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"num_envs": 0}, ValueError, r"num_envs of DoubleIntegrator must be an integer >= 1; "
         r"found 0"),
        ({"observe": "pixels"}, ValueError, r"observe .*'state' or 'output'; found 'pixels'"),
        ({"autoreset_mode": "Disabled"}, ValueError, r"autoreset_mode .*one of \['NextStep', "
         r"'SameStep'\]; found 'Disabled'"),
        ({"autoreset_mode": "sometimes"}, ValueError, r"autoreset_mode .*found 'sometimes'"),
        ({"problem": "not a problem"}, TypeError, r"problem must be an LQProblem"),
    ],
)  # fmt: skip
def test_bad_constructor_arguments(di, kwargs, error, match):
    args = {"problem": di, "num_envs": 2} | kwargs
    with pytest.raises(error, match=match):
        LinearQuadraticVectorEnv(args.pop("problem"), args.pop("num_envs"), **args)


def test_step_before_reset_and_bad_reset_arguments(di):
    venv = LinearQuadraticVectorEnv(di, 2)
    with pytest.raises(RuntimeError, match="reset"):
        venv.step(np.zeros((2, 1), np.float32))
    with pytest.raises(ValueError, match=r"list of num_envs=2 ints; found a list of 3"):
        venv.reset(seed=[1, 2, 3])
    with pytest.raises(RuntimeError, match=r"call reset\(\) without reset_mask"):
        venv.reset(options={"reset_mask": np.ones(2, bool)})
    with pytest.raises(
        ValueError, match=r"reset takes no options but reset_mask; found \['other'\]"
    ):
        venv.reset(options={"other": 1})
    venv.reset(seed=0)
    for mask, match in [
        ([True, False], r"bool numpy array of shape \(num_envs,\) = \(2,\); found list"),
        (np.ones(3, bool), r"found ndarray of dtype bool and shape \(3,\)"),
        (np.ones(2), r"found ndarray of dtype float64 and shape \(2,\)"),
        (np.zeros(2, bool), r"must mark at least one env; found none"),
    ]:
        with pytest.raises(ValueError, match=match):
            venv.reset(options={"reset_mask": mask})
    with pytest.raises(ValueError, match=r"takes no seed .* found seed=4"):
        venv.reset(seed=4, options={"reset_mask": np.ones(2, bool)})
