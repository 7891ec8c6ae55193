"""MuJoCo tasks against theory: equilibria, the cart-pole against its analytic model, the
linearisation against ``mjd_transitionFD``, LQR on the twin, and the env conventions."""

from __future__ import annotations

import dataclasses
import math

import gymnasium as gym
import mujoco
import numpy as np
import pytest
import scipy.linalg
import scipy.stats

from lqbench.controllers import LQG, LQR, optimal_cost
from lqbench.envs import (
    MUJOCO_PLANTS,
    MUJOCO_VARIANTS,
    MuJoCoPlant,
    MuJoCoQuadraticEnv,
    cart_pole,
    mujoco_id,
    plant_record,
)
from lqbench.envs.mujoco_env import MUJOCO_MAX_CONTROL
from lqbench.envs.mujoco_model import FD_EPS, continuous_jacobians, residual_force

PLANT_NAMES = sorted(MUJOCO_PLANTS)
#: The plants without contacts: an exact equilibrium (every coordinate actuated or solved for),
#: a smooth step and a diagonal cost (the humanoid's tests are at the end).
SMOOTH_PLANTS = [p for p in PLANT_NAMES if p != "Humanoid"]
TASKS = [(p, v) for p in sorted(MUJOCO_VARIANTS) for v in MUJOCO_VARIANTS[p]]
MUJOCO_IDS = [mujoco_id(p, v) for p, v in TASKS]
#: Linear CartPole state (x, x_dot, theta, theta_dot) -> tangent order (x, theta, x_dot, theta_dot).
TANGENT_ORDER = [0, 2, 1, 3]
EPS = np.finfo(float).eps
#: Bound on a centred difference's error of a function of size ~|f| with step h = FD_EPS:
#: rounding eps |f| / h (the truncation h^2 |f'''| / 6 is ~1e-12 here), with a factor 5 for the
#: sums inside MuJoCo's step.
FD_ERROR = 5 * EPS / FD_EPS


def _env(plant: str, **options) -> MuJoCoQuadraticEnv:
    return MuJoCoQuadraticEnv(MUJOCO_PLANTS[plant](), **options)


def _quiet(plant: str) -> MuJoCoPlant:
    """The plant without process noise."""
    spec = MUJOCO_PLANTS[plant]()
    return dataclasses.replace(spec, force_noise=(0.0,) * len(spec.force_noise))


# -- equilibria --------------------------------------------------------------------------------


@pytest.mark.parametrize("plant", SMOOTH_PLANTS)
def test_the_equilibrium_has_zero_residual_force_and_is_stationary(plant):
    env = _env(plant)
    eq = env.equilibrium
    data = mujoco.MjData(env.model)
    residual = residual_force(env.model, data, eq.qpos, eq.ctrl)
    gravity = np.abs(data.qfrc_bias).max()
    assert np.abs(residual).max() <= 1e-10 * max(gravity, 1.0), residual
    np.testing.assert_array_equal(residual, eq.residual)
    # held there with u = u*, the step leaves it to rounding
    quiet = MuJoCoQuadraticEnv(_quiet(plant))
    quiet._stepper.set_state(np.zeros(2 * env.model.nv))
    quiet._stepper.advance(eq.ctrl, None)
    assert np.abs(quiet._stepper.state()).max() <= 100 * EPS


def test_inverted_pendulums_upright_pose_is_solved_for():
    """Gymnasium's pole leans (fromto 0.001 m over 0.6 m): qpos = 0 leaves a hinge force of
    -0.0246 N m, and the solved pose turns the pole axis vertical, theta* = -atan(0.001/0.6)."""
    env = _env("InvertedPendulum")
    data = mujoco.MjData(env.model)
    at_zero = residual_force(env.model, data, np.zeros(2), np.zeros(1))
    assert at_zero[0] == 0.0 and at_zero[1] == pytest.approx(-0.0246, abs=5e-5)
    theta = env.equilibrium.qpos[1]
    assert theta == pytest.approx(-math.atan(0.001 / 0.6), abs=1e-12)
    assert env.equilibrium.ctrl == pytest.approx([0.0], abs=1e-14)


