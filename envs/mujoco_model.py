"""A MuJoCo model about an equilibrium: tangent-space state errors, one env step, its
linearisation by finite differences and by ``mjd_transitionFD``.

The state error of a MuJoCo state ``(qpos, qvel)`` about an equilibrium ``(q*, 0)`` lies in the
tangent space: ``dx = (dq, qvel)`` with ``dq = mj_differentiatePos(q*, qpos)`` (``nv`` entries,
so ball and free joints work), ``2 nv`` entries in all. One env step holds the control and the
generalised force ``qfrc_applied`` over ``frame_skip`` calls of ``mj_step``.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.optimize
from numpy.typing import NDArray

from lqbench.envs.mujoco_kernel import (
    FLOOR_COORDINATES,
    anchor_to_floor,
    floor_chart,
    rotate_rows,
)

#: Relative step of the centred finite differences of the linearisations.
FD_EPS = 1e-6
#: Largest equilibrium residual accepted, relative to the model's gravity forces at the pose.
EQUILIBRIUM_RTOL = 1e-10


class EquilibriumError(ValueError):
    """No equilibrium was found; the message names the model and the residual."""


@dataclass(frozen=True, eq=False)
class Equilibrium:
    """An equilibrium of a MuJoCo model: ``qacc = 0`` at ``(qpos, qvel = 0, ctrl)``.

    Attributes:
        qpos: (nq,) pose. ctrl: (nu,) control.
        residual: (nv,) generalised force left, ``qfrc_inverse - qfrc_actuator`` from
            ``mj_inverse`` with ``qacc = 0`` (N or N m per coordinate).
    """

    qpos: NDArray[np.float64]
    ctrl: NDArray[np.float64]
    residual: NDArray[np.float64]


def residual_force(
    model: mujoco.MjModel, data: mujoco.MjData, qpos: NDArray, ctrl: NDArray
) -> NDArray[np.float64]:
    """``qfrc_inverse - qfrc_actuator`` at ``(qpos, qvel = 0, ctrl)`` with ``qacc = 0``: the
    generalised force that would still be needed to hold the pose (0 at an equilibrium)."""
    mujoco.mj_resetData(model, data)
    data.qpos[:] = qpos
    data.ctrl[:] = ctrl
    mujoco.mj_forward(model, data)
    actuator = data.qfrc_actuator.copy()
    data.qacc[:] = 0.0
    mujoco.mj_inverse(model, data)
    return data.qfrc_inverse - actuator


def solve_equilibrium(
    model: mujoco.MjModel,
    qpos: NDArray,
    *,
    free_qpos: tuple[int, ...] = (),
    name: str = "model",
) -> Equilibrium:
    """Solve ``residual_force(q, u) = 0`` for every control ``u`` and the pose coordinates
    ``q[free_qpos]`` (the other coordinates of ``qpos`` stay as given), by Newton's method with
    centred finite-difference Jacobians (least squares when the system is not square).

    Raises:
        EquilibriumError: The residual does not fall below ``EQUILIBRIUM_RTOL`` times the size
            of the gravity and bias forces at the pose (or 1e-10, whichever is larger).
    """
    data = mujoco.MjData(model)
    free = list(free_qpos)
    z = np.concatenate([np.zeros(model.nu), np.asarray(qpos, dtype=np.float64)[free]])
    base = np.array(qpos, dtype=np.float64)

    def unpack(z: NDArray) -> tuple[NDArray, NDArray]:
        q = base.copy()
        q[free] = z[model.nu :]
        return q, z[: model.nu]

    def f(z: NDArray) -> NDArray:
        return residual_force(model, data, *unpack(z))

    mujoco.mj_resetData(model, data)
    data.qpos[:] = base
    mujoco.mj_forward(model, data)
    scale = max(float(np.abs(data.qfrc_bias).max()), 1.0)
    tol = max(EQUILIBRIUM_RTOL * scale, 1e-10)
    r = f(z)
    for _ in range(50):
        if np.abs(r).max() <= tol:
            break
        J = np.empty((model.nv, z.size))
        for j in range(z.size):
            h = FD_EPS * max(1.0, abs(z[j]))
            e = np.zeros(z.size)
            e[j] = h
            J[:, j] = (f(z + e) - f(z - e)) / (2 * h)
        z = z - np.linalg.lstsq(J, r, rcond=None)[0]
        r = f(z)
    if not np.abs(r).max() <= tol:
        raise EquilibriumError(
            f"{name}: no equilibrium with qacc = 0 found by solving for the controls and qpos"
            f"{free}: residual generalised force {r} (largest accepted {tol:.3g})"
        )
    q, u = unpack(z)
    return Equilibrium(qpos=q, ctrl=u.copy(), residual=r)


def actuator_moments(model: mujoco.MjModel, data: mujoco.MjData) -> NDArray[np.float64]:
    """The dense actuator moment matrix (nu, nv) of the data (``qfrc_actuator = M' ctrl`` for
    motors), from MuJoCo's sparse ``actuator_moment`` (``mj_forward`` must have run)."""
    moments = np.zeros((model.nu, model.nv))
    mujoco.mju_sparse2dense(
        moments,
        data.actuator_moment.reshape(-1),
        data.moment_rownnz,
        data.moment_rowadr,
        data.moment_colind.reshape(-1),
    )
    return moments


