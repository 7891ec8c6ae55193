"""The ``lqbench`` command line."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from lqbench.experiments.config import ConfigError


def _run(args: argparse.Namespace) -> int:
    from lqbench.experiments.config import load_config
    from lqbench.experiments.report import write_report
    from lqbench.experiments.runner import run_sweep

    cfg = load_config(args.config)
    runs = run_sweep(cfg, Path(args.runs_dir))
    out = Path(args.report_dir) if args.report_dir else Path("reports") / cfg.name
    print(f"report: {write_report(runs, out)}")
    return 0


def _report(args: argparse.Namespace) -> int:
    from lqbench.experiments.report import write_report

    runs = Path(args.runs_dir)
    out = Path(args.out) if args.out else Path("reports") / runs.name
    print(f"report: {write_report(runs, out)}")
    return 0


def _list_envs(args: argparse.Namespace) -> int:
    import gymnasium as gym

    from lqbench.controllers import optimal_cost
    from lqbench.envs import env_ids

    print(f"{'id':40s} {'n':>3s} {'m':>3s} {'p':>3s} {'horizon':>8s} {'dt':>6s} {'E[J*]':>10s}")
    for env_id in env_ids():
        pb = gym.make(env_id).unwrapped.problem
        horizon = f"{pb.horizon}{'' if pb.infinite_horizon else ' (fin)'}"
        print(
            f"{env_id:40s} {pb.n:3d} {pb.m:3d} {pb.p:3d} {horizon:>8s} {pb.dt:6.3g} "
            f"{optimal_cost(pb):10.4g}"
        )
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="lqbench",
        description="Benchmark learned control policies against exact linear-quadratic optima.",
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="log every run")
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="train, evaluate and report every run of a config")
    run.add_argument("config", help="YAML experiment config, e.g. configs/quick.yaml")
    run.add_argument("--runs-dir", default="runs", help="run store root (default: runs)")
    run.add_argument("--report-dir", help="report folder (default: reports/<config name>)")
    run.set_defaults(func=_run)

    report = sub.add_parser("report", help="write report.md from a run store")
    report.add_argument("runs_dir", help="folder of one config's runs, e.g. runs/quick")
    report.add_argument("--out", help="report folder (default: reports/<runs folder name>)")
    report.set_defaults(func=_report)

    list_envs = sub.add_parser("list-envs", help="print every registered env id with its sizes")
    list_envs.set_defaults(func=_list_envs)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``lqbench`` console script; returns the exit code."""
    args = build_parser().parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(message)s"
    )
    try:
        return args.func(args)
    except ConfigError as exc:
        print(f"lqbench: config error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
