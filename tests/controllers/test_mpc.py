"""Online MPC and the exact constrained LQR: the LQR law where no constraint binds, the
ordering of costs on a deterministic saturated task, constraint satisfaction, agreement of
solvers, soft constraints, certification, and bad input."""

from __future__ import annotations

from types import SimpleNamespace

import gymnasium as gym
import numpy as np
import pytest

from lqbench.controllers import LQR, MPC, ConstrainedLQR, MPCError
from lqbench.controllers.constrained_lqr import IN_O_INF
from lqbench.controllers.mpc_qp import CondensedQP, HorizonQP, block_length
from lqbench.envs import Constraints, LinearQuadraticEnv, LQProblem, double_integrator, make_task
from lqbench.experiments.evaluation import episode_costs
from lqbench.lq.polytope import Polytope

#: A float32 action carries 24 bits: two units in the last place, relative.
F32 = 2.0**-22
#: Clarabel's tolerances in the cross-check: its duality gap bounds the suboptimality.
CLARABEL_TIGHT = {"tol_gap_abs": 1e-12, "tol_gap_rel": 1e-12, "tol_feas": 1e-12}


def det_sat(horizon: int = 100, spread: float = 1.5) -> LQProblem:
    """The saturated double integrator without process noise (the -Det variant), ``x0`` with
    ``spread`` times the registered standard deviation."""
    pb = make_task("DoubleIntegrator", "sat")
    return pb.replace(W=np.zeros((2, 2)), horizon=horizon, x0_cov=spread**2 * pb.x0_cov)


def det_random(horizon: int = 60) -> LQProblem:
    """The saturated random plant (4 states, 2 inputs, unstable) without process noise: its
    boxes bind on most episodes and short horizons are visibly suboptimal."""
    return make_task("Random", "sat").replace(W=np.zeros((4, 4)), horizon=horizon)


def tight_box() -> LQProblem:
    """Double integrator A = [[1, 1], [0, 1]], B = [[0.5], [1]], Q = I, R = 1, no noise,
    |u| <= 0.25 and x0 ~ N(0, diag(25, 1)): the box binds for many steps."""
    A, B = np.array([[1.0, 1.0], [0.0, 1.0]]), np.array([[0.5], [1.0]])
    return LQProblem(
        A, B, np.eye(2), np.eye(1), saturate=True, u_scale=0.25, horizon=60,
        x0_cov=np.diag([25.0, 1.0]),
    )  # fmt: skip


def speed_limited() -> LQProblem:
    """Double integrator A = [[1, 1], [0, 1]], B = [[0.5], [1]] with |u| <= 1, |v| <= 1."""
    A, B = np.array([[1.0, 1.0], [0.0, 1.0]]), np.array([[0.5], [1.0]])
    return LQProblem(
        A, B, np.eye(2), np.eye(1), saturate=True, u_scale=1.0, horizon=40,
        constraints=Constraints(x_min=[-np.inf, -1.0], x_max=[np.inf, 1.0]),
    )  # fmt: skip


def rollout(policy, pb: LQProblem, seed: int, *, other=None):
    """States, actions (and ``other``'s actions on the same observations) of one episode."""
    env = LinearQuadraticEnv(pb)
    obs, _ = env.reset(seed=seed)
    xs, acts, others = [env.unwrapped.state], [], []
    state = other_state = None
    for _ in range(pb.horizon):
        action, state = policy.predict(obs, state)
        if other is not None:
            b, other_state = other.predict(obs, other_state)
            others.append(b)
        obs, *_ = env.step(action)
        xs.append(env.unwrapped.state)
        acts.append(action)
    return np.array(xs), np.array(acts), np.array(others)


# -- the LQR law where no constraint binds ----------------------------------------------------


@pytest.mark.parametrize(
    "pb",
    [
        double_integrator().replace(horizon=50),
        double_integrator().replace(horizon=50, saturate=True, u_scale=1e3),  # box far away
        make_task("DoubleIntegrator", "finite").replace(horizon=40),  # shrinking horizon
    ],
    ids=["free", "far-box", "finite"],
)
def test_inactive_constraints_give_the_lqr_input_at_every_step(pb):
    """Without binding constraints the QP's minimiser is ``-K_k x`` (with ``P_inf``, or the
    Riccati ``P_{k+N}`` on a finite task): equal up to float32 actions and QP tolerance."""
    mpc = MPC.from_problem(pb, horizon=10)
    _, a_mpc, a_lqr = rollout(mpc, pb, seed=3, other=LQR.from_problem(pb))
    np.testing.assert_allclose(a_mpc, a_lqr, rtol=F32, atol=1e-8)
    stats = mpc.statistics()
    assert stats["steps"] == pb.horizon and stats["status"] == {"solved": pb.horizon}