def solve_contact_equilibrium(
    model: mujoco.MjModel,
    qpos: NDArray,
    *,
    height: int = 2,
    search: float = 1e-3,
    balance: tuple[str, ...] = (),
    name: str = "model",
) -> Equilibrium:
    """An equilibrium in contact, as MuJoCo's LQR tutorial finds it (``python/LQR.ipynb``),
    made exact by the angles of the ``balance`` joints.

    1. The height offset: ``qpos[height]`` is moved by the offset in ``[-search, search]``
       (2001 points, 1 um apart at the default) whose inverse dynamics at ``qacc = 0`` needs
       the smallest vertical force ``|qfrc_inverse[height]|``; here that offset is then
       refined to the sign change of that force next to it (Brent's method), so the vertical
       residual is zero to rounding rather than to the grid.
    2. The control: ``qfrc_inverse`` at that pose mapped through the actuator moments by least
       squares, ``u* = argmin |M' u - qfrc_inverse|`` (``actuator_moments``).

    3. The balance: steps 1 and 2 leave the torques on a free-floating root that the contact
       forces of the pose do not balance (the centre of pressure is not under the centre of
       mass), which no actuator can supply. With ``balance`` joints (hinges or slides, e.g.
       the stance foot's ankle), the controls, the height ``qpos[height]`` and those joints'
       positions are then solved together for a zero residual on every coordinate, by
       Levenberg-Marquardt from steps 1-2: tilting the foot moves the centre of pressure.

    Without ``balance`` the root torques stay in the residual (``Equilibrium.residual``), and
    the pose is no rest point of the dynamics: a closed loop about it settles elsewhere.

    Raises:
        EquilibriumError: No sign change of the vertical force in the search range; a
            ``balance`` name that is no hinge or slide joint of the model; or a residual above
            ``EQUILIBRIUM_RTOL`` of the gravity and bias forces on the actuated coordinates
            (every coordinate with ``balance``): the solve did not reach an equilibrium.
    """
    data = mujoco.MjData(model)
    base = np.array(qpos, dtype=np.float64)

    def inverse(offset: float) -> NDArray[np.float64]:
        mujoco.mj_resetData(model, data)
        data.qpos[:] = base
        data.qpos[height] += offset
        mujoco.mj_forward(model, data)
        data.qacc[:] = 0.0
        mujoco.mj_inverse(model, data)
        return data.qfrc_inverse.copy()

    offsets = np.linspace(-search, search, 2001)
    vertical = np.array([inverse(h)[height] for h in offsets])
    best = int(np.argmin(np.abs(vertical)))
    sides = [j for j in (best - 1, best) if 0 <= j < offsets.size - 1]
    bracket = [j for j in sides if vertical[j] * vertical[j + 1] <= 0]
    if not bracket:
        raise EquilibriumError(
            f"{name}: the vertical force {vertical[best]:.3g} N at the best height offset "
            f"{offsets[best]:.3g} m changes sign nowhere in +-{search} m: no pose in contact "
            "holds the body without an external vertical force"
        )
    j = bracket[0]
    offset = scipy.optimize.brentq(lambda h: inverse(h)[height], offsets[j], offsets[j + 1])
    q = base.copy()
    q[height] += offset
    qfrc = inverse(offset)
    moments = actuator_moments(model, data)
    ctrl = np.linalg.lstsq(moments.T, qfrc, rcond=None)[0]
    scale = max(float(np.abs(data.qfrc_bias).max()), 1.0)
    checked = np.abs(moments).sum(axis=0) > 0
    if balance:
        q, ctrl = _balance(model, data, q, ctrl, height, balance, name)
        checked = np.ones(model.nv, dtype=bool)
    residual = residual_force(model, data, q, ctrl)
    if not np.abs(residual[checked]).max() <= EQUILIBRIUM_RTOL * scale:
        what = "every coordinate" if balance else "the coordinates the actuators move"
        raise EquilibriumError(
            f"{name}: a residual {residual[checked]} is left on {what} (largest accepted "
            f"{EQUILIBRIUM_RTOL * scale:.3g})"
        )
    return Equilibrium(qpos=q, ctrl=ctrl, residual=residual)


