"""The reference of a constrained task: the best constrained baseline on the same episodes.

On a ``"bound"`` task (input box, state constraints) the Riccati ``E[J*]`` is only a lower
bound on what an admissible policy can cost. Regret is then measured against the best
model-based method the config ran on that task: the one with the lowest mean cost over the
evaluation episodes, which every method runs with the same seeds, so the comparison stays
paired episode by episode. On the noise-free ``-Det`` tasks that is ``ConstrainedLQR`` (the
certified infinite-horizon constrained optimum) wherever the config runs it; on noisy tasks
it is usually MPC with a long horizon. The report keeps the Riccati bound beside it and shows
the gap between them.
"""

from __future__ import annotations

import functools
import json
from dataclasses import replace
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from lqbench.experiments.evaluation import mean_interval

#: Columns of ``reference_table``.
REFERENCE_COLUMNS = [
    "env",
    "reference",
    "E[J_ref]",
    "ref low",
    "ref high",
    "E[J*]",
    "gap",
    "relative gap",
    "gap low",
    "gap high",
    "candidates",
    "ROA x0 share",
    "ROA x0 low",
    "ROA x0 high",
]


def best_baselines(store, bound: set[str]) -> pd.DataFrame:
    """The best baseline of each ``bound`` env: among its model-based methods whose every seed
    finished and whose episodes cover the env's evaluation seeds, the lowest mean ``J``.

    A baseline's cost per episode is averaged over its seeds (a controller does not depend
    on the training seed, so they agree). ``E[J_ref]`` is the reference's mean cost with its
    95 % t-interval over the episodes. ``gap`` estimates ``E[J_ref] - E[J*]`` (``E[J*]``
    the Riccati lower bound) paired episode by episode: the mean of ``J_ref - J*`` with
    ``J*`` the unconstrained LQR's cost of the same episode (``unconstrained_costs``), and
    ``gap low``/``gap high`` its 95 % t-interval, relative to ``E[J*]`` like ``relative gap
    = gap / E[J*]``. Where that episode cost is not available the gap is ``E[J_ref] -
    E[J*]`` without an interval. ``candidates``: how many baselines competed; ``ROA x0
    share``: the initial states the clipped LQR certainly recovers (``attraction_share``).
    An env with no finite candidate has no row (its regret stays against the stored
    reference policy).

    Args:
        store: A ``RunStore`` (``lqbench.experiments.tables.collect``).
        bound: The env labels whose task is a bound (``envs_of_reference(labels, "bound")``).
    """
    rows = []
    runs, episodes = store.runs, store.episodes
    for env in sorted(bound):
        env_runs = runs[(runs["env"] == env) & ~runs["learned"].astype(bool)]
        env_episodes = episodes[episodes["env"] == env] if len(episodes) else episodes
        if not len(env_runs) or not len(env_episodes):
            continue
        wanted = set(env_episodes["episode_seed"])
        best: tuple[float, str, pd.Series] | None = None
        candidates = 0
        for method, method_runs in env_runs.groupby("method", sort=True):
            if (method_runs["status"] != "ok").any():
                continue
            g = env_episodes[env_episodes["method"] == method]
            per_episode = g.groupby("episode_seed")["J"].mean()
            if set(per_episode.index) != wanted or not np.all(np.isfinite(per_episode)):
                continue
            candidates += 1
            mean = float(per_episode.mean())
            if best is None or mean < best[0]:
                best = (mean, str(method), per_episode)
        if best is None:
            continue
        mean, method, per_episode = best
        _, low, high = mean_interval(per_episode.to_numpy())
        optimal = float(runs.loc[runs["env"] == env, "optimal_cost"].dropna().iloc[0])
        bound_costs = unconstrained_costs(env, per_episode.index.to_numpy())
        if bound_costs is None:
            gap, gap_low, gap_high = mean - optimal, np.nan, np.nan
        else:
            gap, gap_low, gap_high = mean_interval(per_episode.to_numpy() - bound_costs)
        rows.append(
            {
                "env": env,
                "reference": method,
                "E[J_ref]": mean,
                "ref low": low,
                "ref high": high,
                "E[J*]": optimal,
                "gap": gap,
                "relative gap": gap / optimal,
                "gap low": gap_low / optimal,
                "gap high": gap_high / optimal,
                "candidates": candidates,
                **attraction_share(env),
                "_costs": per_episode,
            }
        )
    table = pd.DataFrame(rows, columns=[*REFERENCE_COLUMNS, "_costs"])
    return table


