"""The ``lqbench`` command line.

``lqbench run CONFIG`` is the whole pipeline (train, evaluate, report); ``train`` and
``evaluate`` run one stage for all or some runs of a config; ``report`` rebuilds a report from
a run store; ``tune`` tunes every learned method with the config's tuning budget and writes
their tuned files; ``list-envs`` prints the registered tasks; ``bench`` runs
``benchmarks/bench_*.py``. A run store is a directory or an fsspec URI
(``lqbench.experiments.uri_store``).
Exit codes: 0 success, 1 failure (runs that failed, with or without this call, or runs left
untrained), 2 bad config or arguments. A failing run does not stop a sweep: the other runs
and the report are done first, then the command names the failed runs and exits 1.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import sys
from pathlib import Path

log = logging.getLogger("lqbench")


def _select(args: argparse.Namespace):
    """The config and the runs selected by ``--env``, ``--method`` and ``--seed``."""
    from lqbench.experiments.config import expand_runs, load_config
    from lqbench.experiments.specs import ConfigError, closest
    from lqbench.experiments.tuned import tuned_learners, untuned_learners

    cfg = load_config(args.config)
    runs = expand_runs(cfg)
    waiting = untuned_learners(cfg)
    if waiting and not args.method:  # named ones are refused by run_sweep
        log.warning(
            "%s: leaving out %s: no tuned file yet, while %s have one (equal tuning runs a "
            "learned method only once `lqbench tune %s` has written its file)",
            args.config, waiting, tuned_learners(cfg),
            args.config,
        )  # fmt: skip
        runs = [r for r in runs if r.method.key not in waiting]
    for option, values, valid, of in (
        ("--env", args.env, list(dict.fromkeys(e.id for e in cfg.envs)), lambda r: r.env.id),
        ("--method", args.method, [m.key for m in cfg.methods], lambda r: r.method.key),
        ("--seed", args.seed, list(cfg.seeds), lambda r: r.seed),
    ):
        if not values:
            continue
        for value in values:
            if value not in valid:
                raise ConfigError(
                    f"{args.config}: {option} {value!r} is not in the config"
                    f"{closest(str(value), [str(v) for v in valid])} (valid: {valid})"
                )
        runs = [r for r in runs if of(r) in values]
    return cfg, runs


def _sweep(args: argparse.Namespace, stage: str) -> int:
    from lqbench.experiments.runner import FAILED_ACTIONS, run_sweep
    from lqbench.experiments.store import FAILED_FILE
    from lqbench.experiments.uri_store import LocalCopy, is_uri

    cfg, runs = _select(args)
    results = run_sweep(
        cfg,
        args.runs_dir if is_uri(args.runs_dir) else Path(args.runs_dir),
        jobs=args.jobs,
        stage=stage,
        runs=runs,
        retry_failed=args.retry_failed,
        backend=args.backend,
        address=args.address,
    )
    counts: dict[str, int] = {}
    for r in results:
        counts[r.action] = counts.get(r.action, 0) + 1
    studies = stage == "all" and not (args.env or args.method or args.seed)
    report = stage == "all" and not args.no_report
    # a URI store's studies and report work in a local copy of the config's runs
    copy = LocalCopy(args.runs_dir, cfg.name, "--runs-dir")
    with copy if studies or report else contextlib.nullcontext():
        if studies:
            from lqbench.experiments.online import ONLINE_DIR, run_online
            from lqbench.experiments.robustness import ROBUSTNESS_DIR, run_robustness

            for study, run in (("online", run_online), ("robustness", run_robustness)):
                for name, action in run(cfg, copy.root):
                    counts[f"{study} {action}"] = counts.get(f"{study} {action}", 0) + 1
                    if action == "failed":
                        log.error("%s: failed (its record holds the exception)", name)
            copy.push((ONLINE_DIR, ROBUSTNESS_DIR))
        log.info("%s: %s", cfg.name, ", ".join(f"{n} {a}" for a, n in sorted(counts.items())))
        if report:
            from lqbench.experiments.report import write_report

            out = Path(args.report_dir) if args.report_dir else Path("reports") / cfg.name
            readme = Path(args.readme) if args.readme else None
            source = f"{args.runs_dir.rstrip('/')}/{cfg.name}" if copy.uri else None
            written = write_report(copy.root / cfg.name, out, Path(args.config), readme, source)
            print(f"report: {written}")
    failed = [r for r in results if r.action in FAILED_ACTIONS]
    if failed:
        log.error(
            "%d of %d runs failed (each run's %s holds the exception and its traceback; "
            "`--retry-failed` reruns them): %s",
            len(failed),
            len(results),
            FAILED_FILE,
            ", ".join(r.run for r in failed),
        )
        return 1
    studies_failed = counts.get("online failed") or counts.get("robustness failed")
    return 1 if counts.get("untrained") or studies_failed else 0


#: Values of ``--backend`` (``lqbench.experiments.runner.BACKENDS``, not imported at parse
#: time).
BACKENDS = ("local", "ray")

README_HELP = (
    "also write the report's summary table into this file, between its lines "
    "'<!-- summary:start -->' and '<!-- summary:end -->' (e.g. README.md)"
)


def _readme_problem(readme: str | None) -> str | None:
    """Why ``--readme`` cannot take the summary (no such file, no markers), or None."""
    if readme is None:
        return None
    from lqbench.experiments.summary import ReadmeMarkersError, replace_summary

    try:
        replace_summary(Path(readme).read_text(), "", readme)
    except OSError as exc:
        return f"--readme {readme}: {exc.strerror}"
    except ReadmeMarkersError as exc:
        return str(exc)
    return None


def _backend_problem(args: argparse.Namespace) -> str | None:
    """Why ``--runs-dir``/``--backend``/``--address`` cannot run the sweep (a store URI that
    fsspec cannot open, an address without Ray, no ray extra with Ray), or None; checked
    before any config is read."""
    from lqbench.experiments.uri_store import StoreURIError, is_uri, open_store

    store = getattr(args, "runs_dir", None) if hasattr(args, "backend") else None  # a sweep
    try:
        if store is not None and is_uri(store):
            open_store(store, "--runs-dir")
    except StoreURIError as exc:
        return str(exc)
    backend = getattr(args, "backend", "local")
    if getattr(args, "address", None) is not None and backend != "ray":
        return f"--address: only used with --backend ray; found --backend {backend}"
    if backend != "ray":
        return None
    from lqbench.experiments.ray_backend import RayNotInstalledError, import_ray

    try:
        import_ray()  # the sweep imports it next anyway
    except RayNotInstalledError as exc:
        return str(exc)
    return None


def _run(args: argparse.Namespace) -> int:
    problem = None if args.no_report else _readme_problem(args.readme)
    if problem is not None:  # before hours of training, not after
        print(f"lqbench: run: {problem}", file=sys.stderr)
        return 2
    return _sweep(args, "all")


def _train(args: argparse.Namespace) -> int:
    return _sweep(args, "train")


def _evaluate(args: argparse.Namespace) -> int:
    return _sweep(args, "evaluate")


def _report(args: argparse.Namespace) -> int:
    from lqbench.experiments.report import NoFinishedRunsError, write_report
    from lqbench.experiments.uri_store import LocalCopy, StoreURIError, folder_problem, is_uri

    uri = is_uri(args.runs_dir)
    runs = Path(args.runs_dir)
    try:
        what = folder_problem(args.runs_dir) if uri else None
    except StoreURIError as exc:
        print(f"lqbench: report: {exc}", file=sys.stderr)
        return 2
    if not uri and not runs.is_dir():
        what = "is not a folder" if runs.exists() else "does not exist"
    if what is not None:
        print(
            f"lqbench: report: run store {args.runs_dir} {what} (expected the folder of one "
            "config's runs, e.g. runs/quick)",
            file=sys.stderr,
        )
        return 2
    store, _, name = args.runs_dir.rstrip("/").rpartition("/") if uri else ("", "", runs.name)
    out = Path(args.out) if args.out else Path("reports") / name
    config = Path(args.config) if args.config else None
    problem = _readme_problem(args.readme)
    if problem is not None:
        print(f"lqbench: report: {problem}", file=sys.stderr)
        return 2
    readme = Path(args.readme) if args.readme else None
    try:
        if uri:  # a local copy of the runs, without their models
            with LocalCopy(store, name, "runs_dir") as copy:
                report = write_report(copy.root / name, out, config, readme, args.runs_dir)
        else:
            report = write_report(runs, out, config, readme)
    except NoFinishedRunsError as exc:
        print(f"lqbench: report: {exc}", file=sys.stderr)
        return 2
    print(f"report: {report}")
    if readme is not None:
        print(f"summary: {readme}")
    return 0


def _tune(args: argparse.Namespace) -> int:
    """``lqbench tune``: exit 1 when a method got no tuned file (no counted trial of one of
    its studies completed) or a study is locked by another process."""
    from lqbench.experiments.config import load_config
    from lqbench.experiments.locks import LockedRunError
    from lqbench.experiments.tuning import tune_config

    cfg = load_config(args.config, tuned=False)  # the tuned files may not exist yet
    try:
        results = tune_config(
            cfg,
            args.config,
            learners=args.learner or (),
            trials=args.trials,
            storage=args.storage,
            out=Path(args.out) if args.out else None,
            jobs=args.jobs,
            backend=args.backend,
            address=args.address,
        )
    except LockedRunError as exc:
        print(f"lqbench: tune: a study is being tuned by another process: {exc}", file=sys.stderr)
        return 1
    status = 0
    for result in results:
        for outcome in result.outcomes:
            (log.warning if outcome.errors else log.info)("%s", outcome.summary(result.method.key))
        if result.path is None:
            log.error("%s: no tuned file written: a study had no complete trial", result.method.key)
            status = 1
            continue
        use = os.path.relpath(result.path, Path(args.config).parent)
        print(f"{result.method.key}: {result.path} (a method uses it with `tuned: {use}`)")
    return status


def _list_envs(args: argparse.Namespace) -> int:
    from lqbench.controllers import optimal_cost
    from lqbench.envs import env_ids, plant_record
    from lqbench.experiments.protocol import (
        DEFAULT_STATE_BOUND,
        default_gamma,
        discount_floor,
        state_bound,
    )

    print(
        f"{'id':52s} {'n':>3s} {'m':>3s} {'p':>3s} {'horizon':>10s} {'dt':>6s} {'E[J*]':>10s}"
        f"  {'reference':10s} {'P(bound)':>8s} {'gamma':>6s} {'floor':>6s}"
        "  u_scale (input for action 1; clipped on -Sat)"
    )
    for env_id in env_ids(namespace=None):
        record = plant_record(env_id)
        pb = record.problem()
        horizon = f"{pb.horizon}{'' if pb.infinite_horizon else ' (fin)'}"
        scale = " ".join(f"{u:.3g}" for u in pb.u_scale)
        reach = state_bound(pb, DEFAULT_STATE_BOUND).probability
        gamma = default_gamma(pb)
        floor = discount_floor(pb, gamma)
        # on a "bound" task the unconstrained Riccati value only bounds the optimum from below
        print(
            f"{env_id:52s} {pb.n:3d} {pb.m:3d} {pb.p:3d} {horizon:>10s} {pb.dt:6.3g} "
            f"{optimal_cost(pb):10.4g}  {record.reference:10s} {reach:8.1e} {gamma:6g} "
            f"{floor:6.2%}  {scale}"
        )
    print(
        f"\nP(bound): upper bound on the chance that the optimal policy reaches the training "
        f"protocol's state bound (c = {DEFAULT_STATE_BOUND:g}) in an episode; gamma: the "
        "default discount of a learner that discounts; floor: the exact relative regret of "
        "DiscountedLQR at that gamma."
    )
    return 0


def _bench(args: argparse.Namespace) -> int:
    """``lqbench bench``: run the scripts, then write the benchmark page; the exit code is the
    largest of the scripts'."""
    import datetime
    import time

    from lqbench.experiments.bench_page import discover, machine, run_script, write_bench
    from lqbench.experiments.specs import ConfigError, closest

    scripts = discover(Path(args.dir))
    if not scripts:
        print(f"no benchmarks: {args.dir}/bench_*.py not found")
        return 0
    if args.list:
        print("\n".join(scripts))
        return 0
    quick = set(filter(None, args.quick_for.split(",")))
    for option, names in (("", args.names), ("--quick-for: ", sorted(quick))):
        for name in names:
            if name not in scripts:
                raise ConfigError(
                    f"bench: {option}unknown benchmark {name!r}{closest(name, list(scripts))} "
                    f"(available: {sorted(scripts)})"
                )
    host = machine()  # before the scripts load it
    started, start = datetime.datetime.now(datetime.UTC), time.perf_counter()
    results = []
    for name in args.names or scripts:
        print(f"== {scripts[name]}", flush=True)
        options = (["--quick"] if args.quick or name in quick else []) + (
            ["--with-report"] if args.with_report else []
        )
        results.append(run_script(name, scripts[name], options, echo=not args.quiet))
        print(f"== {name}: {results[-1].seconds:.0f} s, exit {results[-1].returncode}", flush=True)
    command = " ".join(
        ["lqbench bench", *args.names]
        + (["--quick"] if args.quick else [])
        + ([f"--quick-for {args.quick_for}"] if args.quick_for else [])
        + (["--with-report"] if args.with_report else [])
    )
    seconds = time.perf_counter() - start
    page = write_bench(results, Path(args.out), command, started, seconds, host)
    print(f"bench page: {page}")
    return max((r.returncode for r in results), default=0)


