"""MuJoCo plants with a quadratic cost about an upright equilibrium (``MuJoCoQuadraticEnv``)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import mujoco
import numpy as np
from numpy.typing import NDArray

from lqbench.envs.mujoco_env import MuJoCoPlant
from lqbench.envs.mujoco_model import Equilibrium, solve_contact_equilibrium

#: lqbench's own MJCF files.
ASSETS = Path(__file__).resolve().parent.parent / "assets"


def gymnasium_asset(name: str) -> Path:
    """The path of one of Gymnasium's MuJoCo MJCF files (``gymnasium/envs/mujoco/assets``)."""
    # through the gymnasium package: importing gymnasium.envs.mujoco needs its rendering extras
    return Path(str(resources.files("gymnasium") / "envs" / "mujoco" / "assets" / name))


def mujoco_cart_pole() -> MuJoCoPlant:
    r"""The cart-pole of the linear ``CartPole`` plant as a nonlinear MuJoCo model.

    Model: ``assets/cart_pole.xml``, a cart of mass M = 1.0 kg on a frictionless rail and a
    uniform pole of mass m = 0.1 kg and half-length l = 0.5 m (inertia m (2l)^2 / 12 about
    its centre), g = 9.8 m/s^2: the parameters of ``cart_pole()`` (Barto, Sutton & Anderson
    1983; Florian 2007), whose analytic model is this one's linearisation about the upright
    pose. RK4 with a 5 ms step, 4 sub-steps per env step (dt = 0.02 s, as ``cart_pole``).

    State error ``dx = (x [m], theta [rad], x_dot [m/s], theta_dot [rad/s])`` about the
    upright equilibrium ``qpos = 0``, ``u* = 0``; input: the force on the cart [N],
    ``ctrlrange`` +-13 N (the linear plant's ``u_scale``). Stage cost per step: the linear
    plant's cost rate times dt, ``Q = 0.02 diag(1, 10, 0.1, 0.1)``, ``R = 0.02 * 0.01``.
    Noise: a force on the cart held over each step with standard deviation
    ``sqrt(0.01 / dt)`` N (the linear plant's white-noise intensity 0.01 N^2 s over one
    step). ``dx[0]`` standard deviation 0.05 at spread 1. Lost when ``|x| > 2.4`` m,
    ``|theta| > 0.8`` rad or a speed exceeds 10 m/s or rad/s. ``-PO`` sensors: cart position
    and pole angle, 0.005 m and 0.005 rad noise. Horizon 250 steps (5 s).
    """
    dt = 0.02
    return MuJoCoPlant(
        name="MuJoCoCartPole",
        model_path=ASSETS / "cart_pole.xml",
        frame_skip=4,
        state_weights=(dt * 1.0, dt * 10.0, dt * 0.1, dt * 0.1),
        input_weights=(dt * 0.01,),
        force_noise=((0.01 / dt) ** 0.5, 0.0),
        x0_std=(0.05, 0.05, 0.05, 0.05),
        region=(2.4, 0.8, 10.0, 10.0),
        measured=(0, 1),
        sensor_noise=(0.005, 0.005),
        horizon=250,
    )


def inverted_pendulum() -> MuJoCoPlant:
    r"""Gymnasium's InvertedPendulum-v5 model with a quadratic cost.

    Model: Gymnasium's ``inverted_pendulum.xml`` (from OpenAI Gym's ``InvertedPendulum``): a
    cart (capsule, 10.47 kg) on a rail, a pole (capsule, 5.02 kg, 0.6 m) on a hinge, damping
    1 on both joints, RK4 with a 20 ms step, 2 sub-steps per env step (dt = 0.04 s, as
    InvertedPendulum-v5). Its pole geom leans 0.001 m over 0.6 m, so ``qpos = 0`` is no
    equilibrium (hinge force -0.0246 N m there): the pole angle is solved for
    (``free_qpos=(1,)``), giving ``theta* = -0.001667`` rad with ``u* = 0``.

    State error ``dx = (x [m], theta [rad], x_dot [m/s], theta_dot [rad/s])``; input: the
    motor's control (gear 100: 100 N per unit), ``ctrlrange`` +-3. Stage cost per step
    ``Q = 0.04 diag(1, 10, 0.1, 0.1)``, ``R = 0.04 * 1``. Noise: a force on the cart held
    over each step, standard deviation 2 N. ``dx[0]`` standard deviation 0.01 at spread 1
    (Gymnasium starts uniformly in +-0.01). Lost when ``|x| > 0.9`` m (the rail's limit is
    at 1 m), ``|theta| > 0.2`` rad (Gymnasium's termination) or a speed exceeds 10.
    ``-PO`` sensors: cart position and pole angle, 0.001 m and 0.001 rad noise. Horizon 250
    steps (10 s).
    """
    dt = 0.04
    return MuJoCoPlant(
        name="InvertedPendulum",
        model_path=gymnasium_asset("inverted_pendulum.xml"),
        frame_skip=2,
        state_weights=(dt * 1.0, dt * 10.0, dt * 0.1, dt * 0.1),
        input_weights=(dt * 1.0,),
        force_noise=(2.0, 0.0),
        x0_std=(0.01, 0.01, 0.01, 0.01),
        region=(0.9, 0.2, 10.0, 10.0),
        measured=(0, 1),
        sensor_noise=(0.001, 0.001),
        free_qpos=(1,),
        horizon=250,
    )


