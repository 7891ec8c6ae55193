"""A learner from outside the package, named in configs by import path only.

``LeastSquaresLQR`` identifies ``(A, B)`` by least squares from transitions under random
inputs, then acts with the LQR gain of the estimate (certainty equivalence; Dean, Mania,
Matni, Recht and Tu, "On the sample complexity of the linear quadratic regulator", 2019). It
knows the cost (``Q``, ``R``, ``N``) and the input scale, not the dynamics::

    methods:
      - name: tests.experiments.toy_learner:LeastSquaresLQR
        total_timesteps: 600
        hyperparams: {exploration: 1.0}
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lqbench.controllers import dlqr
from lqbench.experiments.learners import BaseLearner, EnvFactory, LearnCallback
from lqbench.experiments.store import atomic_write

GAIN_FILE = "gain.json"


class LinearPolicy:
    """``a = -G x``: linear state feedback in the env's normalised action units, batched or
    single observations (SB3's ``predict``).

    Args:
        G: Gain, shape (m, n).
    """

    def __init__(self, G: NDArray[np.float64]):
        self.G = G

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """``-G x`` for each observed state ``x``."""
        x = np.asarray(observation, dtype=np.float64)
        return (-(x @ self.G.T)).astype(np.float32), state


def fit_model(
    X: NDArray[np.float64], U: NDArray[np.float64], X_next: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Least squares ``[A B] = argmin sum_k |x_{k+1} - A x_k - B u_k|^2``.

    Args:
        X: States, shape (k, n). U: Inputs, shape (k, m). X_next: Next states, shape (k, n).

    Returns:
        ``(A, B)`` of shapes (n, n) and (n, m).
    """
    theta, *_ = np.linalg.lstsq(np.hstack([X, U]), X_next, rcond=None)
    n = X.shape[1]
    return theta[:n].T, theta[n:].T


class LeastSquaresLQR(BaseLearner):
    """Identify ``(A, B)`` from random-input transitions, then LQR on the estimate.

    Each step applies ``a ~ N(0, exploration^2 I)`` (normalised units); at the end of every
    episode and of learning, ``(A, B u_scale)`` is refitted on all transitions so far and the
    policy becomes ``a = -G x`` with ``G`` the LQR gain of the estimate for the cost in
    normalised units (``R_a = S R S``, ``N_a = N S``, ``S = diag(u_scale)``).

    Args:
        exploration: Standard deviation of the exploration input, > 0.

    Raises:
        ValueError: A non-positive ``exploration``.
    """

    def __init__(self, exploration: float = 1.0):
        if not exploration > 0:
            raise ValueError(f"exploration: expected a number > 0; found {exploration}")
        self.exploration = float(exploration)
        self.gain: NDArray[np.float64] | None = None

    def learn(
        self,
        env_factory: EnvFactory,
        budget: int,
        seed: int,
        callback: LearnCallback | None = None,
        log_dir: Path | None = None,
    ) -> None:
        """Collect ``budget`` transitions of one env seeded ``seed``, refitting as it goes."""
        env = env_factory()
        problem = env.unwrapped.problem
        if env.observation_space.shape != (problem.n,):
            raise ValueError(f"LeastSquaresLQR needs the state observed; env {env.spec.id}")
        S = np.diag(problem.u_scale)
        self.gain = np.zeros((problem.m, problem.n))
        if callback is not None:
            callback(0, self.policy())
        rng = np.random.default_rng(seed)
        X, U, X_next = [], [], []
        x, _ = env.reset(seed=seed)
        for step in range(1, budget + 1):
            a = (self.exploration * rng.standard_normal(problem.m)).astype(np.float32)
            x_next, _, terminated, truncated, _ = env.step(a)
            X.append(x)
            U.append(a)
            X_next.append(x_next)
            x = x_next
            done = terminated or truncated
            if done:
                x, _ = env.reset()
            if done or step == budget:
                A, B = fit_model(*(np.asarray(v, dtype=np.float64) for v in (X, U, X_next)))
                self.gain, _ = dlqr(A, B, problem.Q, S @ problem.R @ S, problem.N @ S)
                if callback is not None:
                    callback(step, self.policy(), final=step == budget)
        env.close()

    def policy(self) -> LinearPolicy:
        """``a = -G x`` with the latest gain."""
        if self.gain is None:
            raise RuntimeError("LeastSquaresLQR: nothing learned yet (call learn or load)")
        return LinearPolicy(self.gain)

    def save(self, directory: Path) -> None:
        """The gain as JSON (``repr`` floats: exact)."""
        atomic_write(directory / GAIN_FILE, json.dumps({"gain": np.asarray(self.gain).tolist()}))

    def load(self, directory: Path) -> None:
        """The gain that ``save`` wrote."""
        self.gain = np.asarray(json.loads((directory / GAIN_FILE).read_text())["gain"])


class PacedLeastSquaresLQR(LeastSquaresLQR):
    """``LeastSquaresLQR`` that takes time, with its results: before learning it sleeps
    ``sleep`` seconds (wall-clock time without CPU time), then runs a child process that
    computes for ``child_cpu`` seconds of CPU time (a child's CPU time).

    It times each phase (``sleep``, ``child``, ``learn``) by wall clock and by the runner's
    ``cpu_seconds`` and saves them with the gain, in ``phases.json``: ``{phase: [wall, cpu]}``.
    """

    def __init__(self, exploration: float = 1.0, sleep: float = 0.0, child_cpu: float = 0.0):
        super().__init__(exploration)
        self.sleep, self.child_cpu = float(sleep), float(child_cpu)
        self.phases: dict[str, list[float]] = {}

    def learn(
        self,
        env_factory: EnvFactory,
        budget: int,
        seed: int,
        callback: LearnCallback | None = None,
        log_dir: Path | None = None,
    ) -> None:
        """Sleep, compute in a child, then ``LeastSquaresLQR.learn``."""
        from lqbench.experiments.runner import cpu_seconds

        def timed(phase: str, work) -> None:
            start, cpu = time.perf_counter(), cpu_seconds()
            work()
            self.phases[phase] = [time.perf_counter() - start, cpu_seconds() - cpu]

        busy = (
            "import time\nt = time.process_time()\n"
            f"while time.process_time() - t < {self.child_cpu}: pass"
        )
        timed("sleep", lambda: time.sleep(self.sleep))
        if self.child_cpu > 0:
            timed(
                "child",
                lambda: subprocess.run([sys.executable, "-c", busy], check=True, timeout=60),
            )
        learn = super().learn
        timed("learn", lambda: learn(env_factory, budget, seed, callback, log_dir))

    def save(self, directory: Path) -> None:
        """The gain, and the phases' timings."""
        super().save(directory)
        atomic_write(directory / "phases.json", json.dumps(self.phases))


class KilledOnce(PacedLeastSquaresLQR):
    """``PacedLeastSquaresLQR`` whose process dies once, as a worker killed mid-run does: the
    first run to start learning creates the file ``marker`` (outside the run store; it holds
    the dying process's pid) and ``kill -9``s its own process; every later run, the retry of
    that one included, finds the file and learns as ``PacedLeastSquaresLQR``, with its
    results."""

    def __init__(
        self, exploration: float = 1.0, sleep: float = 0.0, child_cpu: float = 0.0, marker: str = ""
    ):
        if not marker:
            raise ValueError("marker: expected the path of a file to create; found ''")
        super().__init__(exploration, sleep, child_cpu)
        self.marker = marker

    def learn(
        self,
        env_factory: EnvFactory,
        budget: int,
        seed: int,
        callback: LearnCallback | None = None,
        log_dir: Path | None = None,
    ) -> None:
        """Die if no run died yet, else ``PacedLeastSquaresLQR.learn``."""
        try:
            fd = os.open(self.marker, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
        except FileExistsError:
            super().learn(env_factory, budget, seed, callback, log_dir)
            return
        os.write(fd, str(os.getpid()).encode())
        os.close(fd)
        os.kill(os.getpid(), signal.SIGKILL)


# Classes that are not learners, for the messages that reject them.


class Unfinished(BaseLearner):
    """Implements none of the abstract methods."""


class NoSave:
    """Not a learner: it has ``learn`` but none of the rest."""

    def learn(self, env_factory, budget, seed, callback=None, log_dir=None):
        """Learns nothing."""


class OldLearn(LeastSquaresLQR):
    """A learner whose ``learn`` lacks the protocol's arguments."""

    def learn(self, env_factory):  # type: ignore[override]
        """Learns nothing."""


class Silent(LeastSquaresLQR):
    """Learns, but never reports to its callback."""

    def learn(self, env_factory, budget, seed, callback=None, log_dir=None):
        """``LeastSquaresLQR.learn`` without the callback."""
        super().learn(env_factory, budget, seed)


#: What SB3 raises when a policy's parameters have gone NaN (PPO with gamma > 1, say).
NAN_ERROR = (
    "Expected parameter loc (Tensor of shape (2, 1)) of distribution Normal(loc: "
    "torch.Size([2, 1]), scale: torch.Size([2, 1])) to satisfy the constraint Real(), but "
    "found invalid values:\ntensor([[nan],\n        [nan]])"
)


class Failing(LeastSquaresLQR):
    """Fails as a diverged agent does, on one seed: ``learn`` (``fail_in="learn"``) or
    ``load`` at the final evaluation (``fail_in="load"``) of the run with seed ``fail_seed``
    raises ``ValueError(NAN_ERROR)``, as long as the file ``while_file`` exists (always
    when it is empty)."""

    def __init__(
        self,
        exploration: float = 1.0,
        fail_seed: int = 0,
        fail_in: str = "learn",
        while_file: str = "",
    ):
        super().__init__(exploration)
        self.fail_seed, self.fail_in, self.while_file = fail_seed, fail_in, while_file

    def _fail(self, where: str, seed: int) -> None:
        if where == self.fail_in and seed == self.fail_seed:
            if not self.while_file or Path(self.while_file).exists():
                raise ValueError(NAN_ERROR)

    def learn(self, env_factory, budget, seed, callback=None, log_dir=None):
        """``LeastSquaresLQR.learn``, failing on ``fail_seed``."""
        self._fail("learn", seed)
        super().learn(env_factory, budget, seed, callback)

    def load(self, directory: Path) -> None:
        """``LeastSquaresLQR.load``, failing for the run of ``fail_seed`` (``seed<k>``)."""
        self._fail("load", int(directory.name.removeprefix("seed")))
        super().load(directory)


class Tunable(LeastSquaresLQR):
    """``LeastSquaresLQR`` with a search space of its own (the extension point of
    ``lqbench tune``): the exploration level, log-uniform in [0.1, 3]."""

    @classmethod
    def search_space(cls, trial: Any, method: Any) -> dict[str, Any]:
        """The exploration level."""
        return {
            "hyperparams": {"exploration": trial.suggest_float("exploration", 0.1, 3.0, log=True)}
        }


class TunableFailing(Failing):
    """``Failing`` with ``Tunable``'s search space; the odd-numbered trials set ``fail_seed``
    to the first tuning seed (100), so their training raises."""

    @classmethod
    def search_space(cls, trial: Any, method: Any) -> dict[str, Any]:
        """The exploration level, and a failing seed on odd trials."""
        values = Tunable.search_space(trial, method)
        values["hyperparams"]["fail_seed"] = 100 if trial.number % 2 else -1
        return values


class TunablePaced(PacedLeastSquaresLQR):
    """``PacedLeastSquaresLQR`` with ``Tunable``'s search space: trials that take time, for
    several workers on one study."""

    search_space = Tunable.search_space


class TunableKilledOnce(KilledOnce):
    """``KilledOnce`` with ``Tunable``'s search space: the first trial to train kills its
    worker."""

    search_space = Tunable.search_space


class BadSpace(LeastSquaresLQR):
    """A search space that draws a value the learner refuses (``exploration`` must be > 0),
    so every trial fails."""

    @classmethod
    def search_space(cls, trial: Any, method: Any) -> dict[str, Any]:
        """A negative exploration level."""
        return {"hyperparams": {"exploration": -trial.suggest_float("exploration", 0.1, 1.0)}}
