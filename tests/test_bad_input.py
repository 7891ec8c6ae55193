"""Property-based bad input at the public surface: every public function and constructor given
arbitrary shapes, dtypes, NaN/inf, empty arrays, huge values and non-arrays either answers (a
finite, verified result) or raises one of the project's documented errors from the project's
own code, never a traceback from deep inside numpy or SciPy and never a silent wrong answer."""

from __future__ import annotations

import traceback
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lqbench import controllers, lq
from lqbench.controllers import LQR, ZeroInput, linear_policy_cost, optimal_cost
from lqbench.envs import LQProblem, MatrixError, ProblemError
from lqbench.lq import RiccatiError

#: The errors the public surface documents. LinAlgError subclasses ValueError but is numpy's
#: own, so it is never an acceptable answer.
DOCUMENTED = (MatrixError, ProblemError, RiccatiError, ValueError, TypeError)
PROJECT = ("/lq/", "/envs/", "/controllers/", "/experiments/")

SETTINGS = settings(
    max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)

#: A matrix argument: usually a well-formed float matrix of a plausible size, else one of the
#: ways it can be wrong.
finite = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
bad_float = st.sampled_from([np.nan, np.inf, -np.inf, 1e300, -1e300, 1e-300, 0.0])


@st.composite
def matrix_like(draw: st.DrawFn, rows: int, cols: int) -> Any:
    kind = draw(st.sampled_from(["good", "good", "good", "shape", "bad", "empty", "dtype", "odd"]))
    if kind == "good":
        return np.array(draw(st.lists(finite, min_size=rows * cols, max_size=rows * cols))).reshape(
            rows, cols
        )
    if kind == "shape":
        shape = draw(st.lists(st.integers(0, 4), min_size=0, max_size=3))
        return np.ones(shape)
    if kind == "bad":
        M = np.eye(rows, cols)
        M[draw(st.integers(0, rows - 1)), draw(st.integers(0, cols - 1))] = draw(bad_float)
        return M
    if kind == "empty":
        return np.zeros((0, 0))
    if kind == "dtype":
        return draw(
            st.sampled_from(
                [
                    np.eye(rows, cols, dtype=bool),
                    np.eye(rows, cols, dtype=int),
                    np.eye(rows, cols) * (1 + 1j),
                    np.eye(rows, cols).astype(object),
                ]
            )
        )
    return draw(st.sampled_from([None, "A", [[1, 2], [3]], {"a": 1}, object(), [], 3.0]))


def _answers_or_documented(call: Callable[[], Any]) -> Any:
    """Run ``call``; an exception must be documented and raised by the project's own code."""
    try:
        with np.errstate(all="ignore"):
            return call()
    except np.linalg.LinAlgError as exc:  # numpy's, from deep inside
        raise AssertionError(f"numpy's LinAlgError escaped: {exc}") from exc
    except DOCUMENTED as exc:
        frames = traceback.extract_tb(exc.__traceback__)
        raiser = frames[-1].filename
        assert any(part in raiser for part in PROJECT), (
            f"{type(exc).__name__} raised inside {raiser}:{frames[-1].lineno}: {exc}"
        )
        assert str(exc), "an error must say what is wrong"
        return None


def _finite(value: Any) -> bool:
    arrays = value if isinstance(value, tuple) else (value,)
    return all(np.all(np.isfinite(np.asarray(a, dtype=np.float64))) for a in arrays)


@pytest.mark.parametrize(
    "solver", [lq.solve_dare, lq.solve_care, lq.dlqr, lq.lqr], ids=lambda f: f.__name__
)
@SETTINGS
@given(data=st.data())
def test_riccati_solvers(solver, data):
    n, m = data.draw(st.integers(1, 3)), data.draw(st.integers(1, 2))
    A, B = data.draw(matrix_like(n, n)), data.draw(matrix_like(n, m))
    Q, R = data.draw(matrix_like(n, n)), data.draw(matrix_like(m, m))
    result = _answers_or_documented(lambda: solver(A, B, Q, R))
    if result is not None:
        assert _finite(result)


@SETTINGS
@given(data=st.data())
def test_structure_tests(data):
    n, m = data.draw(st.integers(1, 3)), data.draw(st.integers(1, 2))
    A, B = data.draw(matrix_like(n, n)), data.draw(matrix_like(n, m))
    for f in (lq.is_stabilisable, lq.is_detectable, lq.controllability_rank, lq.observability_rank):
        transpose = f in (lq.is_detectable, lq.observability_rank) and isinstance(B, np.ndarray)
        other = B.T if transpose else B
        _answers_or_documented(lambda f=f, other=other: f(A, other))


@SETTINGS
@given(data=st.data())
def test_kalman_functions(data):
    n, p = data.draw(st.integers(1, 3)), data.draw(st.integers(1, 2))
    A, C = data.draw(matrix_like(n, n)), data.draw(matrix_like(p, n))
    W, V = data.draw(matrix_like(n, n)), data.draw(matrix_like(p, p))
    result = _answers_or_documented(lambda: lq.kalman_gain(A, C, W, V))
    if result is not None:
        assert _finite(tuple(result))
    steps = data.draw(st.integers(1, 4))
    _answers_or_documented(lambda: lq.kalman_recursion(A, C, W, V, np.eye(n), steps))
    L = data.draw(matrix_like(n, p))
    _answers_or_documented(lambda: lq.predictor_gain(A, L))
    _answers_or_documented(lambda: lq.filter_gain(A, L))