# -- costs on a deterministic saturated task ---------------------------------------------------


def test_constrained_lqr_attains_the_open_loop_optimum_of_the_episode():
    """Deterministic: the episode cost of the exact law is the constrained optimum from x0,
    the one T-step QP with terminal cost P_inf (x_T lies in O_inf, so P_inf is the
    constrained tail value); up to float32 observations (relative 6e-8)."""
    pb = det_random()
    clqr = ConstrainedLQR.from_problem(pb)
    for seed in (0, 1, 2):
        J = episode_costs(clqr, lambda: LinearQuadraticEnv(pb), [seed])[0]
        env = LinearQuadraticEnv(pb)
        env.reset(seed=seed)
        x0 = env.unwrapped.state
        qp = HorizonQP(
            pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, pb.horizon,
            input_set=pb.input_set, state_set=None, terminal_set=None,
        )  # fmt: skip
        sol = qp.solve(x0, soft=False)
        z = sol.z
        optimum = 0.5 * z @ qp.P @ z + qp.q(x0) @ z + x0 @ pb.Q @ x0
        assert clqr._invariant(qp.states(z)[-1])
        assert J == pytest.approx(optimum, rel=1e-6)
    assert clqr.statistics()["uncertified"] == 0


def test_a_state_in_o_inf_gets_the_lqr_input_without_a_qp():
    """In ``O_inf`` the constrained optimum is the LQR input: the ``N``-step QP's first input
    there equals ``-K x0`` (to QP tolerance), and the law applies ``-K x0`` without solving
    one; outside, it solves QPs and certifies."""
    pb = det_random()
    clqr = ConstrainedLQR.from_problem(pb)
    rng = np.random.default_rng(7)
    inside = [x for x in 0.3 * rng.standard_normal((40, 4)) if clqr._invariant(x)]
    env = LinearQuadraticEnv(pb)
    env.reset(seed=0)
    outside = env.unwrapped.state  # an episode's start, where the boxes bind
    assert len(inside) >= 5 and not clqr._invariant(outside)
    qp = clqr._qp(clqr.horizon)
    for x0 in inside:
        u_qp = qp.inputs(qp.solve(x0, soft=False).z)[0]
        np.testing.assert_allclose(u_qp, -clqr.K @ x0, rtol=1e-5, atol=1e-7)
        action, _ = clqr.predict(x0)
        np.testing.assert_allclose(action * pb.u_scale, -clqr.K @ x0, rtol=F32)
    clqr.predict(outside)
    assert clqr.log.horizon == [0] * len(inside) + [clqr.log.horizon[-1]]
    assert clqr.log.horizon[-1] >= clqr.horizon and clqr.log.certified[-1]
    assert clqr.log.status[: len(inside)] == [IN_O_INF] * len(inside)


def test_costs_are_ordered_constrained_lqr_mpc_clipped_lqr():
    """Paired episodes: the certified optimum costs no more than MPC(N), which on this task
    costs no more than the clipped LQR; at an N that certifies every step MPC is the exact
    law. Relative slack 1e-6: float32 observations perturb each law by ~1e-7. (MPC(N) below
    the clipped LQR is what this task shows, not a theorem.)"""
    pb = tight_box()
    seeds = list(range(6))

    def costs(policy):
        return episode_costs(policy, lambda: LinearQuadraticEnv(pb), seeds)

    exact = ConstrainedLQR.from_problem(pb)
    J_exact, J_clip = costs(exact), costs(LQR.from_problem(pb))
    assert exact.statistics()["uncertified"] == 0
    largest = int(max(exact.log.horizon))
    for N in (2, 5):
        J_mpc = costs(MPC.from_problem(pb, horizon=N))
        assert np.all(J_exact <= J_mpc * (1 + 1e-6)), N
        assert np.all(J_mpc <= J_clip * (1 + 1e-6)), N
        if N == 2:
            assert np.any(J_exact * (1 + 1e-3) < J_mpc)  # a short horizon is visibly worse
    assert np.any(J_exact < J_clip * (1 - 1e-3))  # the box binds on these episodes
    J_long = costs(MPC.from_problem(pb, horizon=largest))
    np.testing.assert_allclose(J_long, J_exact, rtol=1e-6)