def _balance(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    qpos: NDArray[np.float64],
    ctrl: NDArray[np.float64],
    height: int,
    balance: tuple[str, ...],
    name: str,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Step 3 of ``solve_contact_equilibrium``: the controls, ``qpos[height]`` and the
    positions of the ``balance`` joints with zero residual force on every coordinate."""
    scalar = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    names = [model.joint(i).name for i in range(model.njnt)]
    hinges = [n for i, n in enumerate(names) if int(model.jnt_type[i]) in scalar]
    coordinates = [height]
    for joint in balance:
        if joint not in hinges:
            raise EquilibriumError(
                f"balance of {name} must name hinge or slide joints of the model, one of "
                f"{hinges}; found {joint!r}"
            )
        coordinates.append(int(model.joint(joint).qposadr[0]))

    def unpack(z: NDArray) -> tuple[NDArray, NDArray]:
        q = qpos.copy()
        q[coordinates] = z[model.nu :]
        return q, z[: model.nu]

    z0 = np.concatenate([ctrl, qpos[coordinates]])
    fit = scipy.optimize.least_squares(
        lambda z: residual_force(model, data, *unpack(z)),
        z0,
        method="lm",
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
    )
    return unpack(fit.x)


class TangentStepper:
    """One env step of a model about an equilibrium, in tangent coordinates.

    Args:
        model: The MuJoCo model (no activation states: ``na = 0``).
        equilibrium: Its ``Equilibrium``.
        frame_skip: ``mj_step`` calls per env step (control and applied force held).
        anchor: The body stands on a flat floor on a free root (joint 0): after every step,
            and when a state is set, it is moved back to the equilibrium's horizontal position
            and heading (``mujoco_kernel.anchor_to_floor``). Sliding or turning the whole body
            on the floor changes none of its dynamics, and in contact at rest no input can do
            it, so without the anchor these are modes at ``lambda = 1`` that no input reaches;
            with it, they are ``lambda = 0``. The root's rotation error is then given in the
            world frame (``R* dq[3:6]``, ``root_frame``), so that the three floor coordinates
            of the state, ``dx[0]``, ``dx[1]`` and ``dx[5]``, are exactly 0 (in MuJoCo's frame
            of the root the turn about the vertical is a combination of three coordinates,
            which a float32 observation would not keep at 0).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        equilibrium: Equilibrium,
        frame_skip: int,
        *,
        anchor: bool = False,
    ) -> None:
        if model.na:
            raise ValueError(
                f"models with activation states are not supported; found na={model.na}"
            )
        if anchor and not (model.njnt and model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE):
            raise ValueError(
                "anchor needs a model whose first joint is a free joint; found joint types "
                f"{model.jnt_type[:1].tolist()}"
            )
        self.model, self.eq, self.frame_skip = model, equilibrium, frame_skip
        self.anchor = anchor
        #: the root's rotation matrix at q* (with ``anchor``): world = R* root frame
        self.root_frame: NDArray[np.float64] | None = None
        if anchor:
            R = np.empty(9)
            mujoco.mju_quat2Mat(R, equilibrium.qpos[3:7])
            self.root_frame = R.reshape(3, 3)
        self.data = mujoco.MjData(model)
        self.nv, self.nu = model.nv, model.nu

    def _anchor(self) -> None:
        if self.anchor:
            anchor_to_floor(self.data.qpos[None, :], self.data.qvel[None, :], self.eq.qpos)

    def set_state(self, dx: NDArray) -> None:
        """Put the data at the state error ``dx`` (2 nv,), time 0, no applied force (then
        anchored to the floor, with ``anchor``)."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        d.qpos[:] = self.eq.qpos
        dq = np.array(dx[: self.nv], dtype=np.float64)
        if self.root_frame is not None:  # the world frame's rotation error, in the root's
            rotate_rows(dq[None, 3:6], np.ascontiguousarray(self.root_frame.T))
        mujoco.mj_integratePos(m, d.qpos, dq, 1.0)
        d.qvel[:] = dx[self.nv :]
        self._anchor()

    def state(self) -> NDArray[np.float64]:
        """The state error ``dx`` (2 nv,) of the data."""
        dx = np.empty(2 * self.nv)
        self.state_into(dx)
        return dx

    def state_into(self, dx: NDArray[np.float64]) -> None:
        """Write the state error of the data into ``dx`` (2 nv,), a contiguous array."""
        d = self.data
        mujoco.mj_differentiatePos(self.model, dx[: self.nv], 1.0, self.eq.qpos, d.qpos)
        dx[self.nv :] = d.qvel
        if self.root_frame is not None:
            floor_chart(dx[None, :], self.root_frame)

    def advance(self, ctrl: NDArray, force: NDArray | None) -> None:
        """``frame_skip`` steps of the data with ``ctrl`` (nu,) and ``qfrc_applied = force``.

        The constraint solver's warm start is zeroed first, so that an env step is a function
        of the physics state (``mjSTATE_FULLPHYSICS``) and the inputs alone: the function that
        ``linearize`` differences (from ``mj_resetData``) and that a batched rollout from
        stored states (``mujoco.rollout``) computes. Within the step the sub-steps warm-start
        each other as usual; a model without active constraints is not affected at all.
        """
        m, d = self.model, self.data
        d.ctrl[:] = ctrl
        d.qfrc_applied[:] = 0.0 if force is None else force
        d.qacc_warmstart[:] = 0.0
        for _ in range(self.frame_skip):
            mujoco.mj_step(m, d)
        self._anchor()

    def step(self, dx: NDArray, du: NDArray, force: NDArray | None = None) -> NDArray[np.float64]:
        """The next state error from ``dx`` under ``u = u* + du`` and the applied force."""
        self.set_state(dx)
        self.advance(self.eq.ctrl + du, force)
        return self.state()

    def anchor_jacobian(self) -> NDArray[np.float64]:
        """(2nv, 2nv) the Jacobian at 0 of the state error as set (``set_state``, anchored)
        against the one asked for: the identity without ``anchor``; with it, the projection
        that zeroes the three floor coordinates, the root's ``x, y`` and its rotation about
        the world's vertical (``dx[5]``). The velocities' turn is of second order."""
        P = np.eye(2 * self.nv)
        if self.anchor:
            P[FLOOR_COORDINATES, FLOOR_COORDINATES] = 0.0
        return P

    def chart(self) -> NDArray[np.float64]:
        """(2nv, 2nv) ``T`` with ``dx = T dx_mujoco``: the identity, or with ``anchor`` the
        rotation ``R*`` on the root's rotation error (MuJoCo's root frame to the world's)."""
        T = np.eye(2 * self.nv)
        if self.root_frame is not None:
            T[3:6, 3:6] = self.root_frame
        return T

    def linearize(self) -> tuple[NDArray, NDArray, NDArray]:
        """``(A, B, G)`` of the whole step by centred finite differences of ``step``:
        ``dx+ = A dx + B du + G f`` to first order, with ``f`` the applied generalised force
        (with ``anchor``, exactly 0 on the three floor coordinates).

        Returns:
            A (2nv, 2nv), B (2nv, nu), G (2nv, nv).
        """
        n = 2 * self.nv
        zero_x, zero_u, zero_f = np.zeros(n), np.zeros(self.nu), np.zeros(self.nv)

        def jac(size: int, call) -> NDArray:
            out = np.empty((n, size))
            for j in range(size):
                e = np.zeros(size)
                e[j] = FD_EPS
                out[:, j] = (call(e) - call(-e)) / (2 * FD_EPS)
            return out

        A = jac(n, lambda e: self.step(zero_x + e, zero_u))
        B = jac(self.nu, lambda e: self.step(zero_x, zero_u + e))
        G = jac(self.nv, lambda e: self.step(zero_x, zero_u, zero_f + e))
        if self.anchor:
            # the anchored step has exactly zero rows and columns on the floor coordinates;
            # the differences leave the step's curvature there (about 1e-7), set to 0
            floor = list(FLOOR_COORDINATES)
            A[floor, :] = 0.0
            A[:, floor] = 0.0
            B[floor] = 0.0
            G[floor] = 0.0
        return A, B, G

    def transition_fd(self) -> tuple[NDArray, NDArray]:
        """``(A, B)`` of the whole step from MuJoCo's ``mjd_transitionFD`` (centred) of one
        ``mj_step`` at the equilibrium, composed over the sub-steps: ``A = A1^k``,
        ``B = sum_{i<k} A1^i B1`` (the state stays at the equilibrium, so every sub-step has
        the same Jacobians)."""
        m, d = self.model, self.data
        self.set_state(np.zeros(2 * self.nv))
        d.ctrl[:] = self.eq.ctrl
        n = 2 * self.nv
        A1, B1 = np.zeros((n, n)), np.zeros((n, self.nu))
        mujoco.mjd_transitionFD(m, d, FD_EPS, True, A1, B1, None, None)
        A, B = np.eye(n), np.zeros((n, self.nu))
        for _ in range(self.frame_skip):
            B = B + A @ B1
            A = A1 @ A
        return A, B