@SETTINGS
@given(data=st.data())
def test_finite_horizon_recursions(data):
    n, m = data.draw(st.integers(1, 3)), data.draw(st.integers(1, 2))
    A, B = data.draw(matrix_like(n, n)), data.draw(matrix_like(n, m))
    Q, R, Qf = data.draw(matrix_like(n, n)), data.draw(matrix_like(m, m)), np.eye(n)
    horizon = data.draw(st.sampled_from([0, 1, 3, -1, 2.5, "3"]))
    _answers_or_documented(lambda: lq.riccati_recursion(A, B, Q, R, None, Qf, horizon))
    T = data.draw(st.sampled_from([1.0, 0.0, -1.0, np.nan, np.inf]))
    _answers_or_documented(lambda: lq.care_finite_horizon(A, B, Q, R, None, Qf, T, [0.0]))


@SETTINGS
@given(data=st.data())
def test_problem_and_controllers(data):
    n, m = data.draw(st.integers(1, 3)), data.draw(st.integers(1, 2))
    A, B = data.draw(matrix_like(n, n)), data.draw(matrix_like(n, m))
    Q, R = data.draw(matrix_like(n, n)), data.draw(matrix_like(m, m))
    W = (
        data.draw(st.sampled_from([None, np.eye(n) * 0.1]))
        if data.draw(st.booleans())
        else (data.draw(matrix_like(n, n)))
    )
    horizon = data.draw(st.sampled_from([10, 0, -3, 2.5, "10", True]))
    pb = _answers_or_documented(lambda: LQProblem(A, B, Q, R, W=W, horizon=horizon))
    if pb is None:
        return
    cost = _answers_or_documented(lambda: optimal_cost(pb))
    assert cost is None or cost >= 0
    for cls in (LQR, ZeroInput, controllers.DiscountedLQR):
        _answers_or_documented(lambda cls=cls: cls.from_problem(pb))
    K = data.draw(matrix_like(m, n))
    value = _answers_or_documented(lambda: linear_policy_cost(pb, K))
    assert value is None or value >= 0 or np.isinf(value)
    obs = data.draw(matrix_like(1, n))
    _answers_or_documented(lambda: LQR.from_problem(pb).predict(obs))


@SETTINGS
@given(action=matrix_like(1, 1), shape=st.sampled_from([(1,), (), (2,), (1, 1)]))
def test_env_step(action, shape):
    from lqbench.envs import LinearQuadraticEnv, double_integrator

    env = LinearQuadraticEnv(double_integrator())
    env.reset(seed=0)
    value = np.asarray(action, dtype=object)
    arg = value.reshape(shape) if value.size == int(np.prod(shape)) else value
    result = _answers_or_documented(lambda: env.step(arg))
    if result is not None:
        assert np.isfinite(result[4]["cost"]) or np.isinf(result[4]["cost"])


@SETTINGS
@given(data=st.data())
def test_batched_solver_and_sampling(data):
    n, m = data.draw(st.integers(1, 3)), data.draw(st.integers(1, 2))
    A, B = data.draw(matrix_like(n, n)), data.draw(matrix_like(n, m))
    Q, R = data.draw(matrix_like(n, n)), data.draw(matrix_like(m, m))
    stack = np.stack([A, A]) if isinstance(A, np.ndarray) and A.ndim == 2 else A
    result = _answers_or_documented(lambda: lq.solve_dare_batched(stack, B, Q, R))
    assert result is None or np.asarray(result).shape == (2, n, n)
    dt = data.draw(st.sampled_from([0.1, 0.0, -1.0, np.nan, "0.1", None]))
    pb = _answers_or_documented(lambda: LQProblem.from_continuous(A, B, Q, R, dt=dt))
    assert pb is None or _finite((pb.A, pb.B, pb.Q, pb.R, pb.N))


@SETTINGS
@given(data=st.data())
def test_output_feedback_and_vector_env(data):
    from lqbench.controllers import LQG, certainty_equivalence_cost
    from lqbench.envs import LinearQuadraticVectorEnv, double_integrator

    pb = double_integrator(measure_outputs=True)
    L = data.draw(matrix_like(pb.n, pb.p))
    value = _answers_or_documented(lambda: certainty_equivalence_cost(pb, L))
    assert value is None or value >= 0
    obs = data.draw(matrix_like(1, pb.p))
    _answers_or_documented(lambda: LQG.from_problem(pb).predict(obs))
    venv = LinearQuadraticVectorEnv(double_integrator(), 2)
    venv.reset(seed=0)
    actions = data.draw(matrix_like(2, 1))
    _answers_or_documented(lambda: venv.step(actions))


