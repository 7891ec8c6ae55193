"""Report tables computed from the run store alone: regret, learning curves, samples to reach
a relative regret, training budgets."""

from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pandas as pd

from lqbench.controllers import CONTROLLERS
from lqbench.envs.plants import lost_episodes
from lqbench.envs.registration import plant_record, reference_kind
from lqbench.experiments.evaluation import exact_cost, exact_regret, mean_interval, steps_to_reach
from lqbench.experiments.specs import method_key
from lqbench.experiments.store import (
    COMPLETE_FILE,
    CONFIG_FILE,
    CURVE_EPISODES_FILE,
    EPISODES_FILE,
    FAILED_FILE,
    TRAINED_FILE,
    read_json,
)

#: Columns of ``regret_table`` (the CSV), beyond the shown ones' formatting.
TABLE_COLUMNS = [
    "env",
    "method",
    "budget",
    "budget (steps)",
    "seeds",
    "status",
    "E[J*]",
    "mean J",
    "mean regret",
    "regret low",
    "regret high",
    "seed low",
    "seed high",
    "relative regret",
    "exact regret",
    "median regret",
    "lost",
    "diverged",
]
#: Relative regret thresholds of the sample-efficiency table.
THRESHOLDS = (0.1, 0.01)


def share_text(x: float) -> str:
    """A fraction of episodes as text: ``0%`` only when there are none, ``<1%`` when some."""
    return "0%" if x == 0 else "<1%" if x < 0.01 else f"{x:.0%}"


@dataclass
class RunStore:
    """Everything a report needs, read from the finished runs of a store.

    Attributes:
        runs: One row per finished or failed run: env, method, seed, status, error, budget,
            optimal_cost, exact_regret, train_seconds, learned, settings (JSON), and for a run
            that raised (status ``failed``, ``failed.json``) the stage it failed in
            (``failed_stage``: ``train`` or ``evaluate``; empty for finished runs) and its
            failure marker (``failure_file``).
        episodes: One row per final evaluation episode: env, method, seed, episode_seed, J,
            J_optimal, regret.
        curves: One row per learning-curve episode: env, method, seed, steps, episode_seed, J,
            J_optimal, regret.
        incomplete: Run directories with neither a completion nor a failure marker.
    """

    runs: pd.DataFrame
    episodes: pd.DataFrame
    curves: pd.DataFrame
    incomplete: list[Path] = field(default_factory=list)


def env_label(env: dict) -> str:
    """An env's name in the report: its id, with its kwargs when it has any."""
    if not env.get("kwargs"):
        return env["id"]
    return f"{env['id']} {json.dumps(env['kwargs'], sort_keys=True)}"


def _compact(value: object) -> str:
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_compact(v)}" for k, v in sorted(value.items())) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(_compact(v) for v in value) + "]"
    return str(value)


def _settings(method: dict, learned: bool) -> str:
    """A method's settings in one line: options of a controller, training setup of an agent."""
    if not learned:
        options = sorted(method["options"].items())
        return ", ".join(f"{k}={_compact(v)}" for k, v in options) or "(no options)"
    parts = [p for p in (method["policy"], f"n_envs={method['n_envs']}") if p]
    norm = method.get("normalize")
    if norm and (norm["norm_obs"] or norm["norm_reward"]):
        what = "+".join(k[5:] for k in ("norm_obs", "norm_reward") if norm[k])
        parts.append(f"VecNormalize({what}, gamma={norm['gamma']:g})")
    noise = method.get("action_noise")
    if noise:
        parts.append(f"{noise['kind']} action noise sigma={noise['sigma']:g}")
    parts += [f"{k}={_compact(v)}" for k, v in sorted(method["hyperparams"].items())]
    return ", ".join(parts)


