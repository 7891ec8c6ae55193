"""Every registered task: determinism, common random numbers and exact paired regret, the optimal
cost against theory."""

from __future__ import annotations

import copy
import pickle

import gymnasium as gym
import numpy as np
import pytest
import scipy.stats

from lqbench.controllers import LQG, LQR, optimal_cost
from lqbench.envs import (
    MUJOCO_VARIANTS,
    PLANT_VARIANTS,
    PLANTS,
    VARIANTS,
    env_id,
    env_ids,
    make_task,
    mujoco_id,
)
from lqbench.envs.registration import _rounded
from tests.envs.task_kinds import skip_mujoco

FULLY_OBSERVED = [i for i in env_ids() if "-PO-v" not in i]
OPTIMUM_IDS = [env_id(p, v) for p in sorted(PLANTS) for v in ("nominal", "finite")]


def test_every_plant_is_registered_in_every_variant():
    expected = {env_id(p, v) for p in PLANTS for v in PLANT_VARIANTS[p]}
    assert set(PLANT_VARIANTS["CartPole"]) == set(VARIANTS)
    mujoco = {
        mujoco_id(p, v, twin=twin)
        for p, variants in MUJOCO_VARIANTS.items()
        for v in variants
        for twin in (False, True)
    }
    assert expected | mujoco == set(env_ids())
    assert "lqbench/CartPole-Finite-v1" in expected and "lqbench/Quadrotor-Sat-v1" in expected


#: Why the test of the linear noise skips the MuJoCo tasks.
NO_LINEAR_NOISE = (
    "its noise is a generalised force inside MuJoCo's step, not an additive w[k] to recover "
    "from x[k+1] - A x[k] - B u[k] (test_mujoco_env.py tests its common random numbers from "
    "the applied forces)"
)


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


def _optimal_policy(venv):
    """The task's optimal policy: LQR on the state, LQG (time-varying Kalman filter) on outputs."""
    if venv.observe == "state":
        return LQR.from_problem(venv.problem, time_aware=venv.time_aware)
    return LQG.from_problem(venv.problem, observe="output", time_aware=venv.time_aware)


class _Exploring:
    """A policy plus uniform action noise from its own generator: the optimal policy's
    actions changed by up to half the box on every step, as an exploring learner's are."""

    def __init__(self, policy, seed: int) -> None:
        self.policy, self.rng = policy, np.random.default_rng(seed)

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        a, state = self.policy.predict(obs, state)
        return (a + self.rng.uniform(-0.5, 0.5, a.shape)).astype(np.float32), state


def _trajectories(env_id_, seeds, policy_for):
    """One vector env of len(seeds) envs (env i reset with seeds[i]) under ``policy_for(venv)``:
    the states (E, T+1, n), physical inputs applied (E, T, m), observations (E, T+1, d) and J
    of each env's first episode (which ends before T where a MuJoCo task's state is lost)."""
    venv = gym.make_vec(env_id_, num_envs=len(seeds)).unwrapped
    pb, policy = venv.problem, policy_for(venv)
    obs, _ = venv.reset(seed=list(seeds))
    X, U, Y, J, state = [venv.states], [], [obs], np.zeros(len(seeds)), None
    running = np.ones(len(seeds), dtype=bool)
    for _ in range(pb.horizon):
        a, state = policy.predict(obs, state)
        a = np.asarray(a, np.float32).astype(np.float64)
        U.append(pb.u_scale * (np.clip(a, -1.0, 1.0) if pb.saturate else a))
        obs, _, terminated, truncated, info = venv.step(a)
        X.append(venv.states)
        Y.append(obs)
        J += np.where(running, info["cost"], 0.0)
        ended = running & (terminated | truncated)
        if ended.any():
            J[ended] += info["terminal_cost"][ended]
        running &= ~ended
    assert not running.any()
    X, U, Y = (np.stack(v, axis=1) for v in (X, U, Y))
    return X, U, Y, J


def _process_noise(pb, X, U):
    """w[k] = x[k+1] - A x[k] - B u[k] recovered from a trajectory, and a bound on its rounding
    error: the env and this recomputation each sum n + m products (error at most
    (n + m) eps sum |G_j z_j|, Higham's gamma bound) and round x[k+1] and w[k] once more."""
    x, x_next = X[:, :-1], X[:, 1:]
    w = x_next - x @ pb.A.T - U @ pb.B.T
    size = np.abs(x) @ np.abs(pb.A).T + np.abs(U) @ np.abs(pb.B).T + np.abs(x_next)
    return w, 2 * (pb.n + pb.m + 2) * np.finfo(float).eps * size


def _sensor_noise(pb, X, Y):
    """v[k] = y[k] - C x[k] recovered from a trajectory, and a bound on its rounding error: the
    observation is rounded to float32 (relative error eps32 / 2) and C x sums n products."""
    y = Y[..., : pb.p].astype(np.float64)
    v = y - X @ pb.C.T
    err = np.finfo(np.float32).eps * np.abs(y)
    return v, err + 2 * (pb.n + 1) * np.finfo(float).eps * (np.abs(X) @ np.abs(pb.C).T)


