"""One colour, line style, marker and position per method, the same in every figure and table.

Baselines (model-based controllers) are drawn in greys with dashed lines and square-ish
markers, learners in distinct colours with solid lines and round markers, so the two groups
read apart at a glance; no method has a triangle, the figures' sign of a value at the edge.
Order: baselines first, then learners, each in the fixed order below (the optimum first,
``ZeroInput`` last of the baselines; model-based learning, then on-policy, then off-policy
agents), then methods the lists do not know, by name.

A method key of a known method (``PPO``) always gets the same style; a labelled variant or a
method the lists do not know (``PPO-stack4``, a learner by import path) gets one of the spare
styles, chosen from its key (the same key, the same style in every report), moved to the next
free one when another method of the report already has it.
"""

from __future__ import annotations

import zlib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

#: Baselines (model-based controllers) in report order: the optimum first, doing nothing last.
BASELINE_ORDER = (
    "LQR",
    "LQG",
    "DiscountedLQR",
    "ContinuousLQR",
    "PolePlacementLQG",
    "ConstrainedLQR",
    "MPC",
    "AdaptiveLQR",
    "RobustLQR",
    "ZeroInput",
)
#: Learners in report order: system identification, on-policy, then off-policy agents.
LEARNER_ORDER = (
    "IdentifiedLQR", "PPO", "RecurrentPPO", "A2C", "ARS",
    "SAC", "SBX-SAC", "TD3", "SBX-TD3", "DDPG", "SBX-DDPG",
)  # fmt: skip

#: (colour, line style, marker) of each known baseline: greys, dashed.
BASELINE_STYLES = {
    "LQR": ("#000000", "--", "s"),
    "LQG": ("#000000", ":", "s"),
    "DiscountedLQR": ("#4d4d4d", "-.", "D"),
    "ContinuousLQR": ("#737373", ":", "p"),
    "PolePlacementLQG": ("#8c8c8c", "--", "P"),
    "ConstrainedLQR": ("#262626", (0, (5, 2, 1, 2)), "h"),
    "MPC": ("#5e5e5e", (0, (1, 1)), "H"),
    "AdaptiveLQR": ("#999999", "-.", "8"),
    "RobustLQR": ("#404040", (0, (3, 1, 1, 1, 1, 1)), "*"),
    "ZeroInput": ("#a6a6a6", "--", "X"),
}
#: Colour of each known learner (solid lines, round markers).
LEARNER_COLORS = {
    "IdentifiedLQR": "#8c564b",
    "PPO": "#1f77b4",
    "RecurrentPPO": "#17becf",
    "A2C": "#2ca02c",
    "ARS": "#bcbd22",
    "SAC": "#d62728",
    "TD3": "#ff7f0e",
    "DDPG": "#9467bd",
    # SBX: the light shade of its SB3 namesake's colour
    "SBX-SAC": "#ff9896",
    "SBX-TD3": "#ffbb78",
    "SBX-DDPG": "#c5b0d5",
}
#: Spare styles for methods the lists do not know.
SPARE_LEARNER_COLORS = (
    "#e377c2", "#aec7e8", "#98df8a", "#c49c94", "#f7b6d2",
    "#dbdb8d", "#9edae5", "#393b79", "#637939",
)  # fmt: skip
SPARE_BASELINE_STYLES = (
    ("#333333", (0, (2, 2)), "d"),
    ("#6b6b6b", (0, (4, 1, 1, 1)), "d"),
    ("#b3b3b3", (0, (1, 2)), "h"),
    ("#1a1a1a", (0, (6, 2)), "p"),
    ("#808080", (0, (2, 1, 2, 3)), "H"),
)


@dataclass(frozen=True)
class MethodStyle:
    """How one method is drawn.

    Attributes:
        key: The method key (``method_key``: label or name).
        learned: True for a learner, False for a baseline (model-based controller).
        color: A matplotlib colour.
        linestyle: A matplotlib line style (solid for learners, dashed kinds for baselines).
        marker: A matplotlib marker.
        rank: Its position in every figure and table, 0 first.
    """

    key: str
    learned: bool
    color: str
    linestyle: str | tuple
    marker: str
    rank: int


def method_sort_key(key: str, learned: bool) -> tuple[int, int, str]:
    """The position of a method: baselines before learners, each in its fixed order
    (``BASELINE_ORDER``, ``LEARNER_ORDER``), a labelled variant (``PPO-stack4``) right after
    its method, unknown methods last, ties by key."""
    order = LEARNER_ORDER if learned else BASELINE_ORDER
    base = key if key in order else key.split("-")[0]
    position = order.index(base) if base in order else len(order)
    return (int(learned), position, key)


def method_styles(
    methods: Mapping[str, bool] | Iterable[tuple[str, bool]],
) -> dict[str, MethodStyle]:
    """The style of every method of a report, in report order.

    Args:
        methods: Method key -> learned (True for a learner), or such pairs.

    Returns:
        Method key -> ``MethodStyle``, ordered by ``method_sort_key``.
    """
    pairs = dict(methods.items() if isinstance(methods, Mapping) else methods)
    ordered = sorted(pairs, key=lambda k: method_sort_key(k, pairs[k]))
    looks: dict[str, tuple] = {}  # key -> (colour, line style, marker)
    for key in ordered:
        if pairs[key] and key in LEARNER_COLORS:
            looks[key] = (LEARNER_COLORS[key], "-", "o")
        elif not pairs[key] and key in BASELINE_STYLES:
            looks[key] = BASELINE_STYLES[key]
    taken = {look[:2] for look in looks.values()}
    for key in sorted(set(ordered) - set(looks)):  # by key: the same whatever else is there
        options = (
            [(c, "-", "o") for c in SPARE_LEARNER_COLORS]
            if pairs[key]
            else list(SPARE_BASELINE_STYLES)
        )
        start = zlib.crc32(key.encode()) % len(options)
        free = [options[(start + i) % len(options)] for i in range(len(options))]
        free = [look for look in free if look[:2] not in taken]
        looks[key] = free[0] if free else options[start]  # more methods than spares: share
        taken.add(looks[key][:2])
    return {
        key: MethodStyle(key, pairs[key], *looks[key], rank) for rank, key in enumerate(ordered)
    }
