"""Steps per second of the MuJoCo tasks: the single env against raw ``mj_step`` and Gymnasium's
InvertedPendulum-v5, the batched vector env against the single env, and linearisation times.

Run: ``.venv/bin/python benchmarks/bench_mujoco.py`` (about two minutes; ``--quick``: a smoke
run). Every ratio is measured side by side: each repeat times every contender of a row in turn,
for the same wall time, and the table gives the median over repeats with the range
``[min, max]`` in brackets, so that load from other processes shows as spread rather than bias.

* Single env: ``env.step`` replaying the actions of a closed-loop run of the twin's LQR
  (recorded before the clock starts, so the episodes are those of the LQR, none lost, with a
  reset every ``horizon`` steps), against raw ``mj_step``: the physics alone of the same
  episodes from Python (each env step writes the ``ctrl`` and ``qfrc_applied`` the env
  applied there and calls ``mj_step`` ``frame_skip`` times, each episode from the env's start
  state, so the contacts and the solver's work are the episodes' own: the floor of any env
  step) and, for InvertedPendulum, against ``gym.make("InvertedPendulum-v5")`` (the same
  model and frame_skip) replaying its own LQR run the same way. The vector envs replay the
  same recorded runs per env. Target: the env at least 0.9x raw ``mj_step``.
* Batched: env-steps/s of ``MuJoCoQuadraticVectorEnv`` on ``--threads`` rollout threads and on
  the calling thread alone, against the single env (target: at least 1.8x on 2 threads). The
  last column is what the machine gives a pure-C ``mujoco.rollout`` of the same model on
  ``--threads`` threads against one: the ceiling of any threaded speed-up here.
* Linearisation: wall time of ``env.linearize()`` (centred differences of the whole env step)
  and of building the env (equilibrium, linearisation, the twin's Riccati solution).
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

import gymnasium as gym
import mujoco
import numpy as np
from mujoco import rollout

import lqbench.envs  # noqa: F401  (registers the tasks)
from lqbench.controllers import LQR
from lqbench.envs import MUJOCO_PLANTS, MuJoCoQuadraticEnv, MuJoCoQuadraticVectorEnv, spawn_seeds
from lqbench.experiments.bench_rows import LiveTable, Target, record_rate

PLANTS = list(MUJOCO_PLANTS)
PHYSICS = mujoco.mjtState.mjSTATE_FULLPHYSICS
#: Targets: the single env at least this share of raw ``mj_step``'s rate per env step, and the
#: batched vector env on ``--threads`` threads at least this many times the single env.
SINGLE_TARGET, BATCHED_TARGET = 0.9, 1.8


def _rate(call: Callable[[], int], seconds: float) -> float:
    """Units per second of ``call`` (which returns how many units it did) over ``seconds``."""
    done, start = 0, time.perf_counter()
    while (elapsed := time.perf_counter() - start) < seconds:
        done += call()
    return done / elapsed


def _lqr(env: MuJoCoQuadraticEnv) -> np.ndarray:
    """The twin's LQR gain in normalised actions: ``a = -K dx``."""
    return LQR.from_problem(env.problem).K / env.u_scale[:, None]


def _closed_loop(env, K: np.ndarray, offset: np.ndarray, steps: int, seed: int) -> np.ndarray:
    """Actions ``a = -K (obs - offset)`` of ``steps`` steps of ``env`` reset with ``seed`` and,
    at each episode's end, reset without a seed (its generator continues), with a zero action
    where a NEXT_STEP vector env spends a step on the reset. Replayed in the same order, they
    reproduce these episodes exactly (no episode is lost: the LQR keeps every one)."""
    obs, _ = env.reset(seed=seed)
    actions = []
    while len(actions) < steps:
        a = (-K @ (obs - offset)).astype(np.float32)
        actions.append(a)
        obs, _, terminated, truncated, info = env.step(a)
        assert "lost" not in info, "the LQR lost an episode: the replay would not be one"
        if terminated or truncated:
            actions.append(np.zeros_like(a))
            obs, _ = env.reset()
    return np.array(actions[:steps])


def _stepper(env: gym.Env, actions: np.ndarray, seed: int, batch: int = 100):
    """``batch`` steps of ``env`` per call, replaying ``_closed_loop`` actions (cycled, from
    a reset with ``seed`` each cycle); a single env skips the vector env's reset steps."""
    vector = hasattr(env, "num_envs")
    state = {"i": 0}
    env.reset(seed=seed)

    def run() -> int:
        i, done = state["i"], 0
        for _ in range(batch):
            if i >= len(actions):
                env.reset(seed=seed)
                i = 0
            _, _, terminated, truncated, _ = env.step(actions[i])
            i += 1
            if not vector and (terminated or truncated):
                env.reset()
                i += 1
            done += 1
        state["i"] = i
        return done * getattr(env, "num_envs", 1)

    return run


