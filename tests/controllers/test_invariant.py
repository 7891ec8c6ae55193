"""The maximal positively invariant set (Gilbert & Tan 1991): closed forms, invariance (sampled
and exact, one LP per facet), maximality, and bad input."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize

from lqbench.controllers import InvariantSetError, invariant_set
from lqbench.envs import Constraints, LQProblem
from lqbench.lq import dlqr
from lqbench.lq.polytope import LP_TOL, Polytope

#: A point of O_inf is admissible for this many steps in the sampled checks.
STEPS = 60


def _sample(O_inf: Polytope, count: int, seed: int) -> np.ndarray:
    """Points of O_inf by rejection from its bounding box."""
    rng = np.random.default_rng(seed)
    lo = np.array([-O_inf.support(-e) for e in np.eye(O_inf.dim)])
    hi = np.array([O_inf.support(e) for e in np.eye(O_inf.dim)])
    X = rng.uniform(lo, hi, size=(20 * count, O_inf.dim))
    return X[O_inf.contains(X)][:count]


def _same_set(P: Polytope, H: np.ndarray, h: np.ndarray) -> bool:
    """Whether P = {H x <= h} (unit rows compared after sorting)."""
    Q = Polytope(H, h)
    rows = lambda S: np.array(sorted(map(tuple, np.round(np.column_stack([S.H, S.h]), 9))))  # noqa: E731
    return P.rows == Q.rows and np.allclose(rows(P), rows(Q), atol=1e-8)


def test_scalar_closed_form():
    """``x+ = (a - b k) x``, ``|x| <= 1``, ``|u| <= umax``: ``O_inf = [-c, c]``, ``c = min(1,
    umax / |k|)``, determined at once (``k* = 0``: ``|a_cl| < 1`` keeps every later row
    redundant)."""
    a, b = 1.2, 1.0
    for k, umax in [(0.7, 2.0), (0.7, 0.35), (1.5, 0.6)]:
        O_inf, k_star = invariant_set(
            [[a - b * k]], Polytope.box([-1.0], [1.0]),
            input_set=Polytope.box([-umax], [umax]), K=[[k]],
        )  # fmt: skip
        c = min(1.0, umax / abs(k))
        assert k_star == 0 and O_inf.rows == 2
        assert O_inf.support([1.0]) == pytest.approx(c, rel=1e-12)
        assert -O_inf.support([-1.0]) == pytest.approx(-c, rel=1e-12)


def test_two_dimensional_case_by_hand():
    """``A_cl = (1/2)[[1, 1], [0, 1]]`` with ``|x1| <= 1``: ``A^k = 2^-k [[1, k], [0, 1]]``, so
    step k adds ``|x1 + k x2| <= 2^k``. Step 2 is not implied by steps 0-1 (``x1 + 2 x2 =
    2(x1 + x2) - x1 <= 5 > 4``), step 3 is (``x1 + 3 x2 = 1.5(x1 + 2 x2) - 0.5 x1 <= 6.5 <=
    8``): ``k* = 2`` and O_inf = {|x1| <= 1, |x1 + x2| <= 2, |x1 + 2 x2| <= 4}, none redundant."""
    A = 0.5 * np.array([[1.0, 1.0], [0.0, 1.0]])
    O_inf, k_star = invariant_set(A, Polytope.box([-1.0, -np.inf], [1.0, np.inf]))
    assert k_star == 2
    H = np.array([[1, 0], [-1, 0], [1, 1], [-1, -1], [1, 2], [-1, -2]], dtype=float)
    assert _same_set(O_inf, H, np.array([1, 1, 2, 2, 4, 4], dtype=float))


def _lqr_problem() -> LQProblem:
    """The input-saturated double integrator with a state box: both kinds of constraint."""
    A = np.array([[1.0, 1.0], [0.0, 1.0]])
    B = np.array([[0.5], [1.0]])
    return LQProblem(
        A, B, np.eye(2), np.array([[1.0]]), u_scale=1.0, saturate=True,
        constraints=Constraints(x_min=[-5.0, -2.0], x_max=[5.0, 2.0]),
    )  # fmt: skip


def test_invariance_sampled_and_exact_per_facet():
    """Every facet ``H_i x <= h_i`` of O_inf: ``max_{x in O_inf} H_i A_cl x <= h_i`` (one LP each),
    and sampled points stay in O_inf and admissible (state and input sets) for STEPS steps."""
    pb = _lqr_problem()
    K, _ = dlqr(pb.A, pb.B, pb.Q, pb.R)
    O_inf, k_star = invariant_set(pb)
    assert k_star >= 1
    A_cl = pb.A - pb.B @ K
    for row, h in zip(O_inf.H, O_inf.h, strict=True):
        assert O_inf.support(A_cl.T @ row) <= h + LP_TOL * max(1.0, abs(h))
    X = _sample(O_inf, 300, seed=1)
    assert len(X) == 300
    for _ in range(STEPS):
        assert np.all(pb.state_set.contains(X, tol=1e-9))
        assert np.all(pb.input_set.contains(-X @ K.T, tol=1e-9))
        X = X @ A_cl.T
        assert np.all(O_inf.contains(X, tol=1e-9))


def test_a_slow_closed_loop_under_an_input_box_alone():
    """MassSpringDamper-Det: an input box only, a closed loop at spectral radius 0.98, so
    O_inf takes many steps and its early O_k are unbounded slabs (the LPs there are
    unbounded, and must be read as such): the set is bounded and every facet invariant."""
    from lqbench.envs import make_task

    pb = make_task("MassSpringDamper", "det")
    K, _ = dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)  # sampled in continuous time: a cross term
    O_inf, k_star = invariant_set(pb)
    assert k_star > 10
    A_cl = pb.A - pb.B @ K
    for row, h in zip(O_inf.H, O_inf.h, strict=True):
        assert O_inf.support(A_cl.T @ row) <= h + LP_TOL * max(1.0, abs(h))
    assert np.all(pb.input_set.contains(-_sample(O_inf, 200, seed=2) @ K.T, tol=1e-9))


def test_a_nearly_unbounded_constraint_set_of_six_masses():
    """MassSpringDamper6-Det: its constraint set is bounded but nearly unbounded (the
    smallest singular value of its rows is about 1e-8), on which HiGHS's presolve reports
    numerical difficulties (status 4) for the support LPs: they are solved without it, and
    O_inf is bounded, its every facet invariant, its sampled points admissible."""
    from lqbench.envs import make_task

    pb = make_task("MassSpringDamper6", "det")
    K, _ = dlqr(pb.A, pb.B, pb.Q, pb.R, pb.N)
    O_inf, k_star = invariant_set(pb)
    assert k_star > 10
    assert all(np.isfinite(O_inf.support(s * e)) for e in np.eye(pb.n) for s in (1.0, -1.0))
    A_cl = pb.A - pb.B @ K
    for row, h in zip(O_inf.H, O_inf.h, strict=True):
        assert O_inf.support(A_cl.T @ row) <= h + LP_TOL * max(1.0, abs(h))
    assert np.all(pb.input_set.contains(-_sample(O_inf, 200, seed=3) @ K.T, tol=1e-9))


def test_maximality_a_point_just_outside_each_facet_leaves_within_k_star_steps():
    """A point beyond any facet violates a constraint within k* steps of the closed loop (so
    no admissible point was cut off), while the facet's own point stays admissible."""
    pb = _lqr_problem()
    K, _ = dlqr(pb.A, pb.B, pb.Q, pb.R)
    O_inf, k_star = invariant_set(pb)
    A_cl = pb.A - pb.B @ K

    def admissible_for(x: np.ndarray, steps: int) -> bool:
        for _ in range(steps + 1):
            if not (pb.state_set.contains(x, 1e-12) and pb.input_set.contains(-K @ x, 1e-12)):
                return False
            x = A_cl @ x
        return True

    for i, (row, h) in enumerate(zip(O_inf.H, O_inf.h, strict=True)):
        # a relative-interior point of facet i: max r with H_j c + r <= h_j (j != i), H_i c = h_i
        others = np.delete(np.arange(O_inf.rows), i)
        A_ub = np.hstack([O_inf.H[others], np.ones((others.size, 1))])
        res = scipy.optimize.linprog(
            [0.0, 0.0, -1.0], A_ub=A_ub, b_ub=O_inf.h[others], A_eq=[[*row, 0.0]], b_eq=[h],
            bounds=[(None, None)] * 3, method="highs",
        )  # fmt: skip
        assert res.status == 0 and res.x[-1] > 1e-6, f"facet {i} has no relative interior"
        centre = res.x[:2]
        x = centre + 1e-6 * row
        assert not admissible_for(x, k_star), f"facet {i}"
        assert admissible_for(centre - 1e-9 * row, STEPS), f"facet {i}"


