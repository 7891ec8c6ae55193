"""Wall time of the commands: ``lqbench --help`` against the bare interpreter's start, and
``make report`` (the quick config's whole pipeline) against its runs one after another.

Run: ``.venv/bin/python benchmarks/bench_commands.py [--quick] [--with-report]``.

* ``lqbench --help``: the console script beside this interpreter (``python -m
  lqbench.experiments.cli`` without one), each call a fresh process, median of ``--repeats``
  calls; the anchor is ``python -c pass`` timed the same way (what any Python command pays).
  Target: under 1 s. Also printed: whether building the parser imports torch or SB3 (it must
  not: they are imported lazily by the commands that need them).
* ``make report``: with ``--with-report``, ``lqbench run configs/quick.yaml --jobs 2`` (what
  ``make report`` runs) into a fresh temporary store and report folder, timed whole (about 10
  minutes); the anchor is the sum of its runs' recorded train and evaluation times (the runs
  one after another), so the ratio is what ``--jobs 2`` gains. Without it, nothing is rerun:
  the figures are read from the quick store ``runs/quick`` if it exists (its runs' recorded
  times, and the span from its first to its last run file as the sweep's wall time: an
  estimate, exact only for a store written by one uninterrupted ``make report``).
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from lqbench.experiments.bench_rows import BenchRow, Target, record, record_time

QUICK_STORE = Path("runs/quick")
HELP_TARGET = 1.0


def _seconds(command: list[str], repeats: int) -> float:
    """Median wall seconds of ``command`` in a fresh process (output discarded)."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def help_table(repeats: int) -> list[str]:
    script = Path(sys.executable).with_name("lqbench")
    command = (
        [str(script)] if script.exists() else [sys.executable, "-m", "lqbench.experiments.cli"]
    )
    bare = _seconds([sys.executable, "-c", "pass"], repeats)
    helped = _seconds([*command, "--help"], repeats)
    probe = (
        "import sys; from lqbench.experiments.cli import build_parser; build_parser(); "
        "print(sorted(m for m in ('torch', 'stable_baselines3', 'gymnasium', 'scipy') "
        "if m in sys.modules))"
    )
    imported = subprocess.run(
        [sys.executable, "-c", probe], check=True, capture_output=True, text=True
    ).stdout.strip()
    record_time("commands", "lqbench --help", "wall time", helped, "python -c pass", bare,
                target=Target("<", HELP_TARGET, "value"))  # fmt: skip
    verdict = "met" if helped < HELP_TARGET else "NOT met"
    return [
        f"| command | median of {repeats} [s] |",
        "|---|---|",
        f"| python -c pass | {bare:.3f} |",
        f"| {' '.join(Path(c).name for c in command)} --help | {helped:.3f} |",
        "",
        f"Heavy modules imported by building the parser: {imported}. Target: `lqbench --help` "
        f"under {HELP_TARGET:g} s: {verdict} ({helped:.2f} s).",
    ]


def _run_seconds(store: Path) -> tuple[int, float, float]:
    """(runs, the sum of their train + evaluation seconds, the span from the first run file
    written to the last complete.json) of a run store."""
    markers = list(store.glob("**/complete.json"))
    serial = 0.0
    for path in markers:
        marker = json.loads(path.read_text())
        serial += marker.get("train_seconds", 0.0) + marker.get("eval_seconds", 0.0)
    first = min((p.stat().st_mtime for p in store.glob("**/config.json")), default=0.0)
    last = max((p.stat().st_mtime for p in markers), default=0.0)
    return len(markers), serial, last - first


def report_table(with_report: bool) -> list[str]:
    if with_report:
        with tempfile.TemporaryDirectory() as tmp:
            command = [
                str(Path(sys.executable).with_name("lqbench")), "-q", "run",
                "configs/quick.yaml", "--runs-dir", f"{tmp}/runs", "--report-dir",
                f"{tmp}/report", "--jobs", "2",
            ]  # fmt: skip
            start = time.perf_counter()
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
            wall = time.perf_counter() - start
            runs, serial, _ = _run_seconds(Path(tmp) / "runs" / "quick")
        source = "timed now: `lqbench run configs/quick.yaml --jobs 2`, fresh store"
    elif QUICK_STORE.is_dir():
        runs, serial, wall = _run_seconds(QUICK_STORE)
        source = f"read from {QUICK_STORE} (recorded run times; wall: first to last run file)"
    else:
        why = f"not timed: no --with-report, and no quick store {QUICK_STORE} to read"
        record(BenchRow("commands", "make report", "wall time", math.nan, why, None, "s", None, ""))
        return [f"make report: {why} recorded run times from."]
    record_time("commands", f"make report ({source})", "wall time", wall,
                f"its {runs} runs one after another", serial)  # fmt: skip
    return [
        "| source | runs | wall [s] | runs one after another [s] | ratio |",
        "|---|---|---|---|---|",
        f"| {source} | {runs} | {wall:.0f} | {serial:.0f} | {serial / wall:.2f}x |",
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="3 calls instead of 10")
    parser.add_argument("--repeats", type=int, default=None)
    parser.add_argument(
        "--with-report", action="store_true", help="time a fresh `make report` (10 minutes)"
    )
    args = parser.parse_args()
    print("### `lqbench --help`\n")
    print("\n".join(help_table(args.repeats or (3 if args.quick else 10))))
    print("\n### `make report`\n")
    print("\n".join(report_table(args.with_report)))


if __name__ == "__main__":
    main()
