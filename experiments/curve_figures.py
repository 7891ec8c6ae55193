"""The headline figure of a plant: relative regret against environment steps, log–log.

One panel per task of the plant (nominal, finite-horizon, partially observed, saturated, ...);
in each, every learner's median relative regret over its seeds' curve episodes (line: a mean
is decided by its worst episodes and stays lost while most episodes are learned) and the range
of its seeds' own median curves (band: min–max over seeds), the
discount floor of each learner's ``gamma`` (dotted; the task's default ``gamma`` when no
learner discounts) and ZeroInput (what leaving the plant alone costs) as horizontal lines.

Both axes are logarithmic, so what is not positive cannot be placed and is shown at an edge,
never dropped: step 0 (the untrained policy) is left off the step axis (the report's caption
says so; its value is in ``curves.csv``); a point above ``LOST_RELATIVE`` (10^4 %, lost) or
infinite (diverged) is drawn at that level with a ``^``, a point at or below 0, or below the
axis's lowest level ``CURVE_BOTTOM`` (10^-6 %: rounding), at the bottom edge with a ``v``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter, LogLocator

from lqbench.experiments.figures import DPI, percent_label, plt
from lqbench.experiments.formatting import LOST_RELATIVE, exact_text, percent_text
from lqbench.experiments.palette import MethodStyle
from lqbench.experiments.summary import ZERO_INPUT
from lqbench.experiments.tables import FloorLine

#: The ``curve_table`` columns drawn: the line, the band's bottom and top.
CURVE_COLUMNS = ("median relative regret", "seed median min", "seed median max")
#: Where lost and diverged points are drawn (relative regret; 10^4 %).
CURVE_TOP = LOST_RELATIVE
#: The lowest the axis goes, whatever the data (relative regret; 10^-6 %).
CURVE_BOTTOM = 1e-8
#: Ratio between the levels at which the learners of a panel draw their lost points (each its
#: own row above ``CURVE_TOP``, so that one learner's markers do not hide another's).
LOST_STEP = 1.3
#: Colour of a floor shared by several learners, or of the task's default.
SHARED_FLOOR_COLOR = "0.3"


def _placed(
    values: np.ndarray, bottom: float, level: float = CURVE_TOP
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Values where a log axis can draw them: ``(y, above, below)`` with lost and infinite
    values (``above`` ``CURVE_TOP``) at ``level`` and values below the axis, at or below 0 or
    under its ``bottom`` (``below``), at ``bottom``."""
    v = np.asarray(values, dtype=float)
    above = (v > CURVE_TOP) & ~np.isnan(v)
    below = v < bottom
    return np.where(above, level, np.where(below, bottom, v)), above, below


def _panel_range(data: pd.DataFrame, lines: list[float]) -> tuple[float, float, bool]:
    """``(bottom, top, clipped)`` of a panel's relative-regret axis: from a third of the
    smallest positive value to three times the largest (at most ``CURVE_TOP``, which the axis
    then shows with room above it for each learner's row of lost markers, ``LOST_STEP``
    apart)."""
    values = np.concatenate(
        [data[c].to_numpy(dtype=float) for c in CURVE_COLUMNS] + [np.asarray(lines, dtype=float)]
    )
    values = values[~np.isnan(values)]
    clipped = bool((values > CURVE_TOP).any())
    shown = values[(values > 0) & (values <= CURVE_TOP)]
    low = float(shown.min()) if shown.size else 1e-2
    high = float(shown.max()) if shown.size else 1.0
    bottom = max(CURVE_BOTTOM, low / 3)
    rows = data["method"].nunique()
    top = CURVE_TOP * LOST_STEP ** (rows + 1) if clipped else max(high * 3, bottom * 100)
    return bottom, top, clipped


def _floor_lines(ax: Any, floors: list[FloorLine], styles: dict[str, MethodStyle]) -> list[str]:
    """Draw the floors that a log axis can show; returns notes for those it cannot (infinite,
    zero, not computable)."""
    notes = []
    for f in floors:
        who = ", ".join(f.methods) if f.methods else "task default"
        name = f"floor γ={f.gamma:g} ({who})"
        if not (np.isfinite(f.floor) and f.floor > 0):
            notes.append(f"{name}: {exact_text(f.floor, 1.0) if not np.isnan(f.floor) else 'n/a'}")
            continue
        color = styles[f.methods[0]].color if len(f.methods) == 1 else SHARED_FLOOR_COLOR
        ax.axhline(f.floor, color=color, lw=1.2, ls=":", zorder=1)
        ax.annotate(
            name,
            (0.01, f.floor),
            xycoords=("axes fraction", "data"),
            xytext=(0, 2),
            textcoords="offset points",
            fontsize=6.5,
            color=color,
            va="bottom",
        )
    return notes


def _zero_input_line(ax: Any, row: dict | None, styles: dict[str, MethodStyle]) -> list[str]:
    """ZeroInput's relative regret as a horizontal line (at ``CURVE_TOP`` when lost)."""
    if row is None:
        return []
    value = float(row["relative regret"])
    if not value > 0:
        return [f"{ZERO_INPUT}: {percent_text(value)}"]
    style = styles[ZERO_INPUT]
    y = min(value, CURVE_TOP)
    ax.axhline(y, color=style.color, ls=style.linestyle, lw=1.4, zorder=1)
    ax.annotate(
        f"{ZERO_INPUT}: {percent_text(value)}",
        (0.99, y),
        xycoords=("axes fraction", "data"),
        xytext=(0, -2 if value > CURVE_TOP else 2),
        textcoords="offset points",
        fontsize=6.5,
        color="0.35",
        ha="right",
        va="top" if value > CURVE_TOP else "bottom",
    )
    return []


