"""Report figures of the final relative regret (PNG, matplotlib's Agg backend); the learning
curves are in ``lqbench.experiments.curve_figures``.

Relative regret spans zero (the optimal controller), a few percent (good policies) and many
orders of magnitude (policies that lost the plant), and a finite-sample mean may be slightly
negative; the axes are therefore symmetric-log (linear within +-0.1 %, logarithmic beyond) up
to ``LOST_RELATIVE`` (10^4 %). Lost values (beyond it) and diverged ones (infinite cost) are
drawn as triangles at the edge of the axes, never dropped. Every method has one colour, marker
and position in every figure (``lqbench.experiments.palette``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

from lqbench.experiments.formatting import LOST_RELATIVE, percent_text, share_text
from lqbench.experiments.palette import MethodStyle, method_styles

#: Linear range of the symmetric-log axes (relative regret).
LINTHRESH = 1e-3
#: log10 of the highest relative regret the overview grid's colour scale resolves (10^4 %, lost).
OVERVIEW_TOP = float(np.log10(LOST_RELATIVE))
DPI = 130


def percent_label(x: float, _pos: Any = None) -> str:
    """An axis tick of a relative regret: ``0``, ``12%``, ``$10^{4}$%``."""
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
    getattr(ax, f"{axis}axis").set_major_formatter(FuncFormatter(percent_label))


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


def _save(fig: Any, path: Path) -> Path:
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def regret_figure(
    regret: pd.DataFrame,
    out_dir: Path,
    name: str = "relative_regret",
    styles: dict[str, MethodStyle] | None = None,
) -> Path:
    """Final relative regret per env x method (``draw_regret``), saved as ``<name>.png``.

    Args:
        regret: Rows of ``regret_table`` (all, or one plant's).
        out_dir: Where the PNG goes.
        name: File stem; the title names what follows ``relative_regret-`` in it.
        styles: ``method_styles`` of the whole report (default: of these rows).

    Returns:
        The path of ``<name>.png``.
    """
    return _save(draw_regret(regret, name, styles), out_dir / f"{name}.png")


def draw_regret(
    regret: pd.DataFrame,
    name: str = "relative_regret",
    styles: dict[str, MethodStyle] | None = None,
) -> Any:
    """The final-regret figure: per env x method (rows in report order) the mean relative
    regret (filled marker), the median (hollow), the 95% intervals over episodes (thick) and
    seeds (thin), in the method's colour and marker (baselines grey). Values beyond
    ``LOST_RELATIVE`` (10^4 %, lost) sit at the right edge with a ``>`` and their
    ``percent_text``; diverged rows say so. Returns the matplotlib figure."""
    styles = styles or method_styles(zip(regret["method"], regret["learned"], strict=True))
    n = len(regret)
    fig, ax = plt.subplots(figsize=(7.5, 1.3 + 0.5 * n))
    y = np.arange(n)[::-1]
    labels = []
    values = regret.loc[regret["status"] == "ok", ["relative regret", "median relative regret"]]
    finite = values.to_numpy(dtype=float)
    finite = finite[np.isfinite(finite)]
    clipped = bool((values.to_numpy(dtype=float) > LOST_RELATIVE).any())
    right = LOST_RELATIVE if clipped else max(1.0, float(finite.max(initial=0.0)))
    for yi, row in zip(y, regret.to_dict("records"), strict=True):
        style = styles[row["method"]]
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
            ax.plot([1.0], [yi], ">", color=style.color, transform=ax.get_yaxis_transform(),
                    clip_on=False)  # fmt: skip
            ax.annotate(
                f"diverged ({share_text(row['diverged'])} of episodes)",
                (0.98, yi),
                xycoords=("axes fraction", "data"),
                ha="right",
                va="center",
                fontsize=8,
                color=style.color,
            )
            continue
        for lo, hi, lw, alpha in (
            (row["seed low"], row["seed high"], 1.0, 0.5),
            (row["regret low"], row["regret high"], 3.0, 0.9),
        ):
            if np.isfinite(lo) and np.isfinite(hi):
                ax.plot(
                    [min(lo / optimal, right), min(hi / optimal, right)],
                    [yi, yi],
                    color=style.color,
                    lw=lw,
                    alpha=alpha,
                    solid_capstyle="butt",
                )
        median = row["median relative regret"]
        for value, filled in ((median, False), (mean, True)):
            lost = value > LOST_RELATIVE
            ax.plot(
                [min(value, right)],
                [yi],
                ">" if lost else style.marker,
                color=style.color,
                mfc=style.color if filled else "white",
                ms=5,
                zorder=3 + filled,
                clip_on=False,
            )
        ax.annotate(
            percent_text(mean),
            (min(mean, right), yi),
            xytext=(0, 5),
            textcoords="offset points",
            ha="right" if mean > LOST_RELATIVE else "center",
            va="bottom",
            fontsize=7,
            color=style.color,
        )
    _symlog("x", ax, right * 3)
    _thresholds(ax, horizontal=False)
    if clipped:
        ax.axvline(LOST_RELATIVE, color="0.6", lw=0.8, ls="--", zorder=0)
    ax.set_yticks(y, labels, fontsize=8)
    ax.set_ylim(-0.7, n - 0.3)
    ax.set_xlabel(
        "relative regret  (J - J*) / E[J*]\nfilled: mean, hollow: median; bars: 95% CI, thick "
        "over episodes, thin over seeds" + ("\n>: lost, beyond $10^4$%" if clipped else ""),
        fontsize=7.5,
    )
    subject = name.partition("-")[2]
    title = "Final relative regret at the stated budgets" + (f": {subject}" if subject else "")
    ax.set_title(title, fontsize=11, pad=14)
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    return fig


def overview_figure(
    regret: pd.DataFrame, out_dir: Path, styles: dict[str, MethodStyle] | None = None
) -> Path:
    """Every task x method at a glance: a grid coloured by the decade of the mean relative
    regret (the number in each cell, ``percent_text``; ``lost``: beyond 10^4 %, drawn in the
    top colour; blank: not run), methods in report order (``method_styles``).

    Returns:
        The path of ``relative_regret-overview.png``.
    """
    styles = styles or method_styles(zip(regret["method"], regret["learned"], strict=True))
    envs = list(dict.fromkeys(regret["env"]))
    methods = [m for m in styles if m in set(regret["method"])]
    grid = np.full((len(envs), len(methods)), np.nan)
    text = [["" for _ in methods] for _ in envs]
    for row in regret.to_dict("records"):
        i, j = envs.index(row["env"]), methods.index(row["method"])
        value = row["relative regret"]
        if row["status"] != "ok":
            text[i][j] = "failed"
            continue
        text[i][j] = percent_text(value).replace(" (", "\n(")  # lost (x1e7): two lines
        # colour: log10 of the relative regret, with |r| < 0.1% (rounding, optimal) at the floor
        grid[i, j] = np.log10(max(abs(value), LINTHRESH)) if np.isfinite(value) else np.inf
    # colour scale from 0.1% to 10^4% at most (beyond, the plant is lost and the decades no
    # longer tell methods apart; the cell's text gives the order of magnitude); at least to
    # 100%; diverged cells take the top colour
    finite = grid[np.isfinite(grid)]
    top = min(max(2.0, float(finite.max())), OVERVIEW_TOP) if finite.size else 2.0
    fig, ax = plt.subplots(figsize=(1.6 + 0.95 * len(methods), 1.4 + 0.32 * len(envs)))
    image = ax.imshow(
        np.where(np.isinf(grid), top, np.minimum(grid, top)),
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
                    fontsize=6,
                    color="white" if light else "black",
                )
    ax.set_xticks(range(len(methods)), methods, rotation=40, ha="right", fontsize=8)
    for label in ax.get_xticklabels():
        label.set_color("0.35" if not styles[label.get_text()].learned else "black")
    ax.set_yticks(range(len(envs)), [e.split("/")[-1] for e in envs], fontsize=8)
    bar = fig.colorbar(image, ax=ax, fraction=0.04, pad=0.02, extend="max")
    bar.set_label("mean relative regret", fontsize=8)
    bar.ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _p: percent_label(10.0**v)))
    bar.ax.tick_params(labelsize=7)
    ax.set_title("Final relative regret at the stated budgets: overview", fontsize=11)
    fig.tight_layout()
    return _save(fig, out_dir / "relative_regret-overview.png")
