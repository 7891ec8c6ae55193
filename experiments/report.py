"""Reports: ``write_report(runs_dir, out_dir)`` writes ``report.md`` with the regret table, the
sample-efficiency table and the training budgets, each also as CSV and LaTeX, and PNG figures,
every number read from the run store.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from lqbench.envs.plants import SAT_LOST_FACTOR
from lqbench.experiments.runner import first_line
from lqbench.experiments.store import atomic_write
from lqbench.experiments.tables import (
    THRESHOLDS,
    budget_table,
    collect,
    curve_table,
    regret_table,
    sample_table,
    share_text,
)

log = logging.getLogger("lqbench")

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
    "exact regret",
    "median regret",
    "lost",
    "diverged",
]


def _g(x: float) -> str:
    return "nan" if x is None or np.isnan(x) else f"{x:.4g}"


def _ci(lo: pd.Series, hi: pd.Series) -> list[str]:
    return [f"[{_g(a)}, {_g(b)}]" for a, b in zip(lo, hi, strict=True)]


def _pct(x: float) -> str:
    return "inf" if np.isinf(x) else f"{100 * x:.3g}%"


def _steps(x: float) -> str:
    return "not reached" if not np.isfinite(x) else f"{x:,.0f}"


def bound_envs(labels: list[str]) -> set[str]:
    """The env labels (``env_label``) whose task's record says ``"bound"`` (constrained or
    saturated): there the Riccati ``E[J*]`` is only a lower bound and the reference policy is
    the clipped LQR. The record is looked up by id (an older version of a task gives its current
    record); an id no record knows (e.g. registered by a module this process cannot import)
    counts as not bounded."""
    import lqbench.envs  # noqa: F401  (registers the lqbench ids)
    from lqbench.envs.registration import plant_record

    out = set()
    for label in labels:
        try:
            if plant_record(label.partition(" ")[0]).reference == "bound":
                out.add(label)
        except (ValueError, ImportError):
            continue
    return out


def shown_regret_table(table: pd.DataFrame, saturated: set[str] = frozenset()) -> pd.DataFrame:
    """The regret table with formatted numbers (the Markdown and LaTeX version); ``E[J*]`` of
    the ``saturated`` envs is marked as a lower bound."""
    t = table
    ok = t["status"] == "ok"

    def col(name: str, fmt) -> list[str]:
        return [fmt(v) if good else "" for v, good in zip(t[name], ok, strict=True)]

    return pd.DataFrame(
        {
            "env": t["env"],
            "method": t["method"],
            "budget (steps)": t["budget (steps)"],
            "seeds": t["seeds"],
            "E[J*]": [
                _g(v) + (" (bound)" if env in saturated else "")
                for v, env in zip(t["E[J*]"], t["env"], strict=True)
            ],
            "mean J": col("mean J", _g),
            "mean regret": [
                _g(v) if good else s
                for v, good, s in zip(t["mean regret"], ok, t["status"], strict=True)
            ],
            "95% CI (episodes)": np.where(ok, _ci(t["regret low"], t["regret high"]), ""),
            "95% CI (seeds)": np.where(ok, _ci(t["seed low"], t["seed high"]), ""),
            "relative regret": col("relative regret", _pct),
            "exact regret": col("exact regret", lambda x: "—" if np.isnan(x) else _g(x)),
            "median regret": col("median regret", _g),
            "lost": col("lost", share_text),
            "diverged": col("diverged", share_text),
        },
        columns=REGRET_COLUMNS,
    )


def shown_sample_table(table: pd.DataFrame) -> pd.DataFrame:
    """The sample-efficiency table with formatted numbers."""
    out = pd.DataFrame(
        {
            "env": table["env"],
            "method": table["method"],
            "budget (steps)": table["budget"].map(lambda b: f"{b:,}"),
            "final curve relative regret": table["final curve relative regret"].map(_pct),
        }
    )
    for threshold in THRESHOLDS:
        name = f"{threshold:.0%}"
        out[f"steps to {name} (median)"] = table[f"steps to {name}"].map(_steps)
        out[f"seeds reaching {name}"] = table[f"seeds reaching {name}"]
    return out


def _write_table(out_dir: Path, stem: str, data: pd.DataFrame, shown: pd.DataFrame) -> str:
    """``<stem>.csv`` (full precision) and ``<stem>.tex``; returns the Markdown."""
    atomic_write(out_dir / f"{stem}.csv", data.to_csv(index=False, float_format="%.10g"))
    atomic_write(out_dir / f"{stem}.tex", shown.to_latex(index=False, escape=True))
    return shown.to_markdown(index=False)


def run_seconds(marker: dict) -> tuple[float, float | None]:
    """A finished run's wall-clock and CPU seconds of training and evaluation, from its
    completion marker (``train_seconds`` + ``eval_seconds``, ``train_cpu_seconds`` +
    ``eval_cpu_seconds``). The CPU time is None for a run stored before it was recorded,
    whose marker has the wall-clock figures only."""
    wall = float(marker.get("train_seconds") or 0) + float(marker.get("eval_seconds") or 0)
    if marker.get("train_cpu_seconds") is None:
        return wall, None
    return wall, float(marker["train_cpu_seconds"]) + float(marker.get("eval_cpu_seconds") or 0)


def compute_text(wall: Sequence[float], cpu: Sequence[float | None]) -> str:
    """Compute of some runs in words, each figure under its own name: CPU-hours (the CPU time
    of each run's process and children) and wall-clock hours summed over the runs (runs in
    parallel count each; on a loaded machine the sum grows, the CPU time does not). A run
    without its CPU time (``None``) counts in the wall-clock sum only, and the text says so."""
    text = f"{sum(wall) / 3600:.3g} wall-clock hours summed over the runs"
    recorded = [c for c in cpu if c is not None]
    if len(recorded) == len(cpu):
        return f"{sum(recorded) / 3600:.3g} CPU-hours and {text}"
    if not recorded:
        return f"{text} (their CPU time was not recorded)"
    return (
        f"{text}, and {sum(recorded) / 3600:.3g} CPU-hours over the {len(recorded)} of them "
        "that recorded their CPU time"
    )


def _columns(
    seconds: Iterable[list[tuple[float, float | None]]],
) -> tuple[list[float], list[float | None]]:
    """The wall-clock and the CPU seconds of every run, from ``run_seconds`` pairs."""
    pairs = [t for spent in seconds for t in spent]
    return [w for w, _ in pairs], [c for _, c in pairs]


def store_warnings(
    runs_dir: Path, config: Path, name: str, runs: int, done: int, present: int
) -> list[str]:
    """Why a run store may not be the one of a config: its folder is not named after the
    config (``lqbench run`` stores a config's runs in ``<runs-dir>/<name>/``), or it holds
    none of the config's runs finished (``present`` of them have a folder there).

    Args:
        runs_dir: The run store. config: The config file. name: The config's name.
        runs: How many runs the config has. done: How many of them are finished there.
        present: How many of them have a folder there.
    """
    warnings = []
    if runs_dir.resolve().name != name:
        warnings.append(
            f"the run store `{runs_dir}` is named `{runs_dir.resolve().name}`, but the config "
            f"`{config}` is named `{name}` (`lqbench run` stores its runs in "
            f"`<runs-dir>/{name}/`): is it this config's store?"
        )
    if done == 0:
        where = (
            f"{present} of them have a folder there, from other settings"
            if present
            else "none of them is there"
        )
        warnings.append(
            f"none of the {runs} runs of `{config}` is finished in `{runs_dir}` ({where}): "
            "the tables show the store's runs, not this config's."
        )
    return warnings


def progress_lines(runs_dir: Path, config: Path) -> list[str]:
    """A ``## Progress`` section: how many of the config's runs the store holds finished
    (with the config's current resolved settings), per method how many are still to run, and
    the compute they need at each method's mean run time so far (training plus evaluation),
    in CPU-hours and in wall-clock hours summed over the runs.

    The runs are looked up in ``runs_dir`` itself. When it does not look like the config's
    store (its folder is not named after the config, or it holds none of the config's runs
    finished), a warning is logged and put at the top of the section.
    """
    from lqbench.experiments.config import expand_runs, load_config
    from lqbench.experiments.store import completion_marker, config_hash, run_dir

    cfg = load_config(config)
    runs = expand_runs(cfg)
    missing: dict[str, int] = {}
    seconds: dict[str, list[tuple[float, float | None]]] = {}
    present = 0
    for run in runs:
        directory = run_dir(runs_dir.parent, runs_dir.name, run.env, run.method.key, run.seed)
        present += directory.is_dir()
        marker = completion_marker(directory, config_hash(run.resolved()))
        if marker is not None:
            seconds.setdefault(run.method.key, []).append(run_seconds(marker))
        else:
            missing[run.method.key] = missing.get(run.method.key, 0) + 1
    done = len(runs) - sum(missing.values())
    warnings = store_warnings(runs_dir, config, cfg.name, len(runs), done, present)
    for warning in warnings:
        log.warning("report: %s", warning)
    lines = [
        "## Progress",
        "",
        *[f"**Warning:** {w}\n" for w in warnings],
        f"All {len(runs)} runs of `{config}` are finished; their training and evaluation "
        f"took {compute_text(*_columns(seconds.values()))}."
        if not missing
        else f"{done} of the {len(runs)} runs of `{config}` are finished; the tables cover "
        "those. The sweep resumes where it stopped (`lqbench run` skips finished runs).",
    ]
    if missing:
        lines += [
            "",
            "Runs still to do: " + ", ".join(f"{k} {v}" for k, v in missing.items()) + ".",
        ]
        known = {k: v for k, v in missing.items() if k in seconds}
        unknown = sorted(set(missing) - set(known))
        hours = {"wall": 0.0, "cpu": 0.0}
        for k, v in known.items():
            hours["wall"] += v * float(np.mean([w for w, _ in seconds[k]])) / 3600
            recorded = [c for _, c in seconds[k] if c is not None]
            hours["cpu"] += v * float(np.mean(recorded)) / 3600 if recorded else np.nan
        text = f"{hours['wall']:.3g} wall-clock hours summed over the runs"
        if np.isnan(hours["cpu"]):  # some method's finished runs have no CPU time
            text += " (not all of the finished runs recorded their CPU time)"
        else:
            text = f"{hours['cpu']:.3g} CPU-hours and {text}"
        lines.append("")
        if known:
            lines.append(
                f"At each method's mean run time so far, they need about {text} (`--jobs N` "
                "divides the elapsed time by up to N)"
                + (f"; no finished run yet to estimate {', '.join(unknown)}" if unknown else "")
                + "."
            )
        else:
            lines.append(f"There is no finished run yet to estimate {', '.join(unknown)}.")
    return [*lines, ""]


#: Above this many env x method rows the regret figure is split into one figure per plant.
MAX_FIGURE_ROWS = 40


def plant_of(env: str) -> str:
    """The plant of a task id: ``lqbench/CartPole-Sat-v1`` -> ``CartPole``."""
    return env.split("/")[-1].split("-")[0]


def failed_run_lines(failed: pd.DataFrame) -> list[str]:
    """A ``## Failed runs`` section listing the runs that raised (``RunStore.runs`` rows with a
    ``failed_stage``): each with its stage, the first line of its exception and its
    ``failed.json``; nothing when there are none."""
    if failed.empty:
        return []
    stages = {"train": "training", "evaluate": "the final evaluation"}
    lines = [
        "",
        "## Failed runs",
        "",
        f"{len(failed)} run{'s' * (len(failed) != 1)} raised an exception; the cells of their "
        "(env, method) read `failed`. "
        "Each run's `failed.json` holds the exception and the last lines of its traceback. A "
        "failed run is rerun when its config changes, or by `lqbench run --retry-failed`.",
        "",
    ]
    for r in failed.itertuples():
        stage = stages.get(r.failed_stage, r.failed_stage)
        lines.append(
            f"- {r.env} / {r.method} / seed {r.seed}, in {stage}: {first_line(str(r.error))} "
            f"(`{r.failure_file}`)"
        )
    return lines


class NoFinishedRunsError(FileNotFoundError):
    """The run store holds no finished run to report."""


def write_report(runs_dir: Path, out_dir: Path, config: Path | None = None) -> Path:
    """Write ``report.md``, its tables (CSV, LaTeX) and figures (PNG) from a run store; with
    ``config``, also a progress section counting the config's runs still to do.

    Runs that raised are listed in a ``## Failed runs`` section and their table cells read
    ``failed``.

    Raises:
        NoFinishedRunsError: If ``runs_dir`` holds no finished run (a ``FileNotFoundError``).
    """
    from lqbench.experiments.figures import curve_figure, overview_figure, regret_figure

    store = collect(runs_dir)
    if store.runs.empty:
        raise NoFinishedRunsError(f"no finished run under {runs_dir}")
    out_dir.mkdir(parents=True, exist_ok=True)
    regret = regret_table(store)
    saturated = bound_envs(list(regret["env"].unique()))
    n_eval = (
        int(store.episodes.groupby(["env", "method", "seed"]).size().max())
        if not store.episodes.empty
        else 0
    )
    lines = [
        f"# lqbench report: {runs_dir.name}",
        "",
        *(progress_lines(runs_dir, config) if config is not None else []),
        "Regret of each method against the Riccati-optimal controller, paired on the same "
        f"{n_eval} evaluation episodes per seed (common random numbers: the same initial states "
        "and noise). `E[J*]` is the exact expected optimal episode cost; `mean J` and "
        "`mean regret` are Monte Carlo over the evaluation episodes of every seed. The episode "
        "interval is a 95% t-interval over the evaluation episodes of their regret averaged over "
        "the seeds (every seed runs the same episodes, so the episode is the independent unit); "
        "the seed interval is over the per-seed mean regrets (the spread of training outcomes). "
        "`exact regret` is `E[J] - E[J*]` in closed form for the controllers that have one "
        "(linear state feedback, certainty-equivalence output feedback). Diverged "
        "episodes have infinite cost and are counted, never dropped; `lost` episodes cost more "
        f"than {SAT_LOST_FACTOR:g} × `E[J*]` or diverged (the policy did not bring the plant "
        "back), so a finite mean far above `E[J*]` shows whether a few episodes or most of them "
        "went astray. Learned methods are "
        "measured at the stated training budget. The reference is the optimal controller: LQR "
        "when the state is observed, the LQG policy (time-varying Kalman filter, the exact "
        "optimum) on partially observed tasks."
        + (
            " On saturated tasks (`E[J*]` marked `(bound)`) the input box makes the Riccati cost "
            "only a lower bound: regret is measured against the clipped LQR policy, and "
            "relative regret still divides by that bound. The box is the tightest from which "
            "the clipped LQR does not lose the plant (`lqbench list-envs` prints it)."
            if saturated
            else ""
        ),
        "",
        "## Regret",
        "",
        _write_table(out_dir, "regret", regret, shown_regret_table(regret, saturated)),
        "",
        "Data: [regret.csv](regret.csv), [regret.tex](regret.tex).",
        "",
    ]
    written: list[Path] = []
    plants = regret["env"].map(plant_of)
    if len(regret) <= MAX_FIGURE_ROWS:
        written.append(regret_figure(regret, out_dir))
        lines.append(f"![final relative regret]({written[-1].name})")
    else:  # an overview grid, then one figure per plant and its task variants
        written.append(overview_figure(regret, out_dir))
        lines += [f"![final relative regret, overview]({written[-1].name})", ""]
        for plant in plants.unique():
            written.append(
                regret_figure(regret[plants == plant], out_dir, f"relative_regret-{plant}")
            )
            lines += [f"![final relative regret, {plant}]({written[-1].name})", ""]
    samples = sample_table(store)
    if not samples.empty:
        curves = curve_table(store)
        atomic_write(out_dir / "curves.csv", curves.to_csv(index=False, float_format="%.10g"))
        lines += [
            "",
            "## Learning curves",
            "",
            "Relative regret on the learning-curve episodes (seeds disjoint from training and "
            "from the final evaluation) against environment steps: mean over seeds, band the "
            "95% t-interval over the curve episodes (their regret averaged over the seeds), "
            "thin lines single seeds. Steps to reach a "
            "relative regret: the first evaluation point from which a seed's curve stays at or "
            "below it, median over seeds (not reached: at least half the seeds never do).",
            "",
            _write_table(out_dir, "samples", samples, shown_sample_table(samples)),
            "",
            "Data: [samples.csv](samples.csv), [curves.csv](curves.csv).",
            "",
        ]
        for env in curves["env"].unique():
            written.append(curve_figure(curves, store, regret, env, out_dir))
            lines += [f"![learning curves, {env}]({written[-1].name})", ""]
    budgets = budget_table(store)
    lines += [
        "",
        "## Training budgets",
        "",
        "Regret at a budget is what is measured: each learned method's environment steps per "
        "run (`steps trained` may exceed the budget: SB3 completes the rollout it is in) and "
        "its settings; model-based controllers use the model and no samples. Wall times are "
        "informative only (single torch thread, shared machine).",
        "",
        _write_table(out_dir, "budgets", budgets, budgets),
    ]
    failed = store.runs[store.runs["status"] != "ok"]
    baselines = failed[failed["failed_stage"] == ""]
    if len(baselines):
        lines += ["", "## Failed baselines", ""]
        lines += [
            f"- {r.env} / {r.method} / seed {r.seed}: {r.error}" for r in baselines.itertuples()
        ]
    lines += failed_run_lines(failed[failed["failed_stage"] != ""])
    if store.incomplete:
        lines += ["", "## Incomplete runs", ""] + [f"- `{d}`" for d in store.incomplete]
    path = out_dir / "report.md"
    atomic_write(path, "\n".join(lines) + "\n")
    for stale in {*out_dir.glob("relative_regret*.png"), *out_dir.glob("curves-*.png")}:
        if stale not in written:  # a figure of an earlier report that this one replaced
            stale.unlink()
    return path
