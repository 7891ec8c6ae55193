"""The shown numbers: each formatting rule at and beside its boundary, and the rounding
threshold of exact regrets against the solvers' actual rounding."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import lqbench.envs  # noqa: F401  (registers the ids)
from lqbench.controllers import optimal_cost
from lqbench.envs.plants import SAT_LOST_FACTOR
from lqbench.envs.registration import plant_record
from lqbench.experiments.evaluation import exact_cost, reference_policy
from lqbench.experiments.formatting import (
    EXACT_ZERO,
    LOST_RELATIVE,
    exact_text,
    floor_text,
    interval_text,
    number_text,
    percent_text,
)
from lqbench.experiments.protocol import GAMMA_LADDER, task_discount_floor


def test_percentages_up_to_ten_thousand_percent_then_lost_with_the_cost_ratio():
    assert LOST_RELATIVE == SAT_LOST_FACTOR == 100.0  # 10^4 %: the factor of a lost episode
    assert percent_text(0.0) == "0%"
    # a measured regret below rounding of the episode costs prints 0, as an exact one does
    below = 0.999 * EXACT_ZERO
    assert percent_text(below) == percent_text(-below) == "0%"
    assert percent_text(1.001 * EXACT_ZERO) == "1e-10%"
    assert percent_text(0.00267) == "0.267%"
    assert percent_text(0.24) == "24%"
    assert percent_text(-0.005) == "-0.5%"
    assert percent_text(9.99) == "999%"
    assert percent_text(10.0) == "1,000%"  # whole percents from 1000 %
    assert percent_text(LOST_RELATIVE) == "10,000%"  # exactly 10^4 %: still a percentage
    just_above = math.nextafter(LOST_RELATIVE, math.inf)
    assert percent_text(just_above) == "lost (×1e2)"  # J / E[J*] = 101
    # the decade of J / E[J*] = 1 + r, not of r: 6.3e19 % is r = 6.3e17
    assert percent_text(6.3e17) == "lost (×1e17)"
    assert percent_text(998.0) == "lost (×1e2)" and percent_text(999.0) == "lost (×1e3)"


def test_infinite_missing_and_far_negative_values_say_what_they_are():
    assert percent_text(math.inf) == "∞ (diverged)"
    assert percent_text(math.nan) == "—" and percent_text(None) == "—"
    assert percent_text(-LOST_RELATIVE) == "-10,000%"
    assert percent_text(-1.5 * LOST_RELATIVE) == "< -10,000%"
    assert number_text(math.nan) == "—" and number_text(7.14567) == "7.146"


def test_an_interval_that_cannot_be_computed_is_a_dash_never_nan():
    assert interval_text(math.nan, math.nan) == "—"
    assert interval_text(1.0, math.nan, 10.0) == "—"
    assert interval_text(1.0, 2.0, 10.0) == "[10%, 20%]"
    # the seed interval of a few lost runs: its bounds far beyond both ends
    assert interval_text(-2e4, 5e5, 10.0) == "[< -10,000%, lost (×1e4)]"


def test_exact_regret_below_rounding_prints_zero_and_an_unstable_loop_says_so():
    optimal = 7.0
    below = 0.999 * EXACT_ZERO * optimal
    assert exact_text(below, optimal) == "0" and exact_text(-below, optimal) == "0"
    above = 1.001 * EXACT_ZERO * optimal
    assert exact_text(above, optimal) == percent_text(above / optimal) != "0"
    assert exact_text(math.inf, optimal) == "∞ (not stabilising)"
    assert exact_text(math.nan, optimal) == "—" and exact_text(None, optimal) == "—"
    assert exact_text(0.0111 * optimal, optimal) == "1.11%"


def test_floor_text_names_the_discount():
    assert floor_text(0.00267, 0.99) == "0.267% (γ=0.99)"
    assert floor_text(math.nan, None) == "—"  # a learner without gamma
    assert floor_text(math.nan, 0.99) == "n/a (γ=0.99)"  # a task that is not today's
    assert floor_text(math.inf, 0.9) == "∞ (not stabilising) (γ=0.9)"


def _exact_tasks() -> list[str]:
    """Today's registered tasks on which the reference policy states its exact cost."""
    ids = sorted(i for i in gym.registry if i.startswith("lqbench/"))
    return [
        i
        for i in ids
        if plant_record(i).id == i
        and plant_record(i).reference != "bound"
        and not i.rpartition("-")[0].endswith("Sat")
    ]


@pytest.mark.parametrize("env_id", _exact_tasks())
def test_the_rounding_threshold_separates_rounding_from_regret(env_id):
    """On every task the optimal controller's exact regret, the difference of two float64
    costs that are equal in exact arithmetic, is below the threshold, and the smallest
    genuine regret the report shows beside it (the discount floor at the largest gamma of
    the ladder) is far above it. That floor is finite unless the plant has an unstable mode
    the discount hides, ``1 <= |lambda| < 1/sqrt(gamma)`` (the discounted problem of
    ``(sqrt(gamma) A, sqrt(gamma) B)`` sees it as stable and leaves it: the humanoid's slow
    sliding on the floor, |lambda| = 1 + 2e-6)."""
    env = gym.make(env_id)
    problem = env.unwrapped.problem
    cost = exact_cost(reference_policy(env), problem)
    optimal = optimal_cost(problem)
    assert abs(cost - optimal) < EXACT_ZERO * optimal
    assert exact_text(cost - optimal, optimal) == "0"
    gamma = GAMMA_LADDER[-1]
    floor = task_discount_floor(env_id, {}, gamma)
    assert floor > 1e3 * EXACT_ZERO
    size = np.abs(np.linalg.eigvals(problem.A))
    hidden = np.any((size >= 1.0) & (size < 1.0 / np.sqrt(gamma)))
    assert np.isfinite(floor) or hidden