# -- the cart-pole against the analytic model ----------------------------------------------------


def test_cart_pole_model_has_the_linear_plants_parameters():
    model = _env("MuJoCoCartPole").model
    np.testing.assert_array_equal(model.body_mass[1:], [1.0, 0.1])
    np.testing.assert_allclose(model.body_ipos[2], [0, 0, 0.5])
    assert model.body_inertia[2, 1] == pytest.approx(0.1 * 1.0**2 / 12, rel=1e-15)
    assert model.opt.gravity[2] == -9.8
    assert np.all(model.dof_damping == 0) and np.all(model.dof_armature == 0)


def test_cart_pole_continuous_linearisation_is_the_analytic_model():
    """The Jacobian of MuJoCo's accelerations at the equilibrium is the linear CartPole's
    (Ac, Bc) of Florian's equations, to centred-difference accuracy."""
    env = _env("MuJoCoCartPole")
    Ac, Bc = continuous_jacobians(env.model, env.equilibrium)
    lin = cart_pole().continuous
    P = TANGENT_ORDER
    scale = max(1.0, np.abs(lin.Ac).max())
    np.testing.assert_allclose(Ac, lin.Ac[np.ix_(P, P)], rtol=0, atol=FD_ERROR * scale)
    np.testing.assert_allclose(Bc, lin.Bc[P], rtol=0, atol=FD_ERROR * scale)


def _discretisation_errors(integrator: str, substeps: tuple[int, ...]) -> np.ndarray:
    """Largest entry error of the env step's (A, B) against the exact zero-order-hold sample of
    the analytic model over dt = 0.02 s, with ``substeps`` MuJoCo steps of dt / k."""
    lin, dt = cart_pole().continuous, 0.02
    M = scipy.linalg.expm(np.block([[lin.Ac, lin.Bc], [np.zeros((1, 5))]]) * dt)
    P = TANGENT_ORDER
    Ad, Bd = M[:4, :4][np.ix_(P, P)], M[:4, 4:][P]
    errors = []
    for k in substeps:
        pb = _env("MuJoCoCartPole", frame_skip=k, timestep=dt / k, integrator=integrator).problem
        errors.append(max(np.abs(pb.A - Ad).max(), np.abs(pb.B - Bd).max()))
    return np.array(errors)


@pytest.mark.parametrize(("integrator", "order"), [("rk4", 4), ("euler", 1)])
def test_cart_pole_step_converges_to_the_exact_discretisation_at_the_integrators_order(
    integrator, order
):
    """Halving MuJoCo's step divides the error of the env step against the analytic model's
    exact discretisation by 2^order (RK4: 16, semi-implicit Euler: 2). The ratio's deviation
    from 2^order is of relative size h |lambda|_max (the next term of the error expansion)."""
    substeps = (1, 2, 4, 8)
    errors = _discretisation_errors(integrator, substeps)
    lam = np.abs(np.linalg.eigvals(cart_pole().continuous.Ac)).max()
    for i in range(len(substeps) - 1):
        h = 0.02 / substeps[i]
        ratio = errors[i] / errors[i + 1]
        assert abs(ratio - 2**order) <= 2**order * h * lam, (errors, ratio)


# -- the linearisation ---------------------------------------------------------------------------


@pytest.mark.parametrize("plant", SMOOTH_PLANTS)
@pytest.mark.parametrize("integrator", ["euler", "implicitfast"])
def test_finite_differences_of_the_step_agree_with_composed_mjd_transition_fd(plant, integrator):
    """Both are centred differences of the same map at the same step: they differ by rounding
    (FD_ERROR per entry and sub-step)."""
    env = _env(plant, integrator=integrator)
    A, B = env.transition_fd()
    bound = FD_ERROR * env.frame_skip * max(1.0, np.abs(env.problem.A).max())
    np.testing.assert_allclose(A, env.problem.A, rtol=0, atol=bound)
    np.testing.assert_allclose(B, env.problem.B, rtol=0, atol=bound)


