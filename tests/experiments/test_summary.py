"""The one-screen summary: which learner it picks and what it sets beside it, and the README
markers it is written between."""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest

from lqbench.envs.plants import SAT_LOST_FACTOR
from lqbench.experiments.summary import (
    SUMMARY_END,
    SUMMARY_START,
    ReadmeMarkersError,
    replace_summary,
    shown_summary,
    summary_table,
    write_readme_summary,
)
from lqbench.experiments.tables import regret_table
from tests.experiments.test_tables import ENV, OPTIMAL, _store

LOST = 10 * SAT_LOST_FACTOR * OPTIMAL


def _task() -> dict[str, np.ndarray]:
    """Regret per method (1 seed x 10 episodes): SAC has the lowest median but two lost
    episodes (so the highest mean of the learners); PPO the lowest mean but a higher median;
    IdentifiedLQR and LQR are lower still, but are not candidates."""
    sac = np.full(10, 0.1 * OPTIMAL)
    sac[:2] = LOST
    return {
        "LQR": np.zeros(10),
        "ZeroInput": np.full(10, 3.0 * OPTIMAL),
        "PPO": np.full(10, 0.3 * OPTIMAL),
        "SAC": sac,
        "IdentifiedLQR": np.full(10, 0.01 * OPTIMAL),
    }


def _regret(task: dict[str, np.ndarray], env: str = ENV, gammas=None):
    gammas = gammas or {"PPO": 0.99, "SAC": 0.98, "IdentifiedLQR": None}
    learned = {m: g for m, g in gammas.items() if m in task}
    return regret_table(_store({m: r[None, :] for m, r in task.items()}, learned=learned, env=env))


def test_the_best_learner_has_the_lowest_median_not_the_lowest_mean():
    regret = _regret(_task())
    row = summary_table(regret).iloc[0]
    sac = regret.set_index("method").loc["SAC"]
    assert regret.set_index("method")["relative regret"].loc["PPO"] < sac["relative regret"]
    assert row["best learner"] == "SAC"
    assert row["median relative regret"] == pytest.approx(0.1)
    assert row["relative regret"] == sac["relative regret"]
    assert row["lost"] == pytest.approx(0.2)
    assert row["gamma"] == 0.98 and row["floor"] == sac["floor"]
    assert row["IdentifiedLQR median relative regret"] == pytest.approx(0.01)
    assert row["ZeroInput median relative regret"] == pytest.approx(3.0)
    shown = shown_summary(summary_table(regret), regret).iloc[0]
    assert shown["best learner"] == "SAC (1,000 steps)"
    assert (shown["median"], shown["lost"], shown["tuned"]) == ("10%", "20%", "no")
    assert (shown["IdentifiedLQR"], shown["ZeroInput"]) == ("1%", "300%")


def test_ties_in_the_median_go_to_the_lower_mean():
    task = _task()
    task["PPO"] = np.full(10, 0.1 * OPTIMAL)  # SAC's median, without its lost episodes
    assert summary_table(_regret(task)).iloc[0]["best learner"] == "PPO"


def test_a_task_without_learners_or_references_shows_dashes():
    regret = _regret({"LQR": np.zeros(10)})
    row = summary_table(regret).iloc[0]
    assert np.isnan(row["IdentifiedLQR median relative regret"])
    shown = shown_summary(summary_table(regret), regret).iloc[0]
    for column in ("best learner", "median", "mean", "lost", "floor", "IdentifiedLQR"):
        assert shown[column] == "—"


def test_one_row_per_task_in_table_order():
    other = "lqbench/MassSpringDamper-v1"
    regret = pd.concat([_regret(_task()), _regret(_task(), env=other)], ignore_index=True)
    assert list(summary_table(regret)["env"]) == [ENV, other]


README = (
    f"# Project\n\nIntro.\n\n{SUMMARY_START}\nproduced by the next run\n{SUMMARY_END}\n\nRest.\n"
)


def test_the_summary_replaces_what_is_between_the_markers_and_nothing_else():
    once = replace_summary(README, "| a |\n|---|\n| 1 |\n")
    assert once == README.replace("produced by the next run", "| a |\n|---|\n| 1 |")
    assert replace_summary(once, "| a |\n|---|\n| 1 |\n") == once  # idempotent
    assert replace_summary(once, "new") == README.replace("produced by the next run", "new")
    # a marker quoted inside a line is text, not a marker
    quoted = f"{README}| `report` | between `{SUMMARY_START}` and `{SUMMARY_END}` |\n"
    assert replace_summary(quoted, "new") == quoted.replace("produced by the next run", "new")
    assert replace_summary(README.rstrip("\n"), "new").endswith(f"{SUMMARY_END}\n\nRest.")