def inverted_double_pendulum() -> MuJoCoPlant:
    r"""Gymnasium's InvertedDoublePendulum-v5 model with a quadratic cost.

    Model: Gymnasium's ``inverted_double_pendulum.xml`` (from OpenAI Gym's
    ``InvertedDoublePendulum``): a cart (capsule, 10.47 kg) on a rail and two poles (capsules,
    4.20 kg and 0.6 m each) on hinges, damping 0.05 on every joint, RK4 with a 10 ms step, 5
    sub-steps per env step (dt = 0.05 s, as InvertedDoublePendulum-v5). Its gravity has a
    1e-5 m/s^2 component along the rail, so the upright pose ``qpos = 0`` is no equilibrium:
    the control and both pole angles are solved for (``free_qpos=(1, 2)``), giving
    ``u* = -3.77e-7`` and ``theta1* = -1.02e-6`` rad.

    State error ``dx = (x [m], theta1, theta2 [rad], x_dot [m/s], theta1_dot, theta2_dot
    [rad/s])`` (``theta2`` relative to the first pole); input: the motor's control (gear 500:
    500 N per unit), ``ctrlrange`` +-1. Stage cost per step
    ``Q = 0.05 diag(1, 10, 10, 0.1, 0.1, 0.1)``, ``R = 0.05 * 0.1``. Noise: a force on the
    cart held over each step, standard deviation 5 N. ``dx[0]`` standard deviation 0.01 at
    spread 1. Lost when ``|x| > 0.9`` m (the rail's limit is at 1 m), a pole angle exceeds
    0.5 rad or a speed 20. ``-PO`` sensors: cart position and both angles, 0.001 noise each.
    Horizon 200 steps (10 s).
    """
    dt = 0.05
    return MuJoCoPlant(
        name="InvertedDoublePendulum",
        model_path=gymnasium_asset("inverted_double_pendulum.xml"),
        frame_skip=5,
        state_weights=tuple(dt * w for w in (1.0, 10.0, 10.0, 0.1, 0.1, 0.1)),
        input_weights=(dt * 0.1,),
        force_noise=(5.0, 0.0, 0.0),
        x0_std=(0.01,) * 6,
        region=(0.9, 0.5, 0.5, 20.0, 20.0, 20.0),
        measured=(0, 1, 2),
        sensor_noise=(0.001, 0.001, 0.001),
        free_qpos=(1, 2),
        horizon=200,
    )


#: The humanoid's cost coefficients, MuJoCo's LQR tutorial's: the centre of mass over the foot,
#: the joints that balancing needs (the abdomen's and the left leg's, their z joints aside),
#: the other joints.
BALANCE_COST, BALANCE_JOINT_COST, OTHER_JOINT_COST = 1000.0, 3.0, 0.3


def humanoid_balance_cost(model: mujoco.MjModel, equilibrium: Equilibrium) -> NDArray[np.float64]:
    r"""The state weight of MuJoCo's LQR tutorial at the equilibrium, ``Q = [[Qpos, 0], [0, 0]]``
    (no velocity weight), with

    .. math::
        Q_{pos} = 1000\, J'J + Q_{joint},\qquad J = J_{com} - J_{foot},

    ``J_com`` the Jacobian of the torso subtree's centre of mass (``mj_jacSubtreeCom``), ``J_foot``
    that of the left foot's (``mj_jacBodyCom``), and ``Q_joint`` diagonal: 0 on the root's six
    coordinates, ``BALANCE_JOINT_COST`` on the balancing joints, ``OTHER_JOINT_COST`` on the
    others. The root's horizontal position and heading carry no weight: the task anchors them
    to the floor (``MuJoCoPlant.floor_anchor``).
    """
    nv = model.nv
    data = mujoco.MjData(model)
    data.qpos[:] = equilibrium.qpos
    mujoco.mj_forward(model, data)
    jac_com, jac_foot = np.zeros((3, nv)), np.zeros((3, nv))
    mujoco.mj_jacSubtreeCom(model, data, jac_com, model.body("torso").id)
    mujoco.mj_jacBodyCom(model, data, jac_foot, None, model.body("foot_left").id)
    J = jac_com - jac_foot
    names = [model.joint(i).name for i in range(model.njnt)]
    abdomen = [model.joint(n).dofadr[0] for n in names if "abdomen" in n and "z" not in n]
    left_leg = [
        model.joint(n).dofadr[0]
        for n in names
        if "left" in n and any(j in n for j in ("hip", "knee", "ankle")) and "z" not in n
    ]
    balance = abdomen + left_leg
    joint = np.full(nv, OTHER_JOINT_COST)
    joint[:6] = 0.0
    joint[balance] = BALANCE_JOINT_COST
    Q = np.zeros((2 * nv, 2 * nv))
    Qpos = BALANCE_COST * J.T @ J + np.diag(joint)
    Q[:nv, :nv] = 0.5 * (Qpos + Qpos.T)  # exactly symmetric (the product may round apart)
    return Q