def stated_exact_regret(resolved: dict, optimal: float) -> float | None:
    """The exact regret a model-based run's controller states, rebuilt from its resolved config.

    For runs stored without one (written before every controller stated its exact cost): the
    closed form depends on the config alone (env and controller options), never on the run's
    episodes. None for a controller that states no cost, or whose env or controller no
    longer builds (an id since withdrawn or superseded by a newer version, a controller
    registered only where the run was made).
    """
    env, method = resolved["env"], resolved["method"]
    cls = CONTROLLERS.get(method["name"])
    if cls is None:
        return None
    try:
        if plant_record(env["id"]).id != env["id"].rpartition(":")[2]:
            return None  # an older version of the task: its closed form is not today's
        probe = gym.make(env["id"], **env["kwargs"])
        policy = cls.from_env(probe, **method["options"])
    except (gym.error.Error, ValueError, TypeError):
        return None
    problem = probe.unwrapped.problem
    return exact_regret(exact_cost(policy, problem), optimal, reference_kind(probe))


def _failed_row(directory: Path, failure: dict, resolved: dict) -> dict:
    """The ``RunStore.runs`` fields of a run that raised: status ``failed``, its stage and
    error, no numbers (a failed evaluation keeps its training's steps and time)."""
    stage = str(failure.get("stage") or "unknown stage")
    trained = read_json(directory / TRAINED_FILE) if stage == "evaluate" else None
    trained = trained if isinstance(trained, dict) else {}
    optimal = failure.get("optimal_cost")
    method = resolved["method"]
    return {
        "status": "failed",
        "error": failure.get("error", ""),
        "budget": method["total_timesteps"],
        "trained": trained.get("trained_timesteps", 0),
        "optimal_cost": np.nan if optimal is None else optimal,
        "exact_regret": None,
        "train_seconds": trained.get("train_seconds", np.nan),
        "failed_stage": stage,
        "failure_file": directory / FAILED_FILE,
    }


def collect(runs_dir: Path) -> RunStore:
    """Read every finished or failed run under ``runs_dir`` (sorted by path, so deterministic).

    A finished model-based run stored without an exact regret gets the one its controller
    states (``stated_exact_regret``), computed once per env and controller settings. A run
    with a failure marker (``failed.json``) and no completion marker is a failed run.
    """
    runs, incomplete = [], []
    episodes, curves = _TableReader(), _TableReader()
    stated: dict[str, float | None] = {}
    for config_file in sorted(runs_dir.glob(f"**/{CONFIG_FILE}")):
        directory = config_file.parent
        complete = read_json(directory / COMPLETE_FILE)
        failure = read_json(directory / FAILED_FILE) if complete is None else None
        if complete is None and not isinstance(failure, dict):
            incomplete.append(directory)
            continue
        resolved = json.loads(config_file.read_text())
        method = resolved["method"]
        key = {
            "env": env_label(resolved["env"]),
            "method": method_key(method["name"], method["label"]),
            "seed": resolved["seed"],
        }
        learned = "curve" in resolved
        settings = {"learned": learned, "settings": _settings(method, learned)}
        if complete is None:
            runs.append({**key, **_failed_row(directory, failure, resolved), **settings})
            continue
        exact = complete.get("exact_regret")
        if exact is None and not learned and complete["status"] == "ok":
            which = json.dumps([resolved["env"], method["name"], method["options"]], sort_keys=True)
            if which not in stated:
                stated[which] = stated_exact_regret(resolved, complete["optimal_cost"])
            exact = stated[which]
        runs.append(
            {
                **key,
                "status": complete["status"],
                "error": complete.get("error", ""),
                "budget": method["total_timesteps"],
                "trained": complete.get("trained_timesteps", 0),
                "optimal_cost": complete["optimal_cost"],
                "exact_regret": exact,
                "train_seconds": complete.get("train_seconds", 0.0),
                "failed_stage": "",
                "failure_file": None,
                **settings,
            }
        )
        if complete["status"] != "ok":
            continue
        episodes.add(directory / EPISODES_FILE, key)
        if (directory / CURVE_EPISODES_FILE).exists():
            curves.add(directory / CURVE_EPISODES_FILE, key)
    return RunStore(pd.DataFrame(runs), episodes.frame(), curves.frame(), incomplete)


