"""The training protocol: what every learned method trains on, and what it cannot beat.

Training only; evaluation always runs the registered task unchanged.

- **State-bound termination.** A quadratic cost on an unstable plant explodes: an untrained
  policy's episode costs grow like ``e^(2 lambda T)`` and the reward statistics an agent learns
  from are all divergent tail. During training an episode ends when some state leaves
  ``|x_j| <= c sigma_j``, where ``sigma_j`` is the largest root-mean-square size of ``x_j`` under
  the optimal closed loop over the episode (``optimal_state_moments``: x0 spread and noise
  included), and the last reward is charged the penalty ``(T - k) sum_j Q_jj (c sigma_j)^2`` for
  the ``T - k`` steps left, so stopping is never cheaper than staying at the bound. The
  multiple ``c`` is the config's ``training.state_bound``; ``bound_probability`` is an upper
  bound on the chance that the optimal policy itself reaches the bound in an episode (the
  default keeps it below ``MAX_BOUND_PROBABILITY`` on every registered task, so the training
  task and the evaluated task have the same optimum).
- **The discount floor.** SB3 agents maximise a discounted return; the best policy for
  discount ``gamma`` is ``DiscountedLQR(gamma)``, whose exact relative regret on the
  undiscounted task is a floor no agent at that ``gamma`` can beat (``discount_floor``). By
  default a learner that discounts gets, per task, the smallest ``gamma`` of ``GAMMA_LADDER``
  whose floor is at most ``FLOOR_TARGET`` (``default_gamma``); a config may fix ``gamma``, and
  the report shows the floor of the ``gamma`` used beside every learned row.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
import scipy.stats
from numpy.typing import NDArray

from lqbench.controllers import DiscountedLQR, linear_policy_cost, optimal_cost
from lqbench.controllers.costs import optimal_state_moments
from lqbench.envs import LQProblem

#: Default multiple ``c`` of the state bound (``training.state_bound`` of a config).
DEFAULT_STATE_BOUND = 10.0
#: What ``bound_probability`` must stay below at the default ``c`` on every registered task.
MAX_BOUND_PROBABILITY = 1e-6
#: The discounts a learner's default ``gamma`` is chosen from, smallest first.
GAMMA_LADDER = (0.98, 0.99, 0.995, 0.998, 0.999)
#: The largest discount floor (relative regret) the default ``gamma`` accepts.
FLOOR_TARGET = 0.005


@dataclass(frozen=True)
class StateBound:
    """The training protocol's state bound of one task.

    Attributes:
        sigma: (n,) ``sqrt(max_k E[x_jk^2])`` under the optimal closed loop, k = 0..T.
        multiple: ``c``.
        bound: (n,) ``c * sigma``: an episode ends when some ``|x_j| > bound_j``.
        penalty_rate: ``sum_j Q_jj bound_j^2``, charged once per step left when it ends.
        probability: Upper bound on the chance the optimal policy crosses the bound in an
            episode (``bound_probability``).
        horizon: ``T``.
    """

    sigma: NDArray[np.float64]
    multiple: float
    bound: NDArray[np.float64]
    penalty_rate: float
    probability: float
    horizon: int

    def penalty(self, steps_done: int) -> float:
        """The penalty of an episode ended after ``steps_done`` steps: ``(T - k) * rate``."""
        return (self.horizon - steps_done) * self.penalty_rate


def state_bound(problem: LQProblem, multiple: float) -> StateBound:
    """The state bound ``c sigma`` of a task (see the module docstring).

    A state the optimal policy never moves (``sigma_j = 0``: no noise or initial spread
    reaches it) would get the bound 0 and end every episode at the first move; it gets the
    largest ``sigma`` of the others instead (no registered task needs this).

    Args:
        problem: The task's ``LQProblem``.
        multiple: ``c > 0``.

    Raises:
        ValueError: ``multiple`` not a finite number > 0.
    """
    if (
        isinstance(multiple, bool)
        or not isinstance(multiple, int | float)
        or not (0 < multiple < np.inf)
    ):
        raise ValueError(f"state_bound: multiple: expected a finite number > 0; found {multiple!r}")
    mean, variance = optimal_state_moments(problem)
    sigma = np.sqrt((variance + mean**2).max(axis=0))
    if not np.all(sigma > 0):
        sigma = np.where(sigma > 0, sigma, sigma.max() if np.any(sigma > 0) else 1.0)
    bound = multiple * sigma
    rate = float(np.sum(np.diag(problem.Q) * bound**2))
    return StateBound(
        sigma=sigma,
        multiple=float(multiple),
        bound=bound,
        penalty_rate=rate,
        probability=bound_probability(mean, variance, bound),
        horizon=problem.horizon,
    )


def bound_probability(
    mean: NDArray[np.float64], variance: NDArray[np.float64], bound: NDArray[np.float64]
) -> float:
    """Union bound on ``P(some |x_jk| > bound_j, k = 1..T)`` for Gaussian states.

    Under the optimal closed loop each ``x_jk`` is ``N(mean_kj, variance_kj)`` (linear policy,
    Gaussian noise), so ``P(|x_jk| > b_j) = Phi((-b_j - m) / s) + Phi((m - b_j) / s)`` exactly;
    the sum over the steps ``k = 1..T`` the protocol checks and the states ``j`` bounds the
    probability of any crossing. A state with zero variance crosses with probability 1 or 0.

    Args:
        mean, variance: (T + 1, n) from ``optimal_state_moments``.
        bound: (n,) positive bounds.
    """
    m, s = mean[1:], np.sqrt(variance[1:])
    with np.errstate(divide="ignore", invalid="ignore"):
        tails = scipy.stats.norm.sf((bound - m) / s) + scipy.stats.norm.sf((bound + m) / s)
    tails = np.where(s > 0, tails, (np.abs(m) > bound).astype(float))
    return float(min(1.0, tails.sum()))


class StateBoundWrapper(gym.Wrapper):
    """A task under the state-bound termination of the training protocol.

    After each step, if the plant state leaves the bound before the episode's last step, the
    episode
    *terminates* there and the reward is charged ``bound.penalty(k)`` for the ``T - k`` steps
    left; ``info["cost"]`` stays the stage cost and ``info["state_bound"]`` holds the penalty.
    A crossing on the last step leaves the episode's own end (and terminal cost) unchanged.

    The plant state is ``env.unwrapped.state`` (lqbench's envs: the true state, also when the
    agent observes outputs); an env without that attribute must observe its full state, which
    is then read from the observation.

    Args:
        env: A single env of the task.
        bound: Its ``StateBound``.

    Raises:
        ValueError: The env has no ``state`` and its observations are not ``n`` states.
    """

    def __init__(self, env: gym.Env, bound: StateBound):
        super().__init__(env)
        self.bound = bound
        self._steps = 0
        self._from_obs = not hasattr(env.unwrapped, "state")
        n = bound.sigma.shape[0]
        if self._from_obs and env.observation_space.shape != (n,):
            name = env.spec.id if env.spec is not None else type(env.unwrapped).__name__
            raise ValueError(
                f"{name}: the training protocol's state bound needs the plant state: an env "
                f"attribute 'state' or observations of the {n} states; found neither "
                f"(observation shape {env.observation_space.shape}); set training.state_bound "
                "to null to train on the task unchanged"
            )

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        self._steps = 0
        return self.env.reset(**kwargs)

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._steps += 1
        if terminated or truncated:
            return obs, reward, terminated, truncated, info
        x = obs if self._from_obs else self.env.unwrapped.state
        if not np.all(np.abs(x) <= self.bound.bound):  # NaN counts as outside
            penalty = self.bound.penalty(self._steps)
            info = {**info, "state_bound": penalty}
            return obs, float(reward) - penalty, True, False, info
        return obs, reward, terminated, truncated, info


class StateBoundVectorWrapper(gym.vector.VectorWrapper):
    """``StateBoundWrapper`` for a natively batched vector env: each env's episode ends at the
    bound on its own, with the same penalty, and restarts at once.

    The wrapped env must autoreset ``SAME_STEP`` (SB3's convention), have ``states`` (each
    env's plant state) and ``episode_steps`` (the steps of each env's episode), and restart
    single envs with ``reset(options={"reset_mask": m})``, as
    ``LinearQuadraticVectorEnv`` and ``MuJoCoQuadraticVectorEnv`` do. An env that crosses the
    bound before its episode's last step *terminates*: its reward is charged
    ``bound.penalty(k)``, its last observation and info go to ``info["final_obs"]`` and
    ``info["final_info"]`` (with ``"state_bound"``, the penalty), and it restarts from its own
    generator. Env ``i`` thus follows bit for bit ``StateBoundWrapper`` of the single env it
    reproduces.

    Args:
        env: The vector env of a task.
        bound: Its ``StateBound``.

    Raises:
        ValueError: The env does not autoreset ``SAME_STEP`` or lacks those attributes.
    """

    def __init__(self, env: gym.vector.VectorEnv, bound: StateBound):
        super().__init__(env)
        native = env.unwrapped
        name = getattr(native, "name", type(native).__name__)
        mode = env.metadata.get("autoreset_mode")
        if mode != gym.vector.AutoresetMode.SAME_STEP:
            raise ValueError(
                f"{name}: the state bound of a vector env needs autoreset mode SAME_STEP; "
                f"found {mode}"
            )
        missing = [a for a in ("states", "episode_steps") if not hasattr(native, a)]
        if missing:
            raise ValueError(
                f"{name}: the state bound of a vector env needs the plant states and the steps "
                f"of each episode (attributes 'states', 'episode_steps'); found no {missing}"
            )
        self.bound = bound

    def step(self, actions: Any) -> tuple[Any, NDArray, NDArray, NDArray, dict[str, Any]]:
        obs, rewards, terminated, truncated, info = self.env.step(actions)
        native = self.env.unwrapped
        inside = np.abs(native.states) <= self.bound.bound  # NaN counts as outside
        if np.logical_and.reduce(inside, axis=None):  # ndarray.all() costs twice as much
            return obs, rewards, terminated, truncated, info
        crossed = ~inside.all(axis=1) & ~(terminated | truncated)
        if not crossed.any():
            return obs, rewards, terminated, truncated, info
        rows = np.flatnonzero(crossed)
        penalty = np.zeros(self.num_envs)
        penalty[rows] = (self.bound.horizon - native.episode_steps[rows]) * self.bound.penalty_rate
        rewards = rewards - penalty
        terminated = terminated | crossed
        info = _end_in_info(info, obs, crossed, {"state_bound": (penalty, crossed)})
        new_obs, _ = self.env.reset(options={"reset_mask": crossed})
        obs = obs.copy()
        obs[rows] = new_obs[rows]
        return obs, rewards, terminated, truncated, info


def _end_in_info(
    info: dict[str, Any],
    obs: NDArray,
    ending: NDArray[np.bool_],
    extra: dict[str, tuple[NDArray, NDArray[np.bool_]]],
) -> dict[str, Any]:
    """A SAME_STEP vector info in which the envs ``ending`` also end their episodes: their
    entries move from the top level to ``final_info`` (with ``extra``), their observations
    to ``final_obs``."""
    E = ending.shape[0]
    top = {key: value for key, value in info.items() if key not in _FINAL}
    final = dict(info.get("final_info", {}))
    final_obs = info.get("final_obs", np.full(E, None, dtype=object)).copy()
    final_mask = info.get("_final_obs", np.zeros(E, dtype=np.bool_)) | ending
    for i in np.flatnonzero(ending):
        final_obs[i] = obs[i].copy()
    moving = {k: (top[k], top[f"_{k}"]) for k in top if not k.startswith("_")}
    for key, (values, mask) in {**moving, **extra}.items():
        take = mask & ending
        if key in moving:
            keep = mask & ~ending
            if keep.any():
                top[key], top[f"_{key}"] = np.where(keep, values, np.zeros_like(values)), keep
            else:
                del top[key], top[f"_{key}"]
        if not take.any():
            continue
        if key in final:
            final[key] = np.where(take, values, final[key])
            final[f"_{key}"] = final[f"_{key}"] | take
        else:
            final[key] = np.where(take, values, np.zeros_like(values))
            final[f"_{key}"] = take
    return top | {
        "final_obs": final_obs,
        "_final_obs": final_mask,
        "final_info": final,
        "_final_info": final_mask.copy(),
    }


_FINAL = ("final_obs", "_final_obs", "final_info", "_final_info")


def discount_floor(problem: LQProblem, gamma: float) -> float:
    """The exact relative regret of ``DiscountedLQR(gamma)``: what discounting alone costs.

    ``(E[J(K_gamma)] - E[J*]) / E[J*]`` with ``K_gamma`` the stationary LQR gain of
    ``(sqrt(gamma) A, sqrt(gamma) B)``, scored exactly (``linear_policy_cost``) on the task
    with full state observation and without constraints: on a partially observed task it
    is the floor of the state-feedback part, on a saturated or constrained one that of the
    unconstrained problem (clipping and state penalties have no closed form). ``inf`` when
    ``K_gamma`` does not stabilise.
    """
    pb = problem
    if not pb.fully_observed or pb.constrained or pb.constraints is not None:
        pb = pb.replace(C=np.eye(pb.n), V=np.zeros((pb.n, pb.n)), saturate=False, constraints=None)
    optimal = optimal_cost(pb)
    cost = linear_policy_cost(pb, DiscountedLQR.from_problem(pb, gamma=gamma).K)
    return float((cost - optimal) / optimal)


def default_gamma(problem: LQProblem) -> float:
    """The smallest ``gamma`` of ``GAMMA_LADDER`` whose ``discount_floor`` is at most
    ``FLOOR_TARGET``; the ladder's largest when none is."""
    return _first_gamma(lambda gamma: discount_floor(problem, gamma))