def test_mjd_transition_fd_refuses_rk4_with_a_clear_error():
    with pytest.raises(ValueError, match="mjd_transitionFD does not support the RK4 integrator"):
        _env("MuJoCoCartPole").transition_fd()


@pytest.mark.parametrize("plant", PLANT_NAMES)
def test_the_twin_carries_the_cost_noise_and_initial_spread_of_the_env(plant):
    env = _env(plant, spread=3.0)
    pb, spec = env.unwrapped.linearize(), env.plant
    if spec.state_cost is None:
        np.testing.assert_array_equal(pb.Q, np.diag(spec.state_weights))
    else:
        T = env._stepper.chart()  # the identity but on a floor (the humanoid's)
        Q = T @ spec.state_cost(env.model, env.equilibrium) @ T.T
        np.testing.assert_array_equal(pb.Q, 0.5 * (Q + Q.T))
    np.testing.assert_array_equal(pb.R, np.diag(spec.input_weights))
    P = env._stepper.anchor_jacobian()  # the identity but on a floor (the humanoid's)
    x0_cov = P @ np.diag((3.0 * np.array(spec.x0_std)) ** 2) @ P.T
    np.testing.assert_array_equal(pb.x0_cov, 0.5 * (x0_cov + x0_cov.T))
    np.testing.assert_array_equal(pb.u_scale, 0.5 * np.diff(env.model.actuator_ctrlrange)[:, 0])
    # W is the force covariance through the force map G = d x+ / d qfrc_applied
    _, _, G = env._stepper.linearize()
    np.testing.assert_allclose(pb.W, G @ np.diag(np.square(spec.force_noise)) @ G.T, atol=1e-18)
    assert pb.dt == pytest.approx(env.model.opt.timestep * env.frame_skip, rel=1e-15)


@pytest.mark.parametrize("plant", PLANT_NAMES)
def test_the_reported_cost_is_the_quadratic_cost_of_the_pre_step_state_and_input(plant):
    env = _env(plant)
    pb = env.problem
    env.reset(seed=4)
    rng = np.random.default_rng(0)
    for _ in range(5):
        dx, a = env.state, rng.uniform(-0.2, 0.2, env.model.nu).astype(np.float32)
        du = pb.u_scale * a.astype(np.float64)
        _, reward, *_, info = env.step(a)
        expected = dx @ pb.Q @ dx + du @ pb.R @ du
        assert info["cost"] == pytest.approx(expected, rel=1e-14) and reward == -info["cost"]


# -- LQR on the twin -------------------------------------------------------------------------------


@pytest.mark.parametrize("plant", SMOOTH_PLANTS)
def test_lqr_on_the_twin_stabilises_the_plant_from_small_perturbations(plant):
    """Noise-free, from a perturbation of 1e-3 x0_std, the nonlinear closed loop follows the
    twin's linear closed loop to relative O(amplitude^2) (1e-6, plus the twin's
    finite-difference error) and decays as the twin predicts: the twin's closed loop is
    stable and the state shrinks by its predicted factor."""
    env = MuJoCoQuadraticEnv(_quiet(plant), spread=1e-3)
    pb = env.problem
    policy = LQR.from_env(env)
    K = policy.K
    A_K = pb.A - pb.B @ K
    assert np.abs(np.linalg.eigvals(A_K)).max() < 1
    obs, _ = env.reset(seed=11)
    x = env.state
    x0_norm = np.linalg.norm(x)
    for _ in range(pb.horizon):
        a, _ = policy.predict(obs)
        obs, *_, info = env.step(a)
        x = A_K @ x
        assert np.linalg.norm(env.state - x) <= 1e-5 * x0_norm
        assert "lost" not in info
    assert np.linalg.norm(env.state) <= 1.01 * np.linalg.norm(x) + 1e-5 * x0_norm


