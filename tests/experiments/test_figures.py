"""Figures: one colour and one position per method in every figure, and learning-curve points
that a log axis cannot place drawn at its edges, never dropped."""

from __future__ import annotations

import matplotlib.colors
import numpy as np
import pandas as pd
import pytest

from lqbench.envs.plants import SAT_LOST_FACTOR
from lqbench.experiments.curve_figures import CURVE_BOTTOM, CURVE_COLUMNS, CURVE_TOP, draw_curves
from lqbench.experiments.figures import draw_regret, plt
from lqbench.experiments.palette import (
    BASELINE_STYLES,
    LEARNER_COLORS,
    method_sort_key,
    method_styles,
)
from lqbench.experiments.tables import FloorLine, RunStore, curve_table, regret_table
from tests.experiments.test_tables import ENV, OPTIMAL, _store

STEPS = (0, 100, 178, 316)
LEARNED = {"PPO": 0.99, "SAC": 0.98, "PPO-stack4": 0.99}


def _curve_store() -> RunStore:
    """LQR and ZeroInput, and three learners with learning curves at ``STEPS`` (2 seeds x 4
    episodes): PPO improves, SAC has a diverged point, a lost one and one below zero (in its
    median, which the figure draws, as in its mean)."""
    rng = np.random.default_rng(0)
    final = {
        "LQR": np.zeros((2, 4)),
        "ZeroInput": np.full((2, 4), 5.0 * OPTIMAL),
        **{m: rng.exponential(OPTIMAL, (2, 4)) for m in LEARNED},
    }
    store = _store(final, learned=LEARNED)
    frames = []
    for k, steps in enumerate(STEPS):
        r = {m: rng.exponential(OPTIMAL / (k + 1), (2, 4)) for m in LEARNED}
        if steps == 100:  # most episodes diverged: the median too
            r["SAC"][:, :3] = np.inf
        if steps == 178:
            r["SAC"][:, :] = 1e3 * SAT_LOST_FACTOR * OPTIMAL
        if steps == 316:
            r["SAC"][:, :] = -0.01 * OPTIMAL
        frames.append(_store(r, steps=steps, learned=LEARNED).curves)
    return RunStore(store.runs, store.episodes, pd.concat(frames, ignore_index=True))


def _rgb(color) -> tuple[float, float, float]:
    return matplotlib.colors.to_rgb(color)


def test_known_methods_keep_their_style_whatever_else_the_report_holds():
    alone = method_styles({"PPO": True, "LQR": False})
    crowded = method_styles({m: True for m in LEARNER_COLORS} | {"LQR": False, "X-1": True})
    for key in ("PPO", "LQR"):
        assert alone[key].color == crowded[key].color
        assert alone[key].linestyle == crowded[key].linestyle


def test_baselines_are_grey_and_dashed_learners_coloured_and_solid():
    styles = method_styles({m: False for m in BASELINE_STYLES} | {m: True for m in LEARNER_COLORS})
    for s in styles.values():
        r, g, b = _rgb(s.color)
        if s.learned:
            assert s.linestyle == "-" and max(r, g, b) - min(r, g, b) > 0.1
        else:
            assert s.linestyle != "-" and r == g == b
        assert s.marker not in ("^", "v", "<", ">")  # the figures' edge markers
    learner_colours = [s.color for s in styles.values() if s.learned]
    assert len(set(learner_colours)) == len(learner_colours)
    ranks = [s.rank for s in styles.values()]
    assert ranks == sorted(ranks) == list(range(len(styles)))
    assert [s.learned for s in styles.values()] == sorted(s.learned for s in styles.values())


def test_unknown_methods_get_distinct_spare_styles_the_same_in_every_report():
    keys = {"PPO-stack4": True, "my.mod:Agent": True, "Agent2": True, "LQG-steady": False}
    one = method_styles(keys)
    two = method_styles(dict(reversed(list(keys.items()))) | {"PPO": True})
    colours = [one[k].color for k in keys if keys[k]]
    assert len(set(colours)) == len(colours)
    assert not set(colours) & set(LEARNER_COLORS.values())
    assert all(one[k].color == two[k].color for k in keys)
    # a labelled variant sits right after its method
    assert method_sort_key("PPO", True) < method_sort_key("PPO-stack4", True)
    assert method_sort_key("PPO-stack4", True) < method_sort_key("RecurrentPPO", True)


