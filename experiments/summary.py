"""The one-screen summary of a report: one row per task, its best learner against the references.

``summary_table`` picks, per task, the learner with the lowest *median* relative regret (the
mean of a learner is decided by its few lost episodes; the median by the typical one) and sets
it beside what a reader compares it with: the exact optimum ``E[J*]``, the discount floor of
the learner's ``gamma`` (what discounting alone costs), IdentifiedLQR (least squares + LQR: a
learner that uses the model structure) and ZeroInput (leaving the plant alone).
``write_readme_summary`` puts the summary between two markers of a README.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd

from lqbench.experiments.formatting import (
    LOST_RELATIVE,
    MISSING,
    floor_text,
    number_text,
    percent_text,
    share_text,
)
from lqbench.experiments.palette import method_sort_key
from lqbench.experiments.store import atomic_write

#: Methods the summary shows in columns of their own (never picked as the best learner).
REFERENCE_LEARNER = "IdentifiedLQR"
#: The baseline of doing nothing.
ZERO_INPUT = "ZeroInput"
#: Columns of ``summary_table`` (the CSV).
SUMMARY_COLUMNS = [
    "env",
    "E[J*]",
    "best learner",
    "budget",
    "median relative regret",
    "relative regret",
    "lost",
    "tuned",
    "gamma",
    "floor",
    f"{REFERENCE_LEARNER} median relative regret",
    f"{REFERENCE_LEARNER} relative regret",
    f"{ZERO_INPUT} median relative regret",
    f"{ZERO_INPUT} relative regret",
]
#: What the summary says about itself, in the report and in the README.
SUMMARY_CAPTION = (
    "One row per task. **Best learner**: the learned method with the lowest *median* relative "
    f"regret over its evaluation episodes (ties: the lower mean; {REFERENCE_LEARNER} has its own "
    "column and is not picked), at its training budget, with its median and mean relative "
    "regret, its share of lost episodes and whether it was tuned (`config's values`: tuned, and "
    "the config's own values beat the best trial at the run budget); **floor**: the discount "
    "floor of its γ, the exact relative regret of `DiscountedLQR(γ)` (what discounting alone "
    f"costs; — for a learner without γ). {REFERENCE_LEARNER} and {ZERO_INPUT}: their median "
    "relative regret (— where not run). Relative regret is `(J − J*) / E[J*]`; beyond "
    f"{100 * LOST_RELATIVE:,.0f}% it prints as `lost (×1eK)`, K the decade of `J / E[J*]`."
)
#: The lines that enclose the summary in a README.
SUMMARY_START = "<!-- summary:start -->"
SUMMARY_END = "<!-- summary:end -->"


def _reference(rows: pd.DataFrame, method: str) -> tuple[float, float]:
    """Median and mean relative regret of one method's row of a task (NaN when not run)."""
    row = rows[rows["method"] == method]
    if row.empty:
        return np.nan, np.nan
    return float(row["median relative regret"].iloc[0]), float(row["relative regret"].iloc[0])


def summary_table(regret: pd.DataFrame) -> pd.DataFrame:
    """One row per env of a ``regret_table``: its best learner and the references.

    The best learner is the finished learned method (``learned``; not ``REFERENCE_LEARNER``)
    with the lowest ``median relative regret``, ties broken by the lower ``relative regret``
    (mean) and then by report order; ``best learner`` is empty when the task has none. The
    ``REFERENCE_LEARNER`` and ``ZERO_INPUT`` columns are NaN where the task has no finished
    row of that method.

    Args:
        regret: ``regret_table`` rows.

    Returns:
        ``SUMMARY_COLUMNS``, one row per env in the order of ``regret``.
    """
    out = []
    for env, rows in regret.groupby("env", sort=False):
        ok = rows[rows["status"] == "ok"]
        candidates = ok[
            ok["learned"].astype(bool)
            & (ok["method"] != REFERENCE_LEARNER)
            & ok["median relative regret"].notna()
        ]
        row: dict[str, object] = {"env": env, "E[J*]": float(rows["E[J*]"].iloc[0])}
        if len(candidates):
            best = min(
                candidates.to_dict("records"),
                key=lambda r: (
                    r["median relative regret"],
                    r["relative regret"],
                    method_sort_key(r["method"], True),
                ),
            )
            row |= {
                "best learner": best["method"],
                "budget": best["budget"],
                "median relative regret": best["median relative regret"],
                "relative regret": best["relative regret"],
                "lost": best["lost"],
                "tuned": best["tuned"],
                "gamma": best["gamma"],
                "floor": best["floor"],
            }
        for method in (REFERENCE_LEARNER, ZERO_INPUT):
            median, mean = _reference(ok, method)
            row[f"{method} median relative regret"] = median
            row[f"{method} relative regret"] = mean
        out.append(row)
    return pd.DataFrame(out, columns=SUMMARY_COLUMNS)


