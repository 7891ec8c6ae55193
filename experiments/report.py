"""Reports: ``write_report(runs_dir, out_dir)`` writes ``report.md`` with the one-screen summary
(``lqbench.experiments.summary``), the regret table, the sample-efficiency table and the
training budgets, each also as CSV and LaTeX, and PNG figures, every number read from the run
store and shown through ``lqbench.experiments.formatting``.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from lqbench.envs.plants import SAT_LOST_FACTOR
from lqbench.experiments.formatting import (
    EXACT_ZERO,
    LOST_RELATIVE,
    MISSING,
    exact_text,
    floor_text,
    interval_text,
    number_text,
    percent_text,
    share_text,
    steps_text,
)
from lqbench.experiments.references import best_baselines, reference_table
from lqbench.experiments.runner import first_line
from lqbench.experiments.store import (
    COMPLETE_FILE,
    CONFIG_FILE,
    FAILED_FILE,
    atomic_write,
    completion_marker,
    config_hash,
    read_json,
    run_dir,
)
from lqbench.experiments.tables import (
    THRESHOLDS,
    budget_table,
    collect,
    curve_table,
    envs_of_reference,
    plant_of,
    regret_table,
    sample_table,
)

log = logging.getLogger("lqbench")

#: Columns of the shown regret table (Markdown, LaTeX); every regret column is relative.
REGRET_COLUMNS = [
    "env",
    "method",
    "budget (steps)",
    "seeds",
    "E[J*]",
    "relative regret",
    "95% CI (episodes)",
    "95% CI (seeds)",
    "median",
    "mean (not lost)",
    "lost",
    "diverged",
    "exact",
    "floor",
    "tuned",
]


def bound_envs(labels: list[str]) -> set[str]:
    """The env labels whose task's record says ``"bound"`` (constrained or saturated): there
    the Riccati ``E[J*]`` is only a lower bound and the reference policy is the clipped LQR
    (``envs_of_reference``)."""
    return envs_of_reference(labels, "bound")


def shown_regret_table(
    table: pd.DataFrame,
    saturated: set[str] = frozenset(),
    linearised: set[str] = frozenset(),
) -> pd.DataFrame:
    """The regret table as a reader reads it (the Markdown and LaTeX version), every number
    through ``lqbench.experiments.formatting``: regrets relative to ``E[J*]`` (``E[J*]`` of the
    ``saturated`` envs marked as a lower bound, of the ``linearised`` ones as the linear twin's
    value), intervals ``—`` where none can be computed, exact regrets ``0`` below rounding;
    ``floor`` and ``tuned`` on learned rows only."""
    t = table
    ok = (t["status"] == "ok").to_numpy()
    learned = t["learned"].astype(bool).to_numpy()
    optimal = t["E[J*]"].to_numpy(dtype=float)
    # what the relative columns divide by: the best baseline's cost where it is the reference
    scale = optimal
    if "E[J_ref]" in t:
        reference = t["E[J_ref]"].to_numpy(dtype=float)
        scale = np.where(np.isfinite(reference), reference, optimal)

    def col(name: str, fmt) -> list[str]:
        return [fmt(v) if good else "" for v, good in zip(t[name], ok, strict=True)]

    def ci(low: str, high: str) -> list[str]:
        return [
            interval_text(lo, hi, e) if good else ""
            for lo, hi, e, good in zip(t[low], t[high], scale, ok, strict=True)
        ]

    shown = pd.DataFrame(
        {
            "env": t["env"],
            "method": t["method"],
            "budget (steps)": t["budget (steps)"],
            "seeds": t["seeds"],
            "E[J*]": [
                number_text(v)
                + (" (bound)" if env in saturated else " (twin)" if env in linearised else "")
                for v, env in zip(t["E[J*]"], t["env"], strict=True)
            ],
            "relative regret": [
                percent_text(v) if good else s
                for v, good, s in zip(t["relative regret"], ok, t["status"], strict=True)
            ],
            "95% CI (episodes)": ci("regret low", "regret high"),
            "95% CI (seeds)": ci("seed low", "seed high"),
            "median": col("median relative regret", percent_text),
            "mean (not lost)": [
                (percent_text(v) if not np.isnan(v) else f"{MISSING} (all lost)") if good else ""
                for v, good in zip(t["relative regret (not lost)"], ok, strict=True)
            ],
            "lost": col("lost", share_text),
            "diverged": col("diverged", share_text),
            "exact": [
                exact_text(v, e) if good else ""
                for v, e, good in zip(t["exact regret"], optimal, ok, strict=True)
            ],
            "floor": [
                floor_text(f, g) if is_learned else ""
                for f, g, is_learned in zip(t["floor"], t["gamma"], learned, strict=True)
            ],
            "tuned": np.where(learned, t["tuned"], ""),
        },
        columns=REGRET_COLUMNS,
    )
    if "violating steps" in t and t["violating steps"].notna().any():
        shown.insert(
            shown.columns.get_loc("diverged") + 1,
            "violations",
            [
                f"{share_text(a)} / {share_text(b)}" if good and not np.isnan(a) else ""
                for a, b, good in zip(
                    t["violating steps"], t["violating episodes"], ok, strict=True
                )
            ],
        )
    return shown


#: What the constrained tasks' section says.
REFERENCE_CAPTION = (
    "On each constrained task, the reference that regret is measured against: the baseline of "
    "lowest mean cost over the evaluation episodes (`candidates`: how many model-based methods "
    "finished there), its mean cost `E[J_ref]` with a 95% t-interval over the episodes, the "
    "Riccati lower bound `E[J*]` (the unconstrained optimum, which no admissible policy can "
    "beat in expectation), and the gap `(E[J_ref] − E[J*]) / E[J*]`: how much of the bound "
    "the constraints cost the best known policy. The gap is estimated episode by episode, as "
    "the mean of `J_ref − J*` with `J*` the unconstrained LQR's cost of the same episode (the "
    "same x0 and noise, without the constraints), with its 95% t-interval (`gap 95% CI`): "
    "pairing removes the episodes' common spread, so the gap is known far more precisely than "
    "`E[J_ref]`, whose sample mean alone can fall below `E[J*]` by chance. On the noise-free "
    "`-Det` tasks ConstrainedLQR is the exact constrained optimum; on noisy ones the best "
    "baseline is an upper bound on it. `x0 in ROA`: the share (95% interval) of the "
    "initial-state distribution inside the clipped LQR's region-of-attraction ellipsoid (a "
    "Lyapunov LMI, `SaturatedLQR.region_of_attraction`), from which it certainly recovers "
    "without noise; empty where none is computed."
)


def shown_reference_table(table: pd.DataFrame) -> pd.DataFrame:
    """``reference_table`` with formatted numbers."""
    return pd.DataFrame(
        {
            "env": table["env"],
            "reference": table["reference"],
            "E[J_ref]": [number_text(v) for v in table["E[J_ref]"]],
            "95% CI": [
                f"{number_text(lo)} – {number_text(hi)}" if np.isfinite(lo) else MISSING
                for lo, hi in zip(table["ref low"], table["ref high"], strict=True)
            ],
            "E[J*] (bound)": [number_text(v) for v in table["E[J*]"]],
            "gap": [percent_text(v) for v in table["relative gap"]],
            "gap 95% CI": [
                f"[{percent_text(lo)}, {percent_text(hi)}]" if np.isfinite(lo) else MISSING
                for lo, hi in zip(table["gap low"], table["gap high"], strict=True)
            ],
            "candidates": table["candidates"],
            "x0 in ROA": [
                f"{share_text(v)} ({share_text(lo)} – {share_text(hi)})" if np.isfinite(v) else ""
                for v, lo, hi in zip(
                    table["ROA x0 share"], table["ROA x0 low"], table["ROA x0 high"], strict=True
                )
            ],
        }
    )


def shown_sample_table(table: pd.DataFrame) -> pd.DataFrame:
    """The sample-efficiency table with formatted numbers."""
    out = pd.DataFrame(
        {
            "env": table["env"],
            "method": table["method"],
            "budget (steps)": table["budget"].map(lambda b: f"{b:,}"),
            "final curve relative regret": table["final curve relative regret"].map(percent_text),
        }
    )
    for threshold in THRESHOLDS:
        name = f"{threshold:.0%}"
        out[f"steps to {name} (median)"] = table[f"steps to {name}"].map(steps_text)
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


@dataclass
class ConfigProgress:
    """Where a config's sweep stands in a run store (``config_progress``).

    Attributes:
        config: The config file. name: The config's name. runs: How many runs it has.
        current: The directories of its runs that were started with its current resolved
            settings (their ``config.json`` is today's): finished, failed or running.
        present: How many of its runs have a directory in the store.
        missing: Per method key, how many of its runs are not finished.
        seconds: Per method key, ``run_seconds`` of each finished run.
        others: How many finished or failed runs in the store are not in ``current``.
        waiting: The learned methods that wait for their tuned file (``untuned_learners``:
            a config that names tuned files runs only learners that have one).
        confirmed: What the confirmation chose in each study of its tuned files
            (``confirmed_choices``), for the ``tuned`` column.
    """

    config: Path
    name: str
    runs: int
    current: list[Path]
    present: int
    missing: dict[str, int]
    seconds: dict[str, list[tuple[float, float | None]]]
    others: int
    waiting: list[str]
    confirmed: dict[tuple[str, str], str]

    @property
    def done(self) -> int:
        """How many of the config's runs are finished with its current settings."""
        return self.runs - sum(self.missing.values())


def config_progress(runs_dir: Path, config: Path) -> ConfigProgress:
    """How far the runs of ``config`` are in the run store ``runs_dir`` (the folder of one
    config's runs), each run judged by its current resolved settings."""
    from lqbench.experiments.config import expand_runs, load_config
    from lqbench.experiments.tuned import confirmed_choices, untuned_learners

    cfg = load_config(config)
    runs = expand_runs(cfg)
    missing: dict[str, int] = {}
    seconds: dict[str, list[tuple[float, float | None]]] = {}
    current: list[Path] = []
    present = 0
    for run in runs:
        directory = run_dir(runs_dir.parent, runs_dir.name, run.env, run.method.key, run.seed)
        present += directory.is_dir()
        digest = config_hash(run.resolved())
        stored = read_json(directory / CONFIG_FILE)
        if isinstance(stored, dict) and config_hash(stored) == digest:
            current.append(directory)
        marker = completion_marker(directory, digest)
        if marker is not None:
            seconds.setdefault(run.method.key, []).append(run_seconds(marker))
        else:
            missing[run.method.key] = missing.get(run.method.key, 0) + 1
    ended = {
        path.parent
        for name in (COMPLETE_FILE, FAILED_FILE)
        for path in runs_dir.glob(f"**/{name}")
        if (path.parent / CONFIG_FILE).is_file()
    }
    others = len(ended - set(current))
    return ConfigProgress(
        config, cfg.name, len(runs), current, present, missing, seconds, others,
        untuned_learners(cfg), confirmed_choices(cfg, config),
    )  # fmt: skip


def progress_lines(runs_dir: Path, progress: ConfigProgress) -> list[str]:
    """A ``## Progress`` section: how many of the config's runs the store holds finished
    (with the config's current resolved settings), per method how many are still to run, and
    the compute they need at each method's mean run time so far (training plus evaluation),
    in CPU-hours and in wall-clock hours summed over the runs; and how many finished runs of
    the store the tables leave out, as not the config's (``write_report``).

    When the store does not look like the config's (its folder is not named after the
    config, or it holds none of the config's runs finished), a warning is logged and put at
    the top of the section.
    """
    config, missing, seconds, done = (
        progress.config,
        progress.missing,
        progress.seconds,
        progress.done,
    )
    warnings = store_warnings(
        runs_dir, config, progress.name, progress.runs, done, progress.present
    )
    for warning in warnings:
        log.warning("report: %s", warning)
    lines = [
        "## Progress",
        "",
        *[f"**Warning:** {w}\n" for w in warnings],
        f"All {progress.runs} runs of `{config}` are finished; their training and evaluation "
        f"took {compute_text(*_columns(seconds.values()))}."
        if not missing
        else f"{done} of the {progress.runs} runs of `{config}` are finished; the tables "
        "cover those. The sweep resumes where it stopped (`lqbench run` skips finished runs).",
    ]
    if done and progress.others:
        one = progress.others == 1
        lines += [
            "",
            f"{progress.others} finished or failed run{'' if one else 's'} in the store "
            f"{'is' if one else 'are'} not one of this config's runs with its current settings "
            "(an earlier config's, or a task or method this config no longer has): the tables "
            f"leave {'it' if one else 'them'} out.",
        ]
    if missing:
        lines += [
            "",
            "Runs still to do: " + ", ".join(f"{k} {v}" for k, v in missing.items()) + ".",
        ]
        waiting = [k for k in progress.waiting if k in missing]
        if waiting:
            lines += [
                "",
                f"Of those, {', '.join(waiting)} wait for their tuning: a config that names "
                "tuned files runs a learned method only once `lqbench tune` has written its "
                "file (equal tuning), and `lqbench run` leaves the others out until then.",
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


#: What the spread figures of the linearised MuJoCo tasks show.
SPREAD_CAPTION = (
    "On a linearised MuJoCo task the plant is nonlinear and the reference is the LQR designed "
    "on its linear twin. Each figure is one plant: every method's mean episode cost divided by "
    "the twin's `E[J*]` at the same initial spread (1, dotted: the twin's optimum), with its "
    "95% interval over the evaluation episodes, against the spread of the initial state (a "
    "multiple of the plant's nominal spread; its `-Wide` task is the widest). As the spread "
    "shrinks the linearisation becomes exact and the LQR reference tends to 1; as it grows the "
    "plant leaves the range where the linear–quadratic answer is right, and a method below the "
    "LQR line has beaten it there. Means above 1,000 times `E[J*]` (lost episodes dominate) "
    "are drawn at that level with ▲."
)
#: Above this many env x method rows the regret figure is split into one figure per plant.
MAX_FIGURE_ROWS = 40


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


def regret_caption(n_eval: int, saturated: bool, linearised: bool = False) -> str:
    """What the regret table's columns mean, for the report (``n_eval`` episodes per seed;
    ``saturated``: some tasks have a bound for ``E[J*]``; ``linearised``: some are nonlinear
    MuJoCo tasks): two paragraphs, the columns, and why the rows of a task err together."""
    columns = (
        "Regret of each method against the Riccati-optimal controller, paired on the same "
        f"{n_eval} evaluation episodes per seed (common random numbers: the same initial states "
        "and noise). `E[J*]` is the exact expected optimal episode cost; every regret column is "
        "relative, `(J − J*) / E[J*]`. `relative regret` is the Monte Carlo mean over the "
        "evaluation episodes of every seed; the episode interval is a 95% t-interval over the "
        "evaluation episodes of their regret averaged over the seeds (every seed runs the same "
        "episodes, so the episode is the independent unit); the seed interval is over the "
        "per-seed mean regrets (the spread of training outcomes; — with one seed, or when an "
        "episode diverged). A mean is decided by its worst episodes (two episodes of 200 that "
        "cost 2.4e9 × `E[J*]` each turn a 24% median into a 2.4e9 % mean), so beside it stand "
        "the `median` over all (seed, episode) pairs, the share of `lost` episodes (cost above "
        f"{SAT_LOST_FACTOR:g} × `E[J*]`, or diverged: the policy did not bring the plant back) "
        "and the `mean (not lost)` over the others; `diverged` episodes have infinite cost and "
        f"are counted, never dropped. Relative regrets beyond {100 * LOST_RELATIVE:,.0f}% "
        "print as `lost (×1eK)`, K the decade of the cost ratio `J / E[J*]`, and below "
        f"{EXACT_ZERO:g} in size as `0%` (rounding of the episode costs). `exact` is "
        "`E[J] − E[J*]` in closed form for the controllers that have one (linear state "
        "feedback, certainty-equivalence output feedback): `0` below the floating-point "
        f"rounding of the two costs ({EXACT_ZERO:g} of `E[J*]`), `∞ (not stabilising)` for an "
        "unstable closed loop. `floor`, on learned rows, is the discount floor of the method's "
        "γ: the exact relative regret of `DiscountedLQR(γ)`, which no agent maximising a "
        "γ-discounted return can beat (— for a learner that does not discount; n/a where the "
        "run's task is an older version than today's); `tuned` says whether its "
        "hyperparameters were tuned, and with how many trials (`config's values`: the best "
        "trial lost to the config's own values where both were trained again at the run "
        "budget, so the row runs with those). Learned methods are measured at the stated training "
        "budget. The reference is the optimal controller: LQR when the state is observed, the "
        "LQG policy (time-varying Kalman filter, the exact optimum) on partially observed tasks."
    )
    if saturated:
        columns += (
            " On constrained tasks (input box, state constraints; `E[J*]` marked `(bound)`) the "
            "Riccati cost is only a lower bound: regret is measured against the best baseline, "
            "the model-based method of lowest mean cost on the same episodes (named with its "
            "cost `E[J_ref]` and its gap to the bound in *Constrained tasks* below; "
            "ConstrainedLQR, the exact constrained optimum, on the noise-free `-Det` tasks), "
            "and relative regret divides by `E[J_ref]`. Where no baseline finished, the "
            "reference is the clipped LQR and relative regret divides by the bound. "
            "`violations` gives the share of steps, then of episodes, whose state left the "
            "task's state set. The `-Sat` box is the tightest from which the clipped LQR does "
            "not lose the plant (`lqbench list-envs` prints it)."
        )
    if linearised:
        columns += (
            " On the linearised MuJoCo tasks (`E[J*]` marked `(twin)`) the plant is nonlinear: "
            "regret is measured against the LQR (LQG on `-PO`) designed on the task's linear "
            "twin and applied to the nonlinear plant, and `E[J*]` is the twin's optimum, the "
            "small-signal value, not an optimum of the task. Regret there can be negative "
            "(a method that beats the linear–quadratic answer on the nonlinear plant) and is "
            "reported as it comes; `exact` is left empty."
        )
    shared = (
        "The rows of a task share one evaluation draw: every method runs on the same episode "
        "seeds, so their Monte Carlo errors move together. When the draw is kinder or harsher "
        "than average, it is so for every row of the task at once; that is why some exact "
        "regrets fall outside their episode intervals (each interval covers its exact value "
        "with 95% probability, but the misses come together, task by task, not one in twenty "
        "rows at random), while differences between the rows of a task are measured more "
        "precisely than the intervals suggest."
    )
    return f"{columns}\n\n{shared}"


def write_report(
    runs_dir: Path,
    out_dir: Path,
    config: Path | None = None,
    readme: Path | None = None,
    source: str | None = None,
) -> Path:
    """Write ``report.md``, its tables (CSV, LaTeX) and figures (PNG) from a run store; with
    ``config``, also a progress section counting the config's runs still to do; with
    ``readme``, also the summary between the summary markers of that file
    (``lqbench.experiments.summary.write_readme_summary``).

    ``report.md`` opens with the one-screen summary (also ``summary.md``, ``.csv``, ``.tex``).
    Runs that raised are listed in a ``## Failed runs`` section and their table cells read
    ``failed``.

    ``source`` names the run store in messages and in the README's summary (default
    ``runs_dir``; the URI of a store that ``runs_dir`` is a local copy of).

    Raises:
        NoFinishedRunsError: If ``runs_dir`` holds no finished run (a ``FileNotFoundError``).
        ReadmeMarkersError: If ``readme`` lacks the summary markers (checked before anything
            is written).
    """
    from lqbench.experiments.curve_figures import curve_figure
    from lqbench.experiments.figures import overview_figure, regret_figure
    from lqbench.experiments.online_report import online_lines
    from lqbench.experiments.palette import method_styles
    from lqbench.experiments.robustness import robustness_lines
    from lqbench.experiments.spread_figures import (
        linearised_envs,
        spread_figure,
        spread_table,
    )
    from lqbench.experiments.summary import (
        SUMMARY_CAPTION,
        replace_summary,
        shown_summary,
        summary_table,
        write_readme_summary,
    )
    from lqbench.experiments.tables import task_floors

    if readme is not None:
        replace_summary(readme.read_text(), "", str(readme))  # refuse before any work
    progress = config_progress(runs_dir, config) if config is not None else None
    # with its config, the tables show that config's runs (unless none of them is finished:
    # then the store's, with a warning)
    store = (
        collect(runs_dir, progress.current if progress.done else None, progress.confirmed)
        if progress is not None
        else collect(runs_dir)
    )
    if store.runs.empty:
        raise NoFinishedRunsError(f"no finished run under {source or runs_dir}")
    out_dir.mkdir(parents=True, exist_ok=True)
    regret = regret_table(store)
    styles = method_styles(zip(regret["method"], regret["learned"].astype(bool), strict=True))
    saturated = bound_envs(list(regret["env"].unique()))
    linearised = linearised_envs(list(regret["env"].unique()))
    summary = summary_table(regret)
    shown = shown_summary(summary, regret, saturated, linearised)
    block = f"{SUMMARY_CAPTION}\n\n{_write_table(out_dir, 'summary', summary, shown)}\n"
    atomic_write(out_dir / "summary.md", f"# lqbench summary: {runs_dir.name}\n\n{block}")
    n_eval = (
        int(store.episodes.groupby(["env", "method", "seed"]).size().max())
        if not store.episodes.empty
        else 0
    )
    lines = [
        f"# lqbench report: {runs_dir.name}",
        "",
        "## Summary",
        "",
        block,
        "Data: [summary.md](summary.md), [summary.csv](summary.csv), [summary.tex](summary.tex).",
        "",
        *(progress_lines(runs_dir, progress) if progress is not None else []),
        "## Regret",
        "",
        regret_caption(n_eval, bool(saturated), bool(linearised)),
        "",
        _write_table(out_dir, "regret", regret, shown_regret_table(regret, saturated, linearised)),
        "",
        "Data: [regret.csv](regret.csv), [regret.tex](regret.tex).",
        "",
    ]
    written: list[Path] = []
    plants = regret["env"].map(plant_of)
    if len(regret) <= MAX_FIGURE_ROWS:
        written.append(regret_figure(regret, out_dir, styles=styles))
        lines.append(f"![final relative regret]({written[-1].name})")
    else:  # an overview grid, then one figure per plant and its task variants
        written.append(overview_figure(regret, out_dir, styles))
        lines += [f"![final relative regret, overview]({written[-1].name})", ""]
        for plant in plants.unique():
            written.append(
                regret_figure(regret[plants == plant], out_dir, f"relative_regret-{plant}", styles)
            )
            lines += [f"![final relative regret, {plant}]({written[-1].name})", ""]
    references = reference_table(
        best_baselines(store, envs_of_reference(list(regret["env"].unique()), "bound"))
    )
    if len(references):
        lines += [
            "",
            "## Constrained tasks: the best baseline against the Riccati bound",
            "",
            REFERENCE_CAPTION,
            "",
            _write_table(out_dir, "references", references, shown_reference_table(references)),
            "",
            "Data: [references.csv](references.csv), [references.tex](references.tex).",
            "",
        ]
    online, online_figures = online_lines(runs_dir, out_dir, _write_table)
    lines += online + robustness_lines(runs_dir, out_dir, _write_table)
    written += online_figures
    spreads = spread_table(store, regret, SAT_LOST_FACTOR)
    if not spreads.empty:
        atomic_write(out_dir / "spreads.csv", spreads.to_csv(index=False, float_format="%.10g"))
        lines += [
            "",
            "## Linearised MuJoCo tasks: cost against the initial spread",
            "",
            SPREAD_CAPTION,
            "",
        ]
        for plant in dict.fromkeys(spreads["plant"]):
            written.append(spread_figure(spreads, plant, styles, out_dir))
            lines += [f"![relative cost against spread, {plant}]({written[-1].name})", ""]
        lines += ["Data: [spreads.csv](spreads.csv).", ""]
    samples = sample_table(store)
    if not samples.empty:
        curves = curve_table(store)
        atomic_write(out_dir / "curves.csv", curves.to_csv(index=False, float_format="%.10g"))
        lines += [
            "",
            "## Learning curves",
            "",
            "Relative regret on the learning-curve episodes (seeds disjoint from training and "
            "from the final evaluation) against environment steps, one figure per plant, one "
            "panel per task, both axes logarithmic: the line is the median relative regret over "
            "all seeds' curve episodes (a mean is decided by its worst episodes and stays lost "
            "while most episodes are learned; the means are in curves.csv), the band the range "
            "(min–max) of the seeds' own median curves. Step 0, the untrained policy, cannot sit "
            "on a log axis and is left out (its value is in curves.csv). Points beyond 10^4 % "
            "(lost) or diverged are drawn at that level with ▲, points at or below 0 at the "
            "bottom edge with ▼: none is dropped. Horizontal lines: the discount floor of each "
            "learner's γ (dotted, in its colour; grey when shared, or the task's default γ when "
            "no learner discounts) and ZeroInput (dashed grey). Steps to reach a relative regret:"
            " the first evaluation point from which a seed's mean curve stays at or below it, "
            "median over seeds (not reached: at least half the seeds never do).",
            "",
            _write_table(out_dir, "samples", samples, shown_sample_table(samples)),
            "",
            "Data: [samples.csv](samples.csv), [curves.csv](curves.csv).",
            "",
        ]
        floors = task_floors(store, regret)
        curve_plants = curves["env"].map(plant_of)
        for plant in dict.fromkeys(curve_plants):
            envs = [
                e for e in regret["env"].unique() if e in set(curves["env"][curve_plants == plant])
            ]
            written.append(curve_figure(curves, regret, floors, plant, envs, styles, out_dir))
            lines += [f"![learning curves, {plant}]({written[-1].name})", ""]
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
        lines += ["Not built for the task (`lqbench run --retry-failed` builds them again):", ""]
        lines += [
            f"- {r.env} / {r.method} / seed {r.seed}: {r.error}" for r in baselines.itertuples()
        ]
    lines += failed_run_lines(failed[failed["failed_stage"] != ""])
    if store.incomplete:
        lines += ["", "## Incomplete runs", ""] + [f"- `{d}`" for d in store.incomplete]
    path = out_dir / "report.md"
    atomic_write(path, "\n".join(lines) + "\n")
    figures = ("relative_regret*.png", "curves-*.png", "spreads-*.png", "online-*.png")
    for stale in {p for pattern in figures for p in out_dir.glob(pattern)}:
        if stale not in written:  # a figure of an earlier report that this one replaced
            stale.unlink()
    if readme is not None:
        report = Path(os.path.relpath(path.resolve(), readme.resolve().parent)).as_posix()
        origin = f"From the run store `{source or runs_dir}`; the whole report: "
        origin += f"[{report}]({report})."
        write_readme_summary(readme, f"{block}\n{origin}")
    return path