class _TableReader:
    """Many small CSV files of one layout read as one table, each row tagged with its run's
    key (env, method, seed): the files are joined as text and parsed once, which is what makes
    the full benchmark's store load in seconds (a ``read_csv`` per file costs about 2 ms).
    A file with another header is parsed on its own."""

    def __init__(self) -> None:
        self.header: str | None = None
        self.lines: list[str] = []
        self.keys: list[dict[str, Any]] = []
        self.others: list[pd.DataFrame] = []

    def add(self, path: Path, key: dict[str, Any]) -> None:
        header, _, body = path.read_text().partition("\n")
        if self.header is None:
            self.header = header
        if header != self.header:
            self.others.append(pd.read_csv(path).assign(**key))
            return
        tag = f",{len(self.keys)}"
        self.lines.extend(line + tag for line in body.splitlines() if line)
        self.keys.append(key)

    def frame(self) -> pd.DataFrame:
        if self.header is None:
            return pd.DataFrame()
        text = "\n".join([self.header + ",_run", *self.lines])
        table = pd.read_csv(io.StringIO(text))
        keys = pd.DataFrame(self.keys)
        table = table.join(keys, on="_run").drop(columns="_run")
        return pd.concat([table, *self.others], ignore_index=True) if self.others else table


def per_episode_mean(episodes: pd.DataFrame) -> np.ndarray:
    """The regret of each evaluation episode averaged over the seeds that ran it (an episode
    diverged in any seed averages to ``inf``)."""
    return episodes.groupby("episode_seed")["regret"].mean().to_numpy()


def regret_table(store: RunStore) -> pd.DataFrame:
    """One row per (env, method): paired regret against the optimal controller.

    Every seed is evaluated on the same episodes (seeds), so the independent unit is the
    episode: the episode interval is the 95% t-interval, over the episodes, of the regret
    ``J_i(method) - J_i(optimal)`` averaged over the seeds (pooling episode x seed pairs would
    count each episode once per seed and shrink the interval by up to sqrt(seeds)); the seed
    interval is the t-interval of the per-seed mean regrets (training-seed variability, NaN
    with one seed). Relative regret is ``mean regret / E[J*]``; ``exact regret`` is
    ``E[J] - E[J*]`` for a controller that states its exact cost (``Controller.exact_cost``;
    NaN otherwise); ``diverged`` is the fraction of episodes with infinite cost (they make the
    mean infinite: counted, never dropped or capped); ``lost`` is the fraction whose cost is
    above ``SAT_LOST_FACTOR`` times ``E[J*]`` or infinite (the policy did not bring the plant
    back, ``lost_episodes``): a finite mean can be all lost episodes. A (env, method)
    with a failed run (a baseline that cannot be built, or a run that raised) has status
    ``failed (k/n seeds)`` and NaN numbers: the seeds that finished are not averaged alone.
    """
    rows = []
    optimal_of = store.runs.groupby("env")["optimal_cost"].first()  # first known, over methods
    for (env, method), runs in store.runs.groupby(["env", "method"], sort=False):
        optimal = float(optimal_of[env])
        budget = int(runs["budget"].iloc[0])
        row = {
            "env": env,
            "method": method,
            "budget": budget,
            "budget (steps)": f"{budget:,}" if budget else "—",
            "seeds": len(runs),
            "E[J*]": optimal,
        }
        failed = runs[runs["status"] != "ok"]
        if len(failed):
            rows.append({**row, "status": f"failed ({len(failed)}/{len(runs)} seeds)"})
            continue
        g = store.episodes[(store.episodes["env"] == env) & (store.episodes["method"] == method)]
        regret, lo, hi = mean_interval(per_episode_mean(g))
        _, slo, shi = mean_interval(g.groupby("seed")["regret"].mean().to_numpy())
        exact = runs["exact_regret"].astype(float)
        J = g["J"].to_numpy()
        rows.append(
            {
                **row,
                "status": "ok",
                "mean J": float(g["J"].mean()),
                "mean regret": regret,
                "regret low": lo,
                "regret high": hi,
                "seed low": slo,
                "seed high": shi,
                "relative regret": regret / optimal,
                "exact regret": float(exact.iloc[0]) if exact.notna().all() else np.nan,
                "median regret": float(np.median(g["regret"].to_numpy())),
                "lost": float(np.mean(lost_episodes(J, optimal))),
                "diverged": float(np.mean(~np.isfinite(J))),
            }
        )
    return pd.DataFrame(rows, columns=TABLE_COLUMNS)


