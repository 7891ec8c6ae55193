"""A natively batched Gymnasium vector env: all envs of an ``LQProblem`` in one numpy update."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from numpy.typing import NDArray

from lqbench.envs.constraints import admissible_input, input_box, state_terms
from lqbench.envs.hidden import task_view
from lqbench.envs.kernel import StepKernel, affine_columns, columns
from lqbench.envs.linear_env import (
    LARGE_ACTION,
    NOISE_BLOCK,
    Observe,
    check_large_action,
    episode_entropy,
    episode_streams,
    noise_factor,
    resolve_observe,
)
from lqbench.envs.problem import LQProblem
from lqbench.envs.seeding import batched_streams, batched_streams_match
from lqbench.lq.validation import psd_factor, real_array

__all__ = ["AutoresetMode", "LinearQuadraticVectorEnv", "reset_rows", "spawn_seeds", "vector_info"]

_MODES = (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP)


def spawn_seeds(seed: int, num_envs: int) -> list[int]:
    """The seeds of the single envs that the envs of a vector env seeded ``seed`` reproduce.

    ``spawn_seeds(s, N)[i] = SeedSequence(s).spawn(N)[i].generate_state(1, uint64)[0] >> 1``
    (a 63-bit integer): env ``i`` of ``LinearQuadraticVectorEnv(problem, N).reset(seed=s)``
    follows bit for bit the trajectory of ``LinearQuadraticEnv(problem).reset(seed=seeds[i])``,
    episode after episode, for the same actions.

    Args:
        seed: Non-negative integer root seed.
        num_envs: Number of envs (>= 1).
    """
    children = np.random.SeedSequence(seed).spawn(num_envs)
    return [int(c.generate_state(1, np.uint64)[0] >> np.uint64(1)) for c in children]


class LinearQuadraticVectorEnv(VectorEnv):
    r"""## Description

    ``num_envs`` copies of ``LinearQuadraticEnv(problem)`` stepped together: one numpy update
    (``StepKernel``, layout ``(state, env)``) advances every env, and each env's noise is drawn
    ``NOISE_BLOCK`` steps at a time, so a step costs no per-env Python call. Env ``i`` after
    ``reset(seed=s)`` reproduces exactly (bitwise states, observations and costs) the single env
    reset with ``seed=spawn_seeds(s, num_envs)[i]``, including across autoresets (the envs'
    episodes all have ``horizon`` steps, so they end and restart together) and partial resets
    (``reset(options={"reset_mask": mask})`` restarts the marked envs alone; from then on the
    envs' episodes end at different steps, each env autoresetting on its own).

    ## Spaces

    ``single_action_space = Box(-1, 1, (m,), float32)`` and ``single_observation_space`` as in
    ``LinearQuadraticEnv``; ``action_space`` and ``observation_space`` are their batches
    ``(num_envs, .)``.

    ## Rewards and info

    ``rewards[i] = -c_i`` (minus the terminal cost on the last step of a finite task), ``c_i``
    with the state penalty of a task that has one, and inputs made admissible, as in
    ``LinearQuadraticEnv`` (clipped to a box input set in one numpy update for all envs).
    ``info["cost"]`` (float64, ``(num_envs,)``) with mask ``info["_cost"]``; on a task with a
    state set ``info["state_violation"]`` (``(num_envs,)``) and its mask; on the last step
    ``info["terminal_cost"]`` and ``info["_terminal_cost"]`` (Gymnasium's vector info convention).

    ## Autoreset

    ``metadata["autoreset_mode"]`` is the instance's mode, ``NEXT_STEP`` (default: the step after
    an episode's end resets, returning the first observation, reward 0 and an empty info) or
    ``SAME_STEP`` (the last step resets at once; its observation and info are in
    ``info["final_obs"]`` and ``info["final_info"]``); ``metadata["autoreset_modes"]`` lists both.

    ## Arguments

    * ``problem``: the ``LQProblem``; ``num_envs`` >= 1.
    * ``observe``, ``time_aware``, ``model``, ``prior``: as ``LinearQuadraticEnv``.
    * ``autoreset_mode``: an ``AutoresetMode`` or its value string.

    ## Version History

    * v0: initial version.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "autoreset_modes": _MODES}  # noqa: RUF012

    def __init__(
        self,
        problem: LQProblem,
        num_envs: int,
        *,
        observe: Observe | None = None,
        time_aware: bool = False,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        large_action: float | None = LARGE_ACTION,
        model: str = "given",
        prior: Mapping[str, Any] | None = None,
    ) -> None:
        observe = resolve_observe(
            problem, observe, getattr(problem, "name", "") or type(self).__name__
        )
        ctx = problem.name or type(self).__name__
        if isinstance(num_envs, bool) or not isinstance(num_envs, int | np.integer) or num_envs < 1:
            raise ValueError(f"num_envs of {ctx} must be an integer >= 1; found {num_envs!r}")
        valid = [m.value for m in _MODES]
        try:
            mode = AutoresetMode(autoreset_mode)
        except ValueError:
            mode = None
        if mode not in _MODES:
            raise ValueError(
                f"autoreset_mode of {ctx} must be one of {valid}; found {autoreset_mode!r}"
            )
        self.problem = problem
        self.num_envs = int(num_envs)
        self.observe: Observe = observe
        self.time_aware = bool(time_aware)
        self.large_action = check_large_action(large_action, ctx)
        self.model = model
        self.task = task_view(problem, model, prior, ctx)
        self.autoreset_mode = mode
        self.metadata = {**type(self).metadata, "autoreset_mode": mode}
        pb, E = problem, self.num_envs
        obs_dim = (pb.n if observe == "state" else pb.p) + int(self.time_aware)
        self.single_observation_space = spaces.Box(-np.inf, np.inf, (obs_dim,), np.float32)
        self.single_action_space = spaces.Box(-1.0, 1.0, (pb.m,), np.float32)
        self.observation_space = batch_space(self.single_observation_space, E)
        self.action_space = batch_space(self.single_action_space, E)
        self._x0_factor = psd_factor(pb.x0_cov) if np.any(pb.x0_cov) else None
        self._w_factor = noise_factor(pb.W)
        self._v_factor = noise_factor(pb.V) if observe == "output" else None
        self._kernel = StepKernel(pb, E)
        # env-major noise blocks: each env's block is one contiguous BLAS output
        self._w = None if self._w_factor is None else np.empty((E, NOISE_BLOCK, pb.n))
        self._v = None if self._v_factor is None else np.empty((E, NOISE_BLOCK, pb.p))
        self._x0_columns = None if self._x0_factor is None else columns(self._x0_factor)
        self._x0_mean = np.ascontiguousarray(pb.x0_mean[:, None])
        self._u_scale = np.ascontiguousarray(pb.u_scale[:, None])
        box = None if pb.input_set is None else input_box(pb.input_set)
        self._box = None if box is None else (box[0][:, None], box[1][:, None])
        self._reject = pb.constraints is not None and pb.constraints.reject_inputs
        self._rngs: list[np.random.Generator] = []
        self._w_rngs: list[np.random.Generator | None] = [None] * E
        self._v_rngs: list[np.random.Generator | None] = [None] * E
        # A clock counts the vector env's steps: the step of env i in its episode is the clock
        # less its episode's start, and each env's noise block sits in a ring indexed by the
        # clock (row i, column clock % NOISE_BLOCK), so the current noise of every env is one
        # column, however far apart the envs' episodes are. Scalars say when the next block
        # draw or episode end is due, so a step needs no per-env bookkeeping.
        self._t = -1  # the clock: the index of the next step (the current observation's)
        self._start = np.zeros(E, dtype=np.int64)  # each episode's first step
        self._w_due = np.zeros(E, dtype=np.int64)  # the step at which env i draws its w block
        self._v_due = np.zeros(E, dtype=np.int64)  # the observation at which it draws its v block
        self._w_next = self._v_next = self._end_next = 0  # the earliest of each over the envs
        self._autoreset = np.zeros(E, dtype=np.bool_)  # NEXT_STEP: reset at the next step
        self._pending = False  # any of them
        self._everyone = np.arange(E)
        self._all = np.ones(E, dtype=np.bool_)
        self._action_shape = (E, pb.m)

    @property
    def name(self) -> str:
        """The env's name in messages: the spec id when registered, else the problem name."""
        if self.spec is not None:
            return self.spec.id
        return self.problem.name or type(self).__name__

    @property
    def states(self) -> NDArray[np.float64]:
        """The current plant states, ``(num_envs, n)`` float64 (a copy)."""
        return self._kernel.x.T.copy()

    @property
    def episode_steps(self) -> NDArray[np.int64]:
        """The steps each env has taken in its current episode, ``(num_envs,)``."""
        return self._t - self._start

    # -- reset -----------------------------------------------------------------------------

    def reset(
        self,
        *,
        seed: int | list[int] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Reset every env, or the envs of ``options["reset_mask"]``.

        Args:
            seed: ``int`` s: env i is seeded with ``spawn_seeds(s, num_envs)[i]``; a list of
                ``num_envs`` ints: env i is seeded with ``seed[i]`` directly; ``None``: the
                first call seeds from OS entropy, later calls continue each env's generator.
            options: Empty, or ``{"reset_mask": mask}`` (Gymnasium's partial reset, in either
                autoreset mode): a ``(num_envs,)`` bool array; only the envs it marks start a
                new episode, each from its own generator (as the single env's ``reset()``),
                the others go on with theirs. It takes no ``seed``.
        """
        rows = reset_rows(options, seed, self.num_envs, bool(self._rngs), self.name)
        if rows is not None:
            self._start_episodes(rows)
            return self._observation(rows), {}
        if isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            super().reset(seed=int(seed))
            seeds: list[int | None] = list(spawn_seeds(int(seed), self.num_envs))
        elif seed is None:
            seeds = [None] * self.num_envs if not self._rngs else []
            if seeds:
                root = int(np.random.SeedSequence().entropy)  # type: ignore[arg-type]
                seeds = list(spawn_seeds(root, self.num_envs))
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(
                    f"{self.name}: seed must be an int, None or a list of num_envs="
                    f"{self.num_envs} ints; found a list of {len(seeds)}"
                )
        if seeds:
            self._rngs = [seeding.np_random(s)[0] for s in seeds]
        self._t = 0
        self._start_episodes(self._everyone)
        return self._observation(self._everyone), {}

    def _start_episodes(self, rows: NDArray[np.intp]) -> None:
        """The next episode of the envs ``rows``, each from its own generator (the single
        env's ``reset``)."""
        pb, kernel = self.problem, self._kernel
        entropy = [episode_entropy(self._rngs[i]) for i in rows]
        factors = (self._x0_factor, self._w_factor, self._v_factor)
        wanted = tuple(c for c, f in enumerate(factors) if f is not None)
        # batched seeding pays from about 2 envs per stream on (a few restarted envs, as the
        # training protocol's bound restarts them, build theirs one by one: the same streams)
        if rows.size > 2 * len(wanted) and batched_streams_match():
            built = dict(zip(wanted, batched_streams(entropy, wanted), strict=True))
        else:  # few envs, or a NumPy whose SeedSequence differs: each env's streams in turn
            streams = [episode_streams(e) for e in entropy]
            built = {c: [s[c] for s in streams] for c in wanted}
        whole = rows.size == self.num_envs
        if self._x0_columns is None:
            if whole:
                kernel.x[:] = self._x0_mean
            else:
                kernel.x[:, rows] = self._x0_mean
        else:
            z = np.empty((rows.size, pb.n))
            for j, rng in enumerate(built[0]):
                rng.standard_normal(out=z[j])
            x0 = affine_columns(self._x0_mean, self._x0_columns, z.T)
            if whole:
                kernel.x[:] = x0
            else:
                kernel.x[:, rows] = x0
        for c, streams in ((1, self._w_rngs), (2, self._v_rngs)):
            for i, rng in zip(rows, built.get(c, ()), strict=False):
                streams[i] = rng
        t = self._t
        if whole:
            self._start[:] = self._w_due[:] = self._v_due[:] = t
            self._autoreset[:] = False
        else:
            self._start[rows] = self._w_due[rows] = self._v_due[rows] = t
            self._autoreset[rows] = False
        self._pending = bool(self._autoreset.any())
        self._schedule()

    def _schedule(self) -> None:
        """The earliest noise draws and episode end over the envs (after a change to them)."""
        self._w_next, self._v_next = int(self._w_due.min()), int(self._v_due.min())
        ends = self._start + self.problem.horizon
        self._end_next = int(ends[~self._autoreset].min()) if not self._autoreset.all() else -1

    def _draw(
        self, ring: NDArray, rngs: list, due: NDArray, left: NDArray, factor: Any, at: int
    ) -> None:
        """The next noise block of each env ``i`` of ``due`` (``min(NOISE_BLOCK, left[i])``
        vectors, ``noise_block``'s draws and BLAS call) into its ring row from column
        ``at % NOISE_BLOCK`` on, wrapping around (``factor`` is ``L'`` from ``noise_factor``)."""
        col = at % NOISE_BLOCK
        for i in due:
            steps = min(NOISE_BLOCK, int(left[i]))
            block = rngs[i].standard_normal((steps, factor.shape[0])) @ factor
            first = min(steps, NOISE_BLOCK - col)
            ring[i, col : col + first] = block[:first]
            ring[i, : steps - first] = block[first:]

    # -- step ------------------------------------------------------------------------------

    def step(
        self, actions: NDArray[np.float32]
    ) -> tuple[
        NDArray[np.float32], NDArray[np.float64], NDArray[np.bool_], NDArray[np.bool_], dict
    ]:
        pb, E, T, t = self.problem, self.num_envs, self.problem.horizon, self._t
        if t < 0:
            raise RuntimeError(f"{self.name}: call reset() before step()")
        a, peak = self._check_actions(actions)
        restart = self._autoreset.copy() if self._pending else None  # NEXT_STEP: only reset
        stepping = None if restart is None else ~restart  # None: every env steps
        if stepping is not None and not stepping.any():  # every episode over
            self._t = t + 1
            self._start_episodes(self._everyone)
            zeros = np.zeros(E, dtype=np.bool_)
            return self._observation(self._everyone), np.zeros(E), zeros, zeros.copy(), {}
        entries: dict[str, tuple[NDArray, NDArray[np.bool_] | None]] = {}
        penalty = self._inputs(a, entries, stepping)
        w = None
        if self._w is not None:
            if t == self._w_next:
                due_now = self._w_due == t
                due = np.flatnonzero(due_now if stepping is None else due_now & stepping)
                self._draw(self._w, self._w_rngs, due, T - (t - self._start), self._w_factor, t)
                self._w_due[due] += NOISE_BLOCK
                self._w_next = int(self._w_due.min())
            w = self._w[:, t % NOISE_BLOCK].T
        cost = self._kernel.step(w).copy()
        if penalty is not None:
            cost += penalty
        rewards = -cost
        if restart is not None:
            rewards[restart] = 0.0
        self._t = t = t + 1
        entries["cost"] = (cost, stepping)
        bound = self.large_action
        if bound is not None and peak > bound:
            largest = np.abs(a).max(axis=1)
            large = largest > bound
            entries["large_action"] = (largest, large if stepping is None else stepping & large)
        terminated = np.zeros(E, dtype=np.bool_)
        truncated = np.zeros(E, dtype=np.bool_)
        done = None
        if t == self._end_next:
            done = self._start == t - T
            if stepping is not None:
                done &= stepping
            entries["terminal_cost"] = (terminal := self._kernel.terminal_cost(), done)
            if pb.infinite_horizon:
                truncated |= done
            else:
                rewards[done] -= terminal[done]
                terminated |= done
        if restart is not None:
            self._start_episodes(np.flatnonzero(restart))
        obs = self._observation(self._everyone)
        if done is None:
            return obs, rewards, terminated, truncated, vector_info(entries)
        if self.autoreset_mode == AutoresetMode.NEXT_STEP:
            self._autoreset |= done
            self._pending = True
            self._schedule()
            return obs, rewards, terminated, truncated, vector_info(entries)
        rows = np.flatnonzero(done)
        final_obs = np.full(E, None, dtype=object)
        for i in rows:
            final_obs[i] = obs[i].copy()
        info = vector_info(entries, ~done)
        info |= {
            "final_obs": final_obs,
            "_final_obs": done,
            "final_info": vector_info(entries, done),
            "_final_info": done.copy(),
        }
        self._start_episodes(rows)
        obs[rows] = self._observation(rows)[rows]
        return obs, rewards, terminated, truncated, info

    def _inputs(
        self,
        a: NDArray[np.float64],
        entries: dict[str, tuple[NDArray, NDArray[np.bool_] | None]],
        stepping: NDArray[np.bool_] | None,
    ) -> NDArray | None:
        """Write every env's admissible input ``u = u_scale a`` into the kernel; on a task with
        a state set, the entry ``state_violation`` of the envs ``stepping`` (None: all) and the
        penalty, both on the pre-step states."""
        pb, kernel = self.problem, self._kernel
        u = kernel.z[pb.n :]
        np.multiply(a.T, self._u_scale, out=u)
        if self._box is not None and not self._reject:  # one clip for all envs
            np.clip(u, self._box[0], self._box[1], out=u)
        elif pb.input_set is not None:
            u[:] = admissible_input(pb, u.T, action=a, owner=self.name)[0].T
        if pb.state_set is None:
            return None
        violation, penalty = state_terms(pb, kernel.x)
        entries["state_violation"] = (violation, stepping)
        return penalty

    def _check_actions(self, actions: Any) -> tuple[NDArray[np.float64], float]:
        """The actions as float64 ``(num_envs, m)`` and their largest magnitude; bad actions
        are refused (``check_batch_actions``)."""
        if (
            type(actions) is np.ndarray
            and actions.shape == self._action_shape
            and actions.dtype.kind == "f"
        ):  # the common case, checked by one reduction
            a = actions.astype(np.float64)
            peak = float(np.maximum.reduce(np.abs(a), axis=None))  # NaN and inf propagate
            if math.isfinite(peak):
                return a, peak
        a = check_batch_actions(actions, self.num_envs, self.problem.m, "m", self.name)
        return a, float(np.abs(a).max())

    def _observation(self, rows: NDArray[np.intp]) -> NDArray[np.float32]:
        """The observations of every env; ``rows``, the envs just stepped or reset, draw their
        sensor noise block where due (the single env's ``_observation``)."""
        pb, t, E = self.problem, self._t, self.num_envs
        if self.observe == "state":
            if not self.time_aware:
                return np.ascontiguousarray(self._kernel.z[: pb.n].T, dtype=np.float32)
            values = self._kernel.x
        else:
            v = None
            if self._v is not None:
                if t == self._v_next:
                    due = rows[self._v_due[rows] == t]
                    left = pb.horizon + 1 - (t - self._start)
                    self._draw(self._v, self._v_rngs, due, left, self._v_factor, t)
                    self._v_due[due] += NOISE_BLOCK
                    self._v_next = int(self._v_due.min())
                v = self._v[:, t % NOISE_BLOCK].T
            values = self._kernel.output(v)
        obs = np.empty((E, self.single_observation_space.shape[0]), dtype=np.float32)
        obs[:, : values.shape[0]] = values.T
        if self.time_aware:
            obs[:, -1] = (t - self._start) / pb.horizon
        return obs


def reset_rows(
    options: dict[str, Any] | None, seed: Any, num_envs: int, started: bool, name: str
) -> NDArray[np.intp] | None:
    """The envs a partial reset restarts (``options["reset_mask"]``), or None for a full reset.

    Refused by a clear error: other options; a mask that is not a ``(num_envs,)`` bool array
    with some True; a seed with it; a partial reset before the first full one.

    Args:
        options: ``reset``'s options.
        seed: The ``seed`` given with them (None with a mask: the envs continue their own
            generators).
        num_envs: Envs of the batch.
        started: Whether a full reset came before.
        name: The env's name in the messages.
    """
    others = sorted(set(options or {}) - {"reset_mask"})
    if others:
        raise ValueError(f"{name}: reset takes no options but reset_mask; found {others}")
    mask = (options or {}).get("reset_mask")
    if mask is None:
        return None
    if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_ or mask.shape != (num_envs,):
        found = (
            f"{type(mask).__name__} of dtype {mask.dtype} and shape {mask.shape}"
            if isinstance(mask, np.ndarray)
            else type(mask).__name__
        )
        raise ValueError(
            f"{name}: options['reset_mask'] must be a bool numpy array of shape "
            f"(num_envs,) = ({num_envs},); found {found}"
        )
    if not mask.any():
        raise ValueError(f"{name}: options['reset_mask'] must mark at least one env; found none")
    if seed is not None:
        raise ValueError(
            f"{name}: a reset with options['reset_mask'] takes no seed (the envs it marks "
            f"continue their own generators); found seed={seed!r}"
        )
    if not started:
        raise RuntimeError(f"{name}: call reset() without reset_mask before a partial reset")
    return np.flatnonzero(mask)


#: An all-True mask per batch size, copied for each info (``np.ones`` costs several times more).
_ALL_TRUE: dict[int, NDArray[np.bool_]] = {}


def _every_env(num_envs: int) -> NDArray[np.bool_]:
    """A new all-True mask of ``num_envs`` envs."""
    mask = _ALL_TRUE.get(num_envs)
    if mask is None:
        mask = _ALL_TRUE[num_envs] = np.ones(num_envs, dtype=np.bool_)
    return mask.copy()


def vector_info(
    entries: dict[str, tuple[NDArray, NDArray[np.bool_] | None]],
    keep: NDArray[np.bool_] | None = None,
) -> dict[str, Any]:
    """Gymnasium's vector info of the envs ``keep`` (None: every env): for each key that one of
    them reports, its values (0 where not reported) and the mask ``_key`` of the envs that
    report it. An entry is ``(values, reported)``, ``reported`` None when every env reports."""
    info: dict[str, Any] = {}
    for key, (values, reported) in entries.items():
        if reported is None and keep is None:  # the common case
            info[key], info[f"_{key}"] = values, _every_env(values.shape[0])
            continue
        mask = keep if reported is None else reported if keep is None else reported & keep
        if mask.all():
            info[key], info[f"_{key}"] = values, mask.copy()
        elif mask.any():
            info[key] = np.where(mask, values, np.zeros_like(values))
            info[f"_{key}"] = mask.copy()
    return info


def check_batch_actions(
    actions: Any, num_envs: int, width: int, width_name: str, name: str
) -> NDArray[np.float64]:
    """A vector env's actions as float64 ``(num_envs, width)``, refused by a clear error when
    they are not real, of another shape, or not finite (naming the envs).

    Args:
        actions: What ``step`` was given.
        num_envs: Envs of the batch.
        width: Inputs per env.
        width_name: The name of ``width`` in the message (``m``, ``nu``).
        name: The env's name in the message.
    """
    a = real_array(actions, f"{name}: actions")
    if a.shape != (num_envs, width):
        raise ValueError(
            f"{name}: actions must have shape (num_envs, {width_name}) = ({num_envs}, {width}); "
            f"found shape {a.shape}"
        )
    if not math.isfinite(a.sum()):  # one reduction in the common case; NaN and inf propagate
        bad = np.flatnonzero(~np.isfinite(a).all(axis=1))
        if bad.size:  # else the sum overflowed on finite actions
            raise ValueError(
                f"{name}: actions must be finite; found NaN or inf in envs {bad[:10].tolist()}"
            )
    return a