def _workers(parser: argparse.ArgumentParser, task: str, shared: str) -> None:
    """``--jobs``, ``--backend`` and ``--address``: where each ``task`` executes (``shared``:
    what the Ray workers must reach)."""
    parser.add_argument(
        "-j",
        "--jobs",
        type=int,
        default=1,
        help=f"{task}s in parallel: processes, or the CPUs of a local Ray cluster (default: 1)",
    )
    parser.add_argument(
        "--backend",
        choices=BACKENDS,
        default="local",
        help=f"where {task}s execute: 'local', this machine's processes, or 'ray', one Ray "
        f"task per {task} (needs the ray extra; {shared}) (default: local)",
    )
    parser.add_argument(
        "--address",
        help="with --backend ray: the address of a running Ray cluster ('auto': the one "
        "started on this machine); default: start a local cluster of --jobs CPUs",
    )


def _selection(parser: argparse.ArgumentParser, jobs: bool = True) -> None:
    parser.add_argument("config", help="YAML experiment config, e.g. configs/quick.yaml")
    parser.add_argument(
        "--runs-dir",
        default="runs",
        help="run store root: a directory, or a URI that fsspec opens, e.g. s3://bucket/runs "
        "(each run is staged in a local scratch copy) (default: runs)",
    )
    if jobs:
        _workers(parser, "run", "the run store must be on a shared file system, or a URI")
    parser.add_argument("--env", action="append", help="only this env id (repeatable)")
    parser.add_argument("--method", action="append", help="only this method (repeatable)")
    parser.add_argument("--seed", action="append", type=int, help="only this seed (repeatable)")
    parser.add_argument(
        "--retry-failed",
        action="store_true",
        help=(
            "rerun runs that failed with the same config, and baselines that could not be "
            "built (by default they stay failed)"
        ),
    )


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="lqbench",
        description="Benchmark learned control policies against exact linear-quadratic optima.",
    )
    verbosity = parser.add_mutually_exclusive_group()
    verbosity.add_argument("-v", "--verbose", action="store_true", help="also log skipped runs")
    verbosity.add_argument("-q", "--quiet", action="store_true", help="log warnings only")
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser(
        "run",
        help="train, evaluate and report every run of a config (the whole pipeline)",
        description="Train and evaluate every (env, method, seed) of a config that has not "
        "finished with the same resolved config, then write the report.",
    )
    _selection(run)
    run.add_argument("--report-dir", help="report folder (default: reports/<config name>)")
    run.add_argument("--no-report", action="store_true", help="do not write the report")
    run.add_argument("--readme", help=README_HELP)
    run.set_defaults(func=_run)

    train = sub.add_parser(
        "train",
        help="train the learned runs of a config (no final evaluation)",
        description="Train (model, normalisation statistics, learning curve) the learned runs "
        "of a config that have not trained with the same resolved config.",
    )
    _selection(train)
    train.set_defaults(func=_train)

    evaluate = sub.add_parser(
        "evaluate",
        help="final paired evaluation of a config's trained runs and baselines",
        description="Evaluate every selected run against the optimal controller on the "
        "evaluation seeds; learned runs must have trained (exit code 1 if some have not).",
    )
    _selection(evaluate)
    evaluate.set_defaults(func=_evaluate)

    report = sub.add_parser(
        "report",
        help="write report.md (tables as Markdown, CSV, LaTeX; PNG figures) from a run store",
        description="Write the report of one config's runs from the run store alone.",
    )
    report.add_argument(
        "runs_dir",
        help="folder of one config's runs, e.g. runs/quick or s3://bucket/runs/quick",
    )
    report.add_argument("--out", help="report folder (default: reports/<runs folder name>)")
    report.add_argument(
        "--config",
        help="the config of these runs: the tables show its runs with its current settings "
        "alone (runs of earlier settings in the store are counted, not shown), and a section "
        "says how many are still to do (and warns when the store does not hold its runs)",
    )
    report.add_argument("--readme", help=README_HELP)
    report.set_defaults(func=_report)

    tune = sub.add_parser(
        "tune",
        help="tune every learned method with the config's tuning budget (Optuna)",
        description="Tune each learned method of a config with the same budget (the config's "
        "tuning section: trials, steps per trial, seeds, envs) by Optuna's TPE sampler and "
        "median pruner; studies resume from their storage; writes one tuned file per method.",
    )
    tune.add_argument("config", help="YAML experiment config with a tuning section")
    tune.add_argument(
        "--learner",
        action="append",
        metavar="KEY",
        help="only this learned method (its key; repeatable; default: all)",
    )
    tune.add_argument("--trials", type=int, help="trials per study (default: tuning.trials)")
    tune.add_argument(
        "--storage",
        metavar="URL",
        help="sqlite file or sqlite:/// URL of the studies (default: tuning.storage, else "
        "runs/tuning/<config name>.db)",
    )
    tune.add_argument(
        "--out", metavar="DIR", help="folder of the tuned files (default: tuned/ beside CONFIG)"
    )
    _workers(tune, "trial", "the studies' storage must be on a shared file system")
    tune.set_defaults(func=_tune)

    list_envs = sub.add_parser(
        "list-envs",
        help="print every registered env id with its sizes and exact optimal cost",
        description="Print every registered lqbench env id with n, m, p, horizon, dt, E[J*].",
    )
    list_envs.set_defaults(func=_list_envs)

    bench = sub.add_parser(
        "bench",
        help="run the benchmark scripts benchmarks/bench_*.py and write the benchmark page",
        description="Run benchmark scripts (all, or those named without the bench_ prefix), "
        "then write OUT/bench.md (machine, versions, each benchmark's ratios against its "
        "anchor, targets, wall times), OUT/bench.png and each script's log in OUT/logs/.",
    )
    bench.add_argument("names", nargs="*", help="benchmarks to run (default: all)")
    bench.add_argument("--list", action="store_true", help="list the benchmarks and exit")
    bench.add_argument("--dir", default="benchmarks", help="folder (default: benchmarks)")
    bench.add_argument("--quick", action="store_true", help="every script at its --quick sizes")
    bench.add_argument(
        "--quick-for",
        metavar="NAMES",
        default="",
        help="only these scripts at their --quick sizes (comma-separated, e.g. "
        "memory,adaptive), the others at full size",
    )
    bench.add_argument(
        "--out", default="reports/bench", help="page folder (default: reports/bench)"
    )
    bench.add_argument(
        "--with-report",
        action="store_true",
        help="also time `make report` (a fresh quick.yaml run, about 10 minutes); without it "
        "the page takes the quick store's recorded run times",
    )
    bench.set_defaults(func=_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``lqbench`` console script; returns the exit code."""
    args = build_parser().parse_args(argv)  # --help and bad arguments end here, unimported
    from lqbench.experiments.specs import ConfigError

    if getattr(args, "jobs", 1) < 1:
        print(f"lqbench: --jobs: expected an integer >= 1; found {args.jobs}", file=sys.stderr)
        return 2
    problem = _backend_problem(args)
    if problem is not None:
        print(f"lqbench: {problem}", file=sys.stderr)
        return 2
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    level = logging.DEBUG if args.verbose else logging.WARNING if args.quiet else logging.INFO
    log.setLevel(level)
    handler = logging.StreamHandler()  # bound to the current stderr (tests swap it)
    handler.setFormatter(logging.Formatter("lqbench: %(message)s"))
    log.handlers = [handler]
    log.propagate = False
    try:
        return args.func(args)
    except ConfigError as exc:
        print(f"lqbench: config error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
