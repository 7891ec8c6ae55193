"""The humanoid balancing on one leg (MuJoCo's LQR tutorial): its sizes and tangent space, its
equilibrium in contact, its linearisation against ``mjd_transitionFD``, and the twin's LQR
keeping it standing."""

from __future__ import annotations

import dataclasses

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from lqbench.controllers import LQR, optimal_cost
from lqbench.envs import MUJOCO_PLANTS, MuJoCoQuadraticEnv, mujoco_id
from lqbench.envs.mujoco_kernel import anchor_to_floor, rotate_rows
from lqbench.envs.mujoco_model import (
    EQUILIBRIUM_RTOL,
    FD_EPS,
    EquilibriumError,
    TangentStepper,
    actuator_moments,
    residual_force,
    solve_contact_equilibrium,
    solve_equilibrium,
)
from lqbench.envs.plants.mujoco_plants import STANCE_ANKLE
from tests.envs.test_mujoco_env import _paired_costs, _t_half_width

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
    logarithm (a few dozen operations on numbers of size 1: 64 eps). (Without the floor
    anchor: the task's stepper anchors what it is given, below.)"""
    m = env.model
    assert (m.nq, m.nv, m.nu) == (28, 27, 21)
    assert (env.problem.n, env.problem.m) == (54, 21)
    stepper = TangentStepper(m, env.equilibrium, 1)
    rng = np.random.default_rng(0)
    for scale in (1e-3, 0.3):
        dx = scale * rng.standard_normal(2 * m.nv)
        stepper.set_state(dx)
        quat = stepper.data.qpos[3:7]
        assert abs(np.linalg.norm(quat) - 1.0) <= 64 * EPS
        assert not np.allclose(quat, env.equilibrium.qpos[3:7])  # the orientation did change
        np.testing.assert_allclose(stepper.state(), dx, rtol=0, atol=64 * EPS)


def test_the_equilibrium_in_contact_is_exact_and_a_rest_point_of_the_step(env):
    """The pose is the keyframe lowered by about the tutorial's height offset (it found
    -0.507 mm on a 1 um grid; solved with the ankle, -0.48 mm) with the left ankle's two
    angles moved by less than 0.02 rad; the residual force is zero on every coordinate, the
    root's included, to EQUILIBRIUM_RTOL of the gravity forces; and one Euler step from the
    pose with u* moves no coordinate by more than 1e-12 (rounding of the contact solver's
    sums: the unstable open loop doubles it in a few steps). The tutorial's own equilibrium,
    without the ankle, leaves torques of over 1 N m on the root, which no actuator supplies,
    and the same step leaves its pose by over 0.01."""
    m, eq = env.model, env.equilibrium
    key = m.key_qpos[1]
    ankle = [m.joint(n).qposadr[0] for n in STANCE_ANKLE]
    moved = np.flatnonzero(eq.qpos != key)
    assert set(moved) <= {2, *ankle}
    assert eq.qpos[2] - key[2] == pytest.approx(-0.5e-3, abs=0.05e-3)
    assert 0 < np.abs(eq.qpos[ankle] - key[ankle]).max() < 0.02
    data = mujoco.MjData(m)
    residual = residual_force(m, data, eq.qpos, eq.ctrl)
    np.testing.assert_array_equal(residual, eq.residual)
    scale = np.abs(data.qfrc_bias).max()
    assert np.abs(residual).max() <= EQUILIBRIUM_RTOL * scale
    stepper = TangentStepper(m, eq, 1)
    assert np.abs(stepper.step(np.zeros(2 * m.nv), np.zeros(m.nu))).max() <= 1e-12
    # the tutorial's equilibrium
    tutorial = solve_contact_equilibrium(m, key.copy())
    assert tutorial.qpos[2] - key[2] == pytest.approx(-0.507e-3, abs=1e-6)
    assert np.abs(tutorial.residual[3:6]).max() > 1.0
    moments = actuator_moments(m, data)
    assert np.linalg.matrix_rank(moments[:, 6:]) == 21  # every hinge actuated, the root not
    assert not np.abs(moments[:, :6]).any()
    away = TangentStepper(m, tutorial, 1).step(np.zeros(2 * m.nv), np.zeros(m.nu))
    assert np.abs(away).max() > 0.01


def test_a_balance_that_is_no_hinge_is_refused_by_name(env):
    with pytest.raises(EquilibriumError, match=r"balance of H must name hinge or slide joints"):
        solve_contact_equilibrium(
            env.model, env.model.key_qpos[1].copy(), balance=("root",), name="H"
        )


def _random_states(rng, count: int) -> list[np.ndarray]:
    """State errors with the body slid up to 0.5 m on the floor and turned up to 1 rad."""
    states = []
    for _ in range(count):
        dx = 0.01 * rng.standard_normal(54)
        dx[:2] = rng.uniform(-0.5, 0.5, 2)
        dx[3:6] += rng.uniform(-1.0, 1.0, 3)
        states.append(dx)
    return states


def test_the_floor_anchor_commutes_with_the_step_and_leaves_no_turn_about_the_vertical(env):
    """Sliding the body on the floor or turning it about the vertical changes none of its
    dynamics, so anchoring before a step changes nothing once the step's result is anchored:
    from 20 states far from the anchor (slid 0.5 m, turned 1 rad), anchor(step(X)) equals
    anchor(step(anchor(X))) to rounding (1e-12 on sizes of 1). Anchored, the root's x, y are
    the equilibrium's, its quaternion is a unit one whose rotation from q* has no world z
    part, and anchoring again changes nothing."""
    m, eq = env.model, env.equilibrium
    plain, anchored = TangentStepper(m, eq, 1), TangentStepper(m, eq, 1, anchor=True)
    rng = np.random.default_rng(1)
    for dx in _random_states(rng, 20):
        du = 0.1 * rng.standard_normal(m.nu)
        plain.set_state(anchored.chart().T @ dx)  # X: dx of the anchored chart, not anchored
        plain.advance(eq.ctrl + du, None)
        qpos, qvel = plain.data.qpos.copy()[None], plain.data.qvel.copy()[None]
        anchor_to_floor(qpos, qvel, eq.qpos)
        anchored.set_state(dx)
        anchored.advance(eq.ctrl + du, None)
        np.testing.assert_allclose(anchored.data.qpos, qpos[0], rtol=0, atol=1e-12)
        np.testing.assert_allclose(anchored.data.qvel, qvel[0], rtol=0, atol=1e-12)
        q = anchored.data.qpos
        assert abs(np.linalg.norm(q[3:7]) - 1.0) <= 4 * EPS
        np.testing.assert_array_equal(q[:2], eq.qpos[:2])
        r = np.empty(4)
        conj = eq.qpos[3:7] * np.array([1.0, -1.0, -1.0, -1.0])
        mujoco.mju_mulQuat(r, q[3:7], conj)
        assert abs(r[3]) <= 4 * EPS
        again_q, again_v = q.copy()[None], anchored.data.qvel.copy()[None]
        anchor_to_floor(again_q, again_v, eq.qpos)
        np.testing.assert_allclose(again_q[0], q, rtol=0, atol=4 * EPS)
        np.testing.assert_allclose(again_v[0], anchored.data.qvel, rtol=0, atol=4 * EPS)


def test_one_row_of_the_anchor_and_the_chart_is_bit_for_bit_a_batch_row():
    """The single env's row goes through Python floats (``anchor_to_floor``, ``rotate_rows``
    on one row), a batch through numpy: the same IEEE operations in the same order, so every
    row of a batch equals the row anchored (rotated) alone, exactly; also for a NaN row, a
    half turn about a horizontal axis (no twist defined), huge and tiny entries."""
    rng = np.random.default_rng(5)
    qpos_eq = np.r_[0.1, -0.2, 1.3, _unit(rng.standard_normal(4)), rng.standard_normal(5)]
    qpos = np.c_[rng.uniform(-1, 1, (40, 3)), rng.standard_normal((40, 4)), np.zeros((40, 5))]
    qpos[:, 3:7] /= np.linalg.norm(qpos[:, 3:7], axis=1, keepdims=True)
    qpos[1, 3:7] = np.nan
    qpos[2, 3:7] = [0.0, 1.0, 0.0, 0.0]  # a half turn about x from the identity
    qpos_eq_half = qpos_eq.copy()
    qpos_eq_half[3:7] = [1.0, 0.0, 0.0, 0.0]
    qpos[3, 3:7] *= 1e300
    qpos[4, 3:7] *= 1e-300
    qvel = rng.standard_normal((40, 11)) * np.logspace(-300, 300, 40)[:, None]
    R = np.linalg.qr(rng.standard_normal((3, 3)))[0]
    for eq in (qpos_eq, qpos_eq_half):
        batch_q, batch_v = qpos.copy(), qvel.copy()
        with np.errstate(all="ignore"):
            anchor_to_floor(batch_q, batch_v, eq)
        rotated = batch_v[:, 3:6].copy()
        rotate_rows(rotated, R)
        for i in range(40):
            one_q, one_v = qpos[i : i + 1].copy(), qvel[i : i + 1].copy()
            anchor_to_floor(one_q, one_v, eq)
            np.testing.assert_array_equal(one_q[0], batch_q[i])
            np.testing.assert_array_equal(one_v[0], batch_v[i])
            one = batch_v[i : i + 1, 3:6].copy()
            rotate_rows(one, R)
            np.testing.assert_array_equal(one[0], rotated[i])
    assert np.array_equal(batch_q[2, :2], qpos_eq_half[:2]) and np.isnan(batch_q[1, 3:7]).all()


def _unit(q: np.ndarray) -> np.ndarray:
    return q / np.linalg.norm(q)


def test_without_the_anchor_the_floors_directions_are_unreachable_modes_at_one():
    """Linearised at rest in contact, sliding and turning the whole body on the floor are
    three modes at lambda = 1 (the dynamics do not change along them) that no input reaches
    (each left eigenvector's reach |u'B| is finite-difference noise, 1e-6 of B's size), so
    the twin would not be stabilisable: in MuJoCo's chart A maps the floor directions (root
    x, root y, the turn about the vertical in the root's coordinates) to themselves. The
    anchor makes them lambda = 0: its A maps its floor coordinates (dx[0], dx[1], dx[5]) to
    zero."""
    spec = MUJOCO_PLANTS["Humanoid"]()
    m = spec.load()
    eq = spec.equilibrium_solver(m, m.key_qpos[1].copy(), name="H")
    A, B, _ = TangentStepper(m, eq, 1).linearize()
    w, U = np.linalg.eig(A.T)
    at_one = np.flatnonzero(np.abs(w - 1) < 1e-6)
    assert at_one.size == 3
    reach = np.abs(np.real(U[:, at_one]).T @ B).max(axis=1)
    assert reach.max() < 1e-6 * np.abs(B).max()
    Aa, _, _ = TangentStepper(m, eq, 1, anchor=True).linearize()
    assert not np.any(np.abs(np.linalg.eigvals(Aa) - 1) < 1e-6)
    R = np.empty(9)
    mujoco.mju_quat2Mat(R, eq.qpos[3:7])
    floor = np.zeros((54, 3))
    floor[0, 0] = floor[1, 1] = 1.0
    floor[3:6, 2] = R.reshape(3, 3).T @ np.array([0.0, 0.0, 1.0])  # world z in the root frame
    np.testing.assert_allclose(A @ floor, floor, rtol=0, atol=1e-6)
    # anchored, the state's chart gives the root's rotation in the world frame: the turn
    # about the vertical is the coordinate dx[5]
    world = np.zeros((54, 3))
    world[0, 0] = world[1, 1] = world[5, 2] = 1.0
    np.testing.assert_allclose(Aa @ world, 0.0, rtol=0, atol=1e-6)


def test_the_anchors_jacobian_is_its_finite_differences(env):
    """The closed form (the three floor coordinates zeroed) against centred differences of
    setting a state with the anchor, to FD_ERROR of entries of size 1; it is a projection of
    rank 2nv - 3, and an anchored state read back has those coordinates exactly 0."""
    stepper = env._stepper
    n = 2 * env.model.nv
    P = stepper.anchor_jacobian()
    D = np.empty((n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = FD_EPS
        stepper.set_state(e)
        plus = stepper.state()
        stepper.set_state(-e)
        D[:, j] = (plus - stepper.state()) / (2 * FD_EPS)
    np.testing.assert_allclose(D, P, rtol=0, atol=5 * EPS / FD_EPS)
    np.testing.assert_allclose(P @ P, P, rtol=0, atol=4 * EPS)
    assert np.linalg.matrix_rank(P) == n - 3
    for dx in _random_states(np.random.default_rng(2), 5):
        stepper.set_state(dx)
        assert not stepper.state()[[0, 1, 5]].any()
        stepper.advance(env.equilibrium.ctrl, None)
        assert not stepper.state()[[0, 1, 5]].any()


def test_anchor_needs_a_free_root():
    model = MUJOCO_PLANTS["MuJoCoCartPole"]().load()
    eq = solve_equilibrium(model, model.qpos0.copy(), name="cart")
    with pytest.raises(ValueError, match=r"anchor needs a model whose first joint is a free"):
        TangentStepper(model, eq, 1, anchor=True)


def test_finite_differences_of_the_step_agree_with_mjd_transition_fd(env):
    """Both are centred differences (step FD_EPS) of one Euler step in contact, in the chart
    about q* (the equilibrium is a rest point: the unperturbed step returns to it). Without
    the floor anchor, the step's (A, B) equal ``mjd_transitionFD``'s to rounding: FD_ERROR per
    entry of each of the two differences, on entries of size up to max|A|. The task's step
    anchors its result and gives the root's rotation in the world frame (``chart`` T, a
    rotation), so its (A, B) are MuJoCo's carried to that chart and mapped by the anchor's
    Jacobian P, ``P T A T'`` and ``P T B``, to that bound for each of the 2nv products of a
    column."""
    m, nv = env.model, env.model.nv
    A, B = env.transition_fd()
    A_plain, B_plain, _ = TangentStepper(m, env.equilibrium, 1).linearize()
    fd_error = 5 * EPS / FD_EPS
    bound = 2 * fd_error * max(1.0, np.abs(A).max())
    np.testing.assert_allclose(A_plain, A, rtol=0, atol=bound)
    np.testing.assert_allclose(B_plain, B, rtol=0, atol=bound)
    A_env, B_env, _ = env.step_jacobians()
    P, T = env._stepper.anchor_jacobian(), env._stepper.chart()
    assert np.abs(A_env - A).max() > 0.1  # the anchor does change the step
    np.testing.assert_allclose(A_env, P @ T @ A @ T.T, rtol=0, atol=2 * nv * bound)
    np.testing.assert_allclose(B_env, P @ T @ B, rtol=0, atol=2 * nv * bound)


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


def _step_prediction_error(env: MuJoCoQuadraticEnv, scale: float) -> float:
    """Median over 10 anchored states of size ``scale`` and hinge forces of the task's size
    times ``scale / 0.01`` (the states' size in an episode) of |x+ - (A dx + G f)| /
    |A dx + G f - dx|: the twin's error on one step's change."""
    A, _, G = env.step_jacobians()
    stepper = env._stepper
    P = stepper.anchor_jacobian()
    rng = np.random.default_rng(5)
    errors = []
    for _ in range(10):
        dx = P @ (scale * rng.standard_normal(A.shape[0]))
        f = np.array(env.plant.force_noise) * rng.standard_normal(G.shape[1]) * scale / 0.01
        linear = A @ dx + G @ f
        error = np.linalg.norm(stepper.step(dx, np.zeros(env.model.nu), f) - linear)
        errors.append(error / np.linalg.norm(linear - dx))
    return float(np.median(errors))


def test_the_tight_solver_tolerance_makes_the_step_differentiable(env):
    """The contact solver stops when an iteration gains less than ``opt.tolerance``: at
    MuJoCo's default 1e-8 that leaves the step a function of the state only to about 1e-8,
    which centred differences with step 1e-6 turn into errors of order 1e-2 in the step's
    Jacobians (the force map G most); the twin then mispredicts even a 1e-6 step's change by
    over 5% (12% measured). At the plant's 1e-12 the differences are clean and the error is
    the step's curvature, of order the step size (under 1e-3 at 1e-6; 2e-4 measured)."""
    assert env.model.opt.tolerance == 1e-12
    assert _step_prediction_error(env, 1e-6) < 1e-3
    default = dataclasses.replace(MUJOCO_PLANTS["Humanoid"](), solver_tolerance=None)
    loose = MuJoCoQuadraticEnv(default)
    assert loose.model.opt.tolerance == 1e-8
    assert _step_prediction_error(loose, 1e-6) > 0.05


@pytest.mark.slow
def test_the_lqr_cost_at_a_small_spread_is_the_twins_optimum():
    """Monte Carlo (100 episodes, common seeds, 99% t-intervals) of the twin's LQR on the
    humanoid at spread 0.25 (the foot's contacts stay closed): the twin driven by the same
    initial states and forces has mean E[J*] (its interval contains it), and the paired
    excess of the humanoid's cost over the twin's, J - J_lin, has an interval that contains
    0 and lies within 10% of E[J*]. (At the tutorial's pose, v0 of this task, the humanoid
    cost 73 times E[J*].)"""
    env = MuJoCoQuadraticEnv(MUJOCO_PLANTS["Humanoid"](), spread=0.25)
    exact = optimal_cost(env.problem)
    J, J_lin = _paired_costs(env, np.arange(50_000, 50_100))
    level = 1 - 0.01 / 2
    assert abs(J_lin.mean() - exact) <= _t_half_width(J_lin, level), (J_lin.mean(), exact)
    D = J - J_lin
    half = _t_half_width(D, level)
    assert abs(D.mean()) <= half, (D.mean() / exact, half / exact)
    assert (abs(D.mean()) + half) / exact < 0.1, (D.mean() / exact, half / exact)
