"""Batched arithmetic of a MuJoCo task's step, shared by the single and the vector env.

Both envs call these functions on arrays laid out ``(batch, coordinate)``, the single env with
batch 1. Every elementwise numpy operation rounds each entry identically whatever the batch
size, and every sum is numpy's reduction along one contiguous row of a fixed length (the same
pairwise summation for each row, whatever the number of rows), so env ``i`` of the vector env
computes bit for bit what the single env computes from the same state. No BLAS call is made:
its kernels may group a sum differently with the batch size.

The physics state of a batch row is MuJoCo's ``mjSTATE_FULLPHYSICS`` vector (``mj_getState``):
``time``, then ``qpos`` (nq) and ``qvel`` (nv), then the model's other physics state
(activations, history, plugins), whatever the model has of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

#: The ``mj_getState`` specification of a batch row: everything ``mj_step`` reads besides the
#: inputs (``ctrl``, ``qfrc_applied``) and the warm start (zeroed at every env step).
PHYSICS = mujoco.mjtState.mjSTATE_FULLPHYSICS.value
#: The inputs held over one env step, in ``mj_setState`` order: ``ctrl`` (nu), then
#: ``qfrc_applied`` (nv).
INPUTS = mujoco.mjtState.mjSTATE_CTRL.value | mujoco.mjtState.mjSTATE_QFRC_APPLIED.value


@dataclass(frozen=True, eq=False)
class CoupledWeights:
    """A weight matrix ``W`` (K, K) split for ``z' W z``: the coordinates that some
    off-diagonal entry couples, with ``W`` among them, and the others with their nonzero
    diagonal weights (coordinates of zero weight are left out: they add nothing)."""

    coupled: NDArray[np.intp]
    W: NDArray[np.float64]
    single: NDArray[np.intp]
    w: NDArray[np.float64]

    @classmethod
    def of(cls, W: NDArray[np.float64]) -> CoupledWeights:
        off = W - np.diag(np.diag(W))
        coupled = np.flatnonzero(np.any(off != 0, axis=0) | np.any(off != 0, axis=1))
        single = np.setdiff1d(np.flatnonzero(np.diag(W)), coupled)
        return cls(coupled, W[np.ix_(coupled, coupled)].copy(), single, np.diag(W)[single].copy())


def quadratic_costs(
    z: NDArray[np.float64],
    weights: NDArray[np.float64] | CoupledWeights,
    out: NDArray[np.float64],
) -> NDArray[np.float64]:
    """The stage cost ``dx'Q dx + du'R du`` per row, ``z = [dx, du]``: with diagonal ``Q``
    and ``R``, ``weights = [diag Q, diag R]`` and ``c_i = sum_j weights_j z_ij^2``; else
    ``weights`` is ``CoupledWeights.of`` the block-diagonal matrix of ``Q`` and ``R``, and
    ``c_i`` is the coupled coordinates' ``terminal_costs`` plus the others' weighted squares.

    Args:
        z: (batch, K) C-contiguous. weights: (K,) or ``CoupledWeights``. out: (batch, K)
            scratch.

    Returns:
        (batch,) a new array.
    """
    if isinstance(weights, CoupledWeights):
        cost = terminal_costs(z[:, weights.coupled], weights.W)
        # a column selection may come out in Fortran order; the rows must be contiguous
        rest = np.ascontiguousarray(z[:, weights.single])
        rest *= rest
        rest *= weights.w
        return cost + np.add.reduce(rest, axis=1)
    np.multiply(z, z, out=out)
    out *= weights
    return np.add.reduce(out, axis=1)


def terminal_costs(dx: NDArray[np.float64], P: NDArray[np.float64]) -> NDArray[np.float64]:
    """``dx_i' P dx_i`` per row, as ``sum_a dx_ia (sum_b P_ab dx_ib)``.

    Args:
        dx: (batch, n). P: (n, n).

    Returns:
        (batch,) a new array.
    """
    dx = np.ascontiguousarray(dx)  # rows in memory order: each reduced the same way
    Px = np.add.reduce(P[None, :, :] * dx[:, None, :], axis=2)
    return np.add.reduce(Px * dx, axis=1)


def tangent_states(
    model: mujoco.MjModel,
    qpos_eq: NDArray[np.float64],
    physics: NDArray[np.float64],
    out: NDArray[np.float64],
    root_frame: NDArray[np.float64] | None = None,
) -> None:
    """The state errors ``dx = (mj_differentiatePos(q*, qpos), qvel)`` of physics rows.

    Args:
        model: The model. qpos_eq: (nq,) the equilibrium pose.
        physics: (batch, nstate) ``PHYSICS`` rows. out: (batch, 2 nv), written in place.
        root_frame: With a body anchored to the floor, the rotation matrix ``R*`` of the
            root at q*: the states are then in the anchored chart (``floor_chart``).
    """
    nq, nv = model.nq, model.nv
    for row, state in zip(out, physics, strict=True):
        mujoco.mj_differentiatePos(model, row[:nv], 1.0, qpos_eq, state[1 : 1 + nq])
    out[:, nv:] = physics[:, 1 + nq : 1 + nq + nv]
    if root_frame is not None:
        floor_chart(out, root_frame)


#: The floor coordinates of an anchored body's state error in the anchored chart: the root's
#: x, y and its rotation about the world's vertical, always exactly 0.
FLOOR_COORDINATES = (0, 1, 5)


def floor_chart(dx: NDArray[np.float64], root_frame: NDArray[np.float64]) -> None:
    """Carry state errors of an anchored body (rows of ``dx``, MuJoCo's tangent chart) to the
    anchored chart, in place: the root's rotation error in the world frame,
    ``dq[3:6] <- R* dq[3:6]``. Its z part, the turn about the vertical that the anchor
    removed, is left as rounding (about 1e-17) and set to exactly 0."""
    rotate_rows(dx[:, 3:6], root_frame)
    dx[:, FLOOR_COORDINATES[2]] = 0.0


def rotate_rows(v: NDArray[np.float64], R: NDArray[np.float64]) -> None:
    """``v_i <- R v_i`` for each row of ``v`` (batch, 3), in place, written out elementwise
    (no BLAS: the same rounding for every batch size; one row, the single env's, on Python
    floats, see ``anchor_to_floor``)."""
    if v.shape[0] == 1:
        a, b, c = v[0].tolist()
        v[0] = [r0 * a + r1 * b + r2 * c for r0, r1, r2 in R.tolist()]
        return
    a, b, c = v[:, 0].copy(), v[:, 1].copy(), v[:, 2].copy()
    for i in range(3):
        v[:, i] = R[i, 0] * a + R[i, 1] * b + R[i, 2] * c


def anchor_to_floor(
    qpos: NDArray[np.float64], qvel: NDArray[np.float64], qpos_eq: NDArray[np.float64]
) -> None:
    """Move each row's body back to the equilibrium's horizontal position and heading, in
    place: a free root (``qpos[:7]`` position and unit quaternion, ``qvel[:3]`` its linear
    velocity in the world frame, ``qvel[3:6]`` its angular velocity in its own frame) on a
    flat, level floor.

    Such a body's dynamics do not change when the whole of it slides on the floor or turns
    about the vertical. The turn removed is the twist about the world's z axis of the root's
    rotation from the equilibrium's, ``r = q conj(q*)``: ``t = (r_w, 0, 0, r_z) / |.|`` and
    ``q <- conj(t) q``, which leaves ``r_z = 0`` (the rotation from ``q*`` has no component
    about the vertical); the root's ``x, y`` are set to the equilibrium's and its linear
    velocity is turned by ``conj(t)``; the angular velocity, in the body's frame, and every
    other joint are left as they are. Applied twice, the second changes nothing. A row whose
    rotation is a half turn about a horizontal axis (no twist is defined, ``r_w = r_z = 0``)
    is only moved.

    One row (the single env's) is computed on Python floats: the same operations in the same
    order, each an IEEE double operation rounded as numpy's elementwise one is, so the row
    comes out bit for bit as in a batch, without numpy's cost per call on arrays of one.

    Args:
        qpos: (batch, nq) rows, C-contiguous or views of such rows. qvel: (batch, nv).
        qpos_eq: (nq,) the equilibrium pose.
    """
    if qpos.shape[0] == 1:
        _anchor_row(qpos[0], qvel[0], qpos_eq)
        return
    w, x, y, z = (qpos[:, 3 + i] for i in range(4))
    e = qpos_eq[3:7]
    # r = q conj(q*), its w and z parts (the Hamilton product written out, elementwise)
    rw = w * e[0] + x * e[1] + y * e[2] + z * e[3]
    rz = -w * e[3] - x * e[2] + y * e[1] + z * e[0]
    size = np.sqrt(rw * rw + rz * rz)
    ok = size > 0
    c = np.where(ok, rw / np.where(ok, size, 1.0), 1.0)  # t = (c, 0, 0, s): turn by 2 atan2
    s = np.where(ok, rz / np.where(ok, size, 1.0), 0.0)
    # conj(t) q with conj(t) = (c, 0, 0, -s)
    turned = np.stack([c * w + s * z, c * x + s * y, c * y - s * x, c * z - s * w], axis=1)
    qpos[:, 3:7] = turned
    qpos[:, 0:2] = qpos_eq[0:2]
    # the rotation of conj(t) about z: by the angle -2 atan2(s, c)
    cos, sin = c * c - s * s, 2 * c * s
    vx, vy = qvel[:, 0].copy(), qvel[:, 1].copy()
    qvel[:, 0] = cos * vx + sin * vy
    qvel[:, 1] = cos * vy - sin * vx


def _anchor_row(
    qpos: NDArray[np.float64], qvel: NDArray[np.float64], qpos_eq: NDArray[np.float64]
) -> None:
    """``anchor_to_floor`` of one row on Python floats, operation for operation."""
    w, x, y, z = qpos[3:7].tolist()
    e0, e1, e2, e3 = qpos_eq[3:7].tolist()
    rw = w * e0 + x * e1 + y * e2 + z * e3
    rz = -w * e3 - x * e2 + y * e1 + z * e0
    size = math.sqrt(rw * rw + rz * rz)
    c, s = (rw / size, rz / size) if size > 0 else (1.0, 0.0)  # NaN: not > 0, as there
    qpos[3:7] = [c * w + s * z, c * x + s * y, c * y - s * x, c * z - s * w]
    qpos[0:2] = qpos_eq[0:2]
    cos, sin = c * c - s * s, 2 * c * s
    vx, vy = qvel[0:2].tolist()
    qvel[0:2] = [cos * vx + sin * vy, cos * vy - sin * vx]


def in_region(dx: NDArray[np.float64], region: NDArray[np.float64]) -> NDArray[np.bool_]:
    """(batch,) whether every ``|dx_ij| <= region_j`` (False where an entry is NaN)."""
    return np.all(np.abs(dx) <= region, axis=1)
