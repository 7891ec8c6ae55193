"""The benchmark page: rows recorded by the scripts, collected by ``lqbench bench`` into
``bench.md`` and ``bench.png`` (structure only: speed targets are checked by the scripts'
ratios, never by timed tests)."""

from __future__ import annotations

import json
import math
import re

import matplotlib.image
import pytest

from lqbench.experiments.bench_rows import (
    ROWS_ENV,
    BenchRow,
    LiveTable,
    Target,
    read_rows,
    record,
    record_rate,
    record_time,
)
from lqbench.experiments.cli import main

TOY = '''"""Toy benchmark: two rows, one target met and one not.

More text.
"""
from lqbench.experiments.bench_rows import Target, record_rate, record_time

record_time("toy", "n=4", "solve", 0.5, "reference", 2.0, target=Target(">=", 3))
record_rate("toy", "n=8", "step", 300.0, "reference", 100.0, target=Target(">=", 5))
print("| toy table |")
'''


def test_rows_round_trip_and_targets(tmp_path, monkeypatch):
    monkeypatch.delenv(ROWS_ENV, raising=False)
    row = record_time("b", "n=4", "solve", 0.5, "SciPy", 2.0, target=Target(">=", 3))
    assert row.ratio == 4.0 and row.ratio_is == "anchor / lqbench" and row.met
    path = tmp_path / "rows.jsonl"
    monkeypatch.setenv(ROWS_ENV, str(path))
    record(row)
    rate = record_rate("b", "E=64", "step", 50.0, "Sync", 100.0, target=Target(">=", 1))
    help_row = record_time(
        "b", "--help", "wall", 1.5, "python", 0.03, target=Target("<", 1, "value")
    )
    assert rate.ratio == 0.5 and not rate.met and not help_row.met
    assert read_rows(path) == [row, rate, help_row]
    assert read_rows(tmp_path / "none.jsonl") == []
    nan = BenchRow("b", "c", "m", math.nan, "not timed", None, "s", None, "")
    assert nan.met is None and BenchRow.from_json(nan.to_json()).ratio is None


def test_a_live_table_prints_each_line_once_as_it_is_added(capsys):
    rows = LiveTable("| a | b |", "|---|---|")
    assert capsys.readouterr().out == "\n| a | b |\n|---|---|\n"
    rows.add("| 1 | 2 |")
    assert capsys.readouterr().out == "| 1 | 2 |\n"
    assert rows == ["| a | b |", "|---|---|", "| 1 | 2 |"]


def test_target_rejects_unknown_operators():
    with pytest.raises(ValueError, match=r"Target\.op: expected one of"):
        Target("=>", 1.0)
    with pytest.raises(ValueError, match=r"Target\.on: expected 'ratio' or 'value'"):
        Target(">=", 1.0, on="share")


def test_bench_writes_the_page(tmp_path, capfd):
    """A toy script and the real ``commands`` benchmark (its quick run takes about a second)
    give a page with the machine, the versions, each row and the scripts' status, a figure
    and each script's log; a failing script is marked failed and sets the exit code."""
    folder = tmp_path / "benchmarks"
    folder.mkdir()
    (folder / "bench_toy.py").write_text(TOY)
    (folder / "bench_broken.py").write_text('"""Broken."""\nraise SystemExit(4)\n')
    out = tmp_path / "page"
    assert main(["bench", "--dir", str(folder), "--out", str(out), "toy", "broken"]) == 4
    assert "| toy table |" in capfd.readouterr().out
    text = (out / "bench.md").read_text()
    assert "- CPU: " in text and "- cores: " in text
    assert "numpy " in text and "stable-baselines3 " in text and "torch " in text
    assert "Toy benchmark: two rows, one target met and one not." in text
    assert (
        "| n=4 | solve | 0.5 s | reference | 2 s | **4x** | anchor / lqbench | >= 3: met |" in text
    )
    assert (
        "| n=8 | step | 300 steps/s | reference | 100 steps/s | **3x** | lqbench / anchor " in text
    )
    assert "| [broken](logs/broken.md) | Broken. | full |" in text and "**failed** (exit 4)" in text
    assert "| ok | 2 | 1 of 2 |" in text and "| >= 5: **NOT met** |" in text
    assert "| toy | n=8 | step | reference | >= 5 | 3x | **no** |" in text
    assert (out / "logs" / "toy.md").read_text().endswith("| toy table |\n")
    data = json.loads((out / "bench.json").read_text())
    assert [(r["name"], r["returncode"], len(r["rows"])) for r in data["scripts"]] == [
        ("toy", 0, 2),
        ("broken", 4, 0),
    ]
    assert data["versions"]["numpy"] and data["machine"]["CPU"]
    assert matplotlib.image.imread(out / "bench.png").shape[0] > 100

    real = main(["bench", "--dir", "benchmarks", "--out", str(out), "--quick", "commands"])
    assert real == 0
    text = (out / "bench.md").read_text()
    assert "| [commands](logs/commands.md) |" in text and "| quick |" in text
    assert "| lqbench --help | wall time |" in text and "value < 1: met" in text
    # not measured, or read from a quick store where the folder has one
    assert re.search(r"\| make report( \(read from [^|]*\))? \| wall time \|", text)