# -- constraints --------------------------------------------------------------------------------


@pytest.mark.parametrize("cls", [MPC, ConstrainedLQR])
def test_no_constraint_is_violated_where_feasible(cls):
    """Inputs in |u| <= 1 (float32 rounding) and speeds in |v| <= 1 up to the solver's and the
    float32 action's error, from states where the hard problem is feasible."""
    pb = speed_limited().replace(x0_mean=np.array([-12.0, 0.5]), x0_cov=0.01 * np.eye(2))
    policy = cls.from_problem(pb, horizon=10) if cls is MPC else cls.from_problem(pb)
    for seed in (0, 1):
        xs, acts, _ = rollout(policy, pb, seed)
        assert np.all(np.abs(acts) <= 1 + F32)
        assert np.max(pb.state_set.violation(xs[1:])) <= 1e-6
    stats = policy.statistics()
    assert stats["infeasible"] == 0 and stats["slack_steps"] == 0
    assert np.max(np.abs(xs[1:, 1])) > 1 - 1e-6  # the speed limit binds


def test_terminal_set_is_met_by_the_plan():
    """A small terminal box is reached by the plan; without it the plan ends outside."""
    pb = speed_limited()
    target = Polytope.box([-0.002, -0.002], [0.002, 0.002], name="target")
    x0 = np.array([3.0, 0.0])
    ends = {}
    for name, terminal in (("with", target), ("without", None)):
        mpc = MPC.from_problem(pb, horizon=8, terminal_set=terminal)
        mpc.predict(x0)
        qp = mpc._qps[(8, -1)]
        ends[name] = qp.states(qp.solve(x0, soft=False).z)[-1]
        assert mpc.statistics()["infeasible"] == 0
    assert target.violation(ends["with"]) <= 1e-7 < 1e-3 < target.violation(ends["without"])


# -- solvers agree --------------------------------------------------------------------------------


def _strong_convexity(qp: HorizonQP) -> float:
    """Smallest eigenvalue of the QP's Hessian on the null space of the dynamics: the
    modulus ``mu`` in ``f(z) - f(z*) >= mu/2 |z - z*|^2`` over plans (slacks excluded)."""
    import scipy.linalg

    s = qp.sections
    rows = qp.Ac[s[0] : s[1]].toarray()[:, ~qp.slack_mask]
    Z = scipy.linalg.null_space(rows)
    P = qp.P.toarray()[np.ix_(~qp.slack_mask, ~qp.slack_mask)]
    return float(np.linalg.eigvalsh(Z.T @ P @ Z).min())


@pytest.mark.parametrize(
    "env_id",
    ["lqbench/DoubleIntegrator-Sat-v1", "lqbench/MassSpringDamper-Sat-v1", "lqbench/Random-Sat-v0"],
)
def test_osqp_agrees_with_clarabel_and_daqp(env_id):
    """On random states (3 sigma, so boxes bind) OSQP's polished plan agrees with DAQP's
    (both solve the active set's KKT system), with Clarabel's, and with OSQP's on the
    condensed QP (``formulation="auto"`` on these input-constrained tasks). Tolerance: a duality gap
    ``g`` bounds the suboptimality, so ``|u - u*| <= sqrt(2 g / mu)``, with ``g`` Clarabel's
    ``1e-12 (1 + |f*|)``; to DAQP the same bound is used."""
    pb = gym.make(env_id).unwrapped.problem
    mpcs = {
        "osqp": MPC.from_problem(pb, horizon=10, formulation="sparse"),
        "condensed": MPC.from_problem(pb, horizon=10),
        "clarabel": MPC.from_problem(pb, horizon=10, solver="clarabel", settings=CLARABEL_TIGHT),
        "daqp": MPC.from_problem(pb, horizon=10, solver="daqp"),
    }
    qp = mpcs["osqp"]._qps[(10, -1)]
    mu = _strong_convexity(qp)
    rng = np.random.default_rng(7)
    X = 3 * rng.multivariate_normal(np.zeros(pb.n), pb.x0_cov, size=6)
    bound = False
    for x0 in X:
        ref = qp.solve(x0, soft=False)
        f = 0.5 * ref.z @ qp.P @ ref.z + qp.q(x0) @ ref.z
        tol = np.sqrt(2 * 1e-12 * (1 + abs(f)) / mu)
        U = qp.inputs(ref.z)
        for name in ("condensed", "clarabel", "daqp"):
            other_qp = mpcs[name]._qps[(10, -1)]
            other = other_qp.solve(x0, soft=False)
            assert other.status == "solved"
            np.testing.assert_allclose(other_qp.inputs(other.z), U, rtol=0, atol=tol, err_msg=name)
        bound |= bool(np.any(np.isclose(np.abs(U), pb.u_scale, rtol=1e-9)))
    assert bound