def curve_table(store: RunStore) -> pd.DataFrame:
    """Learning curves per (env, method, steps), pooled over seeds.

    ``relative regret`` is the mean over all seeds' curve episodes divided by ``E[J*]`` (equal
    to the mean of the per-seed means: every seed has the same episodes); the interval is
    the 95% t-interval over the curve episodes of their regret averaged over the seeds (the
    episode is the independent unit, as in ``regret_table``).
    """
    if store.curves.empty:
        return pd.DataFrame()
    optimal = store.runs.groupby("env")["optimal_cost"].first()
    rows = []
    for (env, method, steps), g in store.curves.groupby(["env", "method", "steps"], sort=False):
        mean, lo, hi = mean_interval(per_episode_mean(g))
        rows.append(
            {
                "env": env,
                "method": method,
                "steps": int(steps),
                "seeds": g["seed"].nunique(),
                "relative regret": mean / optimal[env],
                "low": lo / optimal[env],
                "high": hi / optimal[env],
                "diverged": float(np.mean(~np.isfinite(g["J"].to_numpy()))),
            }
        )
    return pd.DataFrame(rows).sort_values(["env", "method", "steps"], kind="stable")


def sample_table(store: RunStore) -> pd.DataFrame:
    """Samples to reach 10% and 1% relative regret, per (env, learned method).

    Per seed, ``steps_to_reach`` on that seed's learning curve (mean relative regret over the
    curve episodes at each point); the table gives the median over seeds, a seed that never
    reaches the threshold counting as infinite (so the median is "not reached" when at
    least half the seeds do not reach it), and how many seeds reached it. A seed whose run
    failed has no curve and counts as not reaching the threshold.
    """
    if store.curves.empty:
        return pd.DataFrame()
    optimal = store.runs.groupby("env")["optimal_cost"].first()
    budgets = store.runs.groupby(["env", "method"])["budget"].first()
    seeds = store.runs.groupby(["env", "method"])["seed"].nunique()
    rows = []
    for (env, method), g in store.curves.groupby(["env", "method"], sort=False):
        per_seed = g.groupby(["seed", "steps"])["regret"].mean().div(optimal[env])
        row: dict = {"env": env, "method": method, "budget": int(budgets[(env, method)])}
        last = per_seed.groupby(level="seed").last()
        row["final curve relative regret"] = float(last.mean())
        for threshold in THRESHOLDS:
            reached = [
                steps_to_reach(
                    curve.index.get_level_values("steps").to_numpy(), curve.to_numpy(), threshold
                )
                for _, curve in per_seed.groupby(level="seed")
            ]
            values = np.array([np.inf if r is None else r for r in reached], dtype=float)
            failed = int(seeds[(env, method)]) - len(values)  # no curve: never reached
            values = np.concatenate([values, np.full(failed, np.inf)])
            row[f"steps to {threshold:.0%}"] = float(np.median(values))
            row[f"seeds reaching {threshold:.0%}"] = f"{np.isfinite(values).sum()}/{len(values)}"
        rows.append(row)
    return pd.DataFrame(rows)


def budget_table(store: RunStore) -> pd.DataFrame:
    """What each method was given: steps, settings, and mean training wall time per run."""
    rows = []
    for (env, method), runs in store.runs.groupby(["env", "method"], sort=False):
        budget = int(runs["budget"].iloc[0])
        trained = int(runs["trained"].max())
        seconds = float(runs["train_seconds"].mean())
        rows.append(
            {
                "env": env,
                "method": method,
                "total timesteps": f"{budget:,}" if budget else "— (model-based)",
                "steps trained": f"{trained:,}" if budget else "—",
                "train seconds / run": f"{seconds:.1f}" if budget else "—",
                "steps / s": f"{trained / seconds:,.0f}" if budget and seconds > 0 else "—",
                "settings": runs["settings"].iloc[0],
            }
        )
    return pd.DataFrame(rows)
