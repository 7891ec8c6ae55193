"""Riccati solver benchmark: lqbench against SciPy and python-control, side by side in one run.

Prints Markdown tables of wall time (best of several repeats) and relative residual, with
speed-up ratios against SciPy. Usage: ``python benchmarks/bench_riccati.py [--quick]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import scipy.linalg

from lqbench.controllers import solve_care, solve_dare, solve_dare_batched
from lqbench.experiments.bench_rows import record_time
from lqbench.lq.equations import care_residual, dare_residual


def best_time(fn, args: tuple, repeats: int, **kwargs) -> tuple[float, object]:
    """Minimum wall time of ``fn(*args, **kwargs)`` over ``repeats`` calls, and its result."""
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn(*args, **kwargs)
        best = min(best, time.perf_counter() - start)
    return best, out


def system(n: int, seed: int, *, discrete: bool):
    """A random system with some unstable modes (spectral radius 1.05, or abscissa 0.2)."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n))
    lam = np.linalg.eigvals(A)
    A = 1.05 * A / np.max(np.abs(lam)) if discrete else A - (np.max(lam.real) - 0.2) * np.eye(n)
    m = max(1, n // 4)
    return A, rng.normal(size=(n, m)), np.eye(n), np.eye(m), np.zeros((n, m))


def repeats_for(n: int) -> int:
    return 200 if n <= 4 else 30 if n <= 20 else 5 if n <= 100 else 2 if n <= 200 else 1


def dare_table(sizes: list[int]) -> None:
    import control

    print("\n### DARE: time [ms] and relative residual\n")
    print(
        "| n | SciPy | control.dlqr | lqbench auto | ratio SciPy/auto | doubling | newton "
        "| res SciPy | res auto | res newton |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        A, B, Q, R, N = system(n, n, discrete=True)
        args, r = (A, B, Q, R), repeats_for(n)
        t_sp, P_sp = best_time(scipy.linalg.solve_discrete_are, args, r)
        t_ct, _ = best_time(control.dlqr, args, r)
        t_auto, P_auto = best_time(solve_dare, args, r)
        t_dbl, _ = best_time(solve_dare, args, r, method="doubling")
        t_nw, P_nw = best_time(solve_dare, args, max(1, r // 2), method="newton")
        res = [dare_residual(P, A, B, Q, R, N) for P in (P_sp, P_auto, P_nw)]
        record_time("riccati", f"DARE n={n}", "solve_dare", t_auto, "SciPy", t_sp)
        record_time("riccati", f"DARE n={n}", "solve_dare", t_auto, "control.dlqr", t_ct)
        print(
            f"| {n} | {t_sp * 1e3:.3g} | {t_ct * 1e3:.3g} | {t_auto * 1e3:.3g} | "
            f"**{t_sp / t_auto:.1f}x** | {t_dbl * 1e3:.3g} | {t_nw * 1e3:.3g} | "
            f"{res[0]:.1e} | {res[1]:.1e} | {res[2]:.1e} |"
        )


def care_table(sizes: list[int]) -> None:
    import control

    print("\n### CARE: time [ms] and relative residual\n")
    print(
        "| n | SciPy | control.lqr | lqbench auto | ratio SciPy/auto | newton "
        "| res SciPy | res auto | res newton |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        A, B, Q, R, N = system(n, n, discrete=False)
        args, r = (A, B, Q, R), repeats_for(n)
        t_sp, P_sp = best_time(scipy.linalg.solve_continuous_are, args, r)
        t_ct, _ = best_time(control.lqr, args, r)
        t_auto, P_auto = best_time(solve_care, args, r)
        t_nw, P_nw = best_time(solve_care, args, max(1, r // 2), method="newton")
        res = [care_residual(P, A, B, Q, R, N) for P in (P_sp, P_auto, P_nw)]
        record_time("riccati", f"CARE n={n}", "solve_care", t_auto, "SciPy", t_sp)
        record_time("riccati", f"CARE n={n}", "solve_care", t_auto, "control.lqr", t_ct)
        print(
            f"| {n} | {t_sp * 1e3:.3g} | {t_ct * 1e3:.3g} | {t_auto * 1e3:.3g} | "
            f"**{t_sp / t_auto:.1f}x** | {t_nw * 1e3:.3g} | "
            f"{res[0]:.1e} | {res[1]:.1e} | {res[2]:.1e} |"
        )


def scipy_loop(A, B, Q, R):
    """The SciPy reference for a batch: one ``solve_discrete_are`` per problem."""
    return np.stack(
        [scipy.linalg.solve_discrete_are(a, b, Q, R) for a, b in zip(A, B, strict=True)]
    )


def batched_table(batch: int) -> None:
    rng = np.random.default_rng(0)
    A = rng.normal(size=(batch, 4, 4))
    A *= (1.05 / np.max(np.abs(np.linalg.eigvals(A)), axis=-1))[:, None, None]
    B = rng.normal(size=(batch, 4, 2))
    Q, R = np.eye(4), np.eye(2)
    t_loop, P_loop = best_time(scipy_loop, (A, B, Q, R), 1)
    t_batch, P_batch = best_time(solve_dare_batched, (A, B, Q, R), 3)
    diff = np.max(np.abs(P_batch - P_loop) / np.maximum(1.0, np.abs(P_loop)))
    record_time(
        "riccati", f"{batch} 4x4 DAREs", "solve_dare_batched", t_batch, "SciPy loop", t_loop
    )
    print(f"\n### {batch} batched 4x4 DAREs\n")
    print("| SciPy loop [s] | solve_dare_batched [s] | ratio | max relative difference |")
    print("|---|---|---|---|")
    print(f"| {t_loop:.3g} | {t_batch:.3g} | **{t_loop / t_batch:.0f}x** | {diff:.1e} |")


def small_spread_table(seeds: int) -> None:
    """The n = 4 ratio over several random systems (the tables above use one), since at this
    size the iteration count, hence the time, depends on the closed-loop spectrum."""
    rows = []
    for label, sp, ours, discrete in [
        ("DARE", scipy.linalg.solve_discrete_are, solve_dare, True),
        ("CARE", scipy.linalg.solve_continuous_are, solve_care, False),
    ]:
        ratios = []
        for seed in range(seeds):
            args = system(4, seed, discrete=discrete)[:4]
            ratios.append(best_time(sp, args, 100)[0] / best_time(ours, args, 100)[0])
        r = np.array(ratios)
        rows.append(f"| {label} | {np.median(r):.2f}x | {r.min():.2f}x | {r.max():.2f}x |")
    print(f"\n### n = 4 over {seeds} random systems: SciPy time / lqbench auto time\n")
    print("| equation | median | min | max |")
    print("|---|---|---|---|")
    print("\n".join(rows))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="small sizes only")
    args = parser.parse_args()
    sizes = [4, 20, 100] if args.quick else [4, 20, 100, 200, 500]
    dare_table(sizes)
    care_table(sizes)
    batched_table(1000 if args.quick else 4000)
    small_spread_table(3 if args.quick else 10)


if __name__ == "__main__":
    main()