# -- the condensed QP ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "env_id",
    [
        "lqbench/DoubleIntegrator-Sat-v1",
        "lqbench/Random-Sat-v0",
        "lqbench/Quadrotor-Sat-v1",
        "lqbench/CartPole-Sat-v1",
    ],
)
@pytest.mark.parametrize("length", [1, 2, 7, 30])
def test_condensed_and_sparse_qps_have_the_same_plan(env_id, length):
    """Eliminating states changes the variables, not the problem: on random states (3 sigma,
    boxes bind) the condensed QP's inputs, at the chosen block length and (short horizons)
    one step per block and fully condensed, are those of the sparse QP solved exactly (DAQP,
    active set). OSQP's plan is polished where a box binds (the same active set's KKT
    system, refined: measured below 1e-10 of the box, tested at 1e-9; one step per block on
    CartPole's 30 steps is ill-conditioned enough to leave 2e-9); where none binds OSQP
    does not polish and stops at its 1e-8 residuals (measured up to 2e-8 of the box, tested
    at 1e-7). (OSQP on the sparse QP runs out of iterations on one of these CartPole states
    at 30 steps; on the condensed one it does not.)"""
    pb = gym.make(env_id).unwrapped.problem
    args = (pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, length)
    sets = {"input_set": pb.input_set, "state_set": None, "terminal_set": None}
    sparse = HorizonQP(*args, **sets, solver="daqp")
    blocks = [None] + ([1, length] if length <= 7 else [])
    X = 3 * np.random.default_rng(11).multivariate_normal(np.zeros(pb.n), pb.x0_cov, size=4)
    bound = False
    for block in blocks:
        condensed = CondensedQP(*args, input_set=pb.input_set, block=block)
        for x0 in X:
            ref, sol = sparse.solve(x0, soft=False), condensed.solve(x0)
            assert ref.status == sol.status == "solved"
            U = sparse.inputs(ref.z)
            binds = bool(np.any(np.isclose(np.abs(U), pb.u_scale, rtol=1e-9)))
            np.testing.assert_allclose(
                condensed.inputs(sol.z), U, rtol=0,
                atol=(1e-9 if binds else 1e-7) * np.max(pb.u_scale), err_msg=f"block {block}",
            )  # fmt: skip
            bound |= binds
    assert bound


