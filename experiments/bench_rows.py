"""The machine-readable rows of the benchmark scripts (``benchmarks/bench_*.py``).

Besides its Markdown tables for a reader, a benchmark script records each of its headline
figures as one row: a quantity measured for lqbench, the same quantity of its anchor measured
in the same run, and their ratio. ``lqbench bench`` sets ``ROWS_ENV`` to a file for each script
it runs; ``record`` appends one JSON line per row there (and does nothing when the script runs
on its own), and ``lqbench.experiments.bench_page`` builds the benchmark page from the rows.

A ratio reads "how many times better than the anchor": ``anchor / lqbench`` for times and
memory (``record_time``), ``lqbench / anchor`` for rates (``record_rate``; both
``record_pair``); a row whose ratio
means something else (a share, a growth factor) says so in ``ratio_is``.
"""

from __future__ import annotations

import functools
import json
import math
import operator
import os
from dataclasses import asdict, dataclass

#: Environment variable naming the JSON-lines file that ``record`` appends rows to.
ROWS_ENV = "LQBENCH_BENCH_ROWS"
#: Comparison operators a target may use.
OPERATORS = {">=": operator.ge, ">": operator.gt, "<=": operator.le, "<": operator.lt}


@dataclass(frozen=True)
class Target:
    """A benchmark target: ``<on> <op> <bound>``, ``on`` the row's ``"ratio"`` or its
    ``"value"`` (in the row's unit), e.g. ``Target(">=", 20)`` or ``Target("<", 1, "value")``."""

    op: str
    bound: float
    on: str = "ratio"

    def __post_init__(self) -> None:
        if self.op not in OPERATORS:
            raise ValueError(f"Target.op: expected one of {list(OPERATORS)}; found {self.op!r}")
        if self.on not in ("ratio", "value"):
            raise ValueError(f"Target.on: expected 'ratio' or 'value'; found {self.on!r}")

    def met(self, row: BenchRow) -> bool:
        """Whether the row's ratio (or value) meets the target."""
        x = row.ratio if self.on == "ratio" else row.value
        return x is not None and math.isfinite(x) and OPERATORS[self.op](x, self.bound)

    def __str__(self) -> str:
        return f"{'' if self.on == 'ratio' else 'value '}{self.op} {self.bound:g}"


@dataclass(frozen=True)
class BenchRow:
    """One measured figure of a benchmark against its anchor, both measured in the same run.

    Attributes:
        benchmark: The script's name without ``bench_`` (``riccati``).
        case: What distinguishes the row within the benchmark (``DARE n=100``).
        measured: The quantity (``solve time``).
        value: lqbench's value of the quantity, in ``unit``.
        anchor: What it is compared with (``scipy.linalg.solve_discrete_are``).
        anchor_value: The anchor's value, in ``unit`` (None when the anchor is not a measured
            quantity of the same kind).
        unit: Unit of both values (``s``, ``steps/s``, ``MiB``).
        ratio: The row's ratio (see ``ratio_is``); None when the row has no anchor value.
        ratio_is: What the ratio is, e.g. ``anchor / lqbench``.
        target: The benchmark's target for this row, if it has one.
    """

    benchmark: str
    case: str
    measured: str
    value: float
    anchor: str
    anchor_value: float | None
    unit: str
    ratio: float | None
    ratio_is: str
    target: Target | None = None

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @classmethod
    def from_json(cls, line: str) -> BenchRow:
        data = json.loads(line)
        target = data.pop("target")
        return cls(**data, target=None if target is None else Target(**target))

    @property
    def met(self) -> bool | None:
        """Whether the row meets its target; None without one."""
        return None if self.target is None else self.target.met(self)


def record(row: BenchRow) -> BenchRow:
    """Append ``row`` to the file named by ``ROWS_ENV`` (nothing when it is unset); returns it."""
    path = os.environ.get(ROWS_ENV)
    if path:
        with open(path, "a") as f:
            f.write(row.to_json() + "\n")
    return row


def record_pair(
    benchmark: str,
    case: str,
    measured: str,
    value: float,
    anchor: str,
    anchor_value: float,
    *,
    unit: str,
    higher_is_better: bool = False,
    target: Target | None = None,
) -> BenchRow:
    """Record lqbench's ``value`` against the anchor's: ratio ``anchor / lqbench`` when lower
    is better (a time, memory), ``lqbench / anchor`` when higher is better (a rate)."""
    if higher_is_better:
        ratio, ratio_is = _ratio(value, anchor_value), "lqbench / anchor"
    else:
        ratio, ratio_is = _ratio(anchor_value, value), "anchor / lqbench"
    return record(
        BenchRow(benchmark, case, measured, value, anchor, anchor_value, unit, ratio, ratio_is,
                 target)
    )  # fmt: skip


#: ``record_pair`` of a time in seconds (lower is better).
record_time = functools.partial(record_pair, unit="s")
#: ``record_pair`` of a rate in steps per second (higher is better).
record_rate = functools.partial(record_pair, unit="steps/s", higher_is_better=True)


class LiveTable(list):
    """The lines of a Markdown table, each printed when it is added: a long benchmark shows its
    rows as they come, and its log holds each line once. A blank line comes first."""

    def __init__(self, *header: str) -> None:
        super().__init__()
        print(flush=True)
        for line in header:
            self.add(line)

    def add(self, line: str) -> None:
        """Append ``line`` and print it."""
        self.append(line)
        print(line, flush=True)


def read_rows(path: str | os.PathLike) -> list[BenchRow]:
    """The rows a script recorded in ``path`` (none if it does not exist)."""
    try:
        with open(path) as f:
            return [BenchRow.from_json(line) for line in f if line.strip()]
    except FileNotFoundError:
        return []


def _ratio(numerator: float, denominator: float) -> float:
    return numerator / denominator if denominator else math.inf