def continuous_jacobians(
    model: mujoco.MjModel, equilibrium: Equilibrium
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The continuous-time linearisation ``d/dt dx = Ac dx + Bc du`` at the equilibrium:
    ``Ac = [[0, I], [d qacc/d q, d qacc/d qvel]]``, ``Bc = [0; d qacc/d ctrl]``, the
    accelerations of ``mj_forward`` differenced centrally (positions in tangent coordinates).
    """
    data = mujoco.MjData(model)
    nv, nu = model.nv, model.nu

    def qacc(dx: NDArray, du: NDArray) -> NDArray:
        mujoco.mj_resetData(model, data)
        data.qpos[:] = equilibrium.qpos
        mujoco.mj_integratePos(model, data.qpos, np.ascontiguousarray(dx[:nv]), 1.0)
        data.qvel[:] = dx[nv:]
        data.ctrl[:] = equilibrium.ctrl + du
        mujoco.mj_forward(model, data)
        return data.qacc.copy()

    Ac = np.zeros((2 * nv, 2 * nv))
    Ac[:nv, nv:] = np.eye(nv)
    Bc = np.zeros((2 * nv, nu))
    for j in range(2 * nv):
        e = np.zeros(2 * nv)
        e[j] = FD_EPS
        Ac[nv:, j] = (qacc(e, np.zeros(nu)) - qacc(-e, np.zeros(nu))) / (2 * FD_EPS)
    for j in range(nu):
        e = np.zeros(nu)
        e[j] = FD_EPS
        Bc[nv:, j] = (qacc(np.zeros(2 * nv), e) - qacc(np.zeros(2 * nv), -e)) / (2 * FD_EPS)
    return Ac, Bc