def test_the_loose_stage_keeps_only_plans_meeting_the_kkt_conditions():
    """The exact plan (DAQP's, its multipliers from stationarity) passes the check; the same
    plan with a bound multiplier of the wrong sign, or off by 1e-6, does not; with no box
    active the equality-constrained minimiser is returned, and only if it meets the box."""
    pb = gym.make("lqbench/Random-Sat-v0").unwrapped.problem
    qp = CondensedQP(pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, 12, input_set=pb.input_set)
    x0 = 3 * np.sqrt(np.diag(pb.x0_cov))
    sol = qp.solve(x0)
    lower, upper = qp.bounds(x0)
    q, z, y = qp.q(x0), sol.z, sol.y
    active = np.flatnonzero(~qp._equal & (y != 0))
    assert active.size > 0

    def result(z, y, polished=1):
        residual = float(np.max(np.abs(qp.P @ z + q + qp.Ac.T @ y)))
        info = SimpleNamespace(status_polish=polished, prim_res=0.0, dual_res=residual)
        return SimpleNamespace(x=z, y=y, info=info)

    assert qp._exact(result(z, y), q, lower, upper) is not None
    flipped = y.copy()
    flipped[active[0]] *= -1
    assert qp._exact(result(z, flipped), q, lower, upper) is None
    assert qp._exact(result(z + 1e-6, y), q, lower, upper) is None
    # no active row: the minimiser under the links, here outside the box, is refused
    free = y.copy()
    free[~qp._equal] = 0.0
    assert qp._exact(result(z, free, polished=0), q, lower, upper) is None
    x_small = 1e-3 * x0
    lower, upper = qp.bounds(x_small)
    exact = qp._exact(result(z, free, polished=0), qp.q(x_small), lower, upper)
    assert exact is not None
    K = LQR.from_problem(pb.replace(saturate=False)).K
    np.testing.assert_allclose(exact[0][: pb.m], -K @ x_small, rtol=1e-9)


def test_a_loose_plan_that_fails_the_check_is_solved_on_to_the_tight_tolerances(monkeypatch):
    """Where the check refuses the loose stage's plan, ADMM goes on from it to 1e-8: the
    plan is DAQP's, after more iterations than the loose stage's."""
    pb = gym.make("lqbench/Quadrotor-Sat-v1").unwrapped.problem
    args = (pb.A, pb.B, pb.Q, pb.R, pb.N, pb.terminal_weight, 30)
    qp = CondensedQP(*args, input_set=pb.input_set)
    exact = HorizonQP(*args, input_set=pb.input_set, state_set=None, terminal_set=None,
                      solver="daqp")  # fmt: skip
    x0 = np.sqrt(np.diag(pb.x0_cov))  # one sigma: a few inputs bind, the loose plan passes
    loose = qp.solve(x0)
    monkeypatch.setattr(CondensedQP, "_exact", lambda self, *args: None)
    tight = CondensedQP(*args, input_set=pb.input_set).solve(x0)
    assert tight.status == "solved" and tight.iterations > loose.iterations
    U = exact.inputs(exact.solve(x0, soft=False).z)
    assert np.any(np.isclose(np.abs(U), pb.u_scale, rtol=1e-9))
    for sol in (loose, tight):
        np.testing.assert_allclose(qp.inputs(sol.z), U, rtol=0, atol=1e-9 * np.max(pb.u_scale))


def test_block_length_spans_short_and_long_horizons():
    """Short horizons are condensed fully (one dense block beats links); long ones are cut
    into blocks of about ``2n/m`` steps, so the KKT matrix grows linearly in the horizon."""
    assert block_length(5, n=4, m=2) == 5
    assert block_length(1, n=12, m=4) == 1
    for n, m in ((2, 1), (4, 2), (12, 4)):
        assert abs(block_length(300, n, m) - 2 * n / m) <= 2, (n, m)


@pytest.mark.parametrize("warm_start", [True, False])
def test_condensed_mpc_equals_sparse_mpc_in_closed_loop(warm_start):
    """Closed loop on a finite-horizon saturated task (terminal weight ``P_{k+N}`` moving
    with time, horizons shrinking to 1 at the end, warm starts shifted across lengths):
    the two formulations apply the same inputs, to float32 actions."""
    pb = det_random(horizon=25).replace(Qf=3.0 * make_task("Random").terminal_weight)
    condensed = MPC.from_problem(pb, horizon=10, warm_start=warm_start)
    sparse = MPC.from_problem(pb, horizon=10, warm_start=warm_start, formulation="sparse")
    assert isinstance(next(iter(condensed._qps.values())), CondensedQP)
    for seed in (0, 1):
        _, a_cond, a_sparse = rollout(condensed, pb, seed, other=sparse)
        np.testing.assert_allclose(a_cond, a_sparse, rtol=F32, atol=1e-9)
        assert np.any(np.isclose(np.abs(a_cond), 1.0, rtol=F32))  # actions are u / u_scale
    assert condensed.statistics()["status"] == {"solved": 2 * pb.horizon}
    assert len(condensed._qps) > 1  # shorter lengths near the end were solved


# -- soft constraints and infeasibility ---------------------------------------------------------