def _paired_costs(env: MuJoCoQuadraticEnv, seeds) -> tuple[np.ndarray, np.ndarray]:
    """Episode costs of the twin's LQR on the nonlinear env, and of the same LQR on the twin
    driven by the same initial state and the same generalised forces (read back from
    ``qfrc_applied``): ``x+ = A x + B u + G f``. The twin's ``W`` is ``G Cov(f) G'``, so the
    second cost has mean ``E[J*]`` exactly: it is a control variate for the first."""
    pb = env.problem
    policy = LQR.from_env(env)
    A, B, G = env.step_jacobians()
    J, J_lin = np.empty(len(seeds)), np.empty(len(seeds))
    for i, seed in enumerate(seeds):
        obs, _ = env.reset(seed=int(seed))
        x = env.state
        total = total_lin = 0.0
        done = False
        while not done:
            a, _ = policy.predict(obs)
            a_lin, _ = policy.predict(x)
            du_lin = pb.u_scale * a_lin.astype(np.float64)
            total_lin += x @ pb.Q @ x + du_lin @ pb.R @ du_lin
            obs, _, terminated, truncated, info = env.step(a)
            x = A @ x + B @ du_lin + G @ env._stepper.data.qfrc_applied
            total += info["cost"]
            done = terminated or truncated
        assert truncated and "lost" not in info
        J[i] = total + info["terminal_cost"]
        J_lin[i] = total_lin + x @ pb.terminal_weight @ x
    return J, J_lin


def _t_half_width(sample: np.ndarray, level: float) -> float:
    return (
        scipy.stats.t.ppf(0.5 + level / 2, len(sample) - 1)
        * sample.std(ddof=1)
        / np.sqrt(len(sample))
    )


#: Spreads of the Monte Carlo test, largest first.
SPREADS = (4.0, 2.0, 1.0)


@pytest.mark.slow
@pytest.mark.parametrize("plant", SMOOTH_PLANTS)
def test_lqr_cost_tends_to_the_twins_optimum_as_the_spread_shrinks(plant):
    """Monte Carlo (400 episodes, common seeds) of the twin's LQR on the nonlinear plant at
    three spreads, every t-interval at familywise level 99% (Bonferroni over the test's six).
    The linear simulation on the same draws has mean E[J*] (its interval contains it); the
    paired difference J - J_lin estimates the excess E[J] - E[J*] with an interval; the size
    of the relative excess shrinks with the spread, each interval strictly below the
    previous (it has either sign: on the double pendulum the LQR of the twin does better on
    the nonlinear plant than on the twin), and the plain interval of mean J at the smallest
    spread contains E[J*]."""
    seeds = np.arange(50_000, 50_400)
    level = 1 - 0.01 / (2 * len(SPREADS))  # Bonferroni over the intervals of the test
    rows = []
    for spread in SPREADS:
        env = _env(plant, spread=spread)
        exact = optimal_cost(env.problem)
        J, J_lin = _paired_costs(env, seeds)
        assert abs(J_lin.mean() - exact) <= _t_half_width(J_lin, level), (J_lin.mean(), exact)
        D = J - J_lin
        rows.append(
            (spread, exact, J.mean(), _t_half_width(J, level), D.mean(), _t_half_width(D, level))
        )
        print(
            f"{plant} spread {spread}: E[J*] {exact:.5g}; mean J {J.mean():.5g} +- "
            f"{rows[-1][3]:.2g}; relative excess {D.mean() / exact:.3%} +- "
            f"{rows[-1][5] / exact:.3%}"
        )
    # |excess| with its interval: it can have either sign (the nonlinear plant may be cheaper)
    low = [max(0.0, abs(d) - h) / e for _, e, _, _, d, h in rows]
    high = [(abs(d) + h) / e for _, e, _, _, d, h in rows]
    for i in range(len(SPREADS) - 1):
        assert low[i] > high[i + 1], rows  # each interval strictly below the previous one
    _, exact, mean, half, _, _ = rows[-1]
    assert abs(mean - exact) <= half


