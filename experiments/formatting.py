"""How numbers are shown: the one set of formatters every shown table of a report uses.

A relative regret spans zero (the optimal controller), a few percent (good policies) and twenty
orders of magnitude (a policy that lost the plant on an unstable task: ``6.3e+19%`` tells a
reader nothing a plain "lost" does not). The rules:

- a relative regret prints as a percentage up to ``LOST_RELATIVE`` (10^4 %, i.e. a mean cost
  about ``SAT_LOST_FACTOR`` times ``E[J*]``, the factor beyond which an episode counts as lost);
  beyond, as ``lost (×1e15)``: the order of magnitude of the cost ratio ``J / E[J*] = 1 + r``;
  below ``-LOST_RELATIVE`` (only the lower bound of an interval of lost episodes gets there: a
  regret is never below ``-J*``), as ``< -10,000%``;
- an interval that cannot be computed (one seed, a diverged episode) prints ``—``, never
  ``[nan, nan]``;
- an exact regret smaller than ``EXACT_ZERO`` times ``E[J*]`` is rounding and prints ``0``;
  so does a measured one (a relative regret below ``EXACT_ZERO`` prints ``0%``): a paired
  episode's ``J - J*`` is a difference of two float64 sums over at most a few hundred steps,
  rounding of order ``T eps`` ~ 5e-14 of the cost;
- an infinite mean says it diverged, an infinite exact cost that the policy does not stabilise.
"""

from __future__ import annotations

import math

from lqbench.envs.plants import SAT_LOST_FACTOR

#: Relative regret above which a value prints as ``lost (×1e<k>)``: 10^4 %, where the mean cost
#: is ``1 + r`` = about ``SAT_LOST_FACTOR`` times ``E[J*]``, the factor that makes an episode lost.
LOST_RELATIVE = SAT_LOST_FACTOR
#: Relative size below which an exact regret ``E[J] - E[J*]`` is rounding, not regret. Both
#: costs are float64 (eps = 2.2e-16) traces of Riccati and Lyapunov solutions, each accumulated
#: over up to a few hundred steps of an n <= 12 state recursion: a relative error of order
#: ``T n eps`` ~ 200 * 12 * 2.2e-16 ~ 5e-13 each, so their difference means nothing below about
#: 1e-12 of their size. (The optimal controller's exact regret in the committed full report is
#: at most ~1e-14 relative; the smallest genuine one, a discount floor at gamma = 0.999, ~3e-7.)
EXACT_ZERO = 1e-12
#: How a missing value (not applicable, not computable) prints.
MISSING = "—"


def _missing(x: float | None) -> bool:
    return x is None or (isinstance(x, float) and math.isnan(x))


def number_text(x: float | None) -> str:
    """An absolute quantity (a cost) to four significant digits; ``—`` when missing."""
    return MISSING if _missing(x) else f"{x:.4g}"


def cost_ratio_text(r: float) -> str:
    """``×1e<k>``: the decade of the cost ratio ``J / E[J*] = 1 + r`` of a relative regret."""
    return f"×1e{math.floor(math.log10(1.0 + r))}"


def percent_text(r: float | None, infinite: str = "∞ (diverged)") -> str:
    """A relative regret ``r = regret / E[J*]`` as a reader reads it.

    ``—`` when missing; ``infinite`` when ``+inf``; ``lost (×1e<k>)`` above ``LOST_RELATIVE``
    (``cost_ratio_text``); ``< -10,000%`` below ``-LOST_RELATIVE``; ``0%`` when ``|r| <
    EXACT_ZERO`` (rounding of the episode costs); otherwise a percentage, three significant
    digits below 1000 % and whole percents up to 10^4 % (``10,000%`` exactly at the boundary).
    """
    if _missing(r):
        return MISSING
    if math.isinf(r):
        return infinite if r > 0 else "-∞"
    if r > LOST_RELATIVE:
        return f"lost ({cost_ratio_text(r)})"
    if r < -LOST_RELATIVE:
        return f"< -{100 * LOST_RELATIVE:,.0f}%"
    if abs(r) < EXACT_ZERO:
        return "0%"
    p = 100.0 * r
    return f"{p:.3g}%" if abs(p) < 1000 else f"{p:,.0f}%"


def interval_text(low: float | None, high: float | None, scale: float = 1.0) -> str:
    """A confidence interval of a regret, divided by ``scale`` (``E[J*]``: relative), as
    ``[low, high]`` in ``percent_text``; ``—`` when a bound is missing (one seed, or a diverged
    episode makes the sample's spread infinite)."""
    if _missing(low) or _missing(high):
        return MISSING
    return f"[{percent_text(low / scale)}, {percent_text(high / scale)}]"


def exact_text(exact: float | None, optimal: float) -> str:
    """An exact regret ``E[J] - E[J*]`` relative to ``optimal`` (``E[J*]``).

    ``—`` without one (no closed form); ``∞ (not stabilising)`` when infinite (the closed loop
    is unstable); ``0`` when ``|exact| < EXACT_ZERO * E[J*]`` (rounding of the two costs);
    otherwise ``percent_text``.
    """
    if _missing(exact):
        return MISSING
    if math.isinf(exact) and exact > 0:
        return "∞ (not stabilising)"
    if abs(exact) < EXACT_ZERO * abs(optimal):
        return "0"
    return percent_text(exact / optimal)


def floor_text(floor: float | None, gamma: float | None) -> str:
    """The discount floor of a learned row: ``0.41% (γ=0.99)``; ``—`` for a learner without
    ``gamma``; ``n/a (γ=0.99)`` when the floor cannot be computed (the run's task is an
    older version than today's, or no longer builds); ``∞ (not stabilising)`` when
    ``DiscountedLQR(gamma)`` does not stabilise the plant."""
    if _missing(gamma):
        return MISSING
    if _missing(floor):
        return f"n/a (γ={gamma:g})"
    return f"{exact_text(floor, 1.0)} (γ={gamma:g})"


def share_text(x: float) -> str:
    """A fraction of episodes as text: ``0%`` only when there are none, ``<1%`` when some."""
    return "0%" if x == 0 else "<1%" if x < 0.01 else f"{x:.0%}"


def steps_text(x: float) -> str:
    """Environment steps with thousands separators; ``not reached`` when infinite."""
    return "not reached" if not math.isfinite(x) else f"{x:,.0f}"