def _episode_inputs(env: MuJoCoQuadraticEnv, actions: np.ndarray, seed: int):
    """What one cycle of ``_stepper(env, actions, seed)`` hands to MuJoCo: per env step, the
    physics state (``mjSTATE_FULLPHYSICS``) where the step begins an episode (else None),
    and the ``ctrl`` and ``qfrc_applied`` it applies."""
    model, data = env.model, env._stepper.data
    size = mujoco.mj_stateSize(model, PHYSICS)

    def snapshot() -> np.ndarray:
        state = np.empty(size)
        mujoco.mj_getState(model, data, state, PHYSICS)
        return state

    env.reset(seed=seed)
    starts, ctrl, force, i = [snapshot()], [], [], 0
    while i < len(actions):
        _, _, terminated, truncated, _ = env.step(actions[i])
        ctrl.append(data.ctrl.copy())
        force.append(data.qfrc_applied.copy())
        i += 1
        if terminated or truncated:  # as _stepper: reset, skipping the vector env's reset step
            env.reset()
            i += 1
        starts.append(snapshot() if terminated or truncated else None)
    return starts[: len(ctrl)], ctrl, force


def _raw(env: MuJoCoQuadraticEnv, actions: np.ndarray, seed: int, batch: int = 100):
    """``batch`` env steps per call of the physics alone of the episodes that
    ``_stepper(env, actions, seed)`` runs: each step writes the ``ctrl`` and ``qfrc_applied``
    the env applied there (recorded before the clock starts) and calls ``mj_step``
    ``frame_skip`` times, each episode from the env's own start state, so the contacts and the
    constraint solver's work are those of the env's episodes: the floor of any env step."""
    starts, ctrl, force = _episode_inputs(env, actions, seed)
    model, frame_skip = env.model, env.frame_skip
    data = mujoco.MjData(model)
    state = {"i": 0}

    def run() -> int:
        i = state["i"]
        for _ in range(batch):
            if i == len(ctrl):
                i = 0
            if starts[i] is not None:
                mujoco.mj_setState(model, data, starts[i], PHYSICS)
            data.ctrl[:] = ctrl[i]
            data.qfrc_applied[:] = force[i]
            for _ in range(frame_skip):
                mujoco.mj_step(model, data)
            i += 1
        state["i"] = i
        return batch

    return run