#: The humanoid's stance ankle, whose two angles put the centre of pressure of the foot's
#: contacts under the centre of mass (``solve_contact_equilibrium``'s ``balance``).
STANCE_ANKLE = ("ankle_y_left", "ankle_x_left")


def humanoid_equilibrium(
    model: mujoco.MjModel, qpos: NDArray, *, name: str = "Humanoid"
) -> Equilibrium:
    """The humanoid's equilibrium on its left leg: ``solve_contact_equilibrium`` balanced by
    ``STANCE_ANKLE``."""
    return solve_contact_equilibrium(model, qpos, balance=STANCE_ANKLE, name=name)


def humanoid() -> MuJoCoPlant:
    r"""MuJoCo's humanoid balancing on its left leg, as in MuJoCo's LQR tutorial.

    Model: ``assets/humanoid.xml``, MuJoCo's ``model/humanoid/humanoid.xml`` (Apache 2.0, from
    the DeepMind Control Suite's humanoid; google-deepmind/mujoco at commit 395129bb): a
    torso on a free joint (``qpos`` 7: position and unit quaternion; 6 tangent coordinates) and
    21 hinge joints, each with a torque motor (``ctrlrange`` +-1, gears 20-120 N m), contacts
    with the floor (pyramidal friction cones), Euler with a 5 ms step, one step per env step
    (the tutorial's LQR rate). ``nq = 28``, ``nv = 27``: 54 states, 21 inputs.

    Equilibrium (``humanoid_equilibrium``): the tutorial's, the keyframe ``stand_on_left_leg``
    lowered by the height offset at which the inverse dynamics needs no vertical force
    (-0.507 mm), its control the inverse dynamics' generalised forces through the actuator
    moments by least squares, leaves torques of about 3.5, 0.2 and 0.8 N m on the root that no
    actuator supplies, so it is no rest point (v0 of this task stood there, and the twin's LQR
    cost 73 times the twin's E[J*]). Here the left ankle's two angles (changed by -0.0003 and
    -0.0104 rad) are solved for with the height (-0.478 mm) and the controls until every
    coordinate's residual is zero: the exact equilibrium next to the tutorial's.

    Anchored to the floor (``floor_anchor``): sliding or turning the whole body on the floor
    changes nothing and no input can do it at rest, so the root's horizontal position and
    heading are taken out after every step. Solver tolerance 1e-12 (MuJoCo's default 1e-8
    leaves errors of about 10% in the finite differences of the step; Newton's method
    converges in about 3 iterations either way).

    State error ``dx = (dq, qvel)`` in tangent coordinates (``mj_differentiatePos``: the root's
    orientation error is a rotation vector). Stage cost per step: the tutorial's,
    ``humanoid_balance_cost`` and ``R = I``. Noise: generalised forces with standard deviation
    0.5 N m on every hinge, none on the root. ``dx[0]`` standard deviation 0.002 (m, rad, m/s,
    rad/s) at spread 1. Lost when the root is 0.2 m above or below its pose (it fell), its
    orientation 0.5 rad away, a joint 1.5 rad, or a speed exceeds 20 (the horizontal position
    is anchored: always 0). ``-PO`` sensors: every position coordinate, 0.001 noise. Horizon
    1000 steps (5 s, the tutorial's balancing run).
    """
    nv = 27
    root = (1.0, 1.0, 0.2, 0.5, 0.5, 0.5)
    return MuJoCoPlant(
        name="Humanoid",
        model_path=ASSETS / "humanoid.xml",
        frame_skip=1,
        state_weights=(),
        input_weights=(1.0,) * 21,
        force_noise=(0.0,) * 6 + (0.5,) * (nv - 6),
        x0_std=(0.002,) * (2 * nv),
        region=root + (1.5,) * (nv - 6) + (20.0,) * nv,
        measured=tuple(range(nv)),
        sensor_noise=(0.001,) * nv,
        horizon=1000,
        keyframe=1,
        equilibrium_solver=humanoid_equilibrium,
        state_cost=humanoid_balance_cost,
        floor_anchor=True,
        solver_tolerance=1e-12,
    )


#: Plant name -> factory of its ``MuJoCoPlant``.
MUJOCO_PLANTS = {
    "MuJoCoCartPole": mujoco_cart_pole,
    "InvertedPendulum": inverted_pendulum,
    "InvertedDoublePendulum": inverted_double_pendulum,
    "Humanoid": humanoid,
}
