"""The humanoid balancing on one leg (MuJoCo's LQR tutorial): its sizes and tangent space, its
equilibrium in contact, its linearisation against ``mjd_transitionFD``, and the twin's LQR
keeping it standing."""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from lqbench.controllers import LQR
from lqbench.envs import MUJOCO_PLANTS, MuJoCoQuadraticEnv, mujoco_id
from lqbench.envs.mujoco_model import (
    EQUILIBRIUM_RTOL,
    FD_EPS,
    actuator_moments,
    residual_force,
)

EPS = np.finfo(float).eps
ENV_ID = mujoco_id("MuJoCoHumanoid")


@pytest.fixture(scope="module")
def env() -> MuJoCoQuadraticEnv:
    return MuJoCoQuadraticEnv(MUJOCO_PLANTS["Humanoid"]())


def test_sizes_and_the_tangent_space_of_the_free_joint(env):
    """54 states (27 tangent coordinates, the free joint's quaternion counted by its 3
    rotation coordinates) and 21 inputs; a state error put into the data
    (``mj_integratePos``) and read back (``mj_differentiatePos``) is itself, and the root's
    quaternion stays a unit quaternion, to the rounding of the quaternion's exponential and
    logarithm (a few dozen operations on numbers of size 1: 64 eps)."""
    m = env.model
    assert (m.nq, m.nv, m.nu) == (28, 27, 21)
    assert (env.problem.n, env.problem.m) == (54, 21)
    rng = np.random.default_rng(0)
    for scale in (1e-3, 0.3):
        dx = scale * rng.standard_normal(2 * m.nv)
        env._stepper.set_state(dx)
        quat = env._stepper.data.qpos[3:7]
        assert abs(np.linalg.norm(quat) - 1.0) <= 64 * EPS
        assert not np.allclose(quat, env.equilibrium.qpos[3:7])  # the orientation did change
        np.testing.assert_allclose(env._stepper.state(), dx, rtol=0, atol=64 * EPS)


def test_the_equilibrium_in_contact_is_the_tutorials_and_its_residual_is_checked(env):
    """The pose is the keyframe lowered by the tutorial's height offset (-0.5 mm; it found
    -0.507 mm on a 1 um grid, refined here to the sign change), the control leaves no residual
    on the actuated joints (least squares of a square, full-rank map: rounding), the vertical
    residual is the root finder's step (2e-12 m) times the contact's vertical stiffness, and
    what remains are the root torques the contacts of this pose do not balance, under 1% of
    the body's weight times its height (3.5 N m against 400 N x 1.2 m)."""
    m, eq = env.model, env.equilibrium
    key = m.key_qpos[1]
    offset = eq.qpos[2] - key[2]
    assert offset == pytest.approx(-0.507e-3, abs=1e-6)
    np.testing.assert_array_equal(np.delete(eq.qpos, 2), np.delete(key, 2))
    data = mujoco.MjData(m)
    residual = residual_force(m, data, eq.qpos, eq.ctrl)
    np.testing.assert_array_equal(residual, eq.residual)
    scale = np.abs(data.qfrc_bias).max()
    moments = actuator_moments(m, data)
    actuated = np.abs(moments).sum(axis=0) > 0
    assert actuated.tolist() == [False] * 6 + [True] * 21
    assert np.linalg.matrix_rank(moments[:, 6:]) == 21
    assert np.abs(residual[actuated]).max() <= EQUILIBRIUM_RTOL * scale
    # the vertical force's slope at the pose, from two inverse-dynamics evaluations 1 um apart
    up, down = eq.qpos.copy(), eq.qpos.copy()
    up[2] += 5e-7
    down[2] -= 5e-7
    stiffness = abs(
        residual_force(m, data, up, eq.ctrl)[2] - residual_force(m, data, down, eq.ctrl)[2]
    )
    stiffness /= 1e-6
    assert abs(residual[2]) <= stiffness * 2e-12 + 100 * EPS * scale
    assert np.abs(residual[:2]).max() <= 100 * EPS * scale  # gravity and the normals: vertical
    weight = m.body_subtreemass[1] * np.linalg.norm(m.opt.gravity)
    assert 0 < np.abs(residual[3:6]).max() < 0.01 * weight * eq.qpos[2]


def _chart_change(env: MuJoCoQuadraticEnv, q_from, q_to, at) -> np.ndarray:
    """(nv, nv) Jacobian at ``at`` of the map from tangent coordinates about ``q_from`` to those
    about ``q_to`` (identity where the pose is flat, a rotation's correction on the root)."""
    m, nv = env.model, env.model.nv

    def chart(v):
        q = q_from.copy()
        mujoco.mj_integratePos(m, q, np.ascontiguousarray(v), 1.0)
        out = np.zeros(nv)
        mujoco.mj_differentiatePos(m, out, 1.0, q_to, q)
        return out

    D = np.empty((nv, nv))
    for j in range(nv):
        e = np.zeros(nv)
        e[j] = FD_EPS
        D[:, j] = (chart(at + e) - chart(at - e)) / (2 * FD_EPS)
    return D


def test_finite_differences_of_the_step_agree_with_mjd_transition_fd(env):
    """Both are centred differences (step FD_EPS) of one Euler step in contact, with the next
    state in different charts: the env's about the equilibrium pose q*, MuJoCo's about the
    unperturbed next pose, which the root torques left by the equilibrium turn away from q*.
    Mapped into MuJoCo's chart (the chart change's Jacobian, by centred differences too), the
    env's (A, B) equal ``mjd_transitionFD``'s to rounding: FD_ERROR per entry of each of the
    two differences and of the nv products that map a column. Without the chart change they
    differ by about 5e-5, well above that."""
    m, nv = env.model, env.model.nv
    A_fd, B_fd, _ = env.step_jacobians()
    A, B = env.transition_fd()
    stepper = env._stepper
    x1 = stepper.step(np.zeros(2 * nv), np.zeros(m.nu))
    q1 = stepper.data.qpos.copy()
    T = np.eye(2 * nv)
    T[:nv, :nv] = _chart_change(env, env.equilibrium.qpos, q1, x1[:nv])
    fd_error = 5 * EPS / FD_EPS
    bound = (2 + nv) * fd_error * max(1.0, np.abs(A).max())
    assert np.abs(A_fd - A).max() > 5 * bound  # the charts do differ
    np.testing.assert_allclose(T @ A_fd, A, rtol=0, atol=bound)
    np.testing.assert_allclose(T @ B_fd, B, rtol=0, atol=bound)


def test_the_twins_lqr_keeps_the_humanoid_standing_for_whole_episodes():
    """The tutorial's result under this task's noise and initial spread: the LQR designed on
    the twin, applied to the nonlinear humanoid, loses none of three 5 s episodes, and at
    their end the root is within 2 cm of its equilibrium height (it stands on its leg)."""
    env = gym.make(ENV_ID)
    policy = LQR.from_env(env)
    eq = env.unwrapped.equilibrium
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        terminated = truncated = False
        while not (terminated or truncated):
            action, _ = policy.predict(obs)
            obs, _, terminated, truncated, info = env.step(action)
        assert truncated and not terminated and "lost" not in info
        assert abs(env.unwrapped._stepper.data.qpos[2] - eq.qpos[2]) < 0.02
