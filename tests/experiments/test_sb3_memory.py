"""The memory an SB3 run needs: estimated before training, a run above the limit refused with
the figure, and the estimate against the memory that training takes."""

from __future__ import annotations

import pytest

from lqbench.experiments import sb3_memory
from lqbench.experiments.config import ConfigError, load_config
from lqbench.experiments.learners import EnvFactory
from lqbench.experiments.sb3_memory import estimate_memory, format_bytes
from lqbench.experiments.specs import EnvSpec
from tests.experiments.test_config import DI, _with, write_config

GiB = 2**30


@pytest.fixture
def machine(monkeypatch):
    """A machine of 16 GiB of physical memory: the limit of one run is 8 GiB."""
    monkeypatch.setattr(sb3_memory, "physical_memory", lambda: 16 * GiB)


def _load(tmp_path, method: dict):
    return load_config(write_config(tmp_path, _with(methods=[method])))


def test_ppo_on_100000_envs_is_refused_with_the_figure_before_its_envs_are_built(
    tmp_path, machine, monkeypatch
):
    """PPO's default 2048 steps on 100 000 envs: 2.05e8 transitions of 80 B, 15.3 GiB (such a
    run reached 16.8 GB after 300 s); refused before the training envs are built."""
    built = []
    vector_env = EnvFactory.vector_env

    def recorded(self, n_envs, seed):
        built.append(n_envs)
        return vector_env(self, n_envs, seed)

    monkeypatch.setattr(EnvFactory, "vector_env", recorded)
    monkeypatch.setattr(sb3_memory, "_ENV_BYTES", {})  # measure the bytes per env here
    method = {"name": "PPO", "n_envs": 100_000, "total_timesteps": 100}
    with pytest.raises(
        ConfigError,
        match=r"cfg.yaml: methods\[0\] on lqbench/DoubleIntegrator-v1: n_envs: PPO would need at "
        r"least 15.\d GiB of memory to train \(rollout buffer of n_steps x n_envs = 2048 x "
        r"100000 transitions of 80 B: 15.3 GiB; 100000 envs of [\d.]+ KiB: [\d.]+ MiB\), above "
        r"the limit of 8 GiB \(50% of this machine's 16 GiB of physical memory\); lower n_envs "
        r"or n_steps",
    ):
        _load(tmp_path, method)
    k = sb3_memory.PROBE_ENVS
    assert built == [1, k, 2 * k]  # the vector envs that measure the bytes per env, no other
    # a rollout of a tenth of it fits
    _load(tmp_path, {**method, "n_envs": 10_000, "hyperparams": {"n_steps": 512}})


def test_a_replay_buffer_counts_the_transitions_the_budget_can_fill(tmp_path, machine):
    """SB3 allocates the replay buffer with ``np.zeros``: its pages cost memory only when
    written, so a huge ``buffer_size`` is refused only with a budget that fills it."""
    method = {"name": "SAC", "total_timesteps": 10**9, "hyperparams": {"buffer_size": 10**9}}
    with pytest.raises(
        ConfigError,
        match=r"methods\[0\] on lqbench/DoubleIntegrator-v1: buffer_size: SAC would need at least "
        r"29.8 GiB of memory to train \(replay buffer of 1000000000 transitions of 32 B: 29.8 "
        r"GiB; 1 env of .*\), above the limit of 8 GiB .*; lower buffer_size or n_envs",
    ):
        _load(tmp_path, method)
    _load(tmp_path, {**method, "total_timesteps": 1000})


def test_recurrent_ppo_counts_its_lstm_states(tmp_path, monkeypatch):
    """RecurrentPPO stores four LSTM states of 256 units per transition: 2 x 4 x (2 + 1 + 6 +
    1024) + 8 = 8272 B, a hundred times PPO's 80 B."""
    factory = EnvFactory(EnvSpec(DI))
    estimate = estimate_memory("rollout", {"n_steps": 128}, 2000, 100, factory, lstm=(1, 256))
    ppo = estimate_memory("rollout", {"n_steps": 128}, 2000, 100, factory)
    rollout = [size for what, size in estimate.parts.items() if what.startswith("rollout")]
    assert rollout == [128 * 2000 * 8272]
    assert estimate.total - ppo.total == 128 * 2000 * (8272 - 80)
    monkeypatch.setattr(sb3_memory, "physical_memory", lambda: 2 * GiB)
    method = {"name": "RecurrentPPO", "n_envs": 2000, "total_timesteps": 100}
    with pytest.raises(
        ConfigError,
        match=r"n_envs: RecurrentPPO would need at least 1.9\d GiB of memory to train \(rollout "
        r"buffer of n_steps x n_envs = 128 x 2000 transitions of 8272 B: 1.97 GiB",
    ):
        _load(tmp_path, method)
    _load(tmp_path, {**method, "name": "PPO", "hyperparams": {"n_steps": 128}})


def test_ars_stores_no_experience_only_its_envs_count(tmp_path, machine):
    """ARS keeps the returns of its candidates, no transitions: a budget of 10^9 steps needs no
    more memory than one of 100."""
    factory = EnvFactory(EnvSpec(DI))
    estimate = estimate_memory("none", {"n_delta": 8}, 1, 10**9, factory)
    assert list(estimate.parts) == [f"1 env of {format_bytes(sb3_memory.env_bytes(factory))}"]
    assert estimate.total == estimate_memory("none", {}, 1, 100, factory).total
    _load(tmp_path, {"name": "ARS", "total_timesteps": 10**9})
    with pytest.raises(ValueError, match=r"experience: expected one of \['rollout', 'replay', "):
        estimate_memory(True, {"n_steps": 128}, 1, 100, factory)


def test_without_a_known_physical_memory_nothing_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(sb3_memory, "physical_memory", lambda: None)
    assert sb3_memory.memory_limit() is None
    _load(
        tmp_path, {"name": "SAC", "total_timesteps": 10**9, "hyperparams": {"buffer_size": 10**9}}
    )


def test_the_physical_memory_is_the_machines():
    total = sb3_memory.physical_memory()
    assert total is not None and total > GiB
    limit, why = sb3_memory.memory_limit()
    assert limit == int(0.5 * total) and why == (
        f"50% of this machine's {format_bytes(total)} of physical memory"
    )


def test_format_bytes():
    assert [format_bytes(x) for x in (80, 6.5 * 1024, 15.3 * GiB, 2**50)] == [
        "80 B",
        "6.5 KiB",
        "15.3 GiB",
        "1.02e+03 TiB",
    ]