@pytest.mark.parametrize("soft", [None, "auto"])
def test_infeasible_state_uses_slack_and_is_counted(soft):
    """From v = 3 the next speed is at least 2 > 1: no admissible plan; the applied plan
    exceeds the limit by the least L1 amount (full braking) and the step is counted."""
    mpc = MPC.from_problem(speed_limited(), horizon=10, soft_state_penalty=soft)
    action, _ = mpc.predict(np.array([0.0, 3.0]))
    assert action[0] == pytest.approx(-1.0, abs=1e-7)
    stats = mpc.statistics()
    assert stats["infeasible"] == 1 and stats["slack_steps"] == 1
    assert mpc.log.slack[0] == pytest.approx(1.0, rel=1e-6)  # v_1 = 3 - 1 = 2


def test_auto_penalty_is_exact_where_a_feasible_plan_exists():
    """From feasible states where the speed limit binds, the soft QP with the default weight
    uses no slack, needed no raise, and returns the hard QP's input."""
    pb = speed_limited()
    soft = MPC.from_problem(pb, horizon=10, soft_state_penalty="auto")
    hard = MPC.from_problem(pb, horizon=10)
    X = np.array([[-8.0, 1.0], [10.0, -0.9], [-20.0, 0.0], [4.0, 1.0]])
    np.testing.assert_allclose(soft.predict(X)[0], hard.predict(X)[0], rtol=F32, atol=1e-8)
    stats = soft.statistics()
    assert stats["slack_steps"] == 0 and stats["penalty_raised"] == 0
    assert stats["infeasible"] == 0


def test_too_small_penalty_is_caught_and_raised():
    """With rho = 1e-3 the soft QP prefers violating the limit; the check finds the hard QP
    feasible, applies it and raises rho above its multipliers."""
    pb = speed_limited()
    soft = MPC.from_problem(pb, horizon=10, soft_state_penalty=1e-3)
    hard = MPC.from_problem(pb, horizon=10)
    x0 = np.array([-20.0, 0.0])
    np.testing.assert_allclose(soft.predict(x0)[0], hard.predict(x0)[0], rtol=F32, atol=1e-8)
    assert soft.statistics()["penalty_raised"] == 1 and soft.log.slack[0] <= 1e-9
    assert soft.rho > 1e-3
    soft.predict(x0)
    assert soft.statistics()["penalty_raised"] == 1  # the raised weight is exact here


# -- certification ------------------------------------------------------------------------------


def test_certified_horizon_grows_with_the_distance_of_x0():
    clqr = ConstrainedLQR.from_problem(det_sat(), horizon=4)
    for scale in (0.1, 2.0, 8.0, 32.0):
        clqr.predict(np.array([scale, 0.0]))
    N = clqr.log.horizon
    assert N[0] == 0  # 0.1 lies in O_inf: no QP
    assert N == sorted(N) and N[1] == 4 and N[-1] > N[-2] > N[1]
    assert clqr.statistics()["uncertified"] == 0


def test_max_horizon_without_certificate_is_counted():
    clqr = ConstrainedLQR.from_problem(det_sat(), horizon=4, max_horizon=8)
    clqr.predict(np.array([32.0, 0.0]))
    assert clqr.statistics()["uncertified"] == 1 and clqr.log.horizon == [8]


def test_unconstrained_constrained_lqr_is_the_lqr_with_its_exact_cost(di):
    clqr = ConstrainedLQR.from_problem(di)
    assert clqr.O_inf is None and clqr.exact_cost() == pytest.approx(LQR(di).exact_cost())
    assert MPC.from_problem(det_sat()).exact_cost() is None


# -- batches and warm starts ----------------------------------------------------------------------


def test_batched_episodes_equal_single_ones_and_warm_start_saves_iterations():
    pb = det_sat(horizon=30)
    seeds = [4, 5, 6]
    warm = MPC.from_problem(pb, horizon=20)
    batched = episode_costs(warm, lambda: LinearQuadraticEnv(pb), seeds)
    single = [episode_costs(warm, lambda: LinearQuadraticEnv(pb), [s])[0] for s in seeds]
    np.testing.assert_allclose(batched, single, rtol=1e-9)
    cold = MPC.from_problem(pb, horizon=20, warm_start=False)
    np.testing.assert_allclose(
        episode_costs(cold, lambda: LinearQuadraticEnv(pb), seeds), batched, rtol=1e-9
    )
    assert warm.statistics()["mean_iterations"] < cold.statistics()["mean_iterations"]
    assert cold.memory_dim == 0 and warm.memory_dim > 0