def test_default_gain_is_the_lqr_gain():
    pb = _lqr_problem()
    K, _ = dlqr(pb.A, pb.B, pb.Q, pb.R)
    by_problem = invariant_set(pb)
    explicit = invariant_set(pb.A - pb.B @ K, pb.state_set, input_set=pb.input_set, K=K)
    assert by_problem.k_star == explicit.k_star
    assert _same_set(by_problem.polytope, explicit.polytope.H, explicit.polytope.h)


def test_bad_input_is_named():
    box = Polytope.box([-1.0, -1.0], [1.0, 1.0])
    with pytest.raises(InvariantSetError, match=r"Schur stable .* spectral radius 1\.1"):
        invariant_set(np.diag([1.1, 0.5]), box)
    with pytest.raises(InvariantSetError, match=r"state_set .* dimension 3 .* dimension 2"):
        invariant_set(np.eye(3) * 0.5, box)
    with pytest.raises(ValueError, match=r"K of invariant_set must have shape \(1, 2\)"):
        invariant_set(np.eye(2) * 0.5, box, input_set=Polytope.box([-1.0], [1.0]), K=[[1.0]])
    with pytest.raises(InvariantSetError, match=r"needs the gain K"):
        invariant_set(np.eye(2) * 0.5, box, input_set=Polytope.box([-1.0], [1.0]))
    with pytest.raises(InvariantSetError, match=r"needs state_set or input_set; found neither"):
        invariant_set(np.eye(2) * 0.5)
    empty = Polytope(np.array([[1.0, 0.0], [-1.0, 0.0]]), [1.0, -2.0])
    with pytest.raises(InvariantSetError, match=r"constraint set .* is empty"):
        invariant_set(np.eye(2) * 0.5, empty)
    with pytest.raises(InvariantSetError, match=r"origin in its interior"):
        invariant_set(np.eye(2) * 0.5, Polytope.box([0.0, -1.0], [1.0, 1.0]))
    # x2 never reaches the constraint |x1| <= 1: unbounded along x2
    with pytest.raises(InvariantSetError, match=r"unbounded along \+x\[1\]"):
        invariant_set(np.diag([0.5, 0.5]), Polytope.box([-1.0, -np.inf], [1.0, np.inf]))
    # a slow rotation needs many steps: max_steps too small to determine it
    t = 0.05
    rotation = 0.999 * np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])
    with pytest.raises(InvariantSetError, match=r"not finitely determined within max_steps=3"):
        invariant_set(rotation, Polytope.box([-1.0, -np.inf], [1.0, np.inf]), max_steps=3)
    with pytest.raises(InvariantSetError, match=r"max_steps of invariant_set must be an int"):
        invariant_set(np.eye(2) * 0.5, box, max_steps=0)
    with pytest.raises(InvariantSetError, match=r"has no constraints"):
        invariant_set(LQProblem(np.eye(2), np.eye(2), np.eye(2), np.eye(2)))
