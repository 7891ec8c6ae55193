"""The report on linearised MuJoCo tasks: relative cost against the initial spread, each
spread against its own twin's optimum, and the text that says what the reference is."""

from __future__ import annotations

import gymnasium as gym
import matplotlib.image
import numpy as np
import pandas as pd
import pytest

from lqbench.controllers import optimal_cost
from lqbench.experiments.cli import main
from lqbench.experiments.report import shown_regret_table
from lqbench.experiments.spread_figures import linearised_envs
from tests.experiments.test_config import write_config

CART = "lqbench/MuJoCoCartPole-v0"
WIDE = "lqbench/MuJoCoCartPole-Wide-v0"


@pytest.fixture(scope="module")
def spread_report(tmp_path_factory):
    root = tmp_path_factory.mktemp("spreads")
    config = {
        "name": "s",
        "envs": [
            {"id": CART, "kwargs": {"spread": 0.25}},
            {"id": CART},
            {"id": WIDE},
            {"id": "lqbench/MuJoCoCartPole-PO-v0"},  # not on the spread axis
        ],
        "seeds": [0],
        "evaluation": {"episodes": 40, "seed": 1_000_000},
        "methods": [{"name": "LQR", "envs": [CART, WIDE]}, {"name": "ZeroInput"}],
    }
    write_config(root, config)
    argv = ["run", str(root / "cfg.yaml"), "--runs-dir", str(root / "runs")]
    assert main([*argv, "--report-dir", str(root / "rep")]) == 0
    return root / "rep"


def test_each_spread_is_measured_against_its_own_twin(spread_report):
    table = pd.read_csv(spread_report / "spreads.csv")
    wide = gym.make(WIDE).unwrapped.spread
    assert sorted(table["spread"].unique()) == [0.25, 1.0, wide]
    assert set(table["env"].str.partition(" ")[0]) == {CART, WIDE}  # -PO is not on the axis
    lqr = table[table["method"] == "LQR"].set_index("spread")
    # paired against itself, the reference's relative cost is the LQR row's own
    np.testing.assert_array_equal(lqr["relative cost"], lqr["reference relative cost"])
    # the relative cost is the mean episode cost of the run over its own twin's E[J*]
    runs = spread_report.parent / "runs" / "s"
    for spread, env_dir in (
        (1.0, "MuJoCoCartPole-v0"),
        (lqr.index.max(), "MuJoCoCartPole-Wide-v0"),
    ):
        J = pd.read_csv(runs / env_dir / "LQR" / "seed0" / "episodes.csv")["J"]
        row = lqr.loc[spread]
        assert row["relative cost"] == pytest.approx(J.mean() / row["E[J*] (twin)"], rel=1e-9)
        assert row["low"] < row["relative cost"] < row["high"]
    # ... and each spread's E[J*] is the exact optimum of its own twin (x0 part ~ spread^2)
    for spread, value in table.groupby("spread")["E[J*] (twin)"].first().items():
        problem = gym.make(CART, spread=spread).unwrapped.problem
        assert value == pytest.approx(optimal_cost(problem), rel=1e-9)
    # the open loop loses the pole everywhere
    zero = table[table["method"] == "ZeroInput"]
    assert (zero["lost"] == 1.0).all() and (zero["relative cost"] > 100).all()


def test_the_report_says_what_the_reference_of_a_linearised_task_is(spread_report):
    text = (spread_report / "report.md").read_text()
    assert "## Linearised MuJoCo tasks: cost against the initial spread" in text
    assert "designed on the task's linear twin" in text and "can be negative" in text
    assert "](spreads-MuJoCoCartPole.png)" in text
    image = matplotlib.image.imread(spread_report / "spreads-MuJoCoCartPole.png")
    assert image.ndim == 3 and image.shape[1] > 400
    regret = pd.read_csv(spread_report / "regret.csv")
    shown = shown_regret_table(regret, linearised=linearised_envs(list(regret["env"])))
    assert shown["E[J*]"].str.endswith(" (twin)").all()
    summary_rows = [
        line.split("|")[2].strip()  # the E[J*] cell
        for line in text.split("## Regret")[0].splitlines()
        if line.startswith("| lqbench/MuJoCo")
    ]
    assert len(summary_rows) == 4 and all(cell.endswith(" (twin)") for cell in summary_rows)
    # the exact regret is left empty: the closed form holds on the twin only
    assert regret["exact regret"].isna().all()


def test_linear_tasks_are_not_linearised():
    assert linearised_envs(["lqbench/CartPole-v1", CART, "lqbench/MuJoCoCartPoleTwin-v0"]) == {CART}
