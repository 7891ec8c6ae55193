"""Strict configs: every class of bad config names the file and key, and exits with code 2."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from lqbench.experiments.cli import main
from lqbench.experiments.config import ConfigError, load_config

ROOT = Path(__file__).resolve().parents[2]

GOOD = {
    "name": "t",
    "envs": [{"id": "lqbench/DoubleIntegrator-v0"}],
    "methods": [{"name": "LQR"}, {"name": "PPO", "total_timesteps": 256, "n_envs": 2}],
    "seeds": [0, 1],
    "evaluation": {"episodes": 4, "seed": 1_000_000},
}


def _write(tmp_path, data) -> Path:
    path = tmp_path / "cfg.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _with(**changes):
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    for key, value in changes.items():
        data[key] = value
    return data


@pytest.mark.parametrize("path", sorted((ROOT / "configs").glob("*.yaml")))
def test_shipped_configs_are_valid(path):
    assert load_config(path).methods


def test_good_config_loads(tmp_path):
    cfg = load_config(_write(tmp_path, GOOD))
    assert cfg.methods[1].learned and not cfg.methods[0].learned
    assert cfg.evaluation.episodes == 4


@pytest.mark.parametrize(
    ("data", "match"),
    [
        (_with(seed=[0]), r"cfg.yaml: <top level>: unknown key 'seed'; did you mean 'seeds'\?"),
        (
            _with(methods=[{"name": "PPO", "total_timestep": 5}]),
            r"methods\[0\]: unknown key 'total_timestep'; did you mean 'total_timesteps'\?",
        ),
        (
            _with(evaluation={"episodes": "many"}),
            r"evaluation.episodes: expected int; found 'many'",
        ),
        (_with(seeds=[0, 1.5]), r"seeds\[1\]: expected int; found 1.5"),
        (
            _with(envs=[{"id": "lqbench/DoubleIntegrater-v0"}]),
            r"envs\[0\].id: unknown env id .*did you mean 'lqbench/DoubleIntegrator-v0'\?",
        ),
        (_with(methods=[{"name": "PP0"}]), r"methods\[0\].name: unknown method 'PP0'.*'PPO'"),
        (_with(seeds=[]), r"seeds: expected a non-empty list"),
        (_with(seeds=[0, 0]), r"seeds: expected a non-empty list of distinct integers"),
        (_with(seeds=[-1]), r"seeds\[0\]: expected 0 <= seed < 1000000"),
        (_with(seeds=[2_000_000]), r"seeds\[0\]: expected 0 <= seed"),
        (
            _with(methods=[{"name": "PPO", "total_timesteps": 9, "hyperparams": {"gama": 0.9}}]),
            r"unknown PPO hyperparameter 'gama'; did you mean 'gamma'\?",
        ),
        (
            _with(methods=[{"name": "LQR", "total_timesteps": 9}]),
            r"LQR is a model-based controller",
        ),
        (_with(methods=[{"name": "PPO"}]), r"total_timesteps: expected an integer >= 1"),
        (_with(evaluation={"seed": 5}), r"evaluation.seed: expected >= 1000000"),
    ],
)
def test_bad_config_is_rejected_with_key_path(tmp_path, data, match):
    path = _write(tmp_path, data)
    with pytest.raises(ConfigError, match=match):
        load_config(path)


def test_missing_required_key(tmp_path):
    data = _with()
    del data["methods"]
    with pytest.raises(ConfigError, match="methods: required key is missing"):
        load_config(_write(tmp_path, data))


def test_cli_exits_2_on_bad_config(tmp_path, capsys):
    path = _write(tmp_path, _with(methods=[{"name": "PP0"}]))
    assert main(["run", str(path), "--runs-dir", str(tmp_path / "runs")]) == 2
    err = capsys.readouterr().err
    assert "cfg.yaml" in err and "methods[0].name" in err and "'PPO'" in err
    assert not (tmp_path / "runs").exists()


def test_cli_exits_2_on_missing_file(tmp_path, capsys):
    assert main(["run", str(tmp_path / "nope.yaml")]) == 2
    assert "cannot read config" in capsys.readouterr().err
