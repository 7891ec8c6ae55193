"""Where the linear–quadratic answer stops being the best one: relative cost against the
initial-state spread on the linearised MuJoCo tasks.

On a ``"linearised"`` task (``lqbench.envs.PlantRecord.reference``) the reference is the LQR
designed on the linear twin, applied to the nonlinear plant, and ``E[J*]`` is the twin's
optimum: the small-signal value, not an optimum of the task. The figure of a plant puts, for
each method, its mean episode cost over ``E[J*]`` of the same spread (the *relative cost*;
1 is the twin's optimum) against the spread of the initial state (a multiple of the plant's
nominal spread: ``gym.make(id, spread=s)``, and the ``-Wide`` variant). As the spread shrinks
the LQR reference tends to 1 (the linearisation becomes exact); where a learner lies below
the reference it has beaten the linear–quadratic answer on the nonlinear plant.

Only the plant's nominal and ``-Wide`` tasks (with any ``spread``) enter the figure; its
other variants are in the regret table. Costs above ``SPREAD_TOP`` times ``E[J*]`` (lost
episodes dominate the mean) are drawn at that level with a ``^``, never dropped.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

from lqbench.experiments.evaluation import mean_interval
from lqbench.experiments.figures import DPI, plt
from lqbench.experiments.palette import MethodStyle
from lqbench.experiments.tables import envs_of_reference, plant_of

#: Where relative costs above it are drawn (they are lost-dominated).
SPREAD_TOP = 1e3
#: Columns of ``spread_table``.
SPREAD_COLUMNS = [
    "plant",
    "env",
    "spread",
    "method",
    "learned",
    "E[J*] (twin)",
    "relative cost",
    "low",
    "high",
    "reference relative cost",
    "lost",
]
_NOMINAL_OR_WIDE = re.compile(r"^(?P<ns>[^/]+)/(?P<plant>[A-Za-z0-9]+)(-Wide)?-v\d+$")


def linearised_envs(labels: list[str]) -> set[str]:
    """The env labels whose task's record says ``"linearised"`` (``envs_of_reference``)."""
    return envs_of_reference(labels, "linearised")


def _spread(label: str) -> float:
    """The initial spread of an env label: its ``spread`` keyword, else the task's own."""
    import gymnasium as gym

    env_id, _, kwargs = label.partition(" ")
    kwargs = json.loads(kwargs) if kwargs else {}
    if "spread" in kwargs:
        return float(kwargs["spread"])
    env = gym.make(env_id, **kwargs)
    try:
        return float(env.unwrapped.spread)
    finally:
        env.close()


def spread_table(store, regret: pd.DataFrame, lost_factor: float) -> pd.DataFrame:
    """One row per (linearised nominal or ``-Wide`` env, method): the mean episode cost over
    the twin's ``E[J*]`` with its 95% interval over episodes (each episode's cost averaged
    over the seeds, as for regret), the LQR reference's on the same episodes, and the share of
    lost episodes (cost above ``lost_factor`` times ``E[J*]``, or not finite).

    Args:
        store: The ``RunStore`` (``lqbench.experiments.tables.collect``).
        regret: Its ``regret_table`` (for ``E[J*]`` and which methods learn).
        lost_factor: The report's lost threshold.
    """
    envs = [
        e
        for e in linearised_envs(list(regret["env"].unique()))
        if _NOMINAL_OR_WIDE.match(e.partition(" ")[0])
    ]
    rows = []
    episodes = store.episodes
    for env in sorted(envs):
        spread = _spread(env)
        for r in regret[(regret["env"] == env) & (regret["status"] == "ok")].itertuples():
            g = episodes[(episodes["env"] == env) & (episodes["method"] == r.method)]
            if g.empty:
                continue
            optimal = float(regret.loc[r.Index, "E[J*]"])
            per_episode = g.groupby("episode_seed")[["J", "J_optimal"]].mean()
            J = per_episode["J"].to_numpy(dtype=float) / optimal
            J_ref = per_episode["J_optimal"].to_numpy(dtype=float) / optimal
            mean, low, high = mean_interval(J)
            all_J = g["J"].to_numpy(dtype=float) / optimal
            rows.append(
                {
                    "plant": plant_of(env),
                    "env": env,
                    "spread": spread,
                    "method": r.method,
                    "learned": bool(regret.loc[r.Index, "learned"]),
                    "E[J*] (twin)": optimal,
                    "relative cost": mean,
                    "low": low,
                    "high": high,
                    "reference relative cost": float(np.mean(J_ref)),
                    "lost": float(np.mean(~np.isfinite(all_J) | (all_J > lost_factor))),
                }
            )
    return pd.DataFrame(rows, columns=SPREAD_COLUMNS)


def spread_figure(
    table: pd.DataFrame, plant: str, styles: dict[str, MethodStyle], out_dir: Path
) -> Path:
    """``spreads-<plant>.png``: relative cost against spread (both axes logarithmic), one line
    per method in its report style, the reference's relative cost in black, 1 (the twin's
    ``E[J*]``) dotted."""
    data = table[table["plant"] == plant]
    fig, ax = plt.subplots(figsize=(7.4, 4.2), layout="constrained")
    ax.axhline(1.0, color="0.4", linestyle=":", linewidth=1, label="twin's E[J*]")
    order = sorted(data["method"].unique(), key=lambda m: styles[m].rank if m in styles else 99)
    for method in order:
        d = data[data["method"] == method].sort_values("spread")
        style = styles.get(method)
        color = style.color if style else None
        y = d["relative cost"].to_numpy(dtype=float)
        above = ~(y <= SPREAD_TOP)  # lost-dominated or infinite
        shown = np.where(above, SPREAD_TOP, y)
        ax.plot(
            d["spread"],
            shown,
            color=color,
            linestyle=style.linestyle if style else "-",
            marker=style.marker if style else "o",
            markersize=4,
            label=method,
        )
        ok = ~above & np.isfinite(d["low"].to_numpy(dtype=float))
        if ok.any():
            lo = np.maximum(d["low"].to_numpy(dtype=float)[ok], 1e-12)
            hi = d["high"].to_numpy(dtype=float)[ok]
            yy = y[ok]
            ax.errorbar(
                d["spread"].to_numpy()[ok],
                yy,
                yerr=[np.maximum(yy - lo, 0), np.maximum(hi - yy, 0)],
                fmt="none",
                ecolor=color,
                elinewidth=0.8,
                capsize=2,
            )
        if above.any():
            ax.plot(d["spread"].to_numpy()[above], shown[above], "^", color=color, markersize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    spreads = sorted(data["spread"].unique())
    ax.xaxis.set_major_locator(FixedLocator(spreads))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xlabel("initial-state spread (multiple of the nominal)")
    ax.set_ylabel("mean cost / twin's E[J*]")
    ax.set_title(f"{plant}: relative cost against initial spread")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    path = out_dir / f"spreads-{plant}.png"
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path