# -- env conventions -------------------------------------------------------------------------------


@pytest.mark.parametrize("env_id", ["lqbench/MuJoCoCartPole-v0", "lqbench/MuJoCoCartPole-PO-v0"])
def test_a_bigger_action_changes_no_noise_draw(env_id):
    """Common random numbers: the same seed gives the same x0, applied forces and sensor noise
    whatever the actions (the force applied on a step is read back from qfrc_applied; the
    sensor noise from y - dq[measured], to float32 rounding)."""
    runs = []
    for gain in (0.0, 1.0, 3.0):
        env = gym.make(env_id)
        base = env.unwrapped
        obs, _ = env.reset(seed=123)
        x0 = base.state
        forces, noise = [], [obs - base.state[base._measured] if base.observe == "output" else 0]
        rng = np.random.default_rng(7)  # the same draws, scaled by gain
        for _ in range(30):
            a = (gain * rng.uniform(-1, 1, 1)).astype(np.float32)
            obs, *_ = env.step(a)
            forces.append(base._stepper.data.qfrc_applied.copy())
            if base.observe == "output":
                noise.append(obs.astype(np.float64) - base.state[base._measured])
        runs.append((x0, np.array(forces), np.array(noise, dtype=float), base.state))
    for x0, forces, noise, final in runs[1:]:
        np.testing.assert_array_equal(x0, runs[0][0])
        np.testing.assert_array_equal(forces, runs[0][1])
        np.testing.assert_allclose(noise, runs[0][2], rtol=0, atol=1e-6)
        assert not np.array_equal(final, runs[0][3])  # the actions did change the episode
    assert np.abs(runs[0][1]).max() > 0


@pytest.mark.parametrize("env_id", MUJOCO_IDS)
def test_the_same_seed_gives_the_same_episode(env_id):
    rng = np.random.default_rng(1)
    runs = []
    for _ in range(2):
        env = gym.make(env_id)
        actions = rng.uniform(-1, 1, (40, *env.action_space.shape)).astype(np.float32)
        rng = np.random.default_rng(1)
        obs, _ = env.reset(seed=99)
        steps = [env.step(a) for a in actions]
        runs.append(([obs] + [s[0] for s in steps], [s[1] for s in steps], [s[4] for s in steps]))
    np.testing.assert_array_equal(np.array(runs[0][0]), np.array(runs[1][0]))
    assert runs[0][1] == runs[1][1] and runs[0][2] == runs[1][2]


