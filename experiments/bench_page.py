"""The benchmark page: run the scripts ``benchmarks/bench_*.py``, collect their rows and write
``bench.md`` (machine, library versions, each benchmark's ratios against its anchor, the
targets, the scripts' wall times), ``bench.json`` (the same for programs) and ``bench.png``
(the ratios on a log axis, one panel per benchmark, the targets drawn).

Each script runs in its own interpreter (``lqbench bench``), its output kept in
``logs/<name>.md`` beside the page and its rows (``lqbench.experiments.bench_rows``) read back
from the file ``ROWS_ENV`` names. A script that exits non-zero is marked failed on the page,
with the rows it recorded before failing.
"""

from __future__ import annotations

import ast
import datetime
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

from lqbench.experiments.bench_rows import ROWS_ENV, BenchRow, read_rows
from lqbench.experiments.store import library_versions

#: Distributions whose versions the page records (those the benchmarks time).
VERSIONED = (
    "lqbench", "numpy", "scipy", "gymnasium", "stable-baselines3", "sb3-contrib", "torch",
    "mujoco", "osqp", "cvxpy", "daqp", "control", "sbx-rl", "jax", "pandas", "matplotlib",
)  # fmt: skip
PAGE_FILE, FIGURE_FILE, DATA_FILE, LOG_DIR = "bench.md", "bench.png", "bench.json", "logs"


@dataclass
class ScriptResult:
    """One benchmark script's run: its mode (``quick``: run with ``--quick``), exit code, wall
    seconds, rows and output."""

    name: str
    path: Path
    mode: str
    returncode: int
    seconds: float
    rows: list[BenchRow] = field(default_factory=list)
    output: str = ""


def discover(folder: Path) -> dict[str, Path]:
    """Benchmark name (the file name without ``bench_``) -> script, in name order."""
    return {p.stem.removeprefix("bench_"): p for p in sorted(Path(folder).glob("bench_*.py"))}


def accepts(script: Path, option: str) -> bool:
    """Whether a script takes ``option`` (its source names it)."""
    return f'"{option}"' in script.read_text()


def description(script: Path) -> str:
    """The first paragraph of a script's docstring, on one line."""
    doc = ast.get_docstring(ast.parse(script.read_text())) or ""
    return " ".join(doc.strip().split("\n\n")[0].split()).replace("``", "`")


def run_script(name: str, script: Path, options: Sequence[str], echo: bool = True) -> ScriptResult:
    """Run one script with ``options`` (those it accepts), its output echoed and kept."""
    args = [o for o in options if accepts(script, o)]
    with tempfile.TemporaryDirectory() as tmp:
        rows_file = Path(tmp) / "rows.jsonl"
        env = {**os.environ, ROWS_ENV: str(rows_file)}
        start = time.perf_counter()
        process = subprocess.Popen(
            [sys.executable, str(script), *args],
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            env=env,
        )
        lines = []
        for line in process.stdout:
            lines.append(line)
            if echo:
                print(line, end="", flush=True)
        returncode = process.wait()
        seconds = time.perf_counter() - start
        rows = read_rows(rows_file)
    mode = "quick" if "--quick" in args else "full"
    return ScriptResult(name, script, mode, returncode, seconds, rows, "".join(lines))


def machine() -> dict[str, str]:
    """CPU model, cores (logical, usable by this process, physical), memory, OS, load."""
    model, physical = platform.processor() or platform.machine(), set()
    try:
        text = Path("/proc/cpuinfo").read_text()
        block: dict[str, str] = {}
        for line in [*text.splitlines(), ""]:
            key, _, value = line.partition(":")
            if key.strip():
                block[key.strip()] = value.strip()
                continue
            model = block.get("model name", model)
            if "core id" in block:
                physical.add((block.get("physical id"), block["core id"]))
            block = {}
    except OSError:
        pass
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    info = {
        "CPU": model,
        "cores": f"{os.cpu_count()} logical, {usable} usable by this process"
        + (f", {len(physical)} physical" if len(physical) > 1 else ""),
        "OS": platform.platform(),
    }
    try:
        pages = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
        info["memory"] = f"{pages / 2**30:.0f} GiB"
    except (ValueError, OSError, AttributeError):
        pass
    if hasattr(os, "getloadavg"):
        info["load average at start"] = " ".join(f"{x:.2f}" for x in os.getloadavg())
    return info