def test_an_infeasibility_that_osqp_declares_wrongly_is_checked_by_the_fallback():
    """ShearBuilding-Box's soft MPC(30) QP is feasible at every state (its state rows have
    slacks), yet OSQP declares it primal infeasible at this one (storey drifts of a few
    centimetres, a badly scaled QP); the exact fallback solves it, as Clarabel does."""
    env = gym.make("lqbench/ShearBuilding-Box-v1")
    x0 = np.array([0.00468554, 0.00862852, 0.01102582, 0.06394758, 0.14445828, 0.19506548])
    mpc = MPC.from_env(env, horizon=30)
    assert mpc.soft
    action, _ = mpc.predict(x0)
    assert mpc.statistics()["status"] == {"solved (fallback)": 1}
    clarabel = MPC.from_env(env, horizon=30, solver="clarabel")
    reference, _ = clarabel.predict(x0)
    np.testing.assert_allclose(action, reference, atol=1e-5)


# -- bad input ----------------------------------------------------------------------------------


@pytest.mark.parametrize("horizon", [0, -3, 2.5, True, "10"])
def test_bad_horizon_is_named(di, horizon):
    with pytest.raises(MPCError, match=r"horizon of MPC must be an integer >= 1; found"):
        MPC.from_problem(di, horizon=horizon)
    with pytest.raises(MPCError, match=r"horizon of ConstrainedLQR must be an integer >= 1"):
        ConstrainedLQR.from_problem(di, horizon=horizon)


def test_partially_observed_env_is_refused():
    env = gym.make("lqbench/DoubleIntegrator-PO-v1")
    for cls in (MPC, ConstrainedLQR):
        with pytest.raises(MPCError, match=r"needs the full state \(observe='state'\); found"):
            cls.from_env(env)


def test_bad_terminal_set_is_named(di):
    with pytest.raises(MPCError, match=r"terminal_set of MPC must be a Polytope over the state "
                       r"\(dimension 2\) or None; found a Polytope of dimension 3"):  # fmt: skip
        MPC.from_problem(di, terminal_set=Polytope.box(-np.ones(3), np.ones(3)))
    with pytest.raises(MPCError, match=r"terminal_set of MPC .* found ndarray"):
        MPC.from_problem(di, terminal_set=np.eye(2))


@pytest.mark.parametrize(
    ("options", "match"),
    [
        ({"soft_state_penalty": -1.0}, r"soft_state_penalty of MPC must be 'task', None \(hard\)"),
        ({"soft_state_penalty": "big"}, r"soft_state_penalty of MPC must be 'task'"),
        ({"solver": "gurobi"}, r"solver of MPC must be 'osqp' or one of"),
        ({"settings": {"eps_absolute": 1e-6}}, r"settings of MPC: Unrecognized settings"),
        ({"warm_start": "yes"}, r"warm_start of MPC must be True or False"),
        ({"formulation": "dense"}, r"formulation of MPC must be one of \['auto', 'sparse', "),
        (
            {"formulation": "condensed", "terminal_set": Polytope.box(-np.ones(2), np.ones(2))},
            r"formulation='condensed' of MPC needs constraints on the inputs only; found a "
            r"terminal set",
        ),
    ],
)
def test_bad_options_are_named(di, options, match):
    with pytest.raises(MPCError, match=match):
        MPC.from_problem(di, **options)


def test_condensed_formulation_with_a_state_set_is_named():
    with pytest.raises(MPCError, match=r"needs constraints on the inputs only; found a state set"):
        MPC.from_problem(speed_limited(), formulation="condensed")
    assert isinstance(MPC.from_problem(speed_limited())._qps[(10, -1)], HorizonQP)


def test_max_horizon_below_horizon_is_named(di):
    with pytest.raises(MPCError, match=r"max_horizon of ConstrainedLQR must be >= horizon \(8\)"):
        ConstrainedLQR.from_problem(di, horizon=8, max_horizon=4)
