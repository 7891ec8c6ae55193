"""Strict configs: every class of bad config names the file and key, and exits with code 2."""

from __future__ import annotations

import json
import pickle
from pathlib import Path

import pytest
import yaml

from lqbench.experiments.agents import LinearSchedule, agent_kwargs, parse_schedule
from lqbench.experiments.cli import main
from lqbench.experiments.config import (
    ConfigError,
    RunSpec,
    expand_runs,
    load_config,
    resolve_method,
)
from lqbench.experiments.store import config_hash

ROOT = Path(__file__).resolve().parents[2]
DI = "lqbench/DoubleIntegrator-v1"

#: A tiny valid config (also the pipeline tests' sweep): a few hundred training steps.
GOOD = {
    "name": "t",
    "envs": [{"id": DI}],
    "methods": [
        {"name": "LQR"},
        {
            "name": "PPO",
            "n_envs": 2,
            "total_timesteps": 256,
            "normalize": True,
            "hyperparams": {
                "n_steps": 64,
                "batch_size": 64,
                "n_epochs": 2,
                "learning_rate": "lin_3e-4",
                "policy_kwargs": {"net_arch": [16, 16]},
            },
        },
        {
            "name": "TD3",
            "total_timesteps": 160,
            "normalize": False,
            "action_noise": {"kind": "normal", "sigma": 0.1},
            "hyperparams": {"learning_starts": 64, "policy_kwargs": {"net_arch": [16, 16]}},
        },
    ],
    "seeds": [0, 1],
    "evaluation": {
        "episodes": 4,
        "seed": 1_000_000,
        "curve_episodes": 2,
        "curve_spacing": "linear",
        "frequency": 128,
    },
}


