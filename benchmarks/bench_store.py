"""Load time of a run store: ``tables.collect`` against reading each CSV with ``pd.read_csv``.

Run: ``.venv/bin/python benchmarks/bench_store.py [RUNS_DIR]`` (default ``runs/full-v0``, the
committed store of the full benchmark's first version: 1475 runs, about 485 000 episode
rows). Both readers run side by side in one process on the same store; the anchor is the
per-file reader that ``collect`` used before (one ``read_csv`` and ``assign`` per file, then
``concat``). The script checks that both give the same tables and exits 1 if they differ.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import pandas as pd

from lqbench.experiments.bench_rows import record_time
from lqbench.experiments.store import CURVE_EPISODES_FILE, EPISODES_FILE
from lqbench.experiments.tables import collect


def per_file(runs_dir: Path, name: str, keys: pd.DataFrame) -> pd.DataFrame:
    """The anchor: every file of ``name`` read on its own, tagged with its run's key."""
    frames = []
    for row in keys.itertuples(index=False):
        path = row.directory / name
        if path.exists():
            frames.append(pd.read_csv(path).assign(env=row.env, method=row.method, seed=row.seed))
    return pd.concat(frames, ignore_index=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs_dir", nargs="?", default="runs/full-v0", type=Path)
    args = parser.parse_args()
    start = time.perf_counter()
    store = collect(args.runs_dir)
    t_collect = time.perf_counter() - start
    ok = store.runs[store.runs["status"] == "ok"]
    directories = sorted(p.parent for p in args.runs_dir.glob(f"**/{EPISODES_FILE}"))
    start = time.perf_counter()
    keys = pd.DataFrame(
        {"directory": directories, "env": ok["env"], "method": ok["method"], "seed": ok["seed"]}
    )
    episodes = per_file(args.runs_dir, EPISODES_FILE, keys)
    curves = per_file(args.runs_dir, CURVE_EPISODES_FILE, keys)
    t_anchor = time.perf_counter() - start
    record_time(
        "store", f"{args.runs_dir} ({len(store.runs)} runs)", "tables.collect", t_collect,
        "per-file read_csv", t_anchor,
    )  # fmt: skip
    same = store.episodes.equals(episodes) and store.curves.equals(curves)
    print(
        f"### Run store load: {args.runs_dir} ({len(store.runs)} runs, "
        f"{len(store.episodes)} episode rows, {len(store.curves)} curve rows)\n"
    )
    print("| reader | seconds |\n|---|---|")
    print(f"| collect (whole store, runs and markers included) | {t_collect:.2f} |")
    print(f"| per-file read_csv (episode and curve files only) | {t_anchor:.2f} |")
    print(f"\nratio anchor / collect: **{t_anchor / t_collect:.1f}x**; same tables: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
