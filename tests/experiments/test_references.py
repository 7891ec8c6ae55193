"""The best-baseline reference of constrained tasks, and the shares of violating states."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from lqbench.experiments.evaluation import mean_interval
from lqbench.experiments.references import best_baselines, reference_table, unconstrained_costs
from lqbench.experiments.tables import RunStore, regret_table, violation_shares

SAT = "lqbench/DoubleIntegrator-Sat-v1"
EXACT = "lqbench/DoubleIntegrator-v1"
BOUND = 10.0  # the Riccati lower bound E[J*] of the synthetic store


def _store(costs: dict[tuple[str, str], np.ndarray], learned: set[str] = frozenset(),
           failed: set[str] = frozenset()) -> RunStore:  # fmt: skip
    """``costs[(env, method)]`` is (seeds, episodes) of episode costs J; every method runs
    the same episode seeds; the stored reference (``J_optimal``) is the bound itself."""
    runs, episodes = [], []
    for (env, method), J in costs.items():
        for seed, row in enumerate(J):
            runs.append(
                {"env": env, "method": method, "seed": seed,
                 "status": "failed" if method in failed else "ok", "budget": 0,
                 "optimal_cost": BOUND, "exact_regret": np.nan, "learned": method in learned,
                 "env_id": env, "env_kwargs": "{}", "gamma": None, "tuned": "no"}
            )  # fmt: skip
            for i, value in enumerate(row):
                episodes.append(
                    {"env": env, "method": method, "seed": seed, "episode_seed": 100 + i,
                     "J": value, "J_optimal": BOUND, "regret": value - BOUND}
                )  # fmt: skip
    return RunStore(pd.DataFrame(runs), pd.DataFrame(episodes), pd.DataFrame())


def test_the_best_baseline_is_the_lowest_mean_cost_and_regret_is_paired_against_it():
    rng = np.random.default_rng(0)
    shared = rng.exponential(5.0, size=60)  # what each episode's draw does to every policy
    mpc = BOUND + 1.0 + shared
    clipped = BOUND + 3.0 + shared + rng.normal(0, 0.1, size=60)
    agent = BOUND + 2.0 + shared + rng.normal(0, 1.0, size=(2, 60))
    store = _store(
        {(SAT, "MPC"): mpc[None], (SAT, "LQR"): clipped[None], (SAT, "PPO"): agent,
         (SAT, "Broken"): np.zeros((1, 60))},
        learned={"PPO"}, failed={"Broken"},
    )  # fmt: skip
    refs = reference_table(best_baselines(store, {SAT}))
    row = refs.iloc[0]
    # the agent's mean is lower than MPC's on some episodes but it is learned: not a baseline;
    # a failed baseline is no candidate whatever its stored costs
    assert row["reference"] == "MPC" and row["candidates"] == 2
    mean, lo, hi = mean_interval(mpc)
    assert (row["E[J_ref]"], row["ref low"], row["ref high"]) == pytest.approx((mean, lo, hi))
    # the gap is paired: each episode against the unconstrained LQR's cost of that episode
    gap, gap_lo, gap_hi = mean_interval(mpc - unconstrained_costs(SAT, np.arange(100, 160)))
    assert row["gap"] == pytest.approx(gap)
    assert (row["relative gap"], row["gap low"], row["gap high"]) == pytest.approx(
        (gap / BOUND, gap_lo / BOUND, gap_hi / BOUND)
    )

    table = regret_table(store).set_index("method")
    paired = (agent - mpc[None]).mean(axis=0)  # seed-averaged per episode, then the interval
    m, lo, hi = mean_interval(paired)
    ppo = table.loc["PPO"]
    assert (ppo["mean regret"], ppo["regret low"], ppo["regret high"]) == pytest.approx((m, lo, hi))
    assert ppo["relative regret"] == pytest.approx(m / mean)
    assert ppo["reference"] == "MPC" and ppo["E[J_ref]"] == pytest.approx(mean)
    assert table.loc["MPC", "mean regret"] == 0.0
    assert table.loc["LQR", "mean regret"] == pytest.approx(np.mean(clipped - mpc))
    assert ppo["E[J*]"] == BOUND  # the bound stays beside the reference

    from lqbench.experiments.formatting import interval_text
    from lqbench.experiments.report import shown_regret_table

    full = regret_table(store)
    shown = shown_regret_table(full, {SAT}).set_index("method")
    # the shown interval is relative to what the relative regret divides by, E[J_ref]
    assert shown.loc["PPO", "95% CI (episodes)"] == interval_text(lo, hi, mean)


def test_exact_tasks_and_bound_tasks_without_a_finite_baseline_keep_the_stored_reference():
    J = BOUND + np.arange(5.0)[None]
    store = _store(
        {(EXACT, "ZeroInput"): J, (SAT, "ZeroInput"): np.full((1, 5), np.inf),
         (SAT, "PPO"): J},
        learned={"PPO"},
    )  # fmt: skip
    assert best_baselines(store, {SAT}).empty  # the only baseline diverged
    table = regret_table(store)
    for _, row in table.iterrows():
        assert row["reference"] == "" and np.isnan(row["E[J_ref]"])
    ppo = table[(table["env"] == SAT) & (table["method"] == "PPO")].iloc[0]
    assert ppo["relative regret"] == pytest.approx(np.mean(J - BOUND) / BOUND)


def test_violation_shares_count_steps_and_episodes():
    episodes = pd.DataFrame({"violation_steps": [0, 3, 0, 1], "steps": [200, 200, 100, 100]})
    shares = violation_shares(episodes)
    assert shares["violating steps"] == pytest.approx(4 / 600)
    assert shares["violating episodes"] == pytest.approx(0.5)
    nothing = violation_shares(pd.DataFrame({"J": [1.0]}))
    assert np.isnan(nothing["violating steps"]) and np.isnan(nothing["violating episodes"])


def test_the_unconstrained_twin_replays_the_episodes_of_the_constrained_task():
    """``unconstrained_costs`` of DoubleIntegrator-Sat is the LQR on the registered
    unconstrained task, episode by episode (the same x0 and noise; only the float32 actions'
    rounding differs, the action scales being different); on the noise-free -Det task it is
    the closed form ``sum_k x_k' (Q + K'RK) x_k`` of the LQR closed loop from each x0."""
    import gymnasium as gym

    from lqbench.controllers import LQR
    from lqbench.experiments.evaluation import episode_costs

    seeds = np.arange(500, 540)
    nominal = gym.make(EXACT)
    lqr = LQR.from_problem(nominal.unwrapped.problem)
    J = episode_costs(lqr, lambda: gym.make(EXACT), list(seeds))
    np.testing.assert_allclose(unconstrained_costs(SAT, seeds), J, rtol=1e-6)

    det = "lqbench/DoubleIntegrator-Det-v1"
    env = gym.make(det)
    pb = env.unwrapped.problem
    K = LQR.from_problem(pb).K
    stage, closed = pb.Q + K.T @ pb.R @ K - pb.N @ K - K.T @ pb.N.T, pb.A - pb.B @ K
    expected = []
    for seed in seeds:
        env.reset(seed=int(seed))
        x, total = env.unwrapped.state, 0.0
        for _ in range(pb.horizon):
            total += x @ stage @ x
            x = closed @ x
        expected.append(total)
    np.testing.assert_allclose(unconstrained_costs(det, seeds), expected, rtol=1e-6)
    assert unconstrained_costs("lqbench/MuJoCoCartPole-Sat-v0", seeds[:2]) is None
