"""Helpers shared by the plant modules: argument checks, sensor models and the u_scale rule."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from lqbench.envs.problem import LQProblem, ProblemError
from lqbench.lq.equations import dare_gain
from lqbench.lq.validation import psd_factor

#: ``u_scale`` default: this many closed-loop standard deviations of each optimal input.
U_SCALE_SIGMAS = 3.5
#: An episode is lost when the clipped LQR costs more than this many times the optimum's mean.
SAT_LOST_FACTOR = 100.0


def check_count(name: str, value: Any, plant: str, *, low: int = 1, high: int | None = None) -> int:
    """``value`` as an int in ``[low, high]``.

    Raises:
        ProblemError: Naming the argument, the valid range and the value found.
    """
    bad = isinstance(value, bool) or not isinstance(value, int | np.integer)
    if bad or value < low or (high is not None and value > high):
        valid = f"an integer >= {low}" if high is None else f"an integer in [{low}, {high}]"
        raise ProblemError(f"{name} of {plant} must be {valid}; found {value!r}")
    return int(value)


def sensors(
    measured: list[int] | NDArray[np.int64], n: int, noise_std: float | NDArray[np.float64]
) -> dict[str, NDArray[np.float64]]:
    """``C`` and ``V`` of sensors that measure some states with white noise.

    Args:
        measured: Indices of the measured states (p of them).
        n: Number of states.
        noise_std: Standard deviation of each sensor's noise (scalar or (p,)), in the states' units.

    Returns:
        ``{"C": (p, n) selection matrix, "V": (p, p) diagonal noise covariance}``.
    """
    idx = np.asarray(measured, dtype=np.int64)
    std = np.broadcast_to(np.asarray(noise_std, dtype=np.float64), idx.shape)
    return {"C": np.eye(n)[idx], "V": np.diag(std**2)}


def closed_loop_input_std(problem: LQProblem, *, over_episode: str = "max") -> NDArray[np.float64]:
    r"""Root-mean-square size of each input of the optimal policy: its worst step, or the episode's.

    Under ``u = -K x`` with the infinite-horizon gain, ``x_k ~ N(mu_k, S_k)`` with
    ``mu_{k+1} = A_K mu_k``, ``S_{k+1} = A_K S_k A_K' + W`` from ``(x0_mean, x0_cov)``; the
    per-step mean square of input i is ``s_ik = diag(K (S_k + mu_k mu_k') K')_i``; the value
    returned is ``sqrt(max_k s_ik)`` (``over_episode="max"``) or ``sqrt(mean_k s_ik)``
    (``"mean"``), in physical input units.

    Returns:
        (m,) array.
    """
    pb = problem
    K = dare_gain(pb.terminal_weight, pb.A, pb.B, pb.R, pb.N) if pb.infinite_horizon else None
    if K is None:  # finite task: the stationary gain still describes the nominal regime
        K = dare_gain(problem.replace(Qf="infinite").terminal_weight, pb.A, pb.B, pb.R, pb.N)
    A_K = pb.A - pb.B @ K
    S = pb.x0_cov + np.outer(pb.x0_mean, pb.x0_mean)
    mean_square = np.empty((pb.horizon, pb.m))
    for k in range(pb.horizon):
        mean_square[k] = np.einsum("ij,jk,ik->i", K, S, K)
        S = A_K @ S @ A_K.T + pb.W
    if over_episode == "max":
        return np.sqrt(mean_square.max(axis=0))
    if over_episode == "mean":
        return np.sqrt(mean_square.mean(axis=0))
    raise ValueError(f"over_episode must be 'max' or 'mean'; found {over_episode!r}")


def clipped_lqr_costs(
    problem: LQProblem, boxes: list[NDArray[np.float64]], *, episodes: int, seed: int
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.int64]]:
    """Episode costs of the infinite-horizon LQR, unclipped and clipped to each box.

    All policies run on the same ``episodes`` draws of ``x0`` and the process noise, from one
    generator seeded ``seed`` (design episodes, independent of the env's streams), over the
    problem's horizon with its terminal weight.

    Returns:
        ``(J_optimal, J_clipped, clipped_steps)``: ``(episodes,)`` costs of ``u = -K x``,
        ``(len(boxes), episodes)`` costs of ``u = clip(-K x, -box, box)`` (a trajectory that
        overflows costs ``inf``) and the number of steps of each clipped episode on which some
        input was at the box.
    """
    pb = problem
    K = dare_gain(pb.terminal_weight, pb.A, pb.B, pb.R, pb.N)
    rng = np.random.default_rng(seed)
    x0 = pb.x0_mean + rng.standard_normal((episodes, pb.n)) @ psd_factor(pb.x0_cov).T
    w = rng.standard_normal((pb.horizon, episodes, pb.n)) @ psd_factor(pb.W).T
    # one batch: row block 0 unclipped (box inf), then one block per box
    lim = np.concatenate(
        [np.full((episodes, pb.m), np.inf)] + [np.broadcast_to(b, (episodes, pb.m)) for b in boxes]
    )
    x = np.tile(x0, (len(boxes) + 1, 1))
    J = np.zeros(len(x))
    clipped = np.zeros(len(x), dtype=np.int64)
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(pb.horizon):
            u_free = -x @ K.T
            u = np.clip(u_free, -lim, lim)
            clipped += np.any(u != u_free, axis=1)
            J += np.einsum("ij,jk,ik->i", x, pb.Q, x) + np.einsum("ij,jk,ik->i", u, pb.R, u)
            J += 2.0 * np.einsum("ij,jk,ik->i", x, pb.N, u)
            x = x @ pb.A.T + u @ pb.B.T + np.tile(w[k], (len(boxes) + 1, 1))
        J += np.einsum("ij,jk,ik->i", x, pb.terminal_weight, x)
    J = np.where(np.isnan(J), np.inf, J).reshape(len(boxes) + 1, episodes)
    return J[0], J[1:], clipped.reshape(len(boxes) + 1, episodes)[1:]


def lost_episodes(J: NDArray[np.float64], optimal: float) -> NDArray[np.bool_]:
    """Which episodes lost the plant: cost ``J`` above ``SAT_LOST_FACTOR`` times the optimal
    expected cost ``optimal`` (``E[J*]``, or the unclipped optimum's mean over the same
    episodes), or not finite."""
    return ~(J <= SAT_LOST_FACTOR * optimal)


def saturated_box(problem: LQProblem, multiple: float) -> NDArray[np.float64]:
    """``multiple`` episode-RMS sizes of each optimal input: the saturated variant's input box.

    The RMS sizes are ``closed_loop_input_std(problem, over_episode="mean")``; an input the
    optimum never uses gets a box of ``multiple``.
    """
    rms = closed_loop_input_std(problem, over_episode="mean")
    return multiple * np.where(rms > 0, rms, 1.0)


def with_nominal_u_scale(problem: LQProblem, u_scale: Any = None) -> LQProblem:
    """The problem with ``u_scale`` set: as given, or by the catalogue's rule.

    The rule: ``u_scale_i = U_SCALE_SIGMAS * closed_loop_input_std(problem)_i`` rounded up to two
    significant digits, so that each optimal input is Gaussian with at most
    ``1 / U_SCALE_SIGMAS`` of the box half-width as standard deviation at every step (outside the
    box with probability at most 0.05% per input and step). An input whose optimal value is
    always 0 keeps ``u_scale = 1``.
    """
    if u_scale is not None:
        return problem.replace(u_scale=u_scale)
    scale = U_SCALE_SIGMAS * closed_loop_input_std(problem)
    if not np.all(scale > 0):  # an input the optimum never uses keeps unit scale
        scale = np.where(scale > 0, scale, 1.0)
    digits = 10.0 ** (np.floor(np.log10(scale)) - 1)
    return problem.replace(u_scale=np.ceil(scale / digits) * digits)


#: Physical quantities a plant divides by or takes roots of: they must be > 0.
POSITIVE_ARGUMENTS = frozenset(
    {
        "dt",
        "mass",
        "cart_mass",
        "pole_mass",
        "half_length",
        "inertia",
        "stiffness",
        "floor_mass",
        "spectral_radius",
    }
)


def check_plant_arguments(plant: str, factory: Any, kwargs: dict[str, Any]) -> None:
    """Check the real-valued arguments of a plant function before it builds its model.

    Every argument whose default is a float (or a tuple of floats) must be a finite real
    number (or a tuple of them, of the default's length); the physical quantities of
    ``POSITIVE_ARGUMENTS`` must be > 0, and weights, costs, noise levels and damping >= 0.
    Integer and boolean arguments are left to the plant function and ``LQProblem``.

    Raises:
        ProblemError: Naming the plant, the argument, what was expected and what was found.
    """
    import inspect

    defaults = {
        k: p.default
        for k, p in inspect.signature(factory).parameters.items()
        if p.default is not inspect.Parameter.empty
    }
    for name, value in kwargs.items():
        default = defaults.get(name)
        if isinstance(default, bool) or not isinstance(default, float | tuple):
            continue
        if isinstance(default, tuple):
            ok = isinstance(value, list | tuple) and len(value) == len(default)
            values = list(value) if ok else []
            want = f"{len(default)} finite numbers"
        else:
            ok, values, want = True, [value], "a finite number"
        ok = ok and all(
            not isinstance(v, bool)
            and isinstance(v, int | float | np.integer | np.floating)
            and np.isfinite(v)
            for v in values
        )
        if not ok:
            raise ProblemError(f"{name} of {plant} must be {want}; found {value!r}")
        if name in POSITIVE_ARGUMENTS and not all(v > 0 for v in values):
            raise ProblemError(f"{name} of {plant} must be a finite number > 0; found {value!r}")
        nonnegative = ("weight", "noise", "cost", "damping")
        if any(word in name for word in nonnegative) and not all(v >= 0 for v in values):
            raise ProblemError(f"{name} of {plant} must be a finite number >= 0; found {value!r}")
