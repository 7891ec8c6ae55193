"""Report tables on synthetic run stores: the intervals use the right independent unit."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest

from lqbench.controllers import certainty_equivalence_cost
from lqbench.experiments.evaluation import mean_interval
from lqbench.experiments.tables import RunStore, curve_table, regret_table

ENV = "lqbench/DoubleIntegrator-v1"
OPTIMAL = 10.0


def _store(
    regrets: dict[str, np.ndarray],
    steps: int | None = None,
    learned: dict[str, float | None] | None = None,
    env: str = ENV,
) -> RunStore:
    """One env; ``regrets[method]`` has shape (seeds, episodes); every seed runs the same
    episode seeds, as the evaluation protocol does. ``learned`` maps the learned methods to
    their ``gamma`` (None: a learner that does not discount); the others are baselines."""
    learned = learned or {}
    runs, episodes = [], []
    for method, r in regrets.items():
        for seed, row in enumerate(r):
            runs.append(
                {
                    "env": env,
                    "method": method,
                    "seed": seed,
                    "status": "ok",
                    "budget": 1000 if method in learned else 0,
                    "optimal_cost": OPTIMAL,
                    "exact_regret": np.nan,
                    "learned": method in learned,
                    "env_id": env,
                    "env_kwargs": "{}",
                    "gamma": learned.get(method),
                    "tuned": "no",
                }
            )
            for i, value in enumerate(row):
                episodes.append(
                    {
                        "env": env,
                        "method": method,
                        "seed": seed,
                        "episode_seed": 1_000_000 + i,
                        "J": OPTIMAL + value,
                        "J_optimal": OPTIMAL,
                        "regret": value,
                        **({"steps": steps} if steps is not None else {}),
                    }
                )
    frame = pd.DataFrame(episodes)
    return RunStore(pd.DataFrame(runs), frame, frame if steps is not None else pd.DataFrame())


def test_a_deterministic_controller_gets_the_same_interval_from_one_seed_or_five():
    """Five seeds of a deterministic controller are five copies of the same episodes: the
    interval must be that of the episodes, not sqrt(5) narrower."""
    r = np.random.default_rng(0).exponential(2.0, size=50)
    one = regret_table(_store({"C": r[None, :]})).iloc[0]
    five = regret_table(_store({"C": np.tile(r, (5, 1))})).iloc[0]
    mean, lo, hi = mean_interval(r)
    for row in (one, five):
        assert row["mean regret"] == pytest.approx(mean)
        assert (row["regret low"], row["regret high"]) == pytest.approx((lo, hi))
    assert five["seed low"] == pytest.approx(mean) == five["seed high"]  # no seed spread


def test_episode_interval_is_over_episodes_of_the_seed_average():
    rng = np.random.default_rng(1)
    shared = rng.normal(5.0, 3.0, size=40)  # what the episode's noise does to every policy
    r = shared[None, :] + rng.normal(0.0, 0.5, size=(4, 40))  # four trained policies
    row = regret_table(_store({"PPO": r})).iloc[0]
    mean, lo, hi = mean_interval(r.mean(axis=0))
    assert row["mean regret"] == pytest.approx(mean)
    assert (row["regret low"], row["regret high"]) == pytest.approx((lo, hi))
    _, slo, shi = mean_interval(r.mean(axis=1))
    assert (row["seed low"], row["seed high"]) == pytest.approx((slo, shi))
    # the pooled episode x seed interval would be about sqrt(4) narrower here
    _, plo, phi = mean_interval(r.ravel())
    assert (hi - lo) > 1.7 * (phi - plo)


def test_curve_interval_uses_the_same_unit():
    r = np.tile(np.random.default_rng(2).exponential(1.0, size=30), (3, 1))
    curves = curve_table(_store({"PPO": r}, steps=1000)).iloc[0]
    mean, lo, hi = mean_interval(r[0])
    assert curves["relative regret"] == pytest.approx(mean / OPTIMAL)
    assert (curves["low"], curves["high"]) == pytest.approx((lo / OPTIMAL, hi / OPTIMAL))


def test_a_diverged_episode_makes_the_mean_infinite_and_leaves_no_interval():
    r = np.ones((2, 5))
    r[1, 3] = np.inf
    row = regret_table(_store({"SAC": r})).iloc[0]
    assert row["mean regret"] == np.inf and np.isnan(row["regret low"])
    assert row["diverged"] == pytest.approx(0.1)


def test_lost_episodes_are_those_far_above_the_optimum_or_diverged():
    """An episode is lost when its cost exceeds SAT_LOST_FACTOR x E[J*] (or is not finite):
    a finite but exploded episode counts, one just under the factor does not."""
    from lqbench.envs.plants import SAT_LOST_FACTOR

    far = SAT_LOST_FACTOR * OPTIMAL  # regret that puts J just above the factor x E[J*]
    r = np.zeros((2, 10))
    r[0, 0] = far + 1.0  # lost, finite
    r[1, 1] = far - OPTIMAL - 1.0  # J just under the factor: not lost
    r[1, 2] = np.inf  # diverged, also lost
    r[1, 3] = 1e12  # lost, finite
    row = regret_table(_store({"PPO": r})).iloc[0]
    assert row["lost"] == pytest.approx(3 / 20)
    assert row["diverged"] == pytest.approx(1 / 20)
    ok = regret_table(_store({"LQR": np.zeros((1, 5))})).iloc[0]
    assert ok["lost"] == 0.0


def test_shares_of_episodes_show_none_only_when_there_are_none():
    from lqbench.experiments.tables import share_text

    assert [share_text(x) for x in (0.0, 1e-3, 0.15, 1.0)] == ["0%", "<1%", "15%", "100%"]


def test_bound_tasks_mark_their_riccati_cost_as_a_bound():
    """The record says which tasks are bounds, also for results stored under an older version
    of the id (here the v0 of a v1 task)."""
    from lqbench.experiments.report import bound_envs, shown_regret_table

    sat = "lqbench/DoubleIntegrator-Sat-v1"
    old = "lqbench/CartPole-Sat-v0"
    labels = [sat, old, ENV, 'lqbench/DoubleIntegrator-v1 {"horizon": 50}', "lqbench/NoSuch-v0"]
    assert bound_envs(labels) == {sat, old}
    table = regret_table(_store({"LQR": np.zeros((1, 3))}))
    table = pd.concat([table, table.assign(env=sat)], ignore_index=True)
    shown = shown_regret_table(table, {sat})
    assert list(shown["E[J*]"]) == ["10", "10 (bound)"]


def _stored_run(root, env_id: str, name: str, options: dict, exact_regret, learned=False):
    """A finished run in the store layout, its completion marker holding ``exact_regret``."""
    from lqbench.controllers import optimal_cost
    from lqbench.experiments.store import write_json

    label = name + "".join(f"-{k}" for k in options)
    directory = root / env_id.split("/")[1] / label / "seed0"
    directory.mkdir(parents=True)
    method = {"name": name, "label": label, "options": options, "total_timesteps": 0}
    resolved = {"env": {"id": env_id, "kwargs": {}}, "method": method, "seed": 0}
    if learned:
        method.update(policy="MlpPolicy", n_envs=1, hyperparams={})
        resolved["curve"] = {}
    write_json(directory / "config.json", resolved)
    optimal = optimal_cost(gym.make(env_id).unwrapped.problem)
    complete = {"status": "ok", "optimal_cost": optimal, "exact_regret": exact_regret}
    write_json(directory / "complete.json", complete)
    pd.DataFrame(
        {"episode_seed": [1], "J": [optimal], "J_optimal": [optimal], "regret": [0.0]}
    ).to_csv(directory / "episodes.csv", index=False)
    return label


def test_runs_stored_without_an_exact_cost_get_the_one_their_controller_states(tmp_path):
    """A store written before controllers stated their exact costs: each model-based run's
    controller, rebuilt from its resolved config, states it; stored values are kept."""
    from lqbench.controllers import LQG, optimal_cost
    from lqbench.experiments.tables import collect

    po, sat = "lqbench/DoubleIntegrator-PO-v1", "lqbench/DoubleIntegrator-Sat-v1"
    steady = _stored_run(tmp_path, po, "LQG", {"steady_state_filter": True}, None)
    kept = _stored_run(tmp_path, po, "PolePlacementLQG", {}, 123.0)
    clipped = _stored_run(tmp_path, sat, "LQR", {}, None)
    agent = _stored_run(tmp_path, po, "PPO", {}, None, learned=True)
    unknown = _stored_run(tmp_path, po, "NoSuchController", {}, None)
    runs = collect(tmp_path).runs.set_index("method")["exact_regret"]
    pb = gym.make(po).unwrapped.problem
    L = LQG(pb, steady_state_filter=True).observer.L
    assert runs[steady] == certainty_equivalence_cost(pb, L) - optimal_cost(pb) > 0
    assert runs[kept] == 123.0
    for label in (clipped, agent, unknown):  # a bound, a learned policy, nothing to build
        assert runs[label] is None or np.isnan(runs[label])


def test_the_table_reader_equals_reading_each_file(tmp_path):
    """Files joined as text and parsed once give exactly the per-file tables (dtypes, inf,
    keys with commas and quotes), and a file of another layout is read on its own."""
    from lqbench.experiments.tables import _TableReader

    files = {
        "a.csv": "episode_seed,J,regret\n1,2.5,0.5\n2,inf,inf\n",
        "b.csv": "episode_seed,J,regret\n1,3.0,-0.25\n",
        "c.csv": "steps,episode_seed,J\n0,1,4.0\n",
    }
    keys = {
        "a.csv": {"env": 'lqbench/X-v1 {"horizon": 50, "n": 2}', "method": "LQR", "seed": 0},
        "b.csv": {"env": "lqbench/X-v1", "method": "PPO", "seed": 3},
        "c.csv": {"env": "lqbench/Y-v0", "method": "SAC", "seed": 1},
    }
    reader, frames = _TableReader(), []
    for name, text in files.items():
        (tmp_path / name).write_text(text)
        reader.add(tmp_path / name, keys[name])
        frames.append(pd.read_csv(tmp_path / name).assign(**keys[name]))
    expected = pd.concat(frames[:2], ignore_index=True)
    expected = pd.concat([expected, frames[2]], ignore_index=True)
    pd.testing.assert_frame_equal(reader.frame(), expected)
    assert _TableReader().frame().empty


def test_two_lost_episodes_of_200_decide_the_mean_not_the_median():
    """198 episodes at 24 % relative regret and two lost ones at 2.4e10 x E[J*]: the mean is
    2.4e8 x E[J*] (2.4e10 %), the median stays 24 % and so does the mean over the episodes
    that are not lost; the shown row says lost (x1e8) for the mean and 24 % for the others."""
    from lqbench.experiments.report import shown_regret_table

    r = np.full((1, 200), 0.24 * OPTIMAL)
    r[0, [17, 130]] = 2.4e10 * OPTIMAL
    row = regret_table(_store({"PPO": r}, learned={"PPO": 0.99})).iloc[0]
    assert row["relative regret"] == pytest.approx((198 * 0.24 + 2 * 2.4e10) / 200)
    assert row["median relative regret"] == pytest.approx(0.24)
    assert row["median regret"] == pytest.approx(0.24 * OPTIMAL)
    assert row["lost"] == pytest.approx(0.01)
    assert row["mean regret (not lost)"] == pytest.approx(0.24 * OPTIMAL)
    assert row["relative regret (not lost)"] == pytest.approx(0.24)
    shown = shown_regret_table(regret_table(_store({"PPO": r}, learned={"PPO": 0.99}))).iloc[0]
    assert shown["relative regret"] == "lost (×1e8)"
    assert (shown["median"], shown["mean (not lost)"], shown["lost"]) == ("24%", "24%", "1%")


def test_the_statistics_pool_every_seed_and_episode():
    """Median, lost share and the mean over non-lost episodes are over the (seed, episode)
    pairs: a seed that lost an episode another seed kept loses only its own."""
    from lqbench.envs.plants import SAT_LOST_FACTOR

    lost = 10 * SAT_LOST_FACTOR * OPTIMAL
    r = np.array([[1.0, 2.0, 3.0, lost], [5.0, 6.0, 7.0, 8.0]])
    row = regret_table(_store({"SAC": r}, learned={"SAC": 0.98})).iloc[0]
    assert row["median regret"] == pytest.approx(np.median(r.ravel()))
    assert row["lost"] == pytest.approx(1 / 8)
    assert row["mean regret (not lost)"] == pytest.approx(np.mean([1, 2, 3, 5, 6, 7, 8]))
    all_lost = regret_table(_store({"SAC": np.full((2, 3), lost)}, learned={"SAC": 0.98}))
    assert all_lost["lost"].iloc[0] == 1.0 and np.isnan(all_lost["mean regret (not lost)"].iloc[0])


def test_a_single_seed_interval_is_shown_as_a_dash():
    from lqbench.experiments.report import shown_regret_table

    r = np.random.default_rng(3).exponential(1.0, size=(1, 20))
    table = regret_table(_store({"PPO": r}, learned={"PPO": 0.99}))
    assert np.isnan(table["seed low"].iloc[0])
    shown = shown_regret_table(table)
    assert shown["95% CI (seeds)"].iloc[0] == "—"
    assert shown["95% CI (episodes)"].iloc[0].startswith("[")
    assert "nan" not in shown.to_markdown(index=False)


def test_rows_are_baselines_first_then_learners_in_the_fixed_order():
    r = np.zeros((1, 3))
    methods = ["TD3", "ZeroInput", "PPO-stack4", "LQR", "PPO", "MyLearner"]
    learned = {"TD3": 0.99, "PPO-stack4": 0.99, "PPO": 0.99, "MyLearner": None}
    table = regret_table(_store(dict.fromkeys(methods, r), learned=learned))
    assert list(table["method"]) == ["LQR", "ZeroInput", "PPO", "PPO-stack4", "TD3", "MyLearner"]


def test_tuning_of_reads_the_tuning_record():
    from lqbench.experiments.tables import tuning_of

    assert tuning_of({"name": "PPO", "hyperparams": {}}) == "no"
    assert tuning_of({"name": "PPO", "tuning": None}) == "no"
    assert tuning_of({"name": "PPO", "tuning": {"trials": 20, "budget": 1000}}) == (
        "yes (20 trials)"
    )
    assert tuning_of({"name": "PPO", "tuning": {"trials": 1}}) == "yes (1 trial)"
    assert tuning_of({"name": "PPO", "tuning": {"study": "x"}}) == "yes"
    # where the confirmation at the run budget kept the config's own values, it says so
    record = {"file": "tuned/PPO.yaml", "trials": 10, "steps": 20, "env": ENV}
    confirmed = {("tuned/PPO.yaml", ENV): "config", ("tuned/A2C.yaml", ENV): "trial 3"}
    assert tuning_of({"tuning": record}, confirmed) == "yes (10 trials; config's values)"
    assert tuning_of({"tuning": record}, {("tuned/PPO.yaml", ENV): "trial 3"}) == (
        "yes (10 trials)"
    )
    assert tuning_of({"tuning": {**record, "env": "lqbench/CartPole-v1"}}, confirmed) == (
        "yes (10 trials)"
    )
    assert tuning_of({"tuning": record}, {}) == tuning_of({"tuning": record}) == "yes (10 trials)"


def _learned_run(root, env_id: str, label: str, hyperparams: dict, tuning=None) -> None:
    """A finished learned run whose resolved method has ``hyperparams`` (and ``tuning``)."""
    from lqbench.experiments.store import write_json

    directory = root / env_id.split("/")[1] / label / "seed0"
    directory.mkdir(parents=True)
    method = {
        "name": "PPO",
        "label": label,
        "options": {},
        "total_timesteps": 1000,
        "policy": "MlpPolicy",
        "n_envs": 1,
        "hyperparams": hyperparams,
        **({"tuning": tuning} if tuning is not None else {}),
    }
    write_json(
        directory / "config.json",
        {"env": {"id": env_id, "kwargs": {}}, "method": method, "seed": 0, "curve": {}},
    )
    write_json(directory / "complete.json", {"status": "ok", "optimal_cost": OPTIMAL})
    pd.DataFrame(
        {"episode_seed": [1], "J": [2 * OPTIMAL], "J_optimal": [OPTIMAL], "regret": [OPTIMAL]}
    ).to_csv(directory / "episodes.csv", index=False)


def test_the_floor_column_is_the_discount_floor_at_the_runs_gamma(tmp_path):
    """The floor of a learned row is ``task_discount_floor`` at the gamma of its resolved
    config; a learner without gamma has none (—); a run of an older version of the task has
    its gamma but no floor (n/a: today's plant is not its plant)."""
    from lqbench.experiments.protocol import task_discount_floor
    from lqbench.experiments.report import shown_regret_table
    from lqbench.experiments.tables import collect

    _learned_run(tmp_path, ENV, "PPO", {"gamma": 0.95}, tuning={"trials": 12})
    _learned_run(tmp_path, ENV, "PPO-g999", {"gamma": 0.999})
    _learned_run(tmp_path, ENV, "NoDiscount", {})
    old = "lqbench/DoubleIntegrator-v0"
    _learned_run(tmp_path, old, "PPO", {"gamma": 0.95})
    table = regret_table(collect(tmp_path))
    rows = table.set_index(["env", "method"])
    for label, gamma in (("PPO", 0.95), ("PPO-g999", 0.999)):
        assert rows.loc[(ENV, label), "gamma"] == gamma
        assert rows.loc[(ENV, label), "floor"] == task_discount_floor(ENV, {}, gamma)
    assert rows.loc[(ENV, "PPO"), "floor"] > rows.loc[(ENV, "PPO-g999"), "floor"] > 0
    assert np.isnan(rows.loc[(ENV, "NoDiscount"), "gamma"])
    assert np.isnan(rows.loc[(old, "PPO"), "floor"])
    shown = shown_regret_table(table).set_index(["env", "method"])
    floor = task_discount_floor(ENV, {}, 0.95)
    assert shown.loc[(ENV, "PPO"), "floor"] == f"{100 * floor:.3g}% (γ=0.95)"
    assert shown.loc[(ENV, "NoDiscount"), "floor"] == "—"
    assert shown.loc[(old, "PPO"), "floor"] == "n/a (γ=0.95)"
    assert shown.loc[(ENV, "PPO"), "tuned"] == "yes (12 trials)"
    assert shown.loc[(ENV, "NoDiscount"), "tuned"] == "no"
