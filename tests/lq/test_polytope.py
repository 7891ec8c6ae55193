"""Polyhedra: membership, Chebyshev ball, support, redundancy removal and bad input."""

from __future__ import annotations

import numpy as np
import pytest

from lqbench.lq.polytope import Polytope, PolytopeError


def square() -> Polytope:
    return Polytope.box([-1.0, -2.0], [1.0, 2.0], name="rectangle")


def test_box_membership_and_violation() -> None:
    P = square()
    assert P.contains([0.5, -1.9]) and not P.contains([1.1, 0.0])
    np.testing.assert_allclose(P.violation(np.array([[3.0, 0.0], [0.0, -2.5], [0, 0]])),
                               [2.0, 0.5, 0.0])  # fmt: skip


def test_chebyshev_ball_and_support_of_a_rectangle() -> None:
    centre, radius = square().chebyshev()
    assert radius == pytest.approx(1.0, abs=1e-9)
    assert abs(centre[0]) < 1e-9
    # the support function of a box is sum_i |a_i| * half-width_i (about a centred box)
    a = np.array([0.3, -0.7])
    assert square().support(a) == pytest.approx(0.3 * 1 + 0.7 * 2, abs=1e-9)
    assert Polytope.box([-1.0, -np.inf], [1.0, np.inf]).support([0.0, 1.0]) == np.inf


def test_minimal_removes_exactly_the_redundant_rows() -> None:
    rng = np.random.default_rng(0)
    # the unit square plus rows that cannot bind (|x| + |y| <= 2.5, x <= 3, and a copy)
    H = np.vstack([np.eye(2), -np.eye(2), [[1.0, 1.0]], [[1.0, 0.0]], [[0.0, 2.0]]])
    h = np.array([1, 1, 1, 1, 2.5, 3, 2])
    P = Polytope(H, h)
    M = P.minimal()
    assert M.rows == 4
    points = rng.uniform(-3, 3, size=(2000, 2))
    np.testing.assert_array_equal(P.contains(points), M.contains(points))


def test_empty_and_bad_input_are_refused_by_name() -> None:
    empty = Polytope(np.array([[1.0], [-1.0]]), [-1.0, -1.0], name="gap")
    assert empty.is_empty()
    with pytest.raises(PolytopeError, match="gap is empty"):
        empty.check_nonempty()
    with pytest.raises(PolytopeError, match="lower > upper at coordinate"):
        Polytope.box([0.0, 1.0], [1.0, 0.0])
    with pytest.raises(PolytopeError, match="one entry per row of H"):
        Polytope(np.eye(2), [1.0])
    with pytest.raises(PolytopeError, match="must be finite"):
        Polytope(np.eye(2), [1.0, np.nan])
    with pytest.raises(PolytopeError, match="zero with h < 0"):
        Polytope(np.zeros((1, 2)), [-1.0])
    with pytest.raises(PolytopeError, match="dimension"):
        square().intersect(Polytope.box([0.0], [1.0]))


def test_the_whole_space_has_no_rows_and_holds_every_point() -> None:
    """``whole`` and a box open on every side are ``R^d``: no rows, every point inside, an
    infinite ball and support, and ``minimal`` keeps it."""
    for P in (Polytope.whole(2), Polytope.box([-np.inf] * 2, [np.inf] * 2)):
        assert P.rows == 0 and P.dim == 2
        assert P.contains([1e9, -1e9]) and not P.is_empty()
        assert P.chebyshev()[1] == np.inf and P.support([1.0, 0.0]) == np.inf
        assert P.minimal().rows == 0


def test_an_lp_that_presolve_finds_difficult_is_solved_without_it(monkeypatch):
    """``highs_linprog`` (every LP of ``Polytope`` and of the explicit MPC's active sets):
    min x + y s.t. x + y >= 1 (as -x - y <= -1), x - y = 0.5, x, y >= 0 has the optimum 1 at
    (0.75, 0.25); where presolve answers status 4 the LP is solved again without it."""
    import scipy.optimize

    from lqbench.lq.polytope import highs_linprog

    real, calls = scipy.optimize.linprog, []

    def difficult_presolve(*args, options=None, **kwargs):
        calls.append(options)
        if options is None:
            return scipy.optimize.OptimizeResult(status=4, x=None, fun=None)
        return real(*args, options=options, **kwargs)

    monkeypatch.setattr(scipy.optimize, "linprog", difficult_presolve)
    res = highs_linprog(
        np.array([1.0, 1.0]), np.array([[-1.0, -1.0]]), np.array([-1.0]),
        bounds=[(0, None), (0, None)], A_eq=np.array([[1.0, -1.0]]), b_eq=np.array([0.5]),
    )  # fmt: skip
    assert calls == [None, {"presolve": False}]
    assert res.status == 0 and res.fun == pytest.approx(1.0)
    np.testing.assert_allclose(res.x, [0.75, 0.25], atol=1e-12)