@pytest.mark.parametrize(
    ("text", "found"),
    [
        ("# Project\n", "found 0 start and 0 end markers"),
        (f"{SUMMARY_START}\n", "found 1 start and 0 end markers"),
        (f"{SUMMARY_END}\nx\n{SUMMARY_START}\n", "the end marker before the start marker"),
        (f"{SUMMARY_START}\n{SUMMARY_START}\n{SUMMARY_END}\n", "found 2 start and 1 end marker"),
    ],
)
def test_a_readme_without_its_markers_is_refused_with_what_was_found(text, found):
    with pytest.raises(ReadmeMarkersError, match=f"README.md: expected one line .*{found}"):
        replace_summary(text, "table", "README.md")


def test_write_readme_summary_keeps_the_file_mode_and_skips_an_unchanged_file(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(README)
    readme.chmod(0o644)
    assert write_readme_summary(readme, "table") is True
    assert readme.stat().st_mode & 0o777 == 0o644
    mtime = readme.stat().st_mtime_ns
    assert write_readme_summary(readme, "table") is False
    assert readme.stat().st_mtime_ns == mtime
    readme.write_text("no markers\n")
    with pytest.raises(ReadmeMarkersError, match=str(readme)):
        write_readme_summary(readme, "table")
    assert readme.read_text() == "no markers\n"


def test_report_writes_the_summary_into_a_readme_and_refuses_one_without_markers(tmp_path, capsys):
    """End to end on a store of LQR, ZeroInput and a least-squares learner (no discount):
    ``report.md`` opens with the summary, ``summary.md``/``.csv`` hold it, ``--readme`` puts it
    between the markers (a second report leaves the README as it is), and a README without
    markers is refused with exit code 2 before anything is written."""
    from lqbench.experiments.cli import main
    from tests.experiments.test_config import DI, write_config

    learner = "tests.experiments.toy_learner:LeastSquaresLQR"
    cfg = {
        "name": "s",
        "envs": [{"id": DI}],
        "methods": [
            {"name": "LQR"},
            {"name": "ZeroInput"},
            {"name": learner, "total_timesteps": 300, "hyperparams": {"exploration": 1.0}},
        ],
        "seeds": [0],
        "evaluation": {"episodes": 4, "seed": 1_000_000, "curve_episodes": 2},
    }
    config = write_config(tmp_path, cfg)
    readme = tmp_path / "README.md"
    readme.write_text("no markers here\n")
    runs, rep = tmp_path / "runs", tmp_path / "rep"
    argv = ["run", str(config), "--runs-dir", str(runs), "--report-dir", str(rep)]
    assert main([*argv, "--readme", str(readme)]) == 2  # refused before any training
    assert "expected one line '<!-- summary:start -->'" in capsys.readouterr().err
    assert not runs.exists()
    readme.write_text(README)
    assert main([*argv, "--readme", str(readme)]) == 0
    text = (rep / "report.md").read_text()
    assert text.index("## Summary") < text.index("## Regret")
    assert (rep / "summary.md").is_file() and (rep / "curves-DoubleIntegrator.png").is_file()
    summary = pd.read_csv(rep / "summary.csv").iloc[0]
    assert summary["best learner"] == "LeastSquaresLQR" and np.isnan(summary["gamma"])
    block = readme.read_text()
    assert re.search(r"\| LeastSquaresLQR \(300 steps\) +\|", block)
    assert "produced by the next run" not in block and block.endswith(f"{SUMMARY_END}\n\nRest.\n")
    assert "[rep/report.md](rep/report.md)" in block  # relative to the README
    report = ["report", str(runs / "s"), "--out", str(rep), "--readme", str(readme)]
    assert main(report) == 0
    assert readme.read_text() == block  # the same store gives the same README
    readme.write_text("no markers\n")
    before = (rep / "report.md").stat().st_mtime_ns
    assert main(report) == 2
    assert "README.md: expected one line" in capsys.readouterr().err
    assert (rep / "report.md").stat().st_mtime_ns == before