#: YAML-representable junk for config values.
yaml_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(2**70), 2**70)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=12),
    lambda inner: (
        st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=8), inner, max_size=3)
    ),
    max_leaves=8,
)
GOOD_CONFIG = {
    "name": "bad-input",
    "envs": [{"id": "lqbench/DoubleIntegrator-v1"}],
    "methods": [{"name": "LQR"}, {"name": "PPO", "n_envs": 2, "total_timesteps": 256}],
    "seeds": [0],
    "evaluation": {"episodes": 4, "seed": 1_000_000, "curve_episodes": 2, "frequency": 128},
}


@st.composite
def configs(draw: st.DrawFn) -> Any:
    """The good config with one entry (at any depth) replaced by junk, or junk outright."""
    import copy

    if draw(st.integers(0, 9)) == 0:
        return draw(yaml_values)
    data = copy.deepcopy(GOOD_CONFIG)
    key = draw(st.sampled_from([*data, "extra"]))
    if key in ("envs", "methods") and draw(st.booleans()):
        entry = draw(st.sampled_from(data[key]))
        entry[draw(st.sampled_from([*entry, "n_envs", "hyperparams", "kwargs"]))] = draw(
            yaml_values
        )
    else:
        data[key] = draw(yaml_values)
    return data


@settings(
    max_examples=100,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture],  # a fresh folder per example
)
@given(data=configs())
def test_configs_are_accepted_or_rejected_with_a_config_error(tmp_path_factory, data):
    """Any YAML a user may write: either a valid config or a ``ConfigError`` naming the file,
    never another exception (the CLI turns a ConfigError into exit code 2)."""
    import yaml

    from lqbench.experiments.config import ConfigError, load_config

    path = tmp_path_factory.mktemp("cfg") / "cfg.yaml"
    path.write_text(yaml.safe_dump(data))
    try:
        load_config(path)
    except ConfigError as exc:
        assert str(path) in str(exc)


@pytest.mark.slow  # about a minute: list-envs builds every task, each example anew
@settings(
    max_examples=60,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture],  # output is only discarded
)
@given(
    argv=st.lists(
        st.sampled_from(
            [
                "report",
                "list-envs",
                "bench",
                "--list",
                "--config",
                "--out",
                "/nonexistent",
                "runs",
                "--jobs",
                "0",
                "-1",
                "x",
                "--env",
                "--seed",
                "abc",
                "--help",
                "",
            ]
        ),
        min_size=1,
        max_size=4,
    )
)
def test_cli_arguments_end_in_an_exit_code_not_a_traceback(argv, capsys):
    """Random arguments of the commands that train nothing: a usage error (argparse's exit 2),
    a clear error (exit 2) or success, never a traceback. They run in an empty folder, so a
    relative store (``runs``) is missing and no report is written over the committed ones."""
    import os
    import tempfile

    from lqbench.experiments.cli import main

    if argv[0] not in ("report", "list-envs", "bench"):
        argv = ["report", *argv]
    if argv[0] == "bench" and "--list" not in argv:
        argv = [*argv, "--list"]  # list only: never run the benchmark scripts
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as empty:
        os.chdir(empty)
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse: --help (0) or a usage error (2)
            code = exc.code
        finally:
            os.chdir(here)
    assert code in (0, 2), (argv, code)
    capsys.readouterr()


@SETTINGS
@given(
    plant=st.sampled_from(sorted(__import__("lqbench.envs", fromlist=["PLANTS"]).PLANTS)),
    variant=st.sampled_from(["nominal", "finite", "po", "sat", "Sat", ""]),
    name=st.sampled_from(["horizon", "dt", "u_scale", "n", "seed", "mass", "noise", "bogus"]),
    value=st.one_of(
        st.sampled_from([0, -1, 1, 2.5, 1e300, np.nan, np.inf, "x", None, True, [1, 2]]),
        st.integers(-5, 300),
    ),
)
def test_plant_factories(plant, variant, name, value):
    """``make_task`` with any plant argument: a documented problem or a named error."""
    from lqbench.envs import make_task

    pb = _answers_or_documented(lambda: make_task(plant, variant, **{name: value}))
    assert pb is None or _finite((pb.A, pb.B, pb.Q, pb.R, pb.W))


@pytest.mark.parametrize("plant", sorted(__import__("lqbench.envs", fromlist=["PLANTS"]).PLANTS))
def test_every_physical_argument_of_every_plant_refuses_zero_by_name(plant):
    """Each plant argument of ``POSITIVE_ARGUMENTS`` that the plant takes (directly or, like
    MassSpringDamper6, through the function it wraps) is refused at 0 with its name."""
    import inspect

    from lqbench.envs import PLANTS, ProblemError, make_task
    from lqbench.envs.plants._common import POSITIVE_ARGUMENTS

    params = inspect.signature(PLANTS[plant]).parameters
    if plant != "GraphLaplacian":  # a discrete-time plant with no physical parameter
        assert set(params) & POSITIVE_ARGUMENTS, plant
    for name in sorted(set(params) & POSITIVE_ARGUMENTS):
        default = params[name].default
        zero = tuple(0.0 for _ in default) if isinstance(default, tuple) else 0
        with pytest.raises(ProblemError, match=rf"{name} of {plant} must be a finite number > 0"):
            make_task(plant, **{name: zero})