def _panel(
    ax: Any,
    data: pd.DataFrame,
    floors: list[FloorLine],
    zero: dict | None,
    styles: dict[str, MethodStyle],
    title: str,
) -> set[str]:
    """One task's panel; returns what the legend must explain: edge markers (``above``,
    ``below``), a floor line (``floor``), ZeroInput's line (``zero``)."""
    floor_values = [f.floor for f in floors]
    zero_value = [] if zero is None else [float(zero["relative regret"])]
    bottom, top, clipped = _panel_range(data, floor_values + zero_value)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(bottom, top)
    used: set[str] = set()
    for i, method in enumerate(m for m in styles if m in set(data["method"])):
        style = styles[method]
        g = data[data["method"] == method].sort_values("steps")
        steps = g["steps"].to_numpy(dtype=float)
        level = CURVE_TOP * LOST_STEP ** (i + 1)
        line, low, high = (g[c].to_numpy() for c in CURVE_COLUMNS)
        mean, above, below = _placed(line, bottom, level)
        low, _, _ = _placed(low, bottom)
        high, _, _ = _placed(high, bottom)
        seeds = int(g["seeds"].max())
        ax.fill_between(steps, low, high, color=style.color, alpha=0.18, lw=0)
        ax.plot(steps, mean, color=style.color, lw=1.8, label=f"{method} ({seeds} seeds)")
        for mask, marker, where in ((above, "^", "above"), (below, "v", "below")):
            if mask.any():
                used.add(where)
                ax.plot(steps[mask], mean[mask], marker, color=style.color, ms=5, clip_on=False)
    notes = _floor_lines(ax, floors, styles) + _zero_input_line(ax, zero, styles)
    used |= {"floor"} if any(np.isfinite(f.floor) and f.floor > 0 for f in floors) else set()
    used |= {"zero"} if zero is not None and float(zero["relative regret"]) > 0 else set()
    if clipped:
        ax.axhline(CURVE_TOP, color="0.75", lw=0.8, zorder=0)
    ax.yaxis.set_major_locator(LogLocator(base=10, numticks=8))
    ax.yaxis.set_major_formatter(FuncFormatter(percent_label))
    ax.grid(alpha=0.3, which="major")
    ax.set_title(title, fontsize=9)
    if notes:
        ax.text(0.01, 0.01, "\n".join(notes), transform=ax.transAxes, fontsize=6.5, color="0.3")
    return used


def draw_curves(
    curves: pd.DataFrame,
    regret: pd.DataFrame,
    floors: dict[str, list[FloorLine]],
    envs: list[str],
    styles: dict[str, MethodStyle],
    title: str,
) -> Any:
    """The headline figure of ``envs`` (the tasks of one plant), one panel each; returns the
    matplotlib figure (``curve_figure`` saves it).

    Args:
        curves: ``curve_table`` rows.
        regret: ``regret_table`` rows (ZeroInput's line).
        floors: ``task_floors``: the discount floors of each env.
        envs: The env labels, one panel each, in this order.
        styles: ``method_styles`` of the whole report.
        title: The figure's title.
    """
    n = len(envs)
    ncols = 1 if n == 1 else 2
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(5.2 * ncols + 0.6, 3.3 * nrows + 1.2), squeeze=False
    )
    used: set[str] = set()
    for ax, env in zip(axes.flat, envs, strict=False):
        zero = regret[
            (regret["env"] == env) & (regret["method"] == ZERO_INPUT) & (regret["status"] == "ok")
        ]
        data = curves[(curves["env"] == env) & (curves["steps"] > 0)]
        used |= _panel(
            ax,
            data,
            floors.get(env, []),
            zero.iloc[0].to_dict() if len(zero) else None,
            styles,
            env.split("/")[-1],
        )
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("environment steps (log; step 0 left out)", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("relative regret  (J - J*) / E[J*]", fontsize=8)
    drawn: dict[str, Any] = {}
    for ax in axes.flat:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            drawn.setdefault(label, handle)
    rank = {f"{m} ": s.rank for m, s in styles.items()}
    handles = dict(
        sorted(drawn.items(), key=lambda item: rank.get(item[0].rsplit("(", 1)[0], len(rank)))
    )
    if "floor" in used:
        handles["discount floor of γ"] = Line2D([], [], color=SHARED_FLOOR_COLOR, ls=":", lw=1.2)
    if "zero" in used:
        z = styles[ZERO_INPUT]
        handles[ZERO_INPUT] = Line2D([], [], color=z.color, ls=z.linestyle, lw=1.4)
    if "above" in used:
        handles["lost (> $10^4$%) or diverged"] = Line2D([], [], color="0.3", marker="^", ls="")
    if "below" in used:
        handles[f"≤ 0 or < {percent_text(CURVE_BOTTOM)}"] = Line2D(
            [], [], color="0.3", marker="v", ls=""
        )
    fig.legend(
        list(handles.values()),
        list(handles),
        loc="lower center",
        ncol=min(len(handles), 4),
        fontsize=7.5,
        frameon=False,
    )
    fig.suptitle(title, fontsize=11)
    legend_inches = 0.2 + 0.2 * math.ceil(len(handles) / 4)
    fig.tight_layout(rect=(0, legend_inches / fig.get_figheight(), 1, 1))
    return fig


def curve_figure(
    curves: pd.DataFrame,
    regret: pd.DataFrame,
    floors: dict[str, list[FloorLine]],
    plant: str,
    envs: list[str],
    styles: dict[str, MethodStyle],
    out_dir: Path,
) -> Path:
    """``draw_curves`` of one plant's tasks, saved as ``curves-<plant>.png``.

    Returns:
        The path of the PNG.
    """
    fig = draw_curves(curves, regret, floors, envs, styles, f"Learning curves: {plant}")
    path = out_dir / f"curves-{plant}.png"
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path