def write_config(tmp_path, data, name="cfg.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _with(**changes):
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    data.update(changes)
    return data


def _ppo(**changes):
    method = {"name": "PPO", "total_timesteps": 64, "hyperparams": {"n_steps": 64}}
    method.update(changes)
    return method


def _shipped_configs() -> list:
    # validating full.yaml builds every agent of the whole benchmark (about 170): slow
    return [
        pytest.param(path, marks=[pytest.mark.slow] if path.name == "full.yaml" else [])
        for path in sorted((ROOT / "configs").glob("*.yaml"))
    ]


@pytest.mark.parametrize("path", _shipped_configs())
def test_shipped_configs_are_valid(path):
    cfg = load_config(path)
    assert cfg.methods and any(not m.learned for m in cfg.methods)


def test_good_config_loads(tmp_path):
    cfg = load_config(write_config(tmp_path, GOOD))
    assert [m.learned for m in cfg.methods] == [False, True, True]
    assert cfg.evaluation.episodes == 4 and cfg.evaluation.curve_episodes == 2
    assert cfg.methods[1].normalize.norm_obs and cfg.methods[1].normalize.norm_reward


BAD = [
    # unknown keys, at every level, with the closest valid key
    (_with(seed=[0]), r"cfg.yaml: <top level>: unknown key 'seed'; did you mean 'seeds'\?"),
    (
        _with(methods=[_ppo(total_timestep=5)]),
        r"methods\[0\]: unknown key 'total_timestep'; did you mean 'total_timesteps'\?",
    ),
    (
        _with(methods=[_ppo(normalize={"norm_ob": True})]),
        r"methods\[0\].normalize: unknown key 'norm_ob'; did you mean 'norm_obs'\?",
    ),
    (
        _with(methods=[_ppo(overrides={DI: {"n_env": 2}})]),
        r"methods\[0\].overrides\['lqbench/DoubleIntegrator-v1'\]: unknown key 'n_env'; "
        r"did you mean 'n_envs'\?",
    ),
    (
        _with(evaluation={"episode": 5}),
        r"evaluation: unknown key 'episode'; did you mean 'episodes'\?",
    ),
    (
        _with(methods=[_ppo(hyperparams={"gama": 0.9})]),
        r"methods\[0\].hyperparams: unknown PPO keyword 'gama'; did you mean 'gamma'\?",
    ),
    (
        _with(methods=[{"name": "LQR", "options": {"gain": 2}}]),
        r"methods\[0\].options: unknown LQR keyword 'gain' \(LQR takes none\)",
    ),
    # wrong types
    (_with(evaluation={"episodes": "many"}), r"evaluation.episodes: expected int; found 'many'"),
    (_with(methods=[_ppo(n_envs="4")]), r"methods\[0\].n_envs: expected int; found '4'"),
    (
        _with(methods=[_ppo(hyperparams={"gamma": "high"})]),
        r"methods\[0\].hyperparams.gamma: expected float; found 'high'",
    ),
    (
        _with(methods=[_ppo(hyperparams={"n_steps": 6.5})]),
        r"methods\[0\].hyperparams.n_steps: expected int; found 6.5",
    ),
    (
        _with(methods=[_ppo(hyperparams={"learning_rate": "fast"})]),
        r"hyperparams.learning_rate: expected float \| schedule \(lin_<x>\); found 'fast'",
    ),
    (
        _with(methods=[_ppo(hyperparams={"gamma": "lin_0.9"})]),
        r"hyperparams.gamma: a linear schedule 'lin_0.9' is only accepted for",
    ),
    (_with(methods=[_ppo(normalize=3)]), r"methods\[0\].normalize: expected a mapping; found int"),
    (_with(envs={"id": DI}), r"envs: expected a list"),
    (
        _with(methods=[_ppo(hyperparams={"policy_kwargs": {"net_arch": "big"}})]),
        r"methods\[0\] on lqbench/DoubleIntegrator-v1: cannot build the agent: TypeError",
    ),
    (
        _with(methods=[_ppo(hyperparams={"policy_kwargs": {"activation_fn": "Tan"}})]),
        r"cannot build the agent: .*activation_fn: expected a torch.nn activation name",
    ),
    # values the algorithms cannot take, before any training
    (
        _with(methods=[_ppo(hyperparams={"gamma": 2.0})]),
        r"methods\[0\].hyperparams.gamma: expected a discount in \(0, 1\]; found 2.0",
    ),
    (_with(methods=[_ppo(hyperparams={"gamma": 0})]), r"hyperparams.gamma: .*; found 0$"),
    (
        _with(methods=[_ppo(hyperparams={"gamma": float("nan")})]),
        r"hyperparams.gamma: expected a discount in \(0, 1\]; found nan",
    ),
    (
        _with(methods=[_ppo(overrides={DI: {"hyperparams": {"gamma": 1.5}}})]),
        r"methods\[0\].overrides\['lqbench/DoubleIntegrator-v1'\].hyperparams.gamma: expected a "
        r"discount in \(0, 1\]; found 1.5",
    ),
    (
        _with(methods=[_ppo(normalize={"gamma": 1.5})]),
        r"methods\[0\].normalize.gamma: expected a discount in \(0, 1\]; found 1.5",
    ),
    (
        _with(methods=[_ppo(hyperparams={"gae_lambda": 1.5})]),
        r"methods\[0\].hyperparams.gae_lambda: expected a number in \[0, 1\]; found 1.5",
    ),
    (
        _with(methods=[_ppo(name="A2C", hyperparams={"gae_lambda": -0.1})]),
        r"hyperparams.gae_lambda: expected a number in \[0, 1\]; found -0.1",
    ),
    (
        _with(methods=[_ppo(hyperparams={"learning_rate": 0})]),
        r"methods\[0\].hyperparams.learning_rate: expected a finite number > 0; found 0",
    ),
    (
        _with(methods=[_ppo(hyperparams={"learning_rate": -1e-3})]),
        r"hyperparams.learning_rate: expected a finite number > 0; found -0.001",
    ),
    (
        _with(methods=[_ppo(hyperparams={"learning_rate": float("inf")})]),
        r"hyperparams.learning_rate: expected a finite number > 0; found inf",
    ),
    (
        _with(methods=[_ppo(hyperparams={"learning_rate": "lin_0"})]),
        r"hyperparams.learning_rate: expected a finite number > 0; found 'lin_0' \(a schedule "
        r"starting at 0\)",
    ),
    (
        _with(methods=[_ppo(hyperparams={"clip_range": 0.0})]),
        r"hyperparams.clip_range: expected a finite number > 0; found 0.0",
    ),
    (
        _with(methods=[_ppo(n_envs=2, hyperparams={"n_steps": 64, "batch_size": 256})]),
        r"methods\[0\] on lqbench/DoubleIntegrator-v1: hyperparams.batch_size: expected at most "
        r"n_steps x n_envs = 64 x 2 = 128 \(the rollout PPO splits into minibatches\); found 256",
    ),
    (  # PPO's default batch of 64 from a rollout of 32 steps
        _with(methods=[_ppo(hyperparams={"n_steps": 32})]),
        r"batch_size: expected at most n_steps x n_envs = 32 x 1 = 32 .*; found 64",
    ),
    (
        _with(methods=[_ppo(name="RecurrentPPO", hyperparams={"n_steps": 8, "batch_size": 16})]),
        r"batch_size: expected at most n_steps x n_envs = 8 x 1 = 8 \(the rollout RecurrentPPO",
    ),
    (
        _with(methods=[_ppo(name="TD3", hyperparams={"buffer_size": 0})]),
        r"methods\[0\].hyperparams.buffer_size: expected an integer >= 1; found 0",
    ),
    (
        _with(methods=[_ppo(name="SAC", hyperparams={"buffer_size": -5})]),
        r"hyperparams.buffer_size: expected an integer >= 1; found -5",
    ),
    (
        _with(methods=[_ppo(name="DDPG", hyperparams={"tau": 0})]),
        r"hyperparams.tau: expected a soft-update coefficient in \(0, 1\]; found 0",
    ),
    (
        _with(methods=[_ppo(name="SAC", hyperparams={"learning_starts": -1})]),
        r"hyperparams.learning_starts: expected an integer >= 0; found -1",
    ),
    (
        _with(methods=[_ppo(hyperparams={"n_epochs": 0})]),
        r"hyperparams.n_epochs: expected an integer >= 1; found 0",
    ),
    # unknown env ids
    (
        _with(envs=[{"id": "lqbench/DoubleIntegrater-v0"}]),
        r"envs\[0\].id: unknown env id .*did you mean 'lqbench/DoubleIntegrator-v1'\?",
    ),
    (
        _with(envs=[{"id": DI, "kwargs": {"masss": 2.0}}]),
        r"envs\[0\].kwargs: lqbench/DoubleIntegrator-v1 rejects them: .*masss",
    ),
    (
        _with(methods=[_ppo(overrides={"lqbench/DoubleIntegrator-v2": {"n_envs": 2}})]),
        r"methods\[0\].overrides: 'lqbench/DoubleIntegrator-v2' is not an env of this config; "
        r"did you mean 'lqbench/DoubleIntegrator-v1'\?",
    ),
    (
        _with(methods=[_ppo(envs=["lqbench/Double-v0"])]),
        r"methods\[0\].envs\[0\]: 'lqbench/Double-v0' is not an env of this config",
    ),
    # unknown method, policy, noise; misplaced keys
    (_with(methods=[{"name": "PP0"}]), r"methods\[0\].name: unknown method 'PP0'.*'PPO'"),
    (
        _with(methods=[_ppo(policy="MlpPolicyy")]),
        r"policy: unknown PPO policy 'MlpPolicyy'; did you mean 'MlpPolicy'\?",
    ),
    (
        _with(methods=[_ppo(name="TD3", action_noise={"kind": "gauss"})]),
        r"methods\[0\].action_noise.kind: expected one of \['normal', 'ornstein-uhlenbeck'\]",
    ),
    (
        _with(methods=[_ppo(action_noise={"kind": "normal"})]),
        r"methods\[0\].action_noise: PPO takes no action noise",
    ),
    (
        _with(methods=[_ppo(hyperparams={"seed": 3})]),
        r"hyperparams.seed: not a hyperparameter here: seeds come from the config's 'seeds'",
    ),
    (_with(methods=[{"name": "LQR", "total_timesteps": 9}]), r"LQR is a model-based controller"),
    (
        _with(methods=[{"name": "LQR", "overrides": {DI: {"hyperparams": {"gamma": 0.9}}}}]),
        r"methods\[0\].overrides\[.*\]: LQR is a model-based controller; found training keys "
        r"\['hyperparams'\]",
    ),
    (
        _with(methods=[_ppo(options={"gamma": 0.9})]),
        r"methods\[0\].options: PPO is a learned method",
    ),
    (_with(methods=[{"name": "PPO"}]), r"total_timesteps: expected an integer >= 1"),
    (_with(methods=[_ppo(n_envs=0)]), r"n_envs: expected an integer >= 1; found 0"),
    (
        _with(methods=[{"name": "LQR"}, {"name": "LQR"}]),
        r"methods: each method may appear once \(give repeats distinct 'label's\)",
    ),
    # bad seed lists
    (_with(seeds=[]), r"seeds: expected a non-empty list"),
    (_with(seeds=3), r"seeds: expected a list; found 3"),
    (_with(seeds=[0, 0]), r"seeds: expected a non-empty list of distinct integers"),
    (_with(seeds=[0, 1.5]), r"seeds\[1\]: expected int; found 1.5"),
    (_with(seeds=[True]), r"seeds\[0\]: expected int; found True"),
    (_with(seeds=[-1]), r"seeds\[0\]: expected 0 <= seed < 1000000"),
    (_with(seeds=[2_000_000]), r"seeds\[0\]: expected 0 <= seed"),
    (
        _with(seeds=[999_999]),
        r"n_envs: training env seeds run up to seed \+ n_envs - 1 = 1000000",
    ),
    # evaluation protocol
    (_with(evaluation={"seed": 5}), r"evaluation.seed: expected >= 1000000"),
    (_with(evaluation={"curve_episodes": 1}), r"evaluation.curve_episodes: expected an integer"),
    (_with(evaluation={"frequency": 0}), r"evaluation.frequency: expected an integer >= 1"),
    (
        _with(evaluation={"points_per_decade": 0}),
        r"evaluation.points_per_decade: expected an integer >= 1",
    ),
    (
        _with(evaluation={"curve_spacing": "logarithmic"}),
        r"evaluation.curve_spacing: expected one of \['log', 'linear'\]; found 'logarithmic'",
    ),
    (
        _with(evaluation={"episodes": 10, "seed": 1_000_000, "curve_seed": 1_000_005}),
        r"evaluation.curve_seed: the learning-curve seeds \[1000005, 1000025\) overlap the "
        r"final evaluation seeds \[1000000, 1000010\)",
    ),
]


@pytest.mark.parametrize(("data", "match"), BAD)
def test_bad_config_is_rejected_with_key_path(tmp_path, data, match):
    path = write_config(tmp_path, data)
    with pytest.raises(ConfigError, match=match):
        load_config(path)


def test_controller_options_are_checked_against_the_constructor(tmp_path, monkeypatch):
    from lqbench.controllers import CONTROLLERS, LQR

    class Discounted(LQR):
        def __init__(self, problem, *, gamma: float, observe="state", time_aware=False):
            super().__init__(problem, observe=observe, time_aware=time_aware)
            self.gamma = gamma

    monkeypatch.setitem(CONTROLLERS, "Discounted", Discounted)
    for options, match in [
        ({}, r"methods\[0\].options: Discounted needs \['gamma'\]"),
        ({"gama": 0.9}, r"unknown Discounted keyword 'gama'; did you mean 'gamma'\?"),
        ({"gamma": "0.9"}, r"methods\[0\].options.gamma: expected float; found '0.9'"),
    ]:
        path = write_config(tmp_path, _with(methods=[{"name": "Discounted", "options": options}]))
        with pytest.raises(ConfigError, match=match):
            load_config(path)
    good = {"name": "Discounted", "overrides": {DI: {"options": {"gamma": 0.95}}}}
    cfg = load_config(write_config(tmp_path, _with(methods=[good])))
    assert resolve_method(cfg.methods[0], DI).options == {"gamma": 0.95}


def test_missing_required_key(tmp_path):
    data = _with()
    del data["methods"]
    with pytest.raises(ConfigError, match="methods: required key is missing"):
        load_config(write_config(tmp_path, data))


def test_invalid_yaml(tmp_path):
    path = tmp_path / "cfg.yaml"
    path.write_text("name: [unclosed")
    with pytest.raises(ConfigError, match=r"cfg\.yaml: invalid YAML"):
        load_config(path)


@pytest.mark.parametrize(
    ("data", "needles"),
    [
        (_with(seed=[0]), ["<top level>", "unknown key 'seed'", "'seeds'"]),
        (_with(evaluation={"episodes": "many"}), ["evaluation.episodes", "expected int"]),
        (_with(envs=[{"id": "lqbench/DoubleIntegrater-v0"}]), ["envs[0].id", DI]),
        (_with(methods=[{"name": "PP0"}]), ["methods[0].name", "'PPO'"]),
        (_with(seeds=[0, 0]), ["seeds:", "distinct"]),
        (
            _with(envs=[{"id": DI, "kwargs": {"max_episode_steps": 50}}]),
            ["envs[0].kwargs", "['max_episode_steps']", "options of gym.make", "'horizon'"],
        ),
    ],
    ids=["unknown-key", "wrong-type", "unknown-env", "unknown-method", "bad-seeds", "make-option"],
)
@pytest.mark.parametrize("command", ["run", "train", "evaluate"])
def test_cli_exits_2_on_bad_config_before_any_run(tmp_path, capsys, data, needles, command):
    path = write_config(tmp_path, data)
    assert main([command, str(path), "--runs-dir", str(tmp_path / "runs")]) == 2
    err = capsys.readouterr().err
    assert "config error" in err and "cfg.yaml" in err
    for needle in needles:
        assert needle in err
    assert not (tmp_path / "runs").exists()


def test_cli_exits_2_on_missing_file(tmp_path, capsys):
    assert main(["run", str(tmp_path / "nope.yaml")]) == 2
    assert "cannot read config" in capsys.readouterr().err


def test_cli_exits_2_on_unknown_selection(tmp_path, capsys):
    path = write_config(tmp_path, GOOD)
    assert main(["train", str(path), "--method", "PP0", "--runs-dir", str(tmp_path / "r")]) == 2
    assert "--method 'PP0' is not in the config; did you mean 'PPO'?" in capsys.readouterr().err


def test_cli_unknown_env_lists_each_valid_id_once(tmp_path, capsys):
    # two entries of one id (different kwargs) are one valid --env value
    envs = [{"id": DI}, {"id": DI, "kwargs": {"horizon": 50}}]
    path = write_config(tmp_path, _with(envs=envs))
    assert main(["run", str(path), "--env", "DoubleIntegrator-v1"]) == 2
    err = capsys.readouterr().err
    assert f"did you mean '{DI}'? (valid: ['{DI}'])" in err


def test_overrides_are_merged_per_env(tmp_path):
    method = _ppo(
        n_envs=2,
        normalize={"norm_obs": False},
        hyperparams={"n_steps": 64, "gamma": 0.97},
        overrides={DI: {"total_timesteps": 128, "hyperparams": {"batch_size": 32}}},
    )
    cfg = load_config(write_config(tmp_path, _with(methods=[method])))
    resolved = resolve_method(cfg.methods[0], DI)
    assert resolved.total_timesteps == 128 and resolved.n_envs == 2
    assert resolved.hyperparams == {"n_steps": 64, "gamma": 0.97, "batch_size": 32}
    assert resolved.policy == "MlpPolicy" and not resolved.overrides
    # VecNormalize discounts the normalised return with the agent's gamma
    assert resolved.normalize.gamma == 0.97 and not resolved.normalize.norm_obs
    assert resolve_method(cfg.methods[0], "lqbench/Other-v0").total_timesteps == 64


def test_normalize_false_in_an_override_switches_it_off(tmp_path):
    method = _ppo(normalize=True, overrides={DI: {"normalize": False}})
    cfg = load_config(write_config(tmp_path, _with(methods=[method])))
    normalize = resolve_method(cfg.methods[0], DI).normalize
    assert not normalize.norm_obs and not normalize.norm_reward


def test_recurrent_ppo_defaults_to_the_lstm_policy(tmp_path):
    hyperparams = {"n_steps": 32, "batch_size": 32}  # the default 128 is more than a rollout
    method = {"name": "RecurrentPPO", "total_timesteps": 64, "hyperparams": hyperparams}
    cfg = load_config(write_config(tmp_path, _with(methods=[method])))
    assert resolve_method(cfg.methods[0], DI).policy == "MlpLstmPolicy"


def test_labels_allow_one_algorithm_twice(tmp_path):
    methods = [_ppo(), _ppo(label="PPO-g95", hyperparams={"n_steps": 64, "gamma": 0.95})]
    cfg = load_config(write_config(tmp_path, _with(methods=methods)))
    assert [r.method.key for r in expand_runs(cfg)] == ["PPO", "PPO", "PPO-g95", "PPO-g95"]


def test_run_hash_covers_only_what_determines_the_run(tmp_path):
    cfg = load_config(write_config(tmp_path, GOOD))
    ppo = next(r for r in expand_runs(cfg) if r.method.key == "PPO")
    lqr = next(r for r in expand_runs(cfg) if r.method.key == "LQR")

    def changed(run: RunSpec, **evaluation) -> RunSpec:
        from dataclasses import replace

        return replace(run, evaluation=replace(run.evaluation, **evaluation))

    # a changed final evaluation re-evaluates but does not retrain
    more = changed(ppo, episodes=8)
    assert config_hash(more.resolved()) != config_hash(ppo.resolved())
    assert config_hash(more.resolved_training()) == config_hash(ppo.resolved_training())
    # the learning curve belongs to training; controllers have none
    log = changed(ppo, curve_spacing="log")
    assert config_hash(log.resolved_training()) != config_hash(ppo.resolved_training())
    denser = changed(log, points_per_decade=8)
    assert config_hash(denser.resolved_training()) != config_hash(log.resolved_training())
    assert config_hash(changed(lqr, points_per_decade=8).resolved()) == config_hash(lqr.resolved())
    # the spacing's own parameter counts, the other spacing's does not
    assert config_hash(changed(log, frequency=64).resolved()) == config_hash(log.resolved())
    assert config_hash(changed(ppo, frequency=64).resolved()) != config_hash(ppo.resolved())
    assert config_hash(changed(ppo, points_per_decade=8).resolved()) == config_hash(ppo.resolved())


def test_curve_points_are_log_spaced_from_100_or_linear_and_include_start_and_budget():
    from lqbench.experiments.specs import curve_points

    assert curve_points(10_000, "log", 2, 0) == [0, 100, 316, 1000, 3162, 10_000]
    assert curve_points(1000, "log", 1, 0) == [0, 100, 1000]
    assert curve_points(50, "log", 4, 0) == [0, 50]
    assert curve_points(1000, "linear", 4, 300) == [0, 300, 600, 900, 1000]
    # dense ladders never repeat a step
    points = curve_points(200, "log", 1000, 0)
    assert points == sorted(set(points))


def _full_config_runs() -> list[RunSpec]:
    """Every run of the shipped full config, parsed without its tuned files and without the
    validation that builds every agent (``test_shipped_configs_are_valid`` does that)."""
    from lqbench.experiments.specs import parse_config

    full = ROOT / "configs" / "full.yaml"
    return expand_runs(parse_config(yaml.safe_load(full.read_text()), str(full)))


#: The model-based methods the committed store runs/full-v0 was computed with.
STORED_BASELINES = ("LQR", "ContinuousLQR", "DiscountedLQR", "LQG", "PolePlacementLQG", "ZeroInput")


def test_the_committed_store_differs_from_the_shipped_full_config_only_by_the_task():
    """The committed store runs/full-v0 was computed before runs were keyed on the task's
    content, before the v1 ids and before the training protocol: every finished run's marker
    holds the hash of the resolved config stored beside it (the store is intact), and the
    model-based runs on the tasks whose episodes did not change (the v0 ids) resolve to the
    stored config plus its task fingerprint (learned runs train under the protocol now, so
    theirs differ)."""
    from lqbench.experiments.store import CONFIG_FILE, is_complete, run_dir

    store = ROOT / "runs"
    if not (store / "full-v0").is_dir():
        pytest.skip("the committed run store runs/full-v0 is not there (`make clean` removes it)")
    stored = sorted((store / "full-v0").glob("*/*/seed*/" + CONFIG_FILE))
    assert len(stored) > 1000
    for path in stored:
        assert is_complete(path.parent, config_hash(json.loads(path.read_text()))), path
    runs = _full_config_runs()
    unchanged = [  # the MuJoCo tasks (v0 ids too), -Det, -Box and their baselines came after
        r
        for r in runs
        if r.env.id.endswith("-v0")
        and not r.env.id.startswith("lqbench/MuJoCo")
        and not any(f"-{variant}-" in r.env.id for variant in ("Det", "Box"))
        and r.method.name in STORED_BASELINES
    ]
    assert len(unchanged) >= 20  # GraphLaplacian and Random: one run per method and task
    for run in unchanged:
        resolved = run.resolved()
        directory = run_dir(store, "full-v0", run.env, run.method.key, run.seed)
        old = json.loads((directory / CONFIG_FILE).read_text())
        assert "task" not in old and len(resolved.pop("task")) == 16
        assert resolved == old, run.name


def test_every_rl_learner_of_the_full_config_trains_as_many_steps_on_a_task():
    """Equal budgets on each task of the shipped full config: every RL learner (each learned
    method but IdentifiedLQR, the yardstick with its own 10^2 ... 10^4-step axis) trains the
    same env steps there, and every task of CartPole and Quadrotor is raised to 1M for all of
    them (nominal, -Finite, -Sat, -Det, -Box; -PO for the learners with memory)."""
    from lqbench.experiments.summary import REFERENCE_LEARNER

    budgets: dict[str, dict[str, int]] = {}
    for run in _full_config_runs():
        if run.method.learned and run.method.name != REFERENCE_LEARNER:
            budgets.setdefault(run.env.id, {})[run.method.key] = run.method.total_timesteps
    assert len(budgets) > 50
    assert {env: b for env, b in budgets.items() if len(set(b.values())) > 1} == {}
    raised = [e for e in budgets if e.startswith(("lqbench/CartPole-", "lqbench/Quadrotor-"))]
    assert len(raised) == 12
    for env in raised:
        assert set(budgets[env].values()) == {1_000_000}, env
        if "-PO-" in env:
            assert {"PPO-stack4", "RecurrentPPO"} <= set(budgets[env]), env
        else:
            assert {"PPO", "A2C", "ARS", "SAC", "TD3", "DDPG"} <= set(budgets[env]), env


def test_linear_schedule_is_the_zoo_one_and_pickles():
    schedule = parse_schedule("lin_3e-4")
    assert schedule == LinearSchedule(3e-4)
    assert schedule(1.0) == 3e-4 and schedule(0.5) == 1.5e-4 and schedule(0.0) == 0.0
    assert pickle.loads(pickle.dumps(schedule)) == schedule
    assert parse_schedule("lin_x") is None and parse_schedule(0.1) is None


def test_agent_kwargs_translate_yaml_values(tmp_path):
    import torch

    method = {
        "name": "TD3",
        "total_timesteps": 64,
        "action_noise": {"kind": "normal", "sigma": 0.3},
        "hyperparams": {
            "learning_rate": "lin_1e-3",
            "train_freq": [2, "step"],
            "policy_kwargs": {"activation_fn": "Tanh", "net_arch": [8]},
        },
    }
    cfg = load_config(write_config(tmp_path, _with(methods=[method])))
    kwargs = agent_kwargs(resolve_method(cfg.methods[0], DI), n_actions=1)
    assert kwargs["learning_rate"] == LinearSchedule(1e-3)
    assert kwargs["train_freq"] == (2, "step")
    assert kwargs["policy_kwargs"] == {"activation_fn": torch.nn.Tanh, "net_arch": [8]}
    assert kwargs["action_noise"]._sigma.tolist() == [0.3]
