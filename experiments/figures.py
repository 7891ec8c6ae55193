"""Report figures (PNG, matplotlib's Agg backend): learning curves and final relative regret.

Relative regret spans zero (the optimal controller), a few percent (good policies) and many
orders of magnitude (policies that barely stabilise), and a finite-sample mean may be slightly
negative; the axes are therefore symmetric-log (linear within +-0.1 %, logarithmic beyond).
Diverged points (infinite cost) are drawn as triangles at the edge of the axes, never dropped.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

from lqbench.experiments.tables import share_text

#: Linear range of the symmetric-log axes (relative regret).
LINTHRESH = 1e-3
#: log10 of the highest relative regret the overview grid's colour scale resolves (10^6 %).
OVERVIEW_TOP = 4.0
_DPI = 130


def _percent(x: float, _pos: Any = None) -> str:
    p = 100 * x
    if p == 0:
        return "0"
    if abs(p) < 1000:
        return f"{p:g}%"
    return f"$10^{{{np.log10(abs(p)):.0f}}}$%"


def _symlog(axis: str, ax: Any, top: float) -> None:
    """Symmetric-log axis from -LINTHRESH to ``top`` with at most ~8 decade ticks."""
    getattr(ax, f"set_{axis}scale")("symlog", linthresh=LINTHRESH, linscale=0.5)
    getattr(ax, f"set_{axis}lim")(-LINTHRESH, top)
    # decade ticks from 1% up (the 0.1% tick would crowd the 0 tick beside it)
    first, last = -2, max(-2, int(np.floor(np.log10(top))))
    step = max(1, int(np.ceil((last - first + 1) / 8)))
    ticks = [0.0, *(10.0**k for k in range(last, first - 1, -step))][::-1]
    getattr(ax, f"{axis}axis").set_major_locator(FixedLocator(sorted(ticks)))
    getattr(ax, f"{axis}axis").set_minor_locator(NullLocator())
    getattr(ax, f"{axis}axis").set_major_formatter(FuncFormatter(_percent))


def _thresholds(ax: Any, horizontal: bool) -> None:
    for level, label in ((0.1, "10%"), (0.01, "1%")):
        line = ax.axhline if horizontal else ax.axvline
        line(level, color="0.6", lw=0.8, ls=":", zorder=0)
        ax.annotate(
            label,
            (1.0, level) if horizontal else (level, 1.0),
            xycoords=("axes fraction", "data") if horizontal else ("data", "axes fraction"),
            # on the vertical lines the two labels sit close: put 1% left of its line and
            # 10% right of its line so they never overlap
            xytext=(3, 0) if horizontal else ((2, 2) if level == 0.1 else (-2, 2)),
            textcoords="offset points",
            va="center" if horizontal else "bottom",
            ha="left" if horizontal or level == 0.1 else "right",
            fontsize=8,
            color="0.4",
        )


def _slug(env: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "-", env.split("/")[-1]).strip("-")


def curve_figure(
    curves: pd.DataFrame, store: Any, regret: pd.DataFrame, env: str, out_dir: Path
) -> Path:
    """Relative regret against environment steps for every learned method on one env.

    Args:
        curves: ``curve_table`` rows (pooled over seeds).
        store: The ``RunStore`` (for single-seed curves).
        regret: ``regret_table`` rows (model-based methods are drawn as horizontal lines).
        env: The env label.
        out_dir: Where the PNG goes.

    Returns:
        The path of ``curves-<env>.png``.
    """
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    data = curves[curves["env"] == env]
    single = store.curves[store.curves["env"] == env]
    optimal = float(store.runs.loc[store.runs["env"] == env, "optimal_cost"].iloc[0])
    top = 1.0
    for i, (method, g) in enumerate(data.groupby("method", sort=False)):
        color = colors[i % len(colors)]
        steps = g["steps"].to_numpy()
        mean = g["relative regret"].to_numpy()
        finite = np.isfinite(mean)
        seeds = int(g["seeds"].max())
        ax.plot(
            steps,
            np.where(finite, mean, np.nan),
            color=color,
            lw=2,
            label=f"{method} (mean of {seeds} seeds)",
        )
        ax.fill_between(steps, g["low"], g["high"], color=color, alpha=0.2, lw=0)
        for _, s in single[single["method"] == method].groupby("seed"):
            per = s.groupby("steps")["regret"].mean() / optimal
            per = per.where(np.isfinite(per))
            ax.plot(per.index, per.to_numpy(), color=color, lw=0.7, alpha=0.45)
        if (~finite).any():
            ax.plot(
                steps[~finite],
                np.ones((~finite).sum()),
                "^",
                color=color,
                transform=ax.get_xaxis_transform(),
                clip_on=False,
                label=f"{method}: diverged episodes (mean = inf)",
            )
        top = max(
            top, float(np.nanmax(np.where(np.isfinite(g["high"]), g["high"], np.nan), initial=0.0))
        )
    offset = len(data["method"].unique())
    rows = regret[(regret["env"] == env) & (regret["budget"] == 0) & (regret["status"] == "ok")]
    for j, row in enumerate(rows.to_dict("records")):
        ax.axhline(
            row["relative regret"],
            color=colors[(offset + j) % len(colors)],
            lw=1.5,
            ls="--",
            label=f"{row['method']} (model-based)",
        )
    _symlog("y", ax, top * 3)
    _thresholds(ax, horizontal=True)
    ax.set_xlabel("environment steps")
    ax.set_ylabel("relative regret  (J - J*) / E[J*]")
    ax.set_title(f"Learning curves: {env}", fontsize=11)
    ax.grid(alpha=0.3, which="major")
    ax.legend(fontsize=8, loc="best", framealpha=0.9)
    fig.tight_layout()
    path = out_dir / f"curves-{_slug(env)}.png"
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)
    return path


def regret_figure(regret: pd.DataFrame, out_dir: Path, name: str = "relative_regret") -> Path:
    """Final relative regret per env x method: dot, 95% interval over episodes (thick) and
    over seeds (thin).

    Args:
        regret: Rows of ``regret_table`` (all, or one plant's).
        name: File stem; the title names what follows ``relative_regret-`` in it.

    Returns:
        The path of ``<name>.png``.
    """
    n = len(regret)
    fig, ax = plt.subplots(figsize=(7.5, 1.3 + 0.5 * n))
    y = np.arange(n)[::-1]
    labels = []
    right = 1.0
    for yi, row in zip(y, regret.to_dict("records"), strict=True):
        labels.append(
            f"{row['env'].split('/')[-1]}  {row['method']}"
            + (f"  ({share_text(row['lost'])} lost)" if row["lost"] > 0 else "")  # NaN: failed
        )
        if row["status"] != "ok":
            ax.annotate("failed", (0, yi), va="center", fontsize=8, color="C3")
            continue
        optimal = row["E[J*]"]
        mean = row["relative regret"]
        if not np.isfinite(mean):
            ax.plot([1.0], [yi], ">", color="C3", transform=ax.get_yaxis_transform(), clip_on=False)
            ax.annotate(
                f"diverged ({share_text(row['diverged'])} of episodes)",
                (0.98, yi),
                xycoords=("axes fraction", "data"),
                ha="right",
                va="center",
                fontsize=8,
                color="C3",
            )
            continue
        for lo, hi, lw, alpha in (
            (row["seed low"], row["seed high"], 1.0, 0.5),
            (row["regret low"], row["regret high"], 3.0, 0.9),
        ):
            if np.isfinite(lo) and np.isfinite(hi):
                ax.plot(
                    [lo / optimal, hi / optimal],
                    [yi, yi],
                    color="C0",
                    lw=lw,
                    alpha=alpha,
                    solid_capstyle="butt",
                )
                right = max(right, hi / optimal)
        ax.plot([mean], [yi], "o", color="C0", ms=5, zorder=3)
        ax.annotate(
            f"{100 * mean:.3g}%",
            (mean, yi),
            xytext=(0, 5),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=7,
            color="C0",
        )
        right = max(right, mean)
    _symlog("x", ax, right * 3)
    _thresholds(ax, horizontal=False)
    ax.set_yticks(y, labels, fontsize=8)
    ax.set_ylim(-0.7, n - 0.3)
    ax.set_xlabel(
        "relative regret  (J - J*) / E[J*]   (dot: mean; bars: 95% CI, thick episodes, thin seeds)",
        fontsize=8,
    )
    subject = name.partition("-")[2]
    title = "Final relative regret at the stated budgets" + (f": {subject}" if subject else "")
    ax.set_title(title, fontsize=11, pad=14)
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    path = out_dir / f"{name}.png"
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)
    return path


def overview_figure(regret: pd.DataFrame, out_dir: Path) -> Path:
    """Every task x method at a glance: a grid coloured by the decade of the mean relative
    regret (the number in each cell; ``inf``: some episodes diverged; blank: not run).

    Returns:
        The path of ``relative_regret-overview.png``.
    """
    envs = list(dict.fromkeys(regret["env"]))
    methods = list(dict.fromkeys(regret["method"]))
    grid = np.full((len(envs), len(methods)), np.nan)
    text = [["" for _ in methods] for _ in envs]
    for row in regret.to_dict("records"):
        i, j = envs.index(row["env"]), methods.index(row["method"])
        value = row["relative regret"]
        if row["status"] != "ok":
            text[i][j] = "failed"
            continue
        p = 100 * value
        text[i][j] = "inf" if np.isinf(value) else f"{p:.3g}%" if abs(p) < 1000 else _percent(value)
        # colour: log10 of the relative regret, with |r| < 0.1% (rounding, optimal) at the floor
        grid[i, j] = np.log10(max(abs(value), LINTHRESH)) if np.isfinite(value) else np.inf
    finite = grid[np.isfinite(grid)]
    # colour scale from 0.1% to 10^6% at most (beyond, every policy has lost the plant and the
    # decades no longer tell methods apart; the cell's number still gives the value); at least
    # to 100%; diverged cells take the top colour
    top = min(max(2.0, float(finite.max())), OVERVIEW_TOP) if finite.size else 2.0
    fig, ax = plt.subplots(figsize=(1.6 + 0.95 * len(methods), 1.4 + 0.32 * len(envs)))
    image = ax.imshow(
        np.where(np.isinf(grid), top, grid),
        cmap="viridis",
        vmin=np.log10(LINTHRESH),
        vmax=top,
        aspect="auto",
    )
    # white text on the dark half of the scale; dark on the light half, on diverged cells
    # (drawn at the top colour) and on blank (failed) ones
    middle = (top + np.log10(LINTHRESH)) / 2
    for i in range(len(envs)):
        for j in range(len(methods)):
            if text[i][j]:
                light = bool(np.isfinite(grid[i, j]) and grid[i, j] < middle)
                ax.text(
                    j,
                    i,
                    text[i][j],
                    ha="center",
                    va="center",
                    fontsize=6.5,
                    color="white" if light else "black",
                )
    ax.set_xticks(range(len(methods)), methods, rotation=40, ha="right", fontsize=8)
    ax.set_yticks(range(len(envs)), [e.split("/")[-1] for e in envs], fontsize=8)
    bar = fig.colorbar(image, ax=ax, fraction=0.04, pad=0.02, extend="max")
    bar.set_label("mean relative regret", fontsize=8)
    bar.ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _p: _percent(10.0**v)))
    bar.ax.tick_params(labelsize=7)
    ax.set_title("Final relative regret at the stated budgets: overview", fontsize=11)
    fig.tight_layout()
    path = out_dir / "relative_regret-overview.png"
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)
    return path
