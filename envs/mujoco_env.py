"""Gymnasium environment for a nonlinear MuJoCo plant with a quadratic cost about an equilibrium,
and its linear twin (``linearize()``)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import gymnasium as gym
import mujoco
import numpy as np
import scipy.linalg
from gymnasium import spaces
from numpy.typing import NDArray

from lqbench.envs.linear_env import (
    LARGE_ACTION,
    NOISE_BLOCK,
    check_large_action,
    episode_entropy,
    episode_streams,
    noise_block,
    noise_factor,
)
from lqbench.envs.mujoco_kernel import CoupledWeights, quadratic_costs, terminal_costs
from lqbench.envs.mujoco_model import Equilibrium, TangentStepper, solve_equilibrium
from lqbench.envs.problem import LQProblem, ProblemError
from lqbench.lq.validation import real_array

#: ``max`` and ``all`` of a vector without ``ndarray.max``'s Python wrapper (a step is a few
#: microseconds of MuJoCo, so its Python overhead is what the env adds)
_largest, _every = np.maximum.reduce, np.logical_and.reduce
#: Action dtypes taken as they are (anything else goes through ``real_array``'s checks).
_FLOATS = (np.dtype(np.float32), np.dtype(np.float64))
#: MuJoCo's ``mjMAXVAL``: a control of larger magnitude is zeroed by ``mj_step``, not applied.
MUJOCO_MAX_CONTROL = 1e10

#: Integrator names -> MuJoCo's enum (``mjd_transitionFD`` supports all but RK4).
INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
}


@dataclass(frozen=True, eq=False)
class MuJoCoPlant:
    """A MuJoCo model with the quadratic cost, noise, initial spread and region of its task.

    All vectors over the state error ``dx = (dq, qvel)`` have ``2 nv`` entries (tangent
    coordinates, ``mujoco_model``), those over the inputs ``nu`` entries (actuator units).

    Attributes:
        name: Plant name (``MuJoCoCartPole``).
        model_path: The MJCF file. Every actuator must be ``ctrllimited``: its ``ctrlrange``
            half-width is the input for action 1.
        frame_skip: ``mj_step`` calls per env step.
        state_weights: Diagonal of ``Q`` (per env step).
        input_weights: Diagonal of ``R`` (per env step, per actuator unit squared).
        force_noise: (nv,) standard deviation of the generalised force ``qfrc_applied`` drawn
            for each env step and held over its sub-steps [N or N m].
        x0_std: (2nv,) standard deviation of ``dx[0]`` at spread 1.
        region: (2nv,) the episode is lost when some ``|dx_i| > region_i``.
        measured: The position coordinates (indices into ``dq``) the ``-PO`` sensors measure.
        sensor_noise: Standard deviation of each of those sensors.
        free_qpos: ``qpos`` coordinates solved for in the equilibrium (besides the controls).
        horizon: Episode length in env steps.
        timestep: ``mj_step`` time step [s]; None: the model's.
        keyframe: The model keyframe whose ``qpos`` starts the equilibrium search; None: the
            model's ``qpos0``.
        equilibrium_solver: ``solver(model, qpos, name=...) -> Equilibrium``; None:
            ``solve_equilibrium`` over the controls and ``free_qpos``.
        state_cost: ``state_cost(model, equilibrium) -> Q`` (2nv, 2nv), a full state weight
            in MuJoCo's tangent coordinates (with ``floor_anchor`` carried to the state's
            chart, ``T Q T'``, ``TangentStepper.chart``); then ``state_weights`` is empty.
            None: ``Q = diag(state_weights)``.
        floor_anchor: The body stands on a flat floor on a free root: after every step it is
            moved back to the equilibrium's horizontal position and heading, which changes
            none of its dynamics (``TangentStepper``'s ``anchor``).
        solver_tolerance: The constraint solver's ``opt.tolerance``; None: the model's. The
            solver stops once an iteration improves its cost by less than it, which makes the
            step a function of the state only to about that relative size: centred differences
            with step FD_EPS amplify it by 1 / FD_EPS.
    """

    name: str
    model_path: Path
    frame_skip: int
    state_weights: tuple[float, ...]
    input_weights: tuple[float, ...]
    force_noise: tuple[float, ...]
    x0_std: tuple[float, ...]
    region: tuple[float, ...]
    measured: tuple[int, ...]
    sensor_noise: tuple[float, ...]
    free_qpos: tuple[int, ...] = ()
    horizon: int = 250
    timestep: float | None = None
    keyframe: int | None = None
    equilibrium_solver: Callable[..., Equilibrium] | None = None
    state_cost: Callable[[mujoco.MjModel, Equilibrium], NDArray[np.float64]] | None = None
    floor_anchor: bool = False
    solver_tolerance: float | None = None

    def load(self, timestep: float | None = None, integrator: str | None = None) -> mujoco.MjModel:
        """The compiled model, with ``timestep`` (or the plant's) as its time step and
        ``integrator`` (a key of ``INTEGRATORS``; None: the model's)."""
        model = mujoco.MjModel.from_xml_path(str(self.model_path))
        step = timestep if timestep is not None else self.timestep
        if step is not None:
            model.opt.timestep = step
        if integrator is not None:
            if integrator not in INTEGRATORS:
                raise ValueError(
                    f"integrator of {self.name} must be one of {sorted(INTEGRATORS)}; "
                    f"found {integrator!r}"
                )
            model.opt.integrator = INTEGRATORS[integrator]
        if self.solver_tolerance is not None:
            model.opt.tolerance = self.solver_tolerance
        # a diverging state ends the episode as lost instead of being reset by MuJoCo
        model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_AUTORESET
        return model


def _positive_number(name: str, value: Any, owner: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not 0 < value < np.inf:
        raise ValueError(f"{name} of {owner} must be a finite number > 0; found {value!r}")
    return float(value)


class MuJoCoQuadraticEnv(gym.Env[NDArray[np.float32], NDArray[np.float32]]):
    r"""## Description

    A MuJoCo model stepped ``frame_skip`` times per env step with the control and a random
    generalised force held, scored by a quadratic cost about an equilibrium
    ``(q*, qvel = 0, u*)``:

    .. math::
        c_k = dx_k' Q\, dx_k + du_k' R\, du_k,\qquad
        dx = (\mathrm{mj\_differentiatePos}(q^*, q),\ \dot q),\quad du = u - u^*.

    The equilibrium comes from ``mj_inverse`` with ``qacc = 0``: ``u*`` and the plant's
    ``free_qpos`` coordinates are solved so that the residual generalised force vanishes
    (``solve_equilibrium``). ``linearize()`` returns the linear twin, an ``LQProblem`` whose
    optimum is the small-signal reference (``env.unwrapped.problem`` is that twin).

    ## Action Space

    ``Box(-1, 1, (nu,), float32)``: ``u = u* + h a`` with ``h`` the half-width of each
    actuator's ``ctrlrange`` (the twin's ``u_scale``), applied as given (MuJoCo's clamping
    disabled) unless ``saturate``, which clips ``a`` to ``[-1, 1]`` (the ``ctrlrange`` when
    ``u*`` is its centre). Non-finite or wrongly shaped actions raise ``ValueError``; a step
    whose largest ``|a|`` exceeds ``large_action`` reports it as ``info["large_action"]``.

    ## Observation Space

    ``Box(-inf, inf, (d,), float32)``: ``observe="state"``: ``dx`` (``2 nv``); ``"output"``:
    ``y = dq[measured] + v``, joint-position sensors with white noise. With ``time_aware``
    the normalised time ``k / T`` is appended.

    ## Rewards

    ``r = -c`` in the plant's units, ``info["cost"] = c`` (on the state before the step). The
    last step reports ``info["terminal_cost"] = dx_T' Qf dx_T`` (``Qf = P_inf`` of the twin on
    an infinite-horizon task, kept out of the reward there; added on a finite one).

    ## Starting State

    ``dx[0] ~ N(0, diag((spread * x0_std)^2))``. ``dx[0]``, the generalised forces
    ``f ~ N(0, diag(force_noise^2))`` and the sensor noise come from three generators derived
    from the episode seed (``episode_streams``): no draw depends on the actions.

    ## Episode End

    Truncated (infinite horizon) or terminated (finite) after ``T`` steps. When the state
    leaves the plant's region (some ``|dx_i| > region_i``, or not finite) before step ``T``,
    the episode is *lost*: it terminates with ``info["lost"] = True`` and
    ``info["terminal_cost"]`` is the held-at-the-bound penalty
    ``(T - k) sum_i Q_ii region_i^2 + sum_i Qf_ii region_i^2`` (``k`` steps done), charged in
    the reward too: a lost episode is charged as if its state were held at the region's
    bound in every coordinate to the end, so that falling is not a way to stop paying. An input
    beyond MuJoCo's largest control (``MUJOCO_MAX_CONTROL``, which ``mj_step`` would zero
    instead of applying) is not applied and loses the episode the same way.

    ## Arguments

    * ``plant``: the ``MuJoCoPlant``.
    * ``observe``: ``"state"`` or ``"output"``.
    * ``spread``: multiple of ``x0_std`` (> 0).
    * ``finite_qf_factor``: None: infinite-horizon task; a number: finite task with
      ``Qf = finite_qf_factor * P_inf``.
    * ``saturate``, ``time_aware``, ``large_action``: as above.
    * ``frame_skip``, ``timestep``, ``integrator``: override the plant's (``INTEGRATORS``).

    ## Version History

    * v0: initial version.
    """

    metadata = {"render_modes": []}  # noqa: RUF012

    def __init__(
        self,
        plant: MuJoCoPlant,
        *,
        observe: Literal["state", "output"] = "state",
        spread: float = 1.0,
        finite_qf_factor: float | None = None,
        saturate: bool = False,
        time_aware: bool = False,
        large_action: float | None = LARGE_ACTION,
        frame_skip: int | None = None,
        timestep: float | None = None,
        integrator: str | None = None,
        task_name: str | None = None,
        render_mode: None = None,
    ) -> None:
        if not isinstance(plant, MuJoCoPlant):
            raise TypeError(f"plant must be a MuJoCoPlant; found {type(plant).__name__}")
        owner = task_name or plant.name
        if observe not in ("state", "output"):
            raise ValueError(f"observe of {owner} must be 'state' or 'output'; found {observe!r}")
        if render_mode is not None:
            raise ValueError(f"render_mode must be None (no rendering); found {render_mode!r}")
        self.plant = plant
        self.observe = observe
        self.spread = _positive_number("spread", spread, owner)
        self.saturate = bool(saturate)
        self.time_aware = bool(time_aware)
        self.large_action = check_large_action(large_action, owner)
        self.frame_skip = plant.frame_skip if frame_skip is None else frame_skip
        if isinstance(self.frame_skip, bool) or not isinstance(self.frame_skip, int):
            raise ValueError(f"frame_skip of {owner} must be an integer >= 1; found {frame_skip!r}")
        if self.frame_skip < 1:
            raise ValueError(f"frame_skip of {owner} must be an integer >= 1; found {frame_skip!r}")
        self._owner = owner
        model = plant.load(timestep, integrator)
        self.model = model
        nv, nu = model.nv, model.nu
        for name, value, size in (
            ("state_weights", plant.state_weights, 0 if plant.state_cost else 2 * nv),
            ("x0_std", plant.x0_std, 2 * nv),
            ("region", plant.region, 2 * nv),
            ("input_weights", plant.input_weights, nu),
            ("force_noise", plant.force_noise, nv),
            ("sensor_noise", plant.sensor_noise, len(plant.measured)),
        ):
            if len(value) != size:
                raise ValueError(f"{name} of {owner} must have {size} entries; found {len(value)}")
        if not np.all(model.actuator_ctrllimited):
            raise ValueError(
                f"{owner}: every actuator needs a ctrlrange (it sets the input for action 1); "
                f"found ctrllimited={model.actuator_ctrllimited.tolist()}"
            )
        pose = model.qpos0 if plant.keyframe is None else model.key_qpos[plant.keyframe]
        if plant.equilibrium_solver is None:
            self.equilibrium: Equilibrium = solve_equilibrium(
                model, pose.copy(), free_qpos=plant.free_qpos, name=owner
            )
        else:
            self.equilibrium = plant.equilibrium_solver(model, pose.copy(), name=owner)
        if not self.saturate:
            model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CLAMPCTRL
        self.u_scale = 0.5 * (model.actuator_ctrlrange[:, 1] - model.actuator_ctrlrange[:, 0])
        if plant.state_cost is None:
            self.Q = np.diag(np.asarray(plant.state_weights, dtype=np.float64))
        else:
            self.Q = np.array(plant.state_cost(model, self.equilibrium), dtype=np.float64)
            if self.Q.shape != (2 * nv, 2 * nv):
                raise ValueError(
                    f"state_cost of {owner} must return a ({2 * nv}, {2 * nv}) matrix; found "
                    f"shape {self.Q.shape}"
                )
        self.R = np.diag(np.asarray(plant.input_weights, dtype=np.float64))
        self.region = np.asarray(plant.region, dtype=np.float64)
        self._stepper = TangentStepper(
            model, self.equilibrium, self.frame_skip, anchor=plant.floor_anchor
        )
        if plant.floor_anchor:  # the weight in the anchored state's chart
            T = self._stepper.chart()
            Q = T @ self.Q @ T.T
            self.Q = 0.5 * (Q + Q.T)
        self._x0_std = self.spread * np.asarray(plant.x0_std, dtype=np.float64)
        self._w_factor = noise_factor(np.diag(np.square(plant.force_noise)))
        self._measured = np.asarray(plant.measured, dtype=np.int64)
        V = np.diag(np.square(plant.sensor_noise))
        self._v_factor = noise_factor(V) if observe == "output" else None
        self.problem = self.linearize(finite_qf_factor=finite_qf_factor)
        pb = self.problem
        self._terminal = pb.terminal_weight
        self._bound_rate = float(np.sum(np.diag(self.Q) * self.region**2))
        self._bound_terminal = float(np.sum(np.diag(self._terminal) * self.region**2))
        obs_dim = (2 * nv if observe == "state" else len(plant.measured)) + int(self.time_aware)
        self.observation_space = spaces.Box(-np.inf, np.inf, (obs_dim,), np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (nu,), np.float32)
        self._finite_qf_factor = finite_qf_factor
        #: the stage cost's weights (``mujoco_kernel.quadratic_costs``): [diag Q, diag R], or
        #: the block-diagonal matrix of Q and R split where Q is not diagonal
        self.cost_weights: NDArray[np.float64] | CoupledWeights
        if np.count_nonzero(self.Q - np.diag(np.diag(self.Q))):
            self.cost_weights = CoupledWeights.of(scipy.linalg.block_diag(self.Q, self.R))
        else:
            self.cost_weights = np.concatenate([np.diag(self.Q), np.diag(self.R)])
        # [dx, du] of the step; no views are kept as attributes (a deep copy would split them)
        self._z = np.zeros((1, 2 * nv + nu))
        self._scratch = np.empty_like(self._z)
        self._dx = np.zeros(2 * nv)
        self._ctrl = np.zeros(nu)
        self._T, self._infinite = pb.horizon, pb.infinite_horizon
        self._k = -1

    # -- the linear twin -------------------------------------------------------------------

    def linearize(self, *, finite_qf_factor: float | None = None) -> LQProblem:
        """The linear twin of the task: ``dx+ = A dx + B du + w`` about the equilibrium.

        ``A``, ``B`` and the force map ``G`` are centred finite differences of the whole env
        step (``TangentStepper.linearize``); ``B`` acts on physical inputs with
        ``u_scale = h`` (so the twin's normalised actions are the env's); ``Q``, ``R`` are the
        cost's; ``W = G diag(force_noise^2) G'``; ``x0 ~ N(0, diag((spread x0_std)^2))``
        (anchored to the floor with ``floor_anchor``: ``P diag P'``, ``P`` the anchor's
        Jacobian); on ``-PO`` ``C`` selects the measured positions and
        ``V = diag(sensor_noise^2)``.

        Args:
            finite_qf_factor: None: the env's own task (the default); else the finite task
                with ``Qf = finite_qf_factor * P_inf``.

        Raises:
            ProblemError: The twin is not a valid LQ problem (e.g. not stabilisable).
        """
        if finite_qf_factor is None:
            finite_qf_factor = getattr(self, "_finite_qf_factor", None)
        A, B, G = self.step_jacobians()
        nv = self.model.nv
        x0_cov = np.diag(self._x0_std**2)
        if self._stepper.anchor:
            P = self._stepper.anchor_jacobian()
            x0_cov = P @ x0_cov @ P.T
            x0_cov = 0.5 * (x0_cov + x0_cov.T)
        force_var = np.diag(np.square(self.plant.force_noise))
        W = G @ force_var @ G.T
        options: dict[str, Any] = {}
        if self.observe == "output":
            options["C"] = np.eye(2 * nv)[self._measured]
            options["V"] = np.diag(np.square(self.plant.sensor_noise))
        pb = LQProblem(
            A,
            B,
            self.Q,
            self.R,
            W=0.5 * (W + W.T),
            x0_mean=np.zeros(2 * nv),
            x0_cov=x0_cov,
            horizon=self.plant.horizon,
            u_scale=self.u_scale,
            saturate=self.saturate,
            dt=float(self.model.opt.timestep * self.frame_skip),
            name=self._owner,
            **options,
        )
        if finite_qf_factor is not None:
            factor = _positive_number("finite_qf_factor", finite_qf_factor, self._owner)
            pb = pb.replace(Qf=factor * pb.terminal_weight)
        return pb

    def step_jacobians(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(A, B, G)`` of the env step, ``dx+ = A dx + B du + G f`` to first order in the
        state error, the input and the applied generalised force ``f`` (centred differences,
        ``TangentStepper.linearize``); ``linearize()`` builds the twin from them."""
        stepper = TangentStepper(
            self.model, self.equilibrium, self.frame_skip, anchor=self._stepper.anchor
        )
        return stepper.linearize()

    def transition_fd(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(A, B)`` of the env step from ``mjd_transitionFD`` composed over the sub-steps.

        Raises:
            ValueError: The model integrates with RK4, which ``mjd_transitionFD`` does not
                support (build the env with another ``integrator`` to compare).
        """
        if self.model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4:
            raise ValueError(
                f"{self.name}: mjd_transitionFD does not support the RK4 integrator; found "
                "integrator RK4 (build the env with integrator='euler', 'implicit' or "
                "'implicitfast')"
            )
        return TangentStepper(self.model, self.equilibrium, self.frame_skip).transition_fd()

    # -- the env ---------------------------------------------------------------------------

    @property
    def name(self) -> str:
        """The env's name in messages: the spec id when registered, else the task name."""
        return self.spec.id if self.spec is not None else self._owner

    @property
    def state(self) -> NDArray[np.float64]:
        """The current state error ``dx`` (float64, a copy)."""
        return self._dx.copy()

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        super().reset(seed=seed)
        if options:
            raise ValueError(f"{self.name}: reset takes no options; found {sorted(options)}")
        x0_rng, self._w_rng, self._v_rng = episode_streams(episode_entropy(self.np_random))
        dx0 = self._x0_std * x0_rng.standard_normal(self._x0_std.shape[0])
        self._stepper.set_state(dx0)
        self._stepper.state_into(self._dx)
        self._k = 0
        return self._observation(), {}

    def step(
        self, action: NDArray[np.float32]
    ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        T, nu = self._T, self.model.nu
        if self._k < 0 or self._k >= T:
            raise RuntimeError(f"{self.name}: call reset() before step() (episode is over)")
        if type(action) is np.ndarray and action.dtype in _FLOATS and action.shape == (nu,):
            a = action.astype(np.float64)
        else:
            a = real_array(action, f"{self.name}: action")
            if a.shape != (nu,) and not (a.shape == () and nu == 1):
                raise ValueError(
                    f"{self.name}: action must have shape ({nu},); found shape {a.shape}"
                )
            a = a.reshape(nu).copy()
        largest = float(_largest(np.abs(a)))  # NaN or inf where an entry is
        if not math.isfinite(largest):
            raise ValueError(f"{self.name}: action must be finite; found {a}")
        if self.saturate:
            np.clip(a, -1.0, 1.0, out=a)
        z, n = self._z, self._dx.shape[0]
        z[0, :n] = self._dx
        du = z[0, n:]
        np.multiply(self.u_scale, a, out=du)
        cost = float(quadratic_costs(z, self.cost_weights, self._scratch)[0])
        k = self._k
        if k % NOISE_BLOCK == 0:
            self._w = noise_block(self._w_rng, min(NOISE_BLOCK, T - k), self._w_factor)
        force = None if self._w is None else self._w[k % NOISE_BLOCK]
        ctrl = np.add(self.equilibrium.ctrl, du, out=self._ctrl)
        # MuJoCo zeroes a control beyond mjMAXVAL (with a warning) instead of applying it
        applicable = float(_largest(np.abs(ctrl))) <= MUJOCO_MAX_CONTROL
        if applicable:
            self._stepper.advance(ctrl, force)
            self._stepper.state_into(self._dx)
        self._k += 1
        info: dict[str, Any] = {"cost": cost}
        if self.large_action is not None and largest > self.large_action:
            info["large_action"] = largest
        reward = -cost
        # NaN: outside (``in_region`` of the vector env, the same booleans)
        lost = not (applicable and _every(np.abs(self._dx) <= self.region))
        done = self._k == T
        terminated = done and not self._infinite
        truncated = done and self._infinite
        if lost:
            info["lost"] = True
        if lost and not done:
            penalty = (T - self._k) * self._bound_rate + self._bound_terminal
            info["terminal_cost"] = penalty
            reward -= penalty
            terminated = True
        elif done:
            terminal = float(terminal_costs(self._dx[None], self._terminal)[0])
            info["terminal_cost"] = terminal
            if terminated:
                reward -= terminal
        return self._observation(), reward, terminated, truncated, info

    def _observation(self) -> NDArray[np.float32]:
        k, T = self._k, self._T
        if self.observe == "state":
            values = self._dx
        else:
            if k % NOISE_BLOCK == 0:
                self._v = noise_block(self._v_rng, min(NOISE_BLOCK, T + 1 - k), self._v_factor)
            values = self._dx[self._measured]
            if self._v is not None:
                values = values + self._v[k % NOISE_BLOCK]
        if not self.time_aware:
            return values.astype(np.float32)
        obs = np.empty(values.shape[0] + 1, dtype=np.float32)
        obs[:-1] = values
        obs[-1] = k / T
        return obs


__all__ = ["MuJoCoPlant", "MuJoCoQuadraticEnv", "ProblemError"]