def shown_summary(
    summary: pd.DataFrame,
    regret: pd.DataFrame,
    saturated: set[str] = frozenset(),
    linearised: set[str] = frozenset(),
) -> pd.DataFrame:
    """The summary with formatted numbers (``lqbench.experiments.formatting``): what the report
    and the README show. A reference method that ran and failed reads ``failed``.

    Args:
        summary: ``summary_table`` rows.
        regret: The ``regret_table`` it came from (for the failed references).
        saturated: Env labels whose ``E[J*]`` is only a lower bound, marked ``(bound)``.
        linearised: Env labels whose ``E[J*]`` is the linear twin's, marked ``(twin)``.
    """
    bad = regret[regret["status"] != "ok"]
    failed = set(zip(bad["env"], bad["method"], strict=True))
    shown = []
    for r in summary.to_dict("records"):
        has_best = isinstance(r["best learner"], str) and r["best learner"] != ""
        row = {
            "task": r["env"],
            "E[J*]": number_text(r["E[J*]"])
            + (
                " (bound)" if r["env"] in saturated else " (twin)" if r["env"] in linearised else ""
            ),
            "best learner": (
                f"{r['best learner']} ({int(r['budget']):,} steps)" if has_best else MISSING
            ),
            "median": percent_text(r["median relative regret"]) if has_best else MISSING,
            "mean": percent_text(r["relative regret"]) if has_best else MISSING,
            "lost": share_text(r["lost"]) if has_best else MISSING,
            "tuned": r["tuned"] if has_best else MISSING,
            "floor": floor_text(r["floor"], r["gamma"]) if has_best else MISSING,
        }
        for method in (REFERENCE_LEARNER, ZERO_INPUT):
            row[method] = (
                "failed"
                if (r["env"], method) in failed
                else percent_text(r[f"{method} median relative regret"])
            )
        shown.append(row)
    columns = ["task", "E[J*]", "best learner", "median", "mean", "lost", "tuned", "floor"]
    return pd.DataFrame(shown, columns=[*columns, REFERENCE_LEARNER, ZERO_INPUT])


class ReadmeMarkersError(ValueError):
    """A README without the summary markers (or with them out of order)."""


def replace_summary(text: str, block: str, where: str = "README") -> str:
    """``text`` with everything between the line ``SUMMARY_START`` and the line
    ``SUMMARY_END`` replaced by ``block`` (the markers kept, each on its own line): applying it
    twice gives the same text. A marker counts only as a line of its own (surrounding blanks
    aside), so text that quotes one, such as the README's command table, is left alone.

    Raises:
        ReadmeMarkersError: ``text`` does not hold exactly one start line followed by one end
            line; the message names ``where``, the markers expected and what was found.
    """
    lines = text.splitlines(keepends=True)
    starts = [i for i, line in enumerate(lines) if line.strip() == SUMMARY_START]
    ends = [i for i, line in enumerate(lines) if line.strip() == SUMMARY_END]
    if len(starts) != 1 or len(ends) != 1 or starts[0] > ends[0]:
        found = f"{len(starts)} start and {len(ends)} end marker{'s' * (len(ends) != 1)}"
        if len(starts) == 1 == len(ends):
            found = "the end marker before the start marker"
        raise ReadmeMarkersError(
            f"{where}: expected one line {SUMMARY_START!r} and after it one line "
            f"{SUMMARY_END!r}, between which the summary goes; found {found}. Add the two "
            "lines where the summary belongs."
        )
    head, tail = "".join(lines[: starts[0]]), "".join(lines[ends[0] + 1 :])
    end = "\n" if lines[ends[0]].endswith("\n") else ""
    return f"{head}{SUMMARY_START}\n{block.strip()}\n{SUMMARY_END}{end}{tail}"


def write_readme_summary(readme: Path, block: str) -> bool:
    """Put ``block`` between the summary markers of ``readme`` (``replace_summary``), written
    atomically and only when it changes.

    Returns:
        Whether the file changed.

    Raises:
        FileNotFoundError: ``readme`` does not exist.
        ReadmeMarkersError: It lacks the markers.
    """
    text = readme.read_text()
    new = replace_summary(text, block, str(readme))
    if new == text:
        return False
    mode = readme.stat().st_mode
    atomic_write(readme, new)
    os.chmod(readme, mode)  # the temporary file's private mode must not become the README's
    return True
