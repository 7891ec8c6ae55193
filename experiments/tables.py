"""Report tables computed from the run store alone: regret, learning curves, samples to reach
a relative regret, training budgets."""

from __future__ import annotations

import io
import json
from collections.abc import Iterable, Mapping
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
from lqbench.experiments.formatting import share_text  # noqa: F401  (re-exported)
from lqbench.experiments.palette import method_sort_key
from lqbench.experiments.protocol import task_default_gamma, task_discount_floor
from lqbench.experiments.references import best_baselines, rebased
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
    "median relative regret",
    "mean regret (not lost)",
    "relative regret (not lost)",
    "lost",
    "diverged",
    "violating steps",
    "violating episodes",
    "reference",
    "E[J_ref]",
    "learned",
    "gamma",
    "floor",
    "tuned",
]
#: Relative regret thresholds of the sample-efficiency table.
THRESHOLDS = (0.1, 0.01)


@dataclass
class RunStore:
    """Everything a report needs, read from the finished runs of a store.

    Attributes:
        runs: One row per finished or failed run: env, method, seed, status, error, budget,
            optimal_cost, exact_regret, train_seconds, learned, settings (JSON), from its
            resolved config env_id, env_kwargs (JSON), gamma (``method_gamma``; None without)
            and tuned (``tuning_of``), and for a run that raised (status ``failed``,
            ``failed.json``) the stage it failed in (``failed_stage``: ``train`` or
            ``evaluate``; empty for finished runs) and its failure marker (``failure_file``).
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


def envs_of_reference(labels: list[str], kind: str) -> set[str]:
    """The env labels (``env_label``) whose task's record has reference kind ``kind``
    (``"bound"``, ``"linearised"``). The record is looked up by id (an older version of a task
    gives its current record); an id no record knows (e.g. registered by a module this process
    cannot import) is of no kind."""
    out = set()
    for label in labels:
        try:
            if plant_record(label.partition(" ")[0]).reference == kind:
                out.add(label)
        except (ValueError, ImportError):
            continue
    return out


def plant_of(env: str) -> str:
    """The plant of a task id: ``lqbench/CartPole-Sat-v1`` -> ``CartPole``."""
    return env.split("/")[-1].split("-")[0]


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


def tuning_of(method: dict, confirmed: Mapping[tuple[str, str], str] | None = None) -> str:
    """Whether a resolved method was tuned, from its tuning record
    (``lqbench.experiments.tuned.tuning_record``): ``yes (N trials)``, ``yes`` for a record
    without a trial count, ``no`` without a record (every run stored before tuning existed).

    ``confirmed`` (``lqbench.experiments.tuned.confirmed_choices`` of the run's config) says
    what the confirmation at the run budget chose per tuned file and env; where it kept the
    config's own values over the best trial, it says ``config's values``.
    """
    from lqbench.experiments.tuned import CONFIG_VALUES, tuning_record

    record = tuning_record(method)
    if not record:
        return "no"
    trials = record.get("trials")
    parts = []
    if isinstance(trials, int) and not isinstance(trials, bool):
        parts.append(f"{trials} trial{'s' * (trials != 1)}")
    if (confirmed or {}).get((record.get("file"), record.get("env"))) == CONFIG_VALUES:
        parts.append("config's values")
    return f"yes ({'; '.join(parts)})" if parts else "yes"


def method_gamma(method: dict, learned: bool) -> float | None:
    """The discount a learned run trained with: its resolved ``hyperparams.gamma`` (the
    protocol fills in the task's default for a learner that discounts); None for a learner
    that does not discount (ARS, IdentifiedLQR) and for a model-based method."""
    gamma = (method.get("hyperparams") or {}).get("gamma") if learned else None
    return float(gamma) if isinstance(gamma, int | float) and not isinstance(gamma, bool) else None


def run_floor(env_id: str, kwargs: dict | None, gamma: float | None) -> float:
    """The discount floor of a run: ``task_discount_floor`` of its task at its ``gamma``
    (``DiscountedLQR(gamma)``'s exact relative regret: what discounting alone costs).

    NaN without a ``gamma``, and for a task that is not today's (an older version of the id,
    whose plant may differ from today's; an id that no longer builds): the floor depends on the
    task's model, which only today's version gives.
    """
    if gamma is None or (isinstance(gamma, float) and np.isnan(gamma)):
        return np.nan
    try:
        if plant_record(env_id).id != env_id.rpartition(":")[2]:
            return np.nan
        return task_discount_floor(env_id, kwargs, gamma)
    except (gym.error.Error, ValueError, TypeError, ImportError):
        return np.nan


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
        record = plant_record(env["id"])
        if record.id != env["id"].rpartition(":")[2]:
            return None  # an older version of the task: its closed form is not today's
        if record.reference != "exact":
            return None  # exact regret is stated on exact tasks only (``exact_regret``)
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


def collect(
    runs_dir: Path,
    only: Iterable[Path] | None = None,
    confirmed: Mapping[tuple[str, str], str] | None = None,
) -> RunStore:
    """Read every finished or failed run under ``runs_dir`` (sorted by path, so deterministic),
    or with ``only``, those of these run directories; ``confirmed``: what the confirmation
    of the config's tuning chose, for the ``tuned`` column (``tuning_of``).

    A finished model-based run stored without an exact regret gets the one its controller
    states (``stated_exact_regret``), computed once per env and controller settings. A run
    with a failure marker (``failed.json``) and no completion marker is a failed run.
    """
    runs, incomplete = [], []
    episodes, curves = _TableReader(), _TableReader()
    stated: dict[str, float | None] = {}
    found = runs_dir.glob(f"**/{CONFIG_FILE}") if only is None else (d / CONFIG_FILE for d in only)
    for config_file in sorted(found):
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
        settings = {
            "learned": learned,
            "settings": _settings(method, learned),
            "env_id": resolved["env"]["id"],
            "env_kwargs": json.dumps(resolved["env"].get("kwargs") or {}, sort_keys=True),
            "gamma": method_gamma(method, learned),
            "tuned": tuning_of(method, confirmed),
        }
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
    with one seed). On a ``"bound"`` task (constrained or saturated) the reference is the best
    baseline on the same episodes (``lqbench.experiments.references.best_baselines``: the
    model-based method of lowest mean cost; ``reference`` names it, ``E[J_ref]`` is its mean
    cost); elsewhere the stored reference policy, the optimal controller. Relative regret is
    ``mean regret / E[J*]``, or ``mean regret / E[J_ref]`` against a best baseline (median and
    not-lost ones likewise); ``violating steps`` / ``episodes`` are the shares outside a
    state set (``violation_shares``); ``exact regret`` is
    ``E[J] - E[J*]`` for a controller that states its exact cost (``Controller.exact_cost``;
    NaN otherwise); ``diverged`` is the fraction of episodes with infinite cost (they make the
    mean infinite: counted, never dropped or capped); ``lost`` is the fraction whose cost is
    above ``SAT_LOST_FACTOR`` times ``E[J*]`` or infinite (the policy did not bring the plant
    back, ``lost_episodes``): a finite mean can be all lost episodes.

    A mean is dominated by its lost episodes (two of 200 that cost 2.4e9 x ``E[J*]`` turn a
    24 % median into a 2.4e9 % mean), so beside it: the ``median regret`` (and ``median relative
    regret``) and the ``mean regret (not lost)`` (and relative) over the episodes that are not
    lost, NaN when all are. Like ``lost`` and ``diverged``, they are over every (seed, episode)
    pair: a typical episode of a typical trained policy.

    ``gamma`` is the discount of a learned method's runs (``method_gamma``; NaN without one
    or when its seeds differ), ``floor`` its discount floor (``run_floor``) and ``tuned``
    whether it was tuned (``tuning_of``; empty for model-based methods). A (env, method)
    with a failed run (a baseline that cannot be built, or a run that raised) has status
    ``failed (k/n seeds)`` and NaN numbers: the seeds that finished are not averaged alone.
    Rows are in store order of the envs and ``method_sort_key`` order within each.
    """
    rows = []
    optimal_of = store.runs.groupby("env")["optimal_cost"].first()  # first known, over methods
    references = best_baselines(store, envs_of_reference(list(optimal_of.index), "bound"))
    store = rebased(store, references)
    reference_of = dict(zip(references["env"], references["reference"], strict=True))
    reference_cost = dict(zip(references["env"], references["E[J_ref]"], strict=True))
    for (env, method), runs in store.runs.groupby(["env", "method"], sort=False):
        optimal = float(optimal_of[env])
        scale = reference_cost.get(env, optimal)  # what relative regret divides by
        budget = int(runs["budget"].iloc[0])
        learned = bool(runs["learned"].iloc[0])
        gammas = set(runs["gamma"].dropna())
        gamma = float(gammas.pop()) if len(gammas) == 1 else np.nan
        first = runs.iloc[0]
        row = {
            "env": env,
            "method": method,
            "budget": budget,
            "budget (steps)": f"{budget:,}" if budget else "—",
            "seeds": len(runs),
            "E[J*]": optimal,
            "learned": learned,
            "gamma": gamma,
            "floor": run_floor(first["env_id"], json.loads(first["env_kwargs"]), gamma),
            "tuned": ", ".join(sorted(set(runs["tuned"]))) if learned else "",
            "reference": reference_of.get(env, ""),
            "E[J_ref]": reference_cost.get(env, np.nan),
        }
        failed = runs[runs["status"] != "ok"]
        if len(failed):
            rows.append({**row, "status": f"failed ({len(failed)}/{len(runs)} seeds)"})
            continue
        g = store.episodes[(store.episodes["env"] == env) & (store.episodes["method"] == method)]
        regret, lo, hi = mean_interval(per_episode_mean(g))
        _, slo, shi = mean_interval(g.groupby("seed")["regret"].mean().to_numpy())
        exact = runs["exact_regret"].astype(float)
        J, episode_regret = g["J"].to_numpy(), g["regret"].to_numpy()
        lost = lost_episodes(J, optimal)
        median = float(np.median(episode_regret))
        kept = float(np.mean(episode_regret[~lost])) if (~lost).any() else np.nan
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
                "relative regret": regret / scale,
                "exact regret": float(exact.iloc[0]) if exact.notna().all() else np.nan,
                "median regret": median,
                "median relative regret": median / scale,
                "mean regret (not lost)": kept,
                "relative regret (not lost)": kept / scale,
                "lost": float(np.mean(lost)),
                "diverged": float(np.mean(~np.isfinite(J))),
                **violation_shares(g),
            }
        )
    table = pd.DataFrame(rows, columns=TABLE_COLUMNS)
    return sort_methods(table)


def violation_shares(episodes: pd.DataFrame) -> dict[str, float]:
    """``violating steps`` (the share of all evaluated steps whose state was outside the
    task's state set, ``episode_costs``) and ``violating episodes`` (the share of episodes with
    at least one such step), over every (seed, episode) pair; NaN on a task without a state
    set (or stored before violations were counted)."""
    if "violation_steps" not in episodes or episodes["violation_steps"].isna().any():
        return {"violating steps": np.nan, "violating episodes": np.nan}
    counts = episodes["violation_steps"].to_numpy(dtype=float)
    return {
        "violating steps": float(counts.sum() / episodes["steps"].to_numpy(dtype=float).sum()),
        "violating episodes": float(np.mean(counts > 0)),
    }


def sort_methods(table: pd.DataFrame) -> pd.DataFrame:
    """A table's rows with the envs in the order they come and the methods of each env in
    ``method_sort_key`` order (baselines, then learners); needs ``env``, ``method`` and
    ``learned`` columns."""
    if table.empty:
        return table
    env_rank = {env: i for i, env in enumerate(dict.fromkeys(table["env"]))}
    keys = [
        (env_rank[e], *method_sort_key(m, bool(learned)))
        for e, m, learned in zip(table["env"], table["method"], table["learned"], strict=True)
    ]
    order = sorted(range(len(table)), key=keys.__getitem__)
    return table.iloc[order].reset_index(drop=True)


@dataclass(frozen=True)
class FloorLine:
    """A discount floor drawn on a task's learning curves.

    Attributes:
        gamma: The discount.
        floor: ``DiscountedLQR(gamma)``'s exact relative regret (``run_floor``; NaN where the
            task is not today's).
        methods: The learners that trained with this ``gamma``; empty for the task's default
            (drawn when no learner of the task discounts).
    """

    gamma: float
    floor: float
    methods: tuple[str, ...]


def task_floors(store: RunStore, regret: pd.DataFrame) -> dict[str, list[FloorLine]]:
    """The discount floors of each env's learners, one per distinct ``gamma`` (smallest
    first); for an env whose learners have no ``gamma`` (ARS, IdentifiedLQR), the floor of the
    task's default discount (``task_default_gamma``), where today's task builds."""
    out: dict[str, list[FloorLine]] = {}
    learned = regret[regret["learned"].astype(bool)]
    for env, rows in learned.groupby("env", sort=False):
        lines = [
            FloorLine(float(gamma), float(g["floor"].iloc[0]), tuple(g["method"]))
            for gamma, g in rows.dropna(subset=["gamma"]).groupby("gamma")
        ]
        if not lines:
            run = store.runs[store.runs["env"] == env].iloc[0]
            kwargs = json.loads(run["env_kwargs"])
            try:
                gamma = task_default_gamma(run["env_id"], kwargs)
            except (gym.error.Error, ValueError, TypeError, ImportError):
                gamma = None
            if gamma is not None:
                floor = run_floor(run["env_id"], kwargs, gamma)
                lines = [FloorLine(gamma, floor, ())]
        out[env] = lines
    return out


def curve_table(store: RunStore) -> pd.DataFrame:
    """Learning curves per (env, method, steps), pooled over seeds.

    ``relative regret`` is the mean over all seeds' curve episodes divided by ``E[J*]`` (equal
    to the mean of the per-seed means: every seed has the same episodes); the interval is
    the 95% t-interval over the curve episodes of their regret averaged over the seeds (the
    episode is the independent unit, as in ``regret_table``); ``seed min`` and ``seed max``
    bound the seeds' own curves (each seed's mean relative regret over its curve episodes).
    ``median relative regret`` is the median over all (seed, episode) pairs, and ``seed
    median min`` / ``seed median max`` bound the seeds' median curves: a mean is decided by
    its worst episodes, so a curve whose mean stays lost can still show learning in its median.
    """
    if store.curves.empty:
        return pd.DataFrame()
    optimal = store.runs.groupby("env")["optimal_cost"].first()
    rows = []
    for (env, method, steps), g in store.curves.groupby(["env", "method", "steps"], sort=False):
        mean, lo, hi = mean_interval(per_episode_mean(g))
        per_seed = g.groupby("seed")["regret"].mean().to_numpy() / optimal[env]
        seed_median = g.groupby("seed")["regret"].median().to_numpy() / optimal[env]
        rows.append(
            {
                "env": env,
                "method": method,
                "steps": int(steps),
                "seeds": g["seed"].nunique(),
                "relative regret": mean / optimal[env],
                "low": lo / optimal[env],
                "high": hi / optimal[env],
                "seed min": float(per_seed.min()),
                "seed max": float(per_seed.max()),
                "median relative regret": float(np.median(g["regret"])) / optimal[env],
                "seed median min": float(seed_median.min()),
                "seed median max": float(seed_median.max()),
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
    failed has no curve and counts as not reaching the threshold. Rows in ``sort_methods``
    order.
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
    table = pd.DataFrame(rows).assign(learned=True)
    return sort_methods(table).drop(columns="learned")


def budget_table(store: RunStore) -> pd.DataFrame:
    """What each method was given: steps, settings, and mean training wall time per run (rows
    in ``sort_methods`` order)."""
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
                "learned": bool(runs["learned"].iloc[0]),
            }
        )
    return sort_methods(pd.DataFrame(rows)).drop(columns="learned")