def unconstrained_costs(env: str, seeds: NDArray[np.int64]) -> NDArray[np.float64] | None:
    """Episode costs of the Riccati-optimal LQR on the task without its constraints, one per
    episode seed: the same plant, cost, initial-state distribution and noise (a seed draws
    the same ``x0`` and noise whatever the actions and the input box), without the input box,
    the state set and its penalty. Their expectation is the Riccati bound ``E[J*]``, and each
    is paired with the constrained task's episode of that seed. None where the env is not a
    fully observed linear task with its problem (or no longer builds). Computed once per
    env and seeds (a report asks for each twice), returned read-only."""
    return _unconstrained_costs(env, tuple(int(s) for s in seeds))


@functools.lru_cache(maxsize=128)
def _unconstrained_costs(env: str, seeds: tuple[int, ...]) -> NDArray[np.float64] | None:
    from lqbench.controllers import LQR
    from lqbench.envs import LinearQuadraticEnv
    from lqbench.experiments.evaluation import episode_costs

    base = _task_env(env)
    if base is None or type(base) is not LinearQuadraticEnv:
        return None
    if base.model != "given" or base.observe != "state":
        return None
    free = base.problem.replace(saturate=False, constraints=None)
    options = {"observe": base.observe, "time_aware": base.time_aware}
    policy = LQR.from_problem(free, time_aware=base.time_aware)
    costs = episode_costs(policy, lambda: LinearQuadraticEnv(free, **options), list(seeds))
    costs.setflags(write=False)
    return costs


def _task_env(env: str) -> Any:
    """The unwrapped env of a store's env label (``"id"`` or ``"id {kwargs json}"``); None
    where it no longer builds."""
    import gymnasium as gym

    env_id, _, kwargs = env.partition(" ")
    try:
        return gym.make(env_id, **(json.loads(kwargs) if kwargs else {})).unwrapped
    except (ValueError, TypeError, ImportError, gym.error.Error):
        return None


def attraction_share(env: str) -> dict[str, float]:
    """The share of the task's initial-state distribution inside ``SaturatedLQR``'s
    region-of-attraction ellipsoid (``SaturatedLQR.region_of_attraction``: the clipped LQR
    certainly brings those states back, without noise), with its 95 % interval; NaN where no
    ellipsoid is computed (a finite-horizon task, an input set that is not a symmetric box,
    LMIs that fail, an env that no longer builds)."""
    from lqbench.controllers import SaturatedLQR

    nothing = {"ROA x0 share": np.nan, "ROA x0 low": np.nan, "ROA x0 high": np.nan}
    base = _task_env(env)
    if base is None:
        return nothing
    try:
        region = SaturatedLQR.from_problem(base.problem).region_of_attraction(n_samples=20_000)
    except (ValueError, TypeError):
        return nothing
    low, high = region.x0_share_ci
    return {"ROA x0 share": region.x0_share, "ROA x0 low": low, "ROA x0 high": high}


def rebased(store, references: pd.DataFrame):
    """The store with the episodes of each env in ``references`` measured against its best
    baseline: ``J_optimal`` becomes the reference's cost on the same episode and ``regret =
    J - J_optimal``. The learning curves keep the stored reference (the clipped LQR, which
    runs on the curve episodes; the best baseline does not)."""
    if not len(references) or not len(store.episodes):
        return store
    episodes = store.episodes.copy()
    for env, costs in zip(references["env"], references["_costs"], strict=True):
        rows = episodes["env"] == env
        J_ref = episodes.loc[rows, "episode_seed"].map(costs).to_numpy(dtype=float)
        episodes.loc[rows, "J_optimal"] = J_ref
        episodes.loc[rows, "regret"] = episodes.loc[rows, "J"].to_numpy(dtype=float) - J_ref
    return replace(store, episodes=episodes)


def reference_table(references: pd.DataFrame) -> pd.DataFrame:
    """``best_baselines``' table without its per-episode costs (what the report writes)."""
    return references.drop(columns="_costs").reset_index(drop=True)
