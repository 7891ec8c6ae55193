"""Evaluation: episode costs on fixed seeds, paired with the optimal controller, and intervals.

Paired regret of a policy on episode seeds ``s_1..s_n`` is ``Delta_i = J_i(policy) -
J_i(reference)``, both episodes run from the same initial state and noise (the env derives them
from the seed alone). The reference is the optimal controller of the task.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
import scipy.stats
from gymnasium.vector import AutoresetMode
from numpy.typing import NDArray

#: A state is counted as violating its task's state set when ``info["state_violation"]`` (the
#: distance outside the set's farthest facet, unit normals) exceeds this. MPC solves to about
#: 1e-8; an admissible plan's own states are then inside to that, not counted.
VIOLATION_TOL = 1e-6


def episode_costs(
    policy: Any,
    make_env: Callable[[], gym.Env],
    seeds: Sequence[int],
    *,
    violations: dict[str, NDArray[np.int64]] | None = None,
) -> NDArray[np.float64]:
    """Episode costs ``J = sum_k c_k + x_T' Qf x_T`` of a policy, one episode per seed.

    All episodes run side by side and the policy is queried on the batch of observations
    (``predict(obs, state, episode_start, deterministic=True)``, SB3's protocol: one forward
    pass per step for all episodes). Where ``make_env`` has a ``native_vector_env(num_envs)``
    that returns one (``EnvFactory`` on a task with a natively batched vector env), the
    episodes step in it, one numpy update for all of them; otherwise each in its own env. The
    two give the same costs to the last digit (the vector env is bit-identical to the single
    env). ``J`` is summed from ``info["cost"]`` and ``info["terminal_cost"]``, never from
    rewards. An episode whose state, cost or action stops being finite is *diverged*: its
    ``J`` is ``inf`` (counted, never dropped or capped).

    Args:
        policy: Anything with SB3's ``predict`` signature.
        make_env: Factory of a fresh env.
        seeds: Episode seeds; episode i resets with ``seed=seeds[i]``.
        violations: A dict to fill, on a task with a state set (``info["state_violation"]``),
            with ``"violation_steps"`` (steps of each episode whose pre-step state is outside
            the set by more than ``VIOLATION_TOL``) and ``"steps"`` (steps each episode ran);
            left empty on a task without one.

    Returns:
        ``J`` per episode, shape ``(len(seeds),)``.
    """
    native = getattr(make_env, "native_vector_env", None)
    venv = native(len(seeds)) if callable(native) and len(seeds) else None
    episodes = _Episodes(len(seeds))
    with np.errstate(over="ignore", invalid="ignore"):
        if venv is None:
            _run_single(policy, [make_env() for _ in seeds], seeds, episodes)
        else:
            _run_batched(policy, venv, seeds, episodes)
    if violations is not None and episodes.has_state_set:
        violations.update(violation_steps=episodes.violating, steps=episodes.steps)
    return episodes.J


class _Episodes:
    """The running totals of a batch of evaluation episodes."""

    def __init__(self, count: int):
        self.J = np.zeros(count)
        self.steps = np.zeros(count, dtype=np.int64)
        self.violating = np.zeros(count, dtype=np.int64)
        self.done = np.zeros(count, dtype=bool)
        self.has_state_set = False

    def diverged_actions(self, actions: NDArray) -> NDArray[np.bool_]:
        """Marks the running episodes whose action is not finite (an exploding state) as
        diverged; returns them."""
        bad = ~self.done & ~np.all(np.isfinite(actions.reshape(len(self.J), -1)), axis=1)
        self.J[bad], self.done[bad] = np.inf, True
        return bad

    def record(
        self, i: int, cost: float, violation: float | None, end: bool, terminal: float
    ) -> None:
        """Episode ``i`` took a step costing ``cost``; ``end``: it ended, charged ``terminal``."""
        self.J[i] += cost
        self.steps[i] += 1
        if violation is not None:
            self.has_state_set = True
            self.violating[i] += violation > VIOLATION_TOL
        if end:
            self.J[i] += terminal
            self.done[i] = True

    def check(self, i: int, observation: NDArray) -> None:
        if not (np.isfinite(self.J[i]) and np.all(np.isfinite(observation))):
            self.J[i], self.done[i] = np.inf, True


def _run_single(policy: Any, envs: list, seeds: Sequence[int], ep: _Episodes) -> None:
    obs = np.stack([env.reset(seed=int(s))[0] for env, s in zip(envs, seeds, strict=True)])
    state, episode_start = None, np.ones(len(seeds), dtype=bool)
    while not ep.done.all():
        actions, state = policy.predict(
            obs, state=state, episode_start=episode_start, deterministic=True
        )
        episode_start = np.zeros(len(seeds), dtype=bool)
        obs[ep.diverged_actions(actions)] = 0.0
        for i in np.flatnonzero(~ep.done):
            o, _, terminated, truncated, info = envs[i].step(actions[i])
            end = terminated or truncated
            ep.record(
                i, info["cost"], info.get("state_violation"), end,
                info["terminal_cost"] if end else 0.0,
            )  # fmt: skip
            ep.check(i, o)
            obs[i] = o if not ep.done[i] else 0.0
    for env in envs:
        env.close()


def _run_batched(policy: Any, venv: Any, seeds: Sequence[int], ep: _Episodes) -> None:
    """The episodes in one native vector env. Where it can autoreset ``DISABLED`` (the MuJoCo
    one), an env whose episode ended is left alone, so the physics runs for the episodes still
    running only; else (``NEXT_STEP``) an env that ended is reset by its next step, whose
    output is ignored, as are its later ones."""
    native = venv.unwrapped
    if AutoresetMode.DISABLED in native.metadata.get("autoreset_modes", ()):
        native.autoreset_mode = AutoresetMode.DISABLED
        native.metadata = {**native.metadata, "autoreset_mode": AutoresetMode.DISABLED}
    obs, _ = venv.reset(seed=[int(s) for s in seeds])
    state, episode_start = None, np.ones(len(seeds), dtype=bool)
    while not ep.done.all():
        actions, state = policy.predict(
            obs, state=state, episode_start=episode_start, deterministic=True
        )
        episode_start = np.zeros(len(seeds), dtype=bool)
        ep.diverged_actions(actions)
        running = ~ep.done
        step_actions = np.where(running[:, None], actions.reshape(len(seeds), -1), 0.0)
        o, _, terminated, truncated, info = venv.step(step_actions.astype(actions.dtype))
        end = running & (terminated | truncated)
        ep.J[running] += info["cost"][running]
        ep.steps[running] += 1
        violation = info.get("state_violation")
        if violation is not None:
            ep.has_state_set = True
            ep.violating[running] += violation[running] > VIOLATION_TOL
        if end.any():
            ep.J[end] += info["terminal_cost"][end]
            ep.done[end] = True
        finite = np.isfinite(ep.J) & np.all(np.isfinite(o), axis=1)
        ep.J[running & ~finite], ep.done[running & ~finite] = np.inf, True
        obs = np.where(ep.done[:, None], 0.0, o).astype(o.dtype)
    venv.close()


def reference_policy(env: gym.Env) -> Any:
    """The policy that regret is measured against, as the task's ``PlantRecord`` says: its
    ``reference_policy`` when it names one; otherwise the Riccati-optimal ``LQR`` when the env
    observes the state and the ``LQG`` policy (time-varying Kalman filter from the
    initial-state distribution) when it observes outputs, designed on the task's problem
    also where the task hides its model from controllers. That is the exact optimum on an
    ``"exact"`` task, the clipped Riccati policy on a ``"bound"`` task (whose ``E[J*]`` is only a
    lower bound) and the design on the linear twin on a ``"linearised"`` one."""
    from lqbench.controllers import LQG, LQR, env_setup
    from lqbench.envs.registration import env_record

    record = env_record(env)
    if record is not None and record.reference_policy is not None:
        return record.reference_policy(env)
    _, observe, time_aware = env_setup(env)
    problem = env.unwrapped.problem  # the reference knows the model, hidden from controllers or not
    cls = LQR if observe == "state" else LQG
    return cls(problem, observe=observe, time_aware=time_aware)


def exact_cost(policy: Any, problem: Any) -> float | None:
    """The exact expected episode cost a policy states for a task, None if it states none.

    A controller states its own closed form (``Controller.exact_cost``: linear state
    feedback, certainty-equivalence output feedback, None where no closed form exists); a
    policy without an ``exact_cost`` method (a learned one) states none.

    Args:
        policy: Anything with SB3's ``predict``.
        problem: The ``LQProblem`` of the task it runs on.
    """
    stated = getattr(policy, "exact_cost", None)
    return stated(problem) if callable(stated) else None


def exact_regret(cost: float | None, optimal: float, reference: str) -> float | None:
    """Exact regret ``E[J] - E[J*]`` from a stated exact cost, where it means what the paired
    regret estimates: on an ``"exact"`` task (``lqbench.envs.reference_kind``).

    None without a stated cost, and on ``"bound"`` tasks (``E[J*]`` is only a lower bound and
    paired regret is measured against the clipped Riccati policy, whose cost has no closed
    form) and ``"linearised"`` ones (the closed form holds on the linear twin only).

    Args:
        cost: The policy's exact cost (``exact_cost``) or None.
        optimal: ``optimal_cost(problem)``.
        reference: The task's reference kind.
    """
    if cost is None or reference != "exact":
        return None
    return cost - optimal


def steps_to_reach(
    steps: NDArray[np.int64], relative_regret: NDArray[np.float64], threshold: float
) -> int | None:
    """Environment steps after which a learning curve stays at or below ``threshold``.

    The first evaluation step from which the mean relative regret is ``<= threshold`` at every
    later evaluation point too; None (not reached) if the last point is above it (a diverged
    point, ``inf``, is above every threshold).

    Args:
        steps: Evaluation steps, increasing, shape (k,).
        relative_regret: Mean relative regret at each step, shape (k,).
        threshold: E.g. 0.1 for 10 %.
    """
    above = ~(np.asarray(relative_regret, dtype=np.float64) <= threshold)
    if above.size == 0 or above[-1]:
        return None
    last_above = np.flatnonzero(above)
    first = 0 if last_above.size == 0 else int(last_above[-1]) + 1
    return int(np.asarray(steps)[first])


def mean_interval(x: NDArray[np.float64], level: float = 0.95) -> tuple[float, float, float]:
    """Sample mean and its two-sided Student-t confidence interval.

    ``mean +- t_{(1+level)/2, n-1} * s / sqrt(n)`` with ``s`` the sample standard deviation.

    Returns:
        ``(mean, low, high)``; the bounds are NaN with fewer than two values or when a value is
        not finite (a diverged episode makes the mean ``inf``, and no interval is meaningful).
    """
    x = np.asarray(x, dtype=np.float64)
    mean = float(np.mean(x))
    if x.size < 2 or not np.all(np.isfinite(x)):
        return mean, float("nan"), float("nan")
    t = float(scipy.stats.t.ppf(0.5 + level / 2, x.size - 1))
    half = t * float(np.std(x, ddof=1)) / np.sqrt(x.size)
    return mean, mean - half, mean + half