def _number(x: float | None, unit: str = "") -> str:
    if x is None:
        return "—"
    if math.isnan(x):
        return "not measured"
    if unit == "s" and abs(x) < 0.1:
        x, unit = 1e3 * x, "ms"
    text = f"{x:,.0f}" if abs(x) >= 1000 else f"{x:.3g}"
    return f"{text} {unit}".strip()


def _ratio(row: BenchRow) -> str:
    if row.ratio is None:
        return "—"
    return f"{row.ratio:.1%}" if row.unit == "share" else f"{_number(row.ratio)}x"


def _target(row: BenchRow) -> str:
    if row.target is None:
        return ""
    return f"{row.target}: {'met' if row.met else '**NOT met**'}"


def page(
    results: Sequence[ScriptResult],
    command: str,
    started: datetime.datetime,
    seconds: float,
    host: dict[str, str],
    figure: str | None = FIGURE_FILE,
) -> str:
    """The Markdown of the benchmark page; ``host`` is ``machine()`` taken at the start."""
    lines = [
        "# lqbench benchmarks",
        "",
        f"Written by `{command}` on {started:%Y-%m-%d %H:%M} UTC in {seconds:.0f} s. Every "
        "ratio compares lqbench with its anchor measured by the same script in the same run "
        "(ratio > 1: lqbench is better; `anchor / lqbench` for times, `lqbench / anchor` for "
        "rates, unless the row says otherwise). Mode `quick`: the script ran with its "
        "`--quick` sizes. Each script's own tables, with how it measures, are in "
        f"[{LOG_DIR}/]({LOG_DIR}/).",
        "",
        "## Machine",
        "",
        *[f"- {k}: {v}" for k, v in host.items()],
        "",
        "Versions: " + ", ".join(f"{k} {v}" for k, v in library_versions(VERSIONED).items()),
        "",
        "## Scripts",
        "",
        "| benchmark | what it measures | mode | wall [s] | status | rows | targets met |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in results:
        status = "ok" if r.returncode == 0 else f"**failed** (exit {r.returncode})"
        targets = [row.met for row in r.rows if row.met is not None]
        met = f"{sum(targets)} of {len(targets)}" if targets else ""
        lines.append(
            f"| [{r.name}]({LOG_DIR}/{r.name}.md) | {description(r.path)} | {r.mode} | "
            f"{r.seconds:.0f} | {status} | {len(r.rows)} | {met} |"
        )
    targeted = [row for r in results for row in r.rows if row.target is not None]
    if targeted:
        lines += [
            "",
            "## Targets",
            "",
            "| benchmark | case | measured | anchor | target | found | met |",
            "|---|---|---|---|---|---|---|",
        ]
        for row in targeted:
            found = _ratio(row) if row.target.on == "ratio" else _number(row.value, row.unit)
            lines.append(
                f"| {row.benchmark} | {row.case} | {row.measured} | {row.anchor} | "
                f"{row.target} | {found} | {'yes' if row.met else '**no**'} |"
            )
    if figure:
        lines += ["", f"![ratios against their anchors]({figure})"]
    for r in results:
        lines += ["", f"## {r.name}", ""]
        if r.returncode != 0:
            lines += [f"The script failed (exit code {r.returncode}); see its log.", ""]
        if not r.rows:
            lines.append("No rows recorded.")
            continue
        lines += [
            "| case | measured | lqbench | anchor | anchor value | ratio | ratio is | target |",
            "|---|---|---|---|---|---|---|---|",
        ]
        for row in r.rows:
            anchor_value = _number(row.anchor_value, row.unit if row.unit != "share" else "s")
            value = _number(row.value, row.unit if row.unit != "share" else "s")
            lines.append(
                f"| {row.case} | {row.measured} | {value} | {row.anchor} | {anchor_value} | "
                f"**{_ratio(row)}** | {row.ratio_is} | {_target(row)} |"
            )
    return "\n".join(lines) + "\n"


def write_figure(results: Sequence[ScriptResult], path: Path) -> Path | None:
    """``path``: one panel per benchmark with rows, each row's ratio a bar on a log axis, the
    parity line at 1 and each row's target as a red tick; None when no row has a ratio."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    panels = [
        (r.name, [row for row in r.rows if row.ratio is not None and row.ratio > 0])
        for r in results
    ]
    panels = [(name, rows) for name, rows in panels if rows]
    if not panels:
        return None
    heights = [len(rows) + 1.5 for _, rows in panels]
    fig, axes = plt.subplots(
        len(panels), 1, figsize=(10, 0.24 * sum(heights) + 0.6), squeeze=False,
        gridspec_kw={"height_ratios": heights},
    )  # fmt: skip
    for ax, (name, rows) in zip(axes[:, 0], panels, strict=True):
        y = list(range(len(rows)))[::-1]
        ratios = [row.ratio for row in rows]
        colours = ["#4c72b0" if row.met is not False else "#c44e52" for row in rows]
        ax.barh(y, [r - 1.0 for r in ratios], left=1.0, color=colours, height=0.7)  # from parity
        ax.set_xscale("log")
        ax.axvline(1.0, color="black", lw=0.8)
        for yi, row in zip(y, rows, strict=True):
            label = _ratio(row)
            if row.target is not None and row.target.on == "value":
                label += f" ({_number(row.value, row.unit)}; target {row.target})"
            ax.annotate(label, (max(row.ratio, 1.0), yi), xytext=(3, 0), textcoords="offset points",
                        va="center", fontsize=7)  # fmt: skip
            if row.target is not None and row.target.on == "ratio":
                ax.plot([row.target.bound] * 2, [yi - 0.45, yi + 0.45], color="#c44e52", lw=2)
        anchors = {row.anchor for row in rows}
        ratio_is = {row.ratio_is for row in rows}
        labels = [
            f"{row.case} — {row.measured}" + ("" if len(anchors) == 1 else f" vs {row.anchor}")
            for row in rows
        ]
        ax.set_yticks(y, labels, fontsize=7)
        title = name + (f"; anchor: {rows[0].anchor}" if len(anchors) == 1 else "")
        title += f"; ratio: {rows[0].ratio_is}" if len(ratio_is) == 1 else ""
        ax.set_title(title, fontsize=8, loc="left")
        ax.tick_params(axis="x", labelsize=7)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        bounds = [r.target.bound for r in rows if r.target is not None and r.target.on == "ratio"]
        lo, hi = min([*ratios, *bounds, 1.0]), max([*ratios, *bounds, 1.0])
        ax.set_xlim(lo / 2, hi * 4)
    axes[-1, 0].set_xlabel(
        "ratio (log scale; > 1: lqbench better than its anchor; red tick: target, red bar: "
        "target not met)",
        fontsize=8,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_bench(
    results: Sequence[ScriptResult],
    out: Path,
    command: str,
    started: datetime.datetime,
    seconds: float,
    host: dict[str, str] | None = None,
) -> Path:
    """Write into ``out``: ``bench.md``, ``bench.png``, ``bench.json`` (the same content for
    programs: machine, versions, each script's mode, exit code, wall time and rows) and each
    script's log; returns the page. ``host``: ``machine()`` taken at the start (default:
    now)."""
    out = Path(out)
    host = machine() if host is None else host
    (out / LOG_DIR).mkdir(parents=True, exist_ok=True)
    for r in results:
        (out / LOG_DIR / f"{r.name}.md").write_text(
            f"# {r.name}: `{r.path.name}` ({r.mode} mode, {r.seconds:.0f} s, exit code "
            f"{r.returncode})\n\n{r.output}"
        )
    record = {
        "command": command,
        "started": started.isoformat(timespec="seconds"),
        "seconds": seconds,
        "machine": host,
        "versions": library_versions(VERSIONED),
        "scripts": [
            {"name": r.name, "script": r.path.name, "mode": r.mode, "returncode": r.returncode,
             "seconds": r.seconds, "rows": [asdict(row) for row in r.rows]}
            for r in results
        ],
    }  # fmt: skip
    (out / DATA_FILE).write_text(json.dumps(record, indent=1) + "\n")
    figure = write_figure(results, out / FIGURE_FILE)
    text = page(results, command, started, seconds, host, FIGURE_FILE if figure else None)
    (out / PAGE_FILE).write_text(text)
    return out / PAGE_FILE