@pytest.mark.parametrize("env_id_", env_ids())
def test_the_noise_realisation_does_not_depend_on_the_actions(env_id_):
    """Common random numbers, what makes paired regret exact: the optimal policy and a policy
    with other actions (the optimum plus exploration noise), run on the same seeds, start from
    the same x0 (bit for bit) and receive the same process noise w[k] and sensor noise v[k]
    (recovered from each trajectory, to the rounding of that recovery: float64 for w, the
    float32 observation for v), while different seeds give different noise."""
    skip_mujoco(env_id_, NO_LINEAR_NOISE)
    seeds = list(range(1_000_000, 1_000_008))
    X_a, U_a, Y_a, _ = _trajectories(env_id_, seeds, _optimal_policy)
    X_b, U_b, Y_b, _ = _trajectories(env_id_, seeds, lambda v: _Exploring(_optimal_policy(v), 1))
    pb = gym.make(env_id_).unwrapped.problem
    assert np.abs(U_a - U_b).max() > 0.1 * pb.u_scale.min()  # the actions do differ
    np.testing.assert_array_equal(X_a[:, 0], X_b[:, 0])
    np.testing.assert_array_equal(Y_a[:, 0], Y_b[:, 0])
    (w_a, err_a), (w_b, err_b) = _process_noise(pb, X_a, U_a), _process_noise(pb, X_b, U_b)
    assert np.all(np.abs(w_a - w_b) <= err_a + err_b)
    if np.any(pb.W):
        assert np.abs(w_a[0] - w_a[1]).max() > 1e3 * (err_a[0] + err_a[1]).max()  # other seed
    else:  # a deterministic task (-Det): no noise at all, and other seeds start elsewhere
        assert np.all(np.abs(w_a) <= err_a)
        assert not np.array_equal(X_a[0, 0], X_a[1, 0])
    if not pb.fully_observed:
        (v_a, err_a), (v_b, err_b) = _sensor_noise(pb, X_a, Y_a), _sensor_noise(pb, X_b, Y_b)
        assert np.all(np.abs(v_a - v_b) <= err_a + err_b)
        assert np.abs(v_a[0] - v_a[1]).max() > 1e3 * (err_a[0] + err_a[1]).max()


@pytest.mark.parametrize("env_id_", env_ids())
def test_paired_regret_of_the_optimal_controller_is_exactly_zero(env_id_):
    """The optimal controller scored twice through different code paths: built from a fresh
    ``make_vec`` task and stepped in one batched vector env, and built ``from_env`` and
    stepped in separate single envs (``gym.make``, all wrappers) reset with the same seeds.
    Both see the same episodes, so their paired regret is exactly zero, episode by episode
    (an episode lost early, on a MuJoCo task, ends at the same step in both)."""
    seeds = list(range(1_000_000, 1_000_008))
    J_vector = _trajectories(env_id_, seeds, _optimal_policy)[-1]
    envs = [gym.make(env_id_) for _ in seeds]
    reference = LQR if envs[0].unwrapped.observe == "state" else LQG
    policy = reference.from_env(envs[0])
    obs = np.stack([env.reset(seed=s)[0] for env, s in zip(envs, seeds, strict=True)])
    J_single, state = np.zeros(len(seeds)), None
    done = np.zeros(len(seeds), dtype=bool)
    for _ in range(envs[0].unwrapped.problem.horizon):
        actions, state = policy.predict(obs, state)
        for i in np.flatnonzero(~done):
            obs[i], _, terminated, truncated, info = envs[i].step(actions[i])
            J_single[i] += info["cost"]
            if terminated or truncated:
                J_single[i] += info["terminal_cost"]
                done[i] = True
    assert done.all() and np.all(np.isfinite(J_vector))
    np.testing.assert_array_equal(J_vector - J_single, np.zeros(len(seeds)))


@pytest.mark.parametrize("env_id_", OPTIMUM_IDS)
def test_lqr_monte_carlo_cost_matches_the_exact_optimum(env_id_):
    """E[J*] lies in the t-interval of 400 LQR episodes, at familywise level 99% (Bonferroni
    over the parametrised ids: per-id level 1 - 0.01 / len(OPTIMUM_IDS))."""
    J = _episode_costs(env_id_, list(range(2000, 2400)))
    level = 1.0 - 0.01 / len(OPTIMUM_IDS)
    half = scipy.stats.t.ppf(0.5 + level / 2, len(J) - 1) * J.std(ddof=1) / np.sqrt(len(J))
    exact = optimal_cost(gym.make(env_id_).unwrapped.problem)
    assert abs(J.mean() - exact) <= half, (J.mean(), exact, half)


PARTIALLY_OBSERVED = [i for i in env_ids() if "-PO-v" in i]


