"""Reports: tables computed from the run store alone."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from lqbench.experiments.evaluation import mean_interval
from lqbench.experiments.store import COMPLETE_FILE, CONFIG_FILE, EPISODES_FILE, atomic_write

REGRET_COLUMNS = [
    "env",
    "method",
    "budget (steps)",
    "seeds",
    "E[J*]",
    "mean J",
    "mean regret",
    "95% CI (episodes)",
    "95% CI (seeds)",
    "relative regret",
    "diverged",
]


def collect(runs_dir: Path) -> tuple[pd.DataFrame, list[Path]]:
    """Every evaluation episode of every finished run under ``runs_dir``.

    Returns:
        ``(episodes, incomplete)``: one row per (env, method, seed, episode) with columns
        env, method, seed, budget, optimal_cost, episode_seed, J, J_optimal, regret; and the
        run directories that have no completion marker.
    """
    frames, incomplete = [], []
    for config_file in sorted(runs_dir.glob(f"**/{CONFIG_FILE}")):
        directory = config_file.parent
        if not (directory / COMPLETE_FILE).exists():
            incomplete.append(directory)
            continue
        resolved = json.loads(config_file.read_text())
        complete = json.loads((directory / COMPLETE_FILE).read_text())
        frame = pd.read_csv(directory / EPISODES_FILE)
        method = resolved["method"]
        frame.insert(0, "env", resolved["env"]["id"])
        frame.insert(1, "method", method["name"])
        frame.insert(2, "seed", resolved["seed"])
        frame.insert(3, "budget", method["total_timesteps"])
        frame.insert(4, "optimal_cost", complete["optimal_cost"])
        frames.append(frame)
    if not frames:
        return pd.DataFrame(), incomplete
    return pd.concat(frames, ignore_index=True), incomplete


def regret_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """One row per (env, method): paired regret against the optimal controller.

    The episode interval is the t-interval of the pooled per-episode regrets
    ``J_i(method) - J_i(optimal)``; the seed interval is the t-interval of the per-seed mean
    regrets (training-seed variability, NaN with one seed). Relative regret is
    ``mean regret / E[J*]``; ``diverged`` is the fraction of episodes with infinite cost.
    """
    rows = []
    for (env, method), g in episodes.groupby(["env", "method"], sort=False):
        optimal = float(g["optimal_cost"].iloc[0])
        regret, lo, hi = mean_interval(g["regret"].to_numpy())
        _, slo, shi = mean_interval(g.groupby("seed")["regret"].mean().to_numpy())
        budget = int(g["budget"].iloc[0])
        rows.append(
            {
                "env": env,
                "method": method,
                "budget (steps)": f"{budget:,}" if budget else "—",
                "seeds": g["seed"].nunique(),
                "E[J*]": optimal,
                "mean J": float(g["J"].mean()),
                "mean regret": regret,
                "regret low": lo,
                "regret high": hi,
                "seed low": slo,
                "seed high": shi,
                "relative regret": regret / optimal,
                "diverged": float(np.mean(~np.isfinite(g["J"].to_numpy()))),
            }
        )
    return pd.DataFrame(rows)


def _g(x: float) -> str:
    return "nan" if np.isnan(x) else f"{x:.4g}"


def markdown_table(table: pd.DataFrame) -> str:
    """The regret table formatted for ``report.md``."""
    shown = pd.DataFrame(
        {
            "env": table["env"],
            "method": table["method"],
            "budget (steps)": table["budget (steps)"],
            "seeds": table["seeds"],
            "E[J*]": table["E[J*]"].map(_g),
            "mean J": table["mean J"].map(_g),
            "mean regret": table["mean regret"].map(_g),
            "95% CI (episodes)": [
                f"[{_g(a)}, {_g(b)}]"
                for a, b in zip(table["regret low"], table["regret high"], strict=True)
            ],
            "95% CI (seeds)": [
                f"[{_g(a)}, {_g(b)}]"
                for a, b in zip(table["seed low"], table["seed high"], strict=True)
            ],
            "relative regret": table["relative regret"].map(lambda x: f"{x:.2%}"),
            "diverged": table["diverged"].map(lambda x: f"{x:.0%}"),
        },
        columns=REGRET_COLUMNS,
    )
    return shown.to_markdown(index=False)


def write_report(runs_dir: Path, out_dir: Path) -> Path:
    """Write ``report.md`` and ``regret.csv`` from the run store under ``runs_dir``.

    Raises:
        FileNotFoundError: If ``runs_dir`` holds no finished run.
    """
    episodes, incomplete = collect(runs_dir)
    if episodes.empty:
        raise FileNotFoundError(f"no finished run under {runs_dir}")
    table = regret_table(episodes)
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write(out_dir / "regret.csv", table.to_csv(index=False, float_format="%.10g"))
    n_eval = episodes.groupby(["env", "method", "seed"]).size().max()
    lines = [
        f"# lqbench report: {runs_dir.name}",
        "",
        "Regret of each method against the Riccati-optimal controller, paired on the same "
        f"{n_eval} evaluation episodes per seed (common random numbers: the same initial states "
        "and noise). `E[J*]` is the exact expected optimal episode cost; `mean J` and "
        "`mean regret` are Monte Carlo over the evaluation episodes of every seed. The episode "
        "interval is a t-interval over the pooled per-episode regrets; the seed interval is "
        "over the per-seed mean regrets (the spread of training outcomes). Learned methods are "
        "measured at the stated training budget.",
        "",
        "## Regret",
        "",
        markdown_table(table),
        "",
        "Data: [regret.csv](regret.csv).",
    ]
    if incomplete:
        lines += ["", "## Incomplete runs", ""] + [f"- `{d}`" for d in incomplete]
    path = out_dir / "report.md"
    atomic_write(path, "\n".join(lines) + "\n")
    return path
