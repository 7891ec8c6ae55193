"""A natively batched Gymnasium vector env of a MuJoCo task: one multi-threaded
``mujoco.rollout`` call steps every env."""

from __future__ import annotations

import os
from typing import Any

import mujoco
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from mujoco import rollout
from numpy.typing import NDArray

from lqbench.envs.linear_env import (
    NOISE_BLOCK,
    episode_entropy,
    episode_streams,
    noise_block,
)
from lqbench.envs.mujoco_env import MUJOCO_MAX_CONTROL, MuJoCoPlant, MuJoCoQuadraticEnv
from lqbench.envs.mujoco_kernel import (
    INPUTS,
    PHYSICS,
    anchor_to_floor,
    in_region,
    quadratic_costs,
    tangent_states,
    terminal_costs,
)
from lqbench.envs.vector_env import check_batch_actions, reset_rows, spawn_seeds, vector_info

__all__ = ["MuJoCoQuadraticVectorEnv"]

_MODES = (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP, AutoresetMode.DISABLED)


def _count(name: str, value: Any, owner: str, least: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < least:
        raise ValueError(f"{name} of {owner} must be an integer >= {least}; found {value!r}")
    return int(value)


class MuJoCoQuadraticVectorEnv(VectorEnv):
    r"""## Description

    ``num_envs`` copies of ``MuJoCoQuadraticEnv(plant, ...)`` stepped together. Each env's
    physics state is a row of MuJoCo's ``mjSTATE_FULLPHYSICS`` vector; one call of
    ``mujoco.rollout`` (``frame_skip`` steps with the control and the generalised force held,
    on a pool of ``nthread`` threads that run without the GIL) advances every env, and the
    cost, noise, region and observation arithmetic is one numpy update for all of them
    (``mujoco_kernel``, shared with the single env).

    Env ``i`` after ``reset(seed=s)`` reproduces bit for bit (observations, rewards, flags,
    ``info``) the single env reset with ``seed=spawn_seeds(s, num_envs)[i]``, episode after
    episode: its initial state and noise come from its own generator exactly as the single
    env's, and the single env's step is the same function of the physics state (it zeroes the
    warm start at each env step, as a rollout does). A rollout stops stepping an env once
    MuJoCo warns (a diverging state); such an env's step is recomputed with ``mj_step`` alone,
    as the single env computes it.

    ## Spaces

    ``single_action_space`` and ``single_observation_space`` are the single env's;
    ``action_space`` and ``observation_space`` their batches ``(num_envs, .)``.

    ## Rewards, episode ends and info

    As the single env, per env: ``rewards[i] = -c_i`` (less the terminal cost or the lost
    penalty where the single env charges it). Each env's episode ends on its own (time limit,
    or lost when its state leaves the region), and ``info`` follows Gymnasium's vector
    convention, what ``SyncVectorEnv`` of single envs returns: ``info["cost"]`` with mask
    ``info["_cost"]``, and ``"terminal_cost"``, ``"lost"``, ``"large_action"`` with their masks
    on the envs whose single env reports them.

    ## Autoreset

    ``metadata["autoreset_mode"]`` is the instance's mode: ``NEXT_STEP`` (default: the step
    after an env's episode ended resets that env, returning its first observation, reward 0
    and no info), ``SAME_STEP`` (the step that ends it resets it at once; its last
    observation and info are in ``info["final_obs"]`` and ``info["final_info"]``, masked by
    ``info["_final_obs"]`` and ``info["_final_info"]``) or ``DISABLED`` (an env whose episode
    ended is left alone until ``reset`` restarts it, all envs or those of
    ``options["reset_mask"]``: its physics is not stepped, its action is ignored, and each
    step returns its last observation, reward 0, no flags and no info, so evaluation pays
    the physics of the episodes still running only).

    ## Arguments

    * ``plant``: the ``MuJoCoPlant``; ``num_envs`` >= 1.
    * ``autoreset_mode``: an ``AutoresetMode`` or its value string.
    * ``nthread``: rollout threads (0: the calling thread); None: as many as the cores this
      process may use, at most ``num_envs`` (one thread means the calling thread).
    * every other keyword: as ``MuJoCoQuadraticEnv``.

    ## Version History

    * v0: initial version.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "autoreset_modes": _MODES}  # noqa: RUF012

    def __init__(
        self,
        plant: MuJoCoPlant,
        num_envs: int,
        *,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        nthread: int | None = None,
        **env_options: Any,
    ) -> None:
        self.env = MuJoCoQuadraticEnv(plant, **env_options)
        owner = self.env.name
        E = _count("num_envs", num_envs, owner, 1)
        try:
            mode = AutoresetMode(autoreset_mode)
        except ValueError:
            mode = None
        if mode not in _MODES:
            raise ValueError(
                f"autoreset_mode of {owner} must be one of {[m.value for m in _MODES]}; "
                f"found {autoreset_mode!r}"
            )
        if nthread is None:
            nthread = min(E, len(os.sched_getaffinity(0)))
        nthread = _count("nthread", nthread, owner, 0)
        self.nthread = 0 if nthread == 1 else nthread
        self.num_envs = E
        self.autoreset_mode = mode
        self.metadata = {**type(self).metadata, "autoreset_mode": mode}
        env = self.env
        self.problem, self.observe, self.time_aware = env.problem, env.observe, env.time_aware
        self.model, self.frame_skip = env.model, env.frame_skip
        self.single_observation_space = env.observation_space
        self.single_action_space = env.action_space
        self.observation_space = batch_space(self.single_observation_space, E)
        self.action_space = batch_space(self.single_action_space, E)
        m = self.model
        self._n = 2 * m.nv
        self._nstate = mujoco.mj_stateSize(m, PHYSICS)
        self._physics = np.zeros((E, self._nstate))
        self._dx = np.zeros((E, self._n))
        self._z = np.zeros((E, self._n + m.nu))
        self._scratch = np.empty_like(self._z)
        self._k = np.full(E, -1, dtype=np.int64)
        self._autoreset = np.zeros(E, dtype=np.bool_)
        self._rngs: list[np.random.Generator] = []
        self._w_rngs: list[np.random.Generator | None] = [None] * E
        self._v_rngs: list[np.random.Generator | None] = [None] * E
        # env-major noise blocks, each env's drawn by the single env's own call
        self._w = None if env._w_factor is None else np.zeros((E, NOISE_BLOCK, m.nv))
        self._v = None if env._v_factor is None else np.zeros((E, NOISE_BLOCK, len(env._measured)))
        self._pool = rollout.Rollout(nthread=self.nthread)
        self._datas = [mujoco.MjData(m) for _ in range(max(self.nthread, 1))]
        self._work = mujoco.MjData(m)  # resets and recomputed steps

    @property
    def name(self) -> str:
        """The env's name in messages: the spec id when registered, else the task name."""
        return self.spec.id if self.spec is not None else self.env.name

    @property
    def states(self) -> NDArray[np.float64]:
        """The current state errors ``dx``, ``(num_envs, 2 nv)`` float64 (a copy)."""
        return self._dx.copy()

    @property
    def episode_steps(self) -> NDArray[np.int64]:
        """The steps each env has taken in its current episode, ``(num_envs,)`` (a copy)."""
        return self._k.copy()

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
                ``num_envs`` ints: env i is seeded with ``seed[i]``; None: the first call seeds
                from OS entropy, later calls continue each env's generator.
            options: Empty, or ``{"reset_mask": mask}`` (Gymnasium's partial reset, in either
                autoreset mode): a ``(num_envs,)`` bool array; only the envs it marks start a
                new episode, each from its own generator (as the single env's ``reset()``),
                the others go on with theirs. It takes no ``seed``.
        """
        E = self.num_envs
        rows = reset_rows(options, seed, E, bool(self._rngs), self.name)
        if rows is not None:
            for i in rows:
                self._start_episode(i)
            self._autoreset[rows] = False
            return self._observation(rows), {}
        if isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            super().reset(seed=int(seed))
            seeds: list[int | None] = list(spawn_seeds(int(seed), E))
        elif seed is None:
            seeds = [] if self._rngs else list(spawn_seeds(np.random.SeedSequence().entropy, E))
        else:
            seeds = list(seed)
            if len(seeds) != E:
                raise ValueError(
                    f"{self.name}: seed must be an int, None or a list of num_envs={E} ints; "
                    f"found a list of {len(seeds)}"
                )
        if seeds:
            self._rngs = [seeding.np_random(s)[0] for s in seeds]
        everyone = np.arange(E)
        for i in everyone:
            self._start_episode(i)
        self._autoreset[:] = False
        return self._observation(everyone), {}

    def _start_episode(self, i: int) -> None:
        """Env i's next episode from its generator, as ``MuJoCoQuadraticEnv.reset``."""
        env = self.env
        x0_rng, self._w_rngs[i], self._v_rngs[i] = episode_streams(episode_entropy(self._rngs[i]))
        dx0 = env._x0_std * x0_rng.standard_normal(self._n)
        stepper = env._stepper
        data = stepper.data
        stepper.set_state(dx0)
        mujoco.mj_getState(self.model, data, self._physics[i], PHYSICS)
        self._dx[i] = stepper.state()
        self._k[i] = 0

    # -- step ------------------------------------------------------------------------------

    def step(
        self, actions: NDArray[np.float32]
    ) -> tuple[
        NDArray[np.float32], NDArray[np.float64], NDArray[np.bool_], NDArray[np.bool_], dict
    ]:
        E = self.num_envs
        if self._k[0] < 0:
            raise RuntimeError(f"{self.name}: call reset() before step()")
        a = self._check_actions(actions)
        rewards = np.zeros(E)
        terminated, truncated = np.zeros(E, dtype=np.bool_), np.zeros(E, dtype=np.bool_)
        stepping, fresh = np.arange(E), np.arange(E)
        mode = self.autoreset_mode
        if mode == AutoresetMode.NEXT_STEP and self._autoreset.any():
            for i in np.flatnonzero(self._autoreset):
                self._start_episode(i)
            stepping = np.flatnonzero(~self._autoreset)
        elif mode == AutoresetMode.DISABLED and self._autoreset.any():  # over: left alone
            stepping = fresh = np.flatnonzero(~self._autoreset)
        entries: dict[str, tuple[NDArray, NDArray[np.bool_]]] = {}
        ended = np.zeros(E, dtype=np.bool_)
        if stepping.size:
            entries = self._advance(a, stepping, rewards, terminated, truncated)
            ended = terminated | truncated
        obs = self._observation(fresh)
        if mode != AutoresetMode.SAME_STEP:
            self._autoreset = ended | self._autoreset if mode == AutoresetMode.DISABLED else ended
            return obs, rewards, terminated, truncated, vector_info(entries)
        info = vector_info(entries, ~ended)
        if ended.any():
            rows = np.flatnonzero(ended)
            final_obs = np.full(E, None, dtype=object)
            for i in rows:
                final_obs[i] = obs[i].copy()
                self._start_episode(i)
            obs[rows] = self._observation(rows)[rows]
            info |= {
                "final_obs": final_obs,
                "_final_obs": ended,
                "final_info": vector_info(entries, ended),
                "_final_info": ended.copy(),
            }
        return obs, rewards, terminated, truncated, info

    def _advance(
        self,
        a: NDArray[np.float64],
        stepping: NDArray[np.int64],
        rewards: NDArray[np.float64],
        terminated: NDArray[np.bool_],
        truncated: NDArray[np.bool_],
    ) -> dict[str, tuple[NDArray, NDArray[np.bool_]]]:
        """One step of the envs ``stepping`` (as ``MuJoCoQuadraticEnv.step``); fills their
        rewards and flags in place and returns each info key's values and the envs that
        report it."""
        env, E, T, n = self.env, self.num_envs, self.problem.horizon, self._n
        largest = np.abs(a).max(axis=1)
        if env.saturate:
            a = np.clip(a, -1.0, 1.0)
        z = self._z
        du = z[:, n:]
        np.multiply(env.u_scale, a, out=du)
        z[:, :n] = self._dx
        cost = quadratic_costs(z, env.cost_weights, self._scratch)
        k = self._k
        force = None
        if self._w is not None:
            for i in stepping[k[stepping] % NOISE_BLOCK == 0]:
                steps = min(NOISE_BLOCK, T - int(k[i]))
                self._w[i, :steps] = noise_block(self._w_rngs[i], steps, env._w_factor)
            force = self._w[np.arange(E), k % NOISE_BLOCK]
        ctrl = env.equilibrium.ctrl + du
        # MuJoCo zeroes a control beyond mjMAXVAL (with a warning) instead of applying it
        applicable = np.abs(ctrl).max(axis=1) <= MUJOCO_MAX_CONTROL
        run = stepping[applicable[stepping]]
        if run.size:
            self._roll(run, ctrl[run], None if force is None else force[run])
            if env._stepper.anchor:  # as the single env's stepper after its steps
                rows = self._physics[run]
                nq = self.model.nq
                anchor_to_floor(
                    rows[:, 1 : 1 + nq], rows[:, 1 + nq : 1 + nq + n // 2], env.equilibrium.qpos
                )
                self._physics[run] = rows
            self._dx[run] = self._tangent(run)
        k[stepping] += 1
        rewards[stepping] = -cost[stepping]
        step_mask = np.zeros(E, dtype=np.bool_)
        step_mask[stepping] = True
        lost = step_mask & ~(applicable & in_region(self._dx, env.region))  # NaN: outside
        done = step_mask & (k == T)
        cut = lost & ~done
        penalty = (T - k) * env._bound_rate + env._bound_terminal
        rewards[cut] -= penalty[cut]
        terminal = np.zeros(E)
        if done.any():
            ends = np.flatnonzero(done)
            terminal[ends] = terminal_costs(self._dx[ends], env._terminal)
            if not self.problem.infinite_horizon:
                rewards[ends] -= terminal[ends]
        terminal[cut] = penalty[cut]
        terminated[:] = cut | (done & (not self.problem.infinite_horizon))
        truncated[:] = done & self.problem.infinite_horizon
        entries = {"cost": (cost, step_mask)}
        if env.large_action is not None:
            entries["large_action"] = (largest, step_mask & (largest > env.large_action))
        entries["lost"] = (lost, lost)
        entries["terminal_cost"] = (terminal, cut | done)
        return entries

    def _tangent(self, rows: NDArray[np.int64]) -> NDArray[np.float64]:
        out = np.empty((rows.size, self._n))
        tangent_states(
            self.model,
            self.env.equilibrium.qpos,
            self._physics[rows],
            out,
            self.env._stepper.root_frame,
        )
        return out

    def _roll(
        self, rows: NDArray[np.int64], ctrl: NDArray[np.float64], force: NDArray | None
    ) -> None:
        """``frame_skip`` steps of the physics rows ``rows`` with the inputs held."""
        m, fs, nu = self.model, self.frame_skip, self.model.nu
        count = rows.size
        control = np.zeros((count, fs, nu + m.nv))
        control[:, :, :nu] = ctrl[:, None, :]
        if force is not None:
            control[:, :, nu:] = force[:, None, :]
        start = np.ascontiguousarray(self._physics[rows])
        out = np.empty((count, fs, self._nstate))
        chunk = -(-count // max(self.nthread, 1))
        self._pool.rollout(
            [m] * count,
            self._datas,
            start,
            control,
            control_spec=INPUTS,
            skip_checks=True,
            nstep=fs,
            state=out,
            chunk_size=chunk,
        )
        self._physics[rows] = out[:, -1]
        # a rollout stops stepping after MuJoCo's first warning: time stops there
        before = out[:, -2, 0] if fs > 1 else start[:, 0]
        for j in np.flatnonzero(out[:, -1, 0] == before):
            self._physics[rows[j]] = self._step_alone(start[j], control[j, 0])

    def _step_alone(self, start: NDArray, inputs: NDArray) -> NDArray[np.float64]:
        """One env step from a physics row with ``mj_step`` (what the single env runs)."""
        m, d = self.model, self._work
        mujoco.mj_resetData(m, d)
        mujoco.mj_setState(m, d, start, PHYSICS)
        mujoco.mj_setState(m, d, inputs, INPUTS)
        d.qacc_warmstart[:] = 0.0
        for _ in range(self.frame_skip):
            mujoco.mj_step(m, d)
        out = np.empty(self._nstate)
        mujoco.mj_getState(m, d, out, PHYSICS)
        return out

    def _check_actions(self, actions: Any) -> NDArray[np.float64]:
        return check_batch_actions(actions, self.num_envs, self.model.nu, "nu", self.name)

    def _observation(self, rows: NDArray[np.int64]) -> NDArray[np.float32]:
        """The observations of every env (``rows``, those just stepped or reset, draw their
        sensor noise block where due, as the single env's ``_observation``)."""
        env, k, T, E = self.env, self._k, self.problem.horizon, self.num_envs
        if self.observe == "state":
            values = self._dx
        else:
            values = self._dx[:, env._measured]
            if self._v is not None:
                for i in rows[k[rows] % NOISE_BLOCK == 0]:
                    steps = min(NOISE_BLOCK, T + 1 - int(k[i]))
                    self._v[i, :steps] = noise_block(self._v_rngs[i], steps, env._v_factor)
                values = values + self._v[np.arange(E), k % NOISE_BLOCK]
        obs = np.empty((E, self.single_observation_space.shape[0]), dtype=np.float32)
        obs[:, : values.shape[1]] = values
        if self.time_aware:
            obs[:, -1] = k / T
        return obs

    def close_extras(self, **kwargs: Any) -> None:
        if self._pool.rollout_ is not None:
            self._pool.close()