def _first_gamma(floor: Callable[[float], float]) -> float:
    return next((g for g in GAMMA_LADDER if floor(g) <= FLOOR_TARGET), GAMMA_LADDER[-1])


@functools.lru_cache(maxsize=512)
def _problem(env_id: str, kwargs_json: str) -> LQProblem:
    env = gym.make(env_id, **json.loads(kwargs_json))
    problem = env.unwrapped.problem
    env.close()
    return problem


def task_problem(env_id: str, kwargs: dict[str, Any] | None = None) -> LQProblem:
    """The ``LQProblem`` of a registered task (cached: tables and configs ask often)."""
    return _problem(env_id, json.dumps(kwargs or {}, sort_keys=True))


@functools.lru_cache(maxsize=2048)
def _floor(env_id: str, kwargs_json: str, gamma: float) -> float:
    return discount_floor(_problem(env_id, kwargs_json), gamma)


def task_discount_floor(env_id: str, kwargs: dict[str, Any] | None, gamma: float) -> float:
    """``discount_floor`` of a registered task (cached)."""
    return _floor(env_id, json.dumps(kwargs or {}, sort_keys=True), float(gamma))


def task_default_gamma(env_id: str, kwargs: dict[str, Any] | None = None) -> float:
    """``default_gamma`` of a registered task (cached)."""
    return _first_gamma(lambda gamma: task_discount_floor(env_id, kwargs, gamma))