def test_every_figure_draws_a_method_in_its_colour_and_place():
    store = _curve_store()
    regret = regret_table(store)
    styles = method_styles(zip(regret["method"], regret["learned"], strict=True))
    order = list(styles)
    assert order == ["LQR", "ZeroInput", "PPO", "PPO-stack4", "SAC"]

    fig = draw_regret(regret, styles=styles)
    ax = fig.axes[0]
    at = {
        round(y): t.get_text().split()[1]
        for y, t in zip(ax.get_yticks(), ax.get_yticklabels(), strict=True)
    }
    assert [at[y] for y in sorted(at, reverse=True)] == order  # top to bottom, report order
    filled = {}
    for line in ax.get_lines():
        if line.get_marker() not in ("None", "", None) and line.get_mfc() != "white":
            filled[at[round(line.get_ydata()[0])]] = _rgb(line.get_color())
    plt.close(fig)

    floors = {ENV: [FloorLine(0.99, 0.004, ("PPO", "PPO-stack4")), FloorLine(0.98, 0.01, ("SAC",))]}
    fig = draw_curves(curve_table(store), regret, floors, [ENV], styles, "t")
    curves = {
        line.get_label().split()[0]: _rgb(line.get_color())
        for line in fig.axes[0].get_lines()
        if not line.get_label().startswith("_")
    }
    legend = [t.get_text().split()[0] for t in fig.legends[0].get_texts()]
    plt.close(fig)
    for method in LEARNED:
        assert filled[method] == curves[method] == _rgb(styles[method].color)
    assert filled["ZeroInput"] == _rgb(styles["ZeroInput"].color)
    learners_in_legend = [m for m in legend if m in LEARNED]
    assert learners_in_legend == [m for m in order if m in LEARNED]


def test_curve_points_off_the_log_axis_are_drawn_at_its_edges():
    """Step 0 is left out; SAC's diverged (inf) and lost points are drawn with a ^ above
    CURVE_TOP, its point below zero with a v at the bottom edge; PPO's curve keeps every
    positive step."""
    store = _curve_store()
    regret = regret_table(store)
    styles = method_styles(zip(regret["method"], regret["learned"], strict=True))
    curves = curve_table(store)
    sac = curves[curves["method"] == "SAC"].set_index("steps")["relative regret"]
    assert np.isinf(sac[100]) and sac[178] > CURVE_TOP and sac[316] < 0
    median = curves[curves["method"] == "SAC"].set_index("steps")["median relative regret"]
    assert np.isinf(median[100]) and median[178] > CURVE_TOP and median[316] < 0
    fig = draw_curves(curves, regret, {}, [ENV], styles, "t")
    ax = fig.axes[0]
    bottom, _ = ax.get_ylim()
    sac_colour = _rgb(styles["SAC"].color)
    marks = {
        line.get_marker(): (list(line.get_xdata()), list(line.get_ydata()))
        for line in ax.get_lines()
        if _rgb(line.get_color()) == sac_colour and line.get_linestyle() == "None"
    }
    plt.close(fig)
    up_x, up_y = marks["^"]
    assert up_x == [100, 178] and all(y > CURVE_TOP for y in up_y)
    down_x, down_y = marks["v"]
    assert down_x == [316] and down_y == [pytest.approx(bottom)]
    for line in ax.get_lines():
        if line.get_transform() == ax.transData:  # not the horizontal lines (axes fraction)
            assert 0 not in list(line.get_xdata())
    ppo = next(line for line in ax.get_lines() if line.get_label().startswith("PPO ("))
    assert list(ppo.get_xdata()) == [100, 178, 316]


def test_curve_points_below_the_axis_floor_are_drawn_at_its_bottom_edge():
    """A positive relative regret under CURVE_BOTTOM (rounding, as a noise-free task's exact
    identification gives) cannot sit on the axis either: it gets the bottom edge's v, and the
    legend says what the v covers."""
    store = _curve_store()
    regret = regret_table(store)
    styles = method_styles(zip(regret["method"], regret["learned"], strict=True))
    curves = curve_table(store)
    tiny = (curves["method"] == "PPO") & (curves["steps"] == 178)
    curves.loc[tiny, list(CURVE_COLUMNS)] = 1e-15
    fig = draw_curves(curves, regret, {}, [ENV], styles, "t")
    ax = fig.axes[0]
    bottom, _ = ax.get_ylim()
    ppo_colour = _rgb(styles["PPO"].color)
    (down,) = [
        line
        for line in ax.get_lines()
        if _rgb(line.get_color()) == ppo_colour and line.get_marker() == "v"
    ]
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    plt.close(fig)
    assert bottom == CURVE_BOTTOM
    assert list(down.get_xdata()) == [178] and list(down.get_ydata()) == [bottom]
    assert "≤ 0 or < 1e-06%" in legend


def test_curve_table_medians_are_over_all_episodes_and_per_seed():
    store = _curve_store()
    curves = curve_table(store).set_index(["method", "steps"])
    for (method, steps), g in store.curves.groupby(["method", "steps"]):
        row = curves.loc[(method, steps)]
        assert row["median relative regret"] == np.median(g["regret"]) / OPTIMAL
        per_seed = g.groupby("seed")["regret"].median() / OPTIMAL
        assert row["seed median min"] == per_seed.min()
        assert row["seed median max"] == per_seed.max()