def _c_rollout(model: mujoco.MjModel, threads: int, envs: int = 64, nstep: int = 50):
    pool = rollout.Rollout(nthread=threads if threads > 1 else 0)
    datas = [mujoco.MjData(model) for _ in range(max(threads, 1))]
    start = np.zeros((envs, mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS)))
    mujoco.mj_getState(model, datas[0], start[0], mujoco.mjtState.mjSTATE_FULLPHYSICS)
    start[:] = start[0]
    out = np.empty((envs, nstep, start.shape[1]))
    chunk = -(-envs // max(threads, 1))

    def run() -> int:
        pool.rollout([model] * envs, datas, start, nstep=nstep, state=out, chunk_size=chunk)
        return envs * nstep

    return run


def _summary(values: list[float], fmt: str = "{:.2f}") -> str:
    return (
        f"{fmt.format(statistics.median(values))} "
        f"[{fmt.format(min(values))}, {fmt.format(max(values))}]"
    )


def single_table(repeats: int, seconds: float) -> list[str]:
    rows = LiveTable(
        "| plant | frame_skip | env [steps/s] | raw mj_step [steps/s] | env / raw "
        "| Gymnasium v5 [steps/s] | env / v5 |",
        "|---|---|---|---|---|---|---|",
    )
    for plant in PLANTS:
        env = MuJoCoQuadraticEnv(MUJOCO_PLANTS[plant]())
        K, zero = _lqr(env), np.zeros(env.problem.n)
        actions = _closed_loop(env, K, zero, 1000, 0)
        raw = _raw(env, actions, 0)  # records the env's episodes first: it steps the env
        contenders = {"env": _stepper(env, actions, 0), "raw": raw}
        if plant == "InvertedPendulum":
            v5 = gym.make("InvertedPendulum-v5").unwrapped  # no time limit: one long episode
            assert v5.frame_skip == env.frame_skip
            offset = np.concatenate([env.equilibrium.qpos, np.zeros(env.model.nv)])
            contenders["v5"] = _stepper(v5, _closed_loop(v5, K, offset, 1000, 0), 0)
        rates: dict[str, list[float]] = {k: [] for k in contenders}
        for _ in range(repeats):
            for key, call in contenders.items():
                rates[key].append(_rate(call, seconds))
        ratio = [e / r for e, r in zip(rates["env"], rates["raw"], strict=True)]
        med = {k: statistics.median(v) for k, v in rates.items()}
        record_rate(
            "mujoco", plant, "env.step", med["env"], "raw mj_step", med["raw"],
            target=Target(">=", SINGLE_TARGET),
        )  # fmt: skip
        if "v5" in med:
            record_rate("mujoco", plant, "env.step", med["env"], "InvertedPendulum-v5", med["v5"])
        v5_rate, v5_ratio = "—", "—"
        if "v5" in rates:
            v5_rate = _summary(rates["v5"], "{:,.0f}")
            v5_ratio = _summary([e / g for e, g in zip(rates["env"], rates["v5"], strict=True)])
        rows.add(
            f"| {plant} | {env.frame_skip} | {_summary(rates['env'], '{:,.0f}')} | "
            f"{_summary(rates['raw'], '{:,.0f}')} | {_summary(ratio)} | {v5_rate} | {v5_ratio} |"
        )
    return rows


def batched_table(sizes: list[int], threads: int, repeats: int, seconds: float) -> list[str]:
    rows = LiveTable(
        f"| plant | envs | batched, {threads} threads [steps/s] | batched, calling thread "
        f"[steps/s] | single [steps/s] | {threads} threads / single | calling thread / single "
        f"| C rollout {threads} threads / 1 |",
        "|---|---|---|---|---|---|---|---|",
    )
    for plant in PLANTS:
        spec = MUJOCO_PLANTS[plant]()
        single = MuJoCoQuadraticEnv(spec)
        K, zero = _lqr(single), np.zeros(single.problem.n)
        for E in sizes:
            seeds = spawn_seeds(0, E)
            steps = 2 * spec.horizon + 2  # two episodes and their reset steps
            actions = np.stack([_closed_loop(single, K, zero, steps, s) for s in seeds], axis=1)
            contenders = {
                "threads": _stepper(
                    MuJoCoQuadraticVectorEnv(spec, E, nthread=threads), actions, 0, 10
                ),
                "caller": _stepper(MuJoCoQuadraticVectorEnv(spec, E, nthread=0), actions, 0, 10),
                "single": _stepper(single, actions[:, 0], seeds[0]),
                "c_threads": _c_rollout(single.model, threads),
                "c_one": _c_rollout(single.model, 1),
            }
            rates: dict[str, list[float]] = {k: [] for k in contenders}
            for _ in range(repeats):
                for key, call in contenders.items():
                    rates[key].append(_rate(call, seconds))

            med = {k: statistics.median(v) for k, v in rates.items()}
            for key, how in (("threads", f"{threads} threads"), ("caller", "calling thread")):
                record_rate(
                    "mujoco", f"{plant} envs={E}", f"vector env, {how}", med[key],
                    "single env", med["single"],
                    target=Target(">=", BATCHED_TARGET) if key == "threads" else None,
                )  # fmt: skip

            def ratio(a: str, b: str, rates=rates) -> str:
                return _summary([x / y for x, y in zip(rates[a], rates[b], strict=True)])

            rows.add(
                f"| {plant} | {E} | {_summary(rates['threads'], '{:,.0f}')} | "
                f"{_summary(rates['caller'], '{:,.0f}')} | {_summary(rates['single'], '{:,.0f}')} "
                f"| {ratio('threads', 'single')} | {ratio('caller', 'single')} "
                f"| {ratio('c_threads', 'c_one')} |"
            )
    return rows


def linearisation_table(repeats: int) -> list[str]:
    rows = LiveTable(
        "| plant | states | inputs | linearize() [ms] | build the env [ms] |",
        "|---|---|---|---|---|",
    )
    for plant in PLANTS:
        spec = MUJOCO_PLANTS[plant]()
        build, lin = [], []
        for _ in range(repeats):
            start = time.perf_counter()
            env = MuJoCoQuadraticEnv(spec)
            build.append(1e3 * (time.perf_counter() - start))
            start = time.perf_counter()
            pb = env.linearize()
            lin.append(1e3 * (time.perf_counter() - start))
        rows.add(
            f"| {plant} | {pb.n} | {pb.m} | {_summary(lin, '{:.1f}')} | "
            f"{_summary(build, '{:.1f}')} |"
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one short repeat (smoke run)")
    parser.add_argument("--threads", type=int, default=2, help="rollout threads (default 2)")
    parser.add_argument("--repeats", type=int, default=5, help="repeats of every row")
    args = parser.parse_args()
    repeats, seconds = (1, 0.05) if args.quick else (args.repeats, 0.4)
    single_table(repeats, seconds)
    batched_table([16, 64] if not args.quick else [8], args.threads, repeats, seconds)
    linearisation_table(repeats)


if __name__ == "__main__":
    main()