@pytest.mark.parametrize("env_id_", PARTIALLY_OBSERVED)
def test_lqg_is_the_exact_optimum_of_every_partially_observed_task(env_id_):
    """E[J*] (closed form, LQG) lies in the t-interval of 400 LQG episodes at familywise level
    99% (Bonferroni over the ids)."""
    skip_mujoco(
        env_id_,
        "the LQG of its linear twin is a reference, not its optimum (test_mujoco_env.py tests "
        "that the nonlinear cost tends to the twin's E[J*] as the initial spread shrinks)",
    )
    problem = gym.make(env_id_).unwrapped.problem
    J = _episode_costs(
        env_id_, list(range(3000, 3400)), LQG.from_problem(problem, observe="output")
    )
    level = 1.0 - 0.01 / len(PARTIALLY_OBSERVED)
    half = scipy.stats.t.ppf(0.5 + level / 2, len(J) - 1) * J.std(ddof=1) / np.sqrt(len(J))
    exact = optimal_cost(problem)
    assert abs(J.mean() - exact) <= half, (J.mean(), exact, half)


#: Copies of linear tasks (state, output, finite horizon) and of every MuJoCo plant.
COPIED_IDS = [
    "lqbench/DoubleIntegrator-v1",
    "lqbench/CartPole-PO-v1",
    "lqbench/Quadrotor-Finite-v1",
    *(mujoco_id(p) for p in sorted(MUJOCO_VARIANTS)),
]


@pytest.mark.parametrize("env_id", COPIED_IDS)
@pytest.mark.parametrize("how", ["deepcopy", "pickle"])
def test_a_copy_continues_exactly_and_independently(env_id, how):
    """Factories copy a prototype env (``copy.deepcopy``) and process pools pickle one: a copy
    taken mid-episode steps bit for bit as the original does, and stepping it leaves the
    original where it was (the copy's step buffers are its own)."""
    env = gym.make(env_id).unwrapped
    env.reset(seed=5)
    rng = np.random.default_rng(2)
    actions = rng.uniform(-0.1, 0.1, (6, *env.action_space.shape)).astype(np.float32)
    env.step(actions[0])
    twin = copy.deepcopy(env) if how == "deepcopy" else pickle.loads(pickle.dumps(env))
    before = env.state
    for a in actions[1:]:
        out_copy = twin.step(a)
        np.testing.assert_array_equal(env.state, before)  # the original did not move
        out = env.step(a)
        np.testing.assert_array_equal(out[0], out_copy[0])
        assert out[1:] == out_copy[1:]
        before = env.state


@pytest.mark.parametrize("env_id", ["lqbench/Quadrotor-v1", "lqbench/MassSpringDamper6-v1"])
def test_the_task_fingerprint_ignores_rounding_and_sees_a_change(env_id):
    """The fingerprint is the same on every machine: another BLAS kernel changes a task's
    matrices at rounding level only (about 1e-16 of each matrix's largest entry, every digit
    of an entry that exact arithmetic makes 0), which must not change the rounded content; a
    change of one entry by 1e-6 of its matrix's scale must."""
    pb = gym.make(env_id).unwrapped.problem
    rng = np.random.default_rng(0)
    for name in ("A", "B", "Q", "W"):
        M = np.asarray(getattr(pb, name), dtype=np.float64)
        scale = np.abs(M).max()
        noisy = M + 4e-16 * scale * rng.standard_normal(M.shape)  # rounding of a BLAS kernel
        assert _rounded(noisy) == _rounded(M), name
        changed = M.copy()
        changed.flat[int(np.argmax(np.abs(M)))] += 1e-6 * scale
        assert _rounded(changed) != _rounded(M), name
    # entries at rounding level beside order-1 ones round to 0, whatever their digits
    assert _rounded([1.0, 7.754818242684634e-26]) == _rounded([1.0, -1.3234889800848443e-23])
    assert _rounded([0.0, 0.0]) == _rounded([0.0, -0.0]) != _rounded([0.0, 1e-300])
    assert _rounded([np.inf, 1.0])["values"][0] == "inf"


def test_a_task_is_built_once_and_shared_read_only():
    """``make_task`` returns the problem it built for the same arguments (of the same types);
    the shared problem cannot be changed in place, and other arguments build another one."""
    box = make_task("Quadrotor", "box")
    assert make_task("Quadrotor", "box") is box
    for array in (box.A, box.Q, box.x0_cov, box.u_scale, box.state_set.H, box.state_set.h):
        assert not array.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        box.A[0, 0] = 1.0
    heavier = make_task("DoubleIntegrator", mass=2)
    assert heavier is make_task("DoubleIntegrator", mass=2)
    assert heavier is not make_task("DoubleIntegrator")
    np.testing.assert_array_equal(heavier.B, make_task("DoubleIntegrator", mass=2.0).B)
    with pytest.raises(ValueError, match=r"mass.*a finite number.*found True"):
        make_task("DoubleIntegrator", mass=True)  # hashes as 1, still refused
    listed = make_task("Quadrotor", inertia=[0.003, 0.003, 0.005])  # unhashable: built anew
    assert listed is not make_task("Quadrotor", inertia=[0.003, 0.003, 0.005])
