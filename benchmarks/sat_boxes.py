"""Recompute the saturated variant's input boxes (``SAT_MULTIPLE``) from design episodes.

Run: ``.venv/bin/python benchmarks/sat_boxes.py`` (about 10 minutes; ``--plant`` for one plant).
For every plant and every candidate multiple ``c`` of ``SAT_GRID``, the clipped LQR runs on the
box ``saturated_box(pb, c)`` over the same design episodes (``clipped_lqr_costs``) and the table
shows:

* lost: the fraction of episodes that lose the plant (``lost_episodes``: cost above
  ``SAT_LOST_FACTOR`` times the unclipped optimum's mean);
* gap: the clipped LQR's mean cost over the unclipped optimum's, minus 1 (paired, same
  episodes), over the episodes not lost;
* clipped steps / episodes: how often the box is active.

The multiple chosen is the smallest with no lost episode. The script exits with status 1 if
that differs from ``lqbench.envs.registration.SAT_MULTIPLE``.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from lqbench.envs import PLANTS, make_task
from lqbench.envs.plants import clipped_lqr_costs, lost_episodes, saturated_box
from lqbench.envs.registration import SAT_MULTIPLE

#: Candidate boxes, in episode-RMS sizes of each optimal input.
SAT_GRID = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)
EPISODES, CHUNK, SEED = 20_000, 2_000, 20_261_213


def plant_table(plant: str, episodes: int) -> tuple[float | None, list[str]]:
    pb = make_task(plant)
    boxes = [saturated_box(pb, c) for c in SAT_GRID]
    lost = np.zeros(len(boxes))
    kept_cost = np.zeros(len(boxes))
    kept_opt = np.zeros(len(boxes))
    steps = np.zeros(len(boxes))
    touched = np.zeros(len(boxes))
    size = min(CHUNK, episodes)
    for chunk in range(episodes // size):
        J_opt, J_clip, clipped = clipped_lqr_costs(pb, boxes, episodes=size, seed=SEED + chunk)
        is_lost = lost_episodes(J_clip, J_opt.mean())
        lost += is_lost.sum(axis=1)
        kept_cost += np.where(is_lost, 0.0, J_clip).sum(axis=1)
        kept_opt += np.where(is_lost, 0.0, J_opt).sum(axis=1)
        steps += clipped.sum(axis=1)
        touched += (clipped > 0).sum(axis=1)
    total = size * (episodes // size)
    rows = []
    for i, c in enumerate(SAT_GRID):
        gap = kept_cost[i] / kept_opt[i] - 1.0 if kept_opt[i] > 0 else float("nan")
        box = np.array2string(boxes[i], precision=3, separator=", ")
        active = f"{steps[i] / (total * pb.horizon):.1%} | {touched[i] / total:.0%}"
        rows.append(f"| {plant} | {c:g} | {box} | {lost[i] / total:.1e} | {gap:.1%} | {active} |")
    chosen = next((c for c, n_lost in zip(SAT_GRID, lost, strict=True) if n_lost == 0), None)
    return chosen, rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plant", action="append", choices=sorted(PLANTS), help="only this plant")
    parser.add_argument(
        "--episodes", type=int, default=EPISODES, help=f"design episodes ({EPISODES})"
    )
    args = parser.parse_args()
    print("| plant | multiple | box | lost | gap | clipped steps | clipped episodes |")
    print("|---|---|---|---|---|---|---|")
    mismatch = []
    for plant in args.plant or sorted(PLANTS):
        chosen, rows = plant_table(plant, args.episodes)
        print("\n".join(rows), flush=True)
        if chosen != SAT_MULTIPLE[plant]:
            mismatch.append(
                f"{plant}: design gives {chosen}, SAT_MULTIPLE has {SAT_MULTIPLE[plant]}"
            )
    for line in mismatch:
        print(line, file=sys.stderr)
    return 1 if mismatch else 0


if __name__ == "__main__":
    sys.exit(main())