@pytest.mark.parametrize(
    ("action", "match"),
    [
        (
            np.array([np.nan], np.float32),
            r"MuJoCoCartPole-v0: action must be finite; found \[nan\]",
        ),
        (np.array([np.inf], np.float32), r"action must be finite; found \[inf\]"),
        (np.zeros(2, np.float32), r"action must have shape \(1,\); found shape \(2,\)"),
    ],
)
def test_bad_actions_raise_a_clear_error(action, match):
    env = gym.make("lqbench/MuJoCoCartPole-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        env.step(action)


@pytest.mark.parametrize(
    ("options", "match"),
    [
        ({"spread": 0.0}, r"spread of MuJoCoCartPole must be a finite number > 0; found 0.0"),
        ({"spread": "wide"}, r"spread of MuJoCoCartPole must be a finite number > 0; found 'wi"),
        ({"frame_skip": 0}, r"frame_skip of MuJoCoCartPole must be an integer >= 1; found 0"),
        ({"integrator": "rk45"}, r"integrator of MuJoCoCartPole must be one of \['euler'"),
        ({"observe": "y"}, r"observe of MuJoCoCartPole must be 'state' or 'output'; found 'y'"),
        ({"finite_qf_factor": -1.0}, r"finite_qf_factor of MuJoCoCartPole must be a finite"),
    ],
)
def test_bad_env_arguments_raise_a_clear_error(options, match):
    with pytest.raises(ValueError, match=match):
        _env("MuJoCoCartPole", **options)


def test_unknown_mujoco_variants_are_named():
    with pytest.raises(
        ValueError,
        match=r"unknown variant 'sat'; valid variants: \['nominal', 'finite', 'po', 'wide'\]",
    ):
        mujoco_id("MuJoCoInvertedPendulum", "sat")


def test_a_fallen_pole_ends_the_episode_lost_with_the_held_at_the_bound_penalty():
    env = gym.make("lqbench/MuJoCoCartPole-v0")
    base = env.unwrapped
    pb = base.problem
    env.reset(seed=5)
    zero = np.zeros(1, np.float32)
    k = 0
    while k < pb.horizon:
        k += 1
        dx = base.state
        _, reward, terminated, truncated, info = env.step(zero)
        assert info["cost"] == pytest.approx(dx @ pb.Q @ dx, rel=1e-14)
        if terminated:
            break
        assert "lost" not in info and not truncated
    assert terminated and not truncated and info["lost"] and k < pb.horizon
    assert np.abs(base.state[1]) > base.region[1]  # the pole fell past the region
    region = base.region
    penalty = (pb.horizon - k) * np.sum(np.diag(pb.Q) * region**2)
    penalty += np.sum(np.diag(pb.terminal_weight) * region**2)
    assert info["terminal_cost"] == pytest.approx(penalty, rel=1e-14)
    assert reward == pytest.approx(-(info["cost"] + penalty), rel=1e-14)


def test_an_input_mujoco_cannot_apply_loses_the_episode_instead_of_being_zeroed():
    env = gym.make("lqbench/MuJoCoCartPole-v0")
    base = env.unwrapped
    env.reset(seed=0)
    x = base.state
    a = np.array([2 * MUJOCO_MAX_CONTROL / base.u_scale[0]], np.float32)
    _, reward, terminated, _, info = env.step(a)
    assert terminated and info["lost"]
    np.testing.assert_array_equal(base.state, x)  # not stepped with a zeroed control
    assert info["cost"] == pytest.approx(
        x @ base.Q @ x + base.R[0, 0] * (base.u_scale[0] * float(a[0])) ** 2
    )
    assert reward == -(info["cost"] + info["terminal_cost"])


def test_an_unsaturated_task_applies_actions_beyond_the_box_and_sat_clips_them():
    for env_id, applied in (
        ("lqbench/MuJoCoCartPole-v0", 26.0),
        ("lqbench/MuJoCoCartPole-Sat-v0", 13.0),
    ):
        env = gym.make(env_id)
        env.reset(seed=0)
        env.step(np.array([2.0], np.float32))
        assert env.unwrapped._stepper.data.ctrl[0] == applied


@pytest.mark.parametrize(("plant", "variant"), TASKS)
def test_every_mujoco_task_is_linearised_and_its_twin_is_registered_with_its_optimum(
    plant, variant
):
    env_id, twin_id = mujoco_id(plant, variant), mujoco_id(plant, variant, twin=True)
    assert twin_id == env_id.replace(plant, f"{plant}Twin")
    record = plant_record(env_id)
    assert record.reference == "linearised"
    twin = plant_record(twin_id)
    assert twin.reference == ("bound" if "-Sat-" in env_id else "exact")
    env, twin_env = gym.make(env_id), gym.make(twin_id)
    pb, twin_pb = env.unwrapped.problem, twin_env.unwrapped.problem
    for name in ("A", "B", "Q", "R", "W", "C", "V", "x0_cov", "u_scale"):
        np.testing.assert_array_equal(getattr(pb, name), getattr(twin_pb, name), err_msg=name)
    assert env.observation_space == twin_env.observation_space
    assert optimal_cost(twin_pb) == optimal_cost(pb) > 0
    reference = LQR if env.unwrapped.observe == "state" else LQG
    assert isinstance(reference.from_env(env), reference)
