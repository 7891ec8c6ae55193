"""Equal tuning: the tuning section and its errors, plant families, the objective, the search
spaces, studies that resume and record failures, tuned files and the configs that use them,
and ``lqbench tune`` at the command line."""

from __future__ import annotations

import contextlib
import inspect
import itertools
import math
import multiprocessing
import shutil

import numpy as np
import optuna
import pandas as pd
import pytest
import yaml

from lqbench.envs import FAMILY_SUFFIXES, PLANT_VARIANTS, env_id, env_ids, plant_family
from lqbench.experiments.agents import parse_schedule
from lqbench.experiments.cli import main
from lqbench.experiments.config import ConfigError, expand_runs, load_config
from lqbench.experiments.learners import SB3_ALGORITHMS, SBX_ALGORITHMS
from lqbench.experiments.runner import run_sweep
from lqbench.experiments.search_spaces import SB3_SEARCH_SPACES, learning_rates, search_space_for
from lqbench.experiments.specs import (
    EnvSpec,
    MethodSpec,
    TuningSpec,
    check_keywords,
    curve_points,
    keyword_annotations,
)
from lqbench.experiments.store import config_hash
from lqbench.experiments.tuned import (
    TunedEntry,
    TunedFile,
    TunedStudy,
    check_tuned_runs,
    read_tuned_file,
    tuning_record,
    write_tuned_file,
)
from lqbench.experiments.tuning import (
    DIVERGED_VALUE,
    REGRET_FLOOR,
    _settings,
    _storage,
    relative_regret,
    study_name,
    trial_method,
    trial_steps,
    tune_config,
    tuned_methods,
    tuning_base,
    tuning_value,
)
from tests.experiments.test_config import DI, write_config

DI_SAT = "lqbench/DoubleIntegrator-Sat-v1"
TOY = "tests.experiments.toy_learner:Tunable"
DI_FAMILY = sorted(env_id("DoubleIntegrator", v) for v in PLANT_VARIANTS["DoubleIntegrator"])


def _toy(name: str = TOY, **changes) -> dict:
    method = {"name": name, "total_timesteps": 400, "hyperparams": {"exploration": 1.0}}
    method.update(changes)
    return method


def _config(tmp_path, methods=None, tuning=None, **changes) -> dict:
    """LQR and the tunable toy learner on two envs of one family; tuning: 3 trials of 400
    steps on two seeds, on the nominal env, into a storage under ``tmp_path``."""
    data = {
        "name": "t",
        "envs": [{"id": DI}, {"id": DI_SAT}],
        "methods": [{"name": "LQR"}, *(methods or [_toy()])],
        "seeds": [0, 1],
        "evaluation": {"episodes": 4, "curve_episodes": 2, "points_per_decade": 1},
        "tuning": {
            "trials": 3,
            "steps": 400,
            "seeds": [100, 101],
            "envs": [DI],
            "storage": str(tmp_path / "studies.db"),
            **(tuning or {}),
        },
    }
    data.update(changes)
    return data


def _load(tmp_path, data, tuned=True):
    path = write_config(tmp_path, data)
    return load_config(path, tuned=tuned), str(path)


def _study(tmp_path, key="Tunable", env=DI) -> optuna.Study:
    return optuna.load_study(
        study_name=study_name("t", key, env),
        storage=_storage(f"sqlite:///{tmp_path / 'studies.db'}"),
    )


def _open_storages(urls: list[str], barrier) -> int:
    """Open each new storage of ``urls`` at the same moment as the other processes; the
    number opened without an error."""
    opened = 0
    for url in urls:
        barrier.wait()
        with contextlib.suppress(Exception):
            _storage(url)
            opened += 1
    return opened


# the schema and its checks


def test_tuning_section_parses(tmp_path):
    cfg, _ = _load(tmp_path, _config(tmp_path))
    assert cfg.tuning == TuningSpec(
        trials=3, steps=400, seeds=[100, 101], envs=[DI], storage=str(tmp_path / "studies.db")
    )
    cfg, _ = _load(tmp_path, {k: v for k, v in _config(tmp_path).items() if k != "tuning"})
    assert cfg.tuning is None


BAD_TUNING = [
    ({"trial": 3}, r"cfg.yaml: tuning: unknown key 'trial'; did you mean 'trials'\?"),
    ({"storag": "x.db"}, r"tuning: unknown key 'storag'; did you mean 'storage'\?"),
    ({"trials": "3"}, r"tuning.trials: expected int; found '3'"),
    ({"trials": 0}, r"tuning.trials: expected an integer >= 1; found 0"),
    ({"steps": 0}, r"tuning.steps: expected an integer >= 1; found 0"),
    ({"seeds": [100]}, r"tuning.seeds: expected at least 2 distinct training seeds .*\[100\]"),
    ({"seeds": [100, 100]}, r"tuning.seeds: expected at least 2 distinct"),
    ({"seeds": [100, 1]}, r"tuning.seeds\[1\]: 1 is also a seed of the config's runs"),
    ({"seeds": [100, 1_000_000]}, r"tuning.seeds\[1\]: expected 0 <= seed < 1000000"),
    ({"envs": []}, r"tuning.envs: expected at least one env id of the config"),
    (
        {"envs": ["lqbench/DoubleIntegrator-v0"]},
        r"tuning.envs\[0\]: 'lqbench/DoubleIntegrator-v0' is not an env of this config; "
        r"did you mean 'lqbench/DoubleIntegrator-v1'\?",
    ),
    (
        {"envs": [DI, DI_SAT]},
        r"tuning.envs\[1\]: lqbench/DoubleIntegrator-Sat-v1 is of plant family "
        r"lqbench/DoubleIntegrator, as lqbench/DoubleIntegrator-v1 is; expected one env per",
    ),
    ({"storage": "postgresql://db/x"}, r"tuning.storage: expected a sqlite file path"),
    ({"confirm": -1}, r"tuning.confirm: expected an integer from 0 to tuning.trials \(3\); "),
    ({"confirm": 4}, r"tuning.confirm: expected an integer from 0 to tuning.trials \(3\); "),
]


@pytest.mark.parametrize(("tuning", "match"), BAD_TUNING)
def test_bad_tuning_sections_are_refused(tmp_path, tuning, match):
    with pytest.raises(ConfigError, match=match):
        _load(tmp_path, _config(tmp_path, tuning=tuning))


def test_a_missing_tuning_key_is_named(tmp_path):
    data = _config(tmp_path)
    del data["tuning"]["steps"]
    with pytest.raises(ConfigError, match=r"cfg.yaml: tuning.steps: required key is missing"):
        _load(tmp_path, data)


@pytest.mark.parametrize(
    ("method", "where"),
    [
        (_toy(trials=5), r"methods\[1\]"),
        (_toy(tuning={"trials": 5}), r"methods\[1\]"),
        (_toy(overrides={DI: {"trials": 5}}), r"methods\[1\].overrides\['lqbench/Double"),
        (_toy(overrides={DI: {"tuning": {"steps": 10}}}), r"methods\[1\].overrides"),
    ],
)
def test_a_tuning_budget_per_method_is_refused(tmp_path, method, where):
    with pytest.raises(
        ConfigError,
        match=where + r".*: '(trials|tuning)' is not accepted here: the tuning budget is the "
        r"same for every learned method: set it once in the config's 'tuning' section",
    ):
        _load(tmp_path, _config(tmp_path, methods=[method]))


def test_a_controller_is_not_tuned(tmp_path):
    data = _config(tmp_path)
    data["methods"][0]["tuned"] = "tuned/LQR.yaml"
    with pytest.raises(ConfigError, match=r"methods\[0\].tuned: LQR is a model-based controller"):
        _load(tmp_path, data)


# plant families


@pytest.mark.parametrize("env_id", env_ids(namespace=None))
def test_every_task_is_of_its_plants_family(env_id):
    family = plant_family(env_id)
    assert any(f"{family}{suffix}-v" in env_id for suffix in FAMILY_SUFFIXES)
    assert plant_family(f"some.module:{env_id}") == family


def test_plant_families():
    for variant in ("", "-Sat", "-PO", "-Finite", "-Det", "-Box"):
        assert plant_family(f"lqbench/CartPole{variant}-v1") == "lqbench/CartPole"
    assert plant_family("lqbench/MassSpringDamper6-PO-v1") == "lqbench/MassSpringDamper6"
    assert plant_family("lqbench/MassSpringDamper-PO-v1") == "lqbench/MassSpringDamper"
    assert plant_family("toy/Scalar-v0") == "toy/Scalar"
    assert plant_family("lqbench/MuJoCoCartPole-Wide-v0") == "lqbench/MuJoCoCartPole"
    assert plant_family("lqbench/MuJoCoCartPoleTwin-PO-v0") == "lqbench/MuJoCoCartPoleTwin"
    with pytest.raises(ValueError, match=r"plant_family: env_id: expected .*found 'CartPole'"):
        plant_family("CartPole")


# the objective


def test_the_objective_is_log10_of_the_relative_regret_and_always_finite():
    assert tuning_value(0.01) == pytest.approx(-2.0, abs=1e-15)
    assert tuning_value(1e3) == pytest.approx(3.0, abs=1e-15)
    assert tuning_value(math.inf) == DIVERGED_VALUE
    assert tuning_value(math.nan) == DIVERGED_VALUE
    # a relative regret at or below the floor (a policy that matches or beats the reference)
    assert tuning_value(0.0) == tuning_value(-0.5) == math.log10(REGRET_FLOOR)
    # monotone up to the largest float, which stays below the value of a diverged seed
    r = np.logspace(-9, 308, 500)
    values = [tuning_value(x) for x in [*r, np.finfo(np.float64).max]]
    assert all(a < b for a, b in itertools.pairwise(values))
    assert values[-1] < DIVERGED_VALUE


def test_a_diverged_episode_makes_the_seed_diverged_and_is_not_dropped():
    episodes = pd.DataFrame({"regret": [0.5, 1.5, math.inf]})
    assert relative_regret(episodes, 2.0) == math.inf
    assert relative_regret(episodes.iloc[:2], 2.0) == 0.5


# search spaces


@pytest.mark.parametrize("algorithm", SB3_ALGORITHMS + SBX_ALGORITHMS)
def test_the_sb3_search_spaces_give_values_the_learner_accepts(tmp_path, algorithm):
    cfg, _ = _load(tmp_path, _config(tmp_path, methods=[{"name": algorithm, "total_timesteps": 1}]))
    method, env = cfg.methods[1], cfg.envs[0]
    base = tuning_base(method, env, steps=2048)
    space = search_space_for(method, "here")
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0))
    for _ in range(3):
        trial = study.ask()
        values = space(trial, base)
        trial_method(base, env, values, "here")  # the learner's own checks; builds the agent
        hp = values["hyperparams"]
        if algorithm != "ARS":  # ARS does not discount
            assert hp["gamma"] in (0.98, 0.99, 0.995, 0.998, 0.999)
        if "n_steps" in hp:
            assert hp["n_steps"] * values["n_envs"] <= 2048
        assert hp.get("batch_size", 0) <= hp.get("n_steps", 1e9) * values.get("n_envs", 1)


@pytest.mark.parametrize("algorithm", ["PPO", "A2C", "RecurrentPPO", "SAC", "TD3", "DDPG", "ARS"])
@pytest.mark.parametrize("given", ["lin_3e-4", 3e-4, None])
def test_a_tuned_learning_rate_keeps_the_shape_of_the_configs(tmp_path, algorithm, given):
    # the config decides the schedule (lin_x decays linearly from x to 0 over the run),
    # tuning its start: a constant drawn for a lin_ method would keep a rate chosen on a
    # trial's few steps at full size to the end of a run five times longer
    hyperparams = {} if given is None else {"learning_rate": given}
    method = {"name": algorithm, "total_timesteps": 2048, "hyperparams": hyperparams}
    data = _config(tmp_path, methods=[method])
    cfg, _ = _load(tmp_path, data)
    method, env = cfg.methods[1], cfg.envs[0]
    base = tuning_base(method, env, steps=2048)
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=2))
    for _ in range(3):
        trial = study.ask()
        values = search_space_for(method, "here")(trial, base)
        drawn = trial.params["learning_rate"]
        low, high = learning_rates(base)
        assert low <= drawn <= high
        rate = values["hyperparams"]["learning_rate"]
        if given == "lin_3e-4":
            schedule = parse_schedule(rate)
            assert schedule(1.0) == drawn and schedule(0.5) == 0.5 * drawn and schedule(0.0) == 0
        else:
            assert rate == drawn
        trial_method(base, env, values, "here")  # the learner takes it
    # so a study's settings say how its rate was drawn: one whose trials drew constants for
    # a lin_ method (as before) is not resumed as if its values were the schedule's
    settings = _settings(cfg, base, env, [100, 101])
    if given == "lin_3e-4":
        assert settings["learning_rate"] == "the start of the config's linear schedule"
    elif algorithm == "ARS":  # its own range
        assert settings["learning_rate"] == "log-uniform in [0.0001, 0.1]"
    else:  # as every study drew it before: those studies resume
        assert "learning_rate" not in settings


@pytest.mark.parametrize("algorithm", sorted(SB3_SEARCH_SPACES))
def test_every_tuned_range_holds_the_learners_own_default(tmp_path, algorithm):
    # a space that leaves out the default can only tune the learner worse than it ships:
    # ARS's step size in the gradient learners' range lost every CartPole episode
    import sb3_contrib
    import stable_baselines3

    if algorithm.startswith("SBX-"):
        cls = getattr(pytest.importorskip("sbx"), algorithm.removeprefix("SBX-"))
    else:
        cls = getattr(stable_baselines3, algorithm, None) or getattr(sb3_contrib, algorithm)
    defaults = {
        name: p.default
        for name, p in inspect.signature(cls.__init__).parameters.items()
        if isinstance(p.default, (int, float)) and not isinstance(p.default, bool)
    }
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=3))
    trial = study.ask()
    SB3_SEARCH_SPACES[algorithm](trial, tuning_base(MethodSpec(name=algorithm), EnvSpec(DI), 2048))
    checked = []
    for name, dist in trial.distributions.items():
        default = defaults.get(name)
        if default is None or (default == 0 and getattr(dist, "log", False)):
            continue  # not a keyword of its own; a log range stands for 0 by its low end
        if isinstance(dist, optuna.distributions.CategoricalDistribution):
            assert default in dist.choices, (name, default, dist.choices)
        else:
            assert dist.low <= default <= dist.high, (name, default, dist.low, dist.high)
        checked.append(name)
    assert "learning_rate" in checked


def test_the_ars_search_space_fits_ars():
    import sb3_contrib

    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=1))
    for _ in range(20):
        hp = SB3_SEARCH_SPACES["ARS"](study.ask(), MethodSpec(name="ARS"))["hyperparams"]
        check_keywords(hp, keyword_annotations(sb3_contrib.ARS.__init__), "here", "ARS")
        assert 1 <= hp["n_top"] <= hp["n_delta"]


def test_a_learner_declares_its_own_search_space_or_has_none(tmp_path):
    from tests.experiments.toy_learner import Tunable

    assert search_space_for(MethodSpec(name=TOY), "here") == Tunable.search_space
    plain = "tests.experiments.toy_learner:LeastSquaresLQR"
    with pytest.raises(
        ConfigError, match=rf"here.name: no search space for {plain}: its learner LeastSquaresLQR"
    ):
        search_space_for(MethodSpec(name=plain), "here")


# studies


def test_a_method_is_tuned_on_the_tuned_env_of_each_family_it_runs_on(tmp_path):
    cart_pole = "lqbench/CartPole-v1"
    sat_only, on_cart_pole = _toy(envs=[DI_SAT]), _toy(label="cp", envs=[cart_pole])
    data = _config(tmp_path, methods=[sat_only, on_cart_pole])
    data["envs"].append({"id": cart_pole})
    cfg, file = _load(tmp_path, data, tuned=False)
    ((method, envs),) = tuned_methods(cfg, file, learners=["Tunable"])
    assert method.key == "Tunable" and [e.id for e in envs] == [DI]  # transferred to -Sat
    with pytest.raises(
        ConfigError,
        match=r"methods\[2\].envs: cp runs on no plant family of tuning.envs "
        r"\['lqbench/DoubleIntegrator-v1'\]",
    ):
        tuned_methods(cfg, file)


def test_a_tiny_study_writes_the_tuned_file_and_resumes(tmp_path):
    cfg, file = _load(tmp_path, _config(tmp_path), tuned=False)
    (result,) = tune_config(cfg, file, out=tmp_path / "tuned")
    (outcome,) = result.outcomes
    assert result.path == tmp_path / "tuned" / "Tunable.yaml"
    assert outcome.new_trials == 3 and outcome.errors == []
    tuned = read_tuned_file(result.path, "here")
    assert (tuned.learner, tuned.method, tuned.config) == (TOY, "Tunable", "t")
    assert (tuned.trials, tuned.steps, tuned.seeds) == (3, 400, [100, 101])
    study = tuned.studies[DI]
    assert (study.complete, study.pruned, study.failed) == (3, 0, 0)
    assert study.study == "t/Tunable/lqbench/DoubleIntegrator-v1"
    assert study.cpu_seconds > 0 and study.wall_seconds > 0
    optuna_study = _study(tmp_path)
    best = optuna_study.trials[study.best_trial]
    assert study.best_value == best.value == min(t.value for t in optuna_study.trials)
    # every env of the family, tuned on the nominal one, with the best trial's values
    assert sorted(tuned.envs) == DI_FAMILY
    for entry in tuned.envs.values():
        assert entry == TunedEntry(
            tuned_on=DI, hyperparams={"exploration": best.params["exploration"]}
        )
    # the same storage and trials: nothing new; more trials: only the extra ones
    (again,) = tune_config(cfg, file, out=tmp_path / "tuned")
    assert again.outcomes[0].new_trials == 0 and len(_study(tmp_path).trials) == 3
    (more,) = tune_config(cfg, file, trials=5, out=tmp_path / "tuned")
    assert more.outcomes[0].new_trials == 2 and len(_study(tmp_path).trials) == 5
    assert read_tuned_file(more.path, "here").trials == 5


def test_trials_report_the_running_median_at_the_curve_points_of_each_seed(tmp_path):
    cfg, file = _load(tmp_path, _config(tmp_path, tuning={"trials": 1}), tuned=False)
    tune_config(cfg, file, out=tmp_path / "tuned")
    (trial,) = _study(tmp_path).trials
    points = curve_points(400, "log", 1, 5000)
    assert points == [0, 100, 400]
    assert sorted(trial.intermediate_values) == [j * 401 + p for j in (0, 1) for p in points]
    # the last report is the objective: the median of both seeds' final relative regrets
    assert trial.intermediate_values[2 * 401 - 1] == trial.value


def test_a_trial_trains_no_longer_than_the_runs_it_tunes(tmp_path):
    """A method whose run budget (100 steps) is below the tuning's (400) trains each trial for
    its run budget: values tuned at a longer budget need not be the best at its own."""
    methods = [_toy(total_timesteps=100, overrides={DI_SAT: {"total_timesteps": 50}})]
    cfg, file = _load(tmp_path, _config(tmp_path, methods, {"trials": 1}), tuned=False)
    (method,) = [m for m in cfg.methods if m.learned]
    assert trial_steps(method, cfg.envs[0], 400) == 100
    assert trial_steps(method, cfg.envs[1], 400) == 50  # the env's override budget
    assert trial_steps(method, cfg.envs[0], 80) == 80
    tune_config(cfg, file, out=tmp_path / "tuned")
    study = _study(tmp_path)
    (trial,) = study.trials
    points = curve_points(100, "log", 1, 5000)
    assert sorted(trial.intermediate_values) == [j * 101 + p for j in (0, 1) for p in points]
    assert study.user_attrs["settings"]["steps"] == 100


def test_an_interrupted_trial_does_not_count(tmp_path):
    cfg, file = _load(tmp_path, _config(tmp_path, tuning={"trials": 1}), tuned=False)
    tune_config(cfg, file, out=tmp_path / "tuned")
    _study(tmp_path).ask()  # a trial left running, as by a killed process
    (result,) = tune_config(cfg, file, trials=2, out=tmp_path / "tuned")
    trials = _study(tmp_path).trials
    assert [t.state.name for t in trials] == ["COMPLETE", "FAIL", "COMPLETE"]
    assert trials[1].user_attrs["interrupted"] is True
    assert result.outcomes[0].new_trials == 1 and result.outcomes[0].study.failed == 0


def test_a_study_is_not_resumed_with_other_settings(tmp_path):
    cfg, file = _load(tmp_path, _config(tmp_path, tuning={"trials": 1}), tuned=False)
    tune_config(cfg, file, out=tmp_path / "tuned")
    cfg, file = _load(tmp_path, _config(tmp_path, tuning={"trials": 1, "steps": 300}), tuned=False)
    with pytest.raises(
        ConfigError,
        match=r"study 't/Tunable/lqbench/DoubleIntegrator-v1' was run "
        r"with other settings \(changed: \['method', 'steps'\]\)",
    ):
        tune_config(cfg, file, out=tmp_path / "tuned")


def _counting_train(monkeypatch) -> list:
    """Record the budget of every training a study runs (trials and confirmations)."""
    import lqbench.experiments.tuning as tuning_module

    budgets, real = [], tuning_module.train

    def counted(run, directory, **kwargs):
        budgets.append(run.method.total_timesteps)
        return real(run, directory, **kwargs)

    monkeypatch.setattr(tuning_module, "train", counted)
    return budgets


def test_confirmation_retrains_the_config_values_and_the_best_trials_at_the_run_budget(
    tmp_path, monkeypatch
):
    """Trials of 200 steps for runs of 400: the config's own values and the best trial are
    trained again for 400 steps on both seeds, and the better objective there gives the
    entry (a tie goes to the config's values); resuming trains nothing again."""
    data = _config(tmp_path, tuning={"steps": 200, "confirm": 1})
    cfg, file = _load(tmp_path, data, tuned=False)
    budgets = _counting_train(monkeypatch)
    (result,) = tune_config(cfg, file, out=tmp_path / "tuned")
    assert budgets == [200] * 6 + [400] * 4  # 3 trials x 2 seeds, then 2 candidates x 2 seeds
    optuna_study = _study(tmp_path)
    best = min(optuna_study.trials, key=lambda t: (t.value, t.number))
    stored = optuna_study.user_attrs["confirmation"]
    assert sorted(stored) == ["config", f"trial {best.number}"]
    for result_of in stored.values():
        assert result_of["steps"] == 400 and len(result_of["finals"]) == 2
        assert result_of["value"] == tuning_value(float(np.median(result_of["finals"])))
    tuned = read_tuned_file(result.path, "here")
    assert tuned.confirm == 1
    study = tuned.studies[DI]
    objectives = {k: v["value"] for k, v in stored.items()}
    assert study.confirmation == {"config": objectives["config"], **{
        f"trial {best.number}": objectives[f"trial {best.number}"]}}  # fmt: skip
    assert list(study.confirmation) == ["config", f"trial {best.number}"]
    expected = "config"
    if objectives[f"trial {best.number}"] < objectives["config"]:
        expected = f"trial {best.number}"
    assert study.confirmed == expected
    assert study.confirm_cpu_seconds > 0
    values = {} if expected == "config" else best.user_attrs["values"]
    assert tuned.envs[DI] == build_entry(DI, values)
    # resumed: every candidate is stored, nothing trains
    budgets.clear()
    (again,) = tune_config(cfg, file, out=tmp_path / "tuned")
    assert budgets == [] and read_tuned_file(again.path, "here") == tuned
    # a longer run budget is another confirmation: the candidates train again for it
    data["methods"][1]["total_timesteps"] = 500
    cfg, file = _load(tmp_path, data, tuned=False)
    tune_config(cfg, file, out=tmp_path / "tuned")
    assert budgets == [500] * 4


def build_entry(env_id: str, values: dict) -> TunedEntry:
    return TunedEntry(tuned_on=env_id, **values)


@pytest.mark.parametrize("config_wins", [True, False])
def test_confirmation_keeps_the_config_values_unless_a_trial_beats_them(
    tmp_path, monkeypatch, config_wins
):
    """The choice at the run budget, with the trained objective replaced by a known one: the
    config's exploration level (1.0) scores 0.5 at 400 steps, a trial's level x scores 1 (worse)
    or 0 (better); at 200 steps the trials score by their level, so which trial is best is
    known too. The config's own values give an entry without values, and the runs use the
    config's values under the tuning record."""
    import lqbench.experiments.tuning as tuning_module

    def scored(cfg, method, env, optimal, where, finals, reporter=None):
        level = method.hyperparams["exploration"]
        if method.total_timesteps == 200:
            value = level
        elif level == 1.0:
            value = 10**0.5
        else:
            value = 10.0 if config_wins else 1.0
        finals.extend([value, value])

    monkeypatch.setattr(tuning_module, "_train_seeds", scored)
    data = _config(tmp_path, tuning={"steps": 200, "confirm": 2})
    cfg, file = _load(tmp_path, data, tuned=False)
    (result,) = tune_config(cfg, file, out=tmp_path / "tuned")
    trials = sorted(_study(tmp_path).trials, key=lambda t: t.value)
    tuned = read_tuned_file(result.path, "here")
    study = tuned.studies[DI]
    # the config's values first, then the two best trials, best first
    assert list(study.confirmation) == ["config", *(f"trial {t.number}" for t in trials[:2])]
    assert study.confirmation["config"] == pytest.approx(0.5)
    if config_wins:
        assert study.confirmed == "config"
        assert tuned.envs[DI] == TunedEntry(tuned_on=DI)
    else:  # the two trials tie at 0: the better trial at 200 steps
        assert study.confirmed == f"trial {trials[0].number}"
        assert tuned.envs[DI].hyperparams == trials[0].user_attrs["values"]["hyperparams"]
    data["methods"][1]["tuned"] = "tuned/Tunable.yaml"
    cfg, _ = _load(tmp_path, data)
    runs = [r for r in expand_runs(cfg) if r.method.learned and r.env.id == DI]
    exploration = 1.0 if config_wins else trials[0].params["exploration"]
    assert {r.method.hyperparams["exploration"] for r in runs} == {exploration}
    assert tuning_record(runs[0].resolved()["method"])["env"] == DI


def test_a_trial_at_the_run_budget_is_confirmed_by_its_own_value(tmp_path, monkeypatch):
    """Trials as long as the runs (IdentifiedLQR's 10k under a 20k tuning budget): only the
    config's values train again; the best trial keeps the objective it has."""
    data = _config(tmp_path, tuning={"confirm": 1})  # trials of 400 steps, runs of 400
    cfg, file = _load(tmp_path, data, tuned=False)
    budgets = _counting_train(monkeypatch)
    (result,) = tune_config(cfg, file, out=tmp_path / "tuned")
    assert budgets == [400] * 8
    best = min(_study(tmp_path).trials, key=lambda t: (t.value, t.number))
    study = read_tuned_file(result.path, "here").studies[DI]
    assert study.confirmation[f"trial {best.number}"] == best.value
    assert sorted(_study(tmp_path).user_attrs["confirmation"]) == ["config"]


def test_tuned_files_confirmed_otherwise_than_the_config_are_refused(tmp_path):
    _tuned_file(tmp_path)  # written without confirmation (confirm: 0)
    data = _config(tmp_path, methods=[_ppo()], tuning={"confirm": 1})
    with pytest.raises(
        ConfigError,
        match=r"methods\[1\].tuned: tuned/PPO.yaml was written with confirm: 0 \(best trials "
        r"retrained at the run budget\); the config's tuning section has confirm: 1",
    ):
        _load(tmp_path, data)


def test_a_trial_that_raises_is_recorded_and_the_study_finishes(tmp_path, capsys):
    from tests.experiments.toy_learner import NAN_ERROR

    failing = _toy("tests.experiments.toy_learner:TunableFailing")
    path = write_config(tmp_path, _config(tmp_path, methods=[failing]))
    out = tmp_path / "tuned"
    assert main(["tune", str(path), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert (
        "TunableFailing on lqbench/DoubleIntegrator-v1: 3 trials (3 run now): 2 complete, "
        "0 pruned, 1 failed (first: ValueError: Expected parameter loc"
    ) in err
    trials = _study(tmp_path, "TunableFailing").trials
    assert [t.state.name for t in trials] == ["COMPLETE", "FAIL", "COMPLETE"]
    assert trials[1].user_attrs["error"] == "ValueError: " + NAN_ERROR.partition("\n")[0]
    assert trials[1].user_attrs["cpu_seconds"] >= 0
    assert read_tuned_file(out / "TunableFailing.yaml", "here").studies[DI].failed == 1


def test_a_method_whose_trials_all_fail_gets_no_tuned_file(tmp_path, capsys):
    bad = _toy("tests.experiments.toy_learner:BadSpace")
    path = write_config(tmp_path, _config(tmp_path, methods=[bad], tuning={"trials": 2}))
    assert main(["tune", str(path), "--out", str(tmp_path / "tuned")]) == 1
    err = capsys.readouterr().err
    assert "2 failed (first: ConfigError: trial 0 of t/BadSpace/" in err
    assert "exploration: expected a number > 0" in err
    assert "BadSpace: no tuned file written" in err
    assert not (tmp_path / "tuned").exists()


def _overlapping(trials) -> bool:
    """Whether two of the trials ran at the same time."""
    spans = sorted((t.datetime_start, t.datetime_complete) for t in trials)
    return any(later[0] < earlier[1] for earlier, later in itertools.pairwise(spans))


def assert_one_study_of_workers(
    tmp_path, results, trials: int, new: int, overlap: bool = True
) -> list:
    """Several workers tuned one study, ``new`` trials in the last call: it holds the
    budget's ``trials`` counted trials, all complete, with their own values, some of them at
    the same time (unless not ``overlap``); the tuned file says so and holds the best one.
    Returns the study's trials."""
    (result,) = results
    (outcome,) = result.outcomes
    assert outcome.new_trials == new and outcome.errors == []
    done = [
        t for t in _study(tmp_path, "TunablePaced").trials if not t.user_attrs.get("interrupted")
    ]
    assert [t.state.name for t in done] == ["COMPLETE"] * trials
    assert len({t.params["exploration"] for t in done}) == trials
    assert _overlapping(done) or not overlap
    tuned = read_tuned_file(result.path, "here")
    assert tuned.trials == trials and tuned.studies[DI].complete == trials
    best = min(done, key=lambda t: t.value)
    assert tuned.studies[DI].best_value == best.value
    assert tuned.envs[DI].hyperparams["exploration"] == best.params["exploration"]
    return _study(tmp_path, "TunablePaced").trials


#: A tunable learner whose training sleeps 0.5 s per seed, so trials overlap when they can.
PACED = _toy("tests.experiments.toy_learner:TunablePaced", hyperparams={"sleep": 0.5})


@pytest.mark.slow
def test_two_worker_processes_tune_one_study(tmp_path, capsys):
    """``--jobs 2``: two processes run the trials of one study through its storage; the
    budget is exact and a rerun adds nothing."""
    path = write_config(tmp_path, _config(tmp_path, methods=[PACED], tuning={"trials": 4}))
    argv = ["tune", str(path), "--out", str(tmp_path / "tuned"), "--jobs", "2"]
    assert main(argv) == 0
    assert "TunablePaced on lqbench/DoubleIntegrator-v1: 4 trials (4 run now): 4 complete" in (
        capsys.readouterr().err
    )
    cfg, file = _load(tmp_path, _config(tmp_path, methods=[PACED], tuning={"trials": 4}), False)
    results = tune_config(cfg, file, out=tmp_path / "tuned", jobs=2)
    assert results[0].outcomes[0].new_trials == 0
    results = tune_config(cfg, file, trials=6, out=tmp_path / "tuned", jobs=2)
    assert len(assert_one_study_of_workers(tmp_path, results, 6, 2)) == 6


def _paced_trials(tmp_path, state: str | None = None) -> list:
    """The trials of the paced learner's study so far (those in ``state``), none before the
    study exists."""
    if not (tmp_path / "studies.db").exists():
        return []
    try:
        trials = _study(tmp_path, "TunablePaced").trials
    except KeyError:  # the study is not created yet
        return []
    return [t for t in trials if state is None or t.state.name == state]


@pytest.mark.slow
def test_ctrl_c_ends_a_tuning_run_at_once_and_a_rerun_completes_the_budget(tmp_path):
    """Ctrl-C of ``lqbench tune --jobs 2`` once a trial has finished: no queued trial starts
    (leaving a process pool would run every one first), the processes end within seconds,
    and a rerun marks the interrupted trials and runs the missing ones, the budget exact."""
    from tests.experiments.test_processes import (
        Child,
        _alive,
        _descendants,
        _kill,
        _lqbench,
        _wait_until,
    )

    slow = {**PACED, "hyperparams": {"sleep": 2.0}}
    path = write_config(tmp_path, _config(tmp_path, methods=[slow], tuning={"trials": 8}))
    argv = ["tune", str(path), "--out", str(tmp_path / "tuned"), "--jobs", "2"]

    driver = Child("-m", "lqbench.experiments.cli", *argv, session=True)
    rerun, workers = None, {}
    try:
        _wait_until(lambda: _paced_trials(tmp_path, "COMPLETE"), 120, "a finished trial", driver)
        workers = _descendants(driver.pid)
        driver.ctrl_c()
        assert driver.wait(timeout=30) != 0
        _wait_until(lambda: not _alive(workers), 10, f"the end of the workers {workers}")
        after = _paced_trials(tmp_path)
        rerun = _lqbench(*argv)
        assert rerun.wait(timeout=180) == 0, rerun.output
    finally:
        driver.kill()
        if rerun is not None:
            rerun.kill()
        _kill(workers)
    assert len(after) <= 4, [(t.number, t.state.name) for t in after]  # of 8
    final = _study(tmp_path, "TunablePaced").trials
    counted = [t for t in final if not t.user_attrs.get("interrupted")]
    assert len(counted) == 8 and {t.state.name for t in counted} <= {"COMPLETE", "PRUNED"}
    assert read_tuned_file(tmp_path / "tuned" / "TunablePaced.yaml", "here").trials == 8


@pytest.mark.slow
def test_a_killed_tuning_driver_and_its_workers_resume_with_the_budget_exact(tmp_path):
    """``kill -9`` of ``lqbench tune --jobs 2`` once a trial has finished: its workers die
    with it, a rerun keeps the finished trials, marks those left running interrupted (not
    counted) and runs only the missing ones."""
    from tests.experiments.test_processes import _alive, _descendants, _kill, _lqbench, _wait_until

    slow = {**PACED, "hyperparams": {"sleep": 1.0}}
    path = write_config(tmp_path, _config(tmp_path, methods=[slow], tuning={"trials": 5}))
    argv = ["tune", str(path), "--out", str(tmp_path / "tuned"), "--jobs", "2"]

    def finished() -> list:
        return [t.number for t in _paced_trials(tmp_path, "COMPLETE")]

    driver, rerun, workers = _lqbench(*argv), None, {}
    try:
        _wait_until(lambda: _descendants(driver.pid), 60, "the workers", driver)
        before = _wait_until(finished, 120, "a finished trial", driver)
        workers = _descendants(driver.pid)
        driver.kill()
        _wait_until(lambda: not _alive(workers), 10, f"the end of the workers {workers}")
        before = finished()
        assert 0 < len(before) < 5
        rerun = _lqbench(*argv)
        assert rerun.wait(timeout=180) == 0, rerun.output
    finally:
        driver.kill()
        if rerun is not None:
            rerun.kill()
        _kill(workers)
    trials = _study(tmp_path, "TunablePaced").trials
    counted = [t for t in trials if not t.user_attrs.get("interrupted")]
    assert [t.state.name for t in counted] == ["COMPLETE"] * 5
    assert set(before) <= {t.number for t in counted}
    interrupted = [t for t in trials if t.user_attrs.get("interrupted")]
    assert all(t.state.name == "FAIL" for t in interrupted)
    assert len(trials) == 5 + len(interrupted)
    assert f"5 trials ({5 - len(before)} run now): 5 complete" in rerun.output
    assert read_tuned_file(tmp_path / "tuned" / "TunablePaced.yaml", "here").trials == 5


@pytest.mark.slow
def test_processes_opening_a_new_storage_at_once_all_open_it(tmp_path):
    """Opening a storage creates its tables; without the schema lock, four processes opening a
    new file together fail about one time in three ("table studies already exists")."""
    urls = [f"sqlite:///{tmp_path / f'new{i}.db'}" for i in range(6)]
    ctx = multiprocessing.get_context("spawn")
    with ctx.Manager() as manager, ctx.Pool(4) as pool:
        barrier = manager.Barrier(4)
        opened = pool.starmap(_open_storages, [(urls, barrier)] * 4)
    assert opened == [6] * 4
    for url in urls:
        assert optuna.get_all_study_names(_storage(url)) == []


def test_tune_refuses_bad_worker_arguments(tmp_path, capsys):
    path = write_config(tmp_path, _config(tmp_path))
    assert main(["tune", str(path), "--jobs", "0"]) == 2
    assert "lqbench: --jobs: expected an integer >= 1; found 0" in capsys.readouterr().err
    assert main(["tune", str(path), "--address", "auto"]) == 2
    assert "--address: only used with --backend ray; found --backend local" in (
        capsys.readouterr().err
    )
    cfg, file = _load(tmp_path, _config(tmp_path), tuned=False)
    with pytest.raises(ValueError, match=r"^jobs: expected an integer >= 1; found 0"):
        tune_config(cfg, file, jobs=0)
    assert not (tmp_path / "tuned").exists() and not (tmp_path / "studies.db").exists()


# configs that use tuned files


def _tuned_file(
    tmp_path, name="PPO.yaml", learner="PPO", trials=3, steps=400, confirmed="", **hyperparams
):
    study = TunedStudy("t/PPO/x", "s.db", trials, 0, 0, 0, -1.0, 1.0, 1.0, confirmed)
    entry = TunedEntry(
        tuned_on=DI, n_envs=2, hyperparams={"gamma": 0.99, "n_steps": 64, **hyperparams}
    )
    tuned = TunedFile(
        learner,
        learner,
        "t",
        trials,
        steps,
        [100, 101],
        "o",
        {DI: study},
        dict.fromkeys(DI_FAMILY, entry),
    )
    (tmp_path / "tuned").mkdir(exist_ok=True)
    write_tuned_file(tmp_path / "tuned" / name, tuned)
    return tuned


def _ppo(**changes) -> dict:
    method = {
        "name": "PPO",
        "total_timesteps": 256,
        "tuned": "tuned/PPO.yaml",
        "hyperparams": {"n_steps": 128, "batch_size": 64, "learning_rate": 1e-3},
        "overrides": {DI_SAT: {"hyperparams": {"gamma": 0.98}}},
    }
    method.update(changes)
    return method


def test_a_tuned_method_resolves_to_the_tuned_values_under_its_overrides(tmp_path):
    written = _tuned_file(tmp_path)
    assert read_tuned_file(tmp_path / "tuned" / "PPO.yaml", "here") == written
    cfg, _ = _load(tmp_path, _config(tmp_path, methods=[_ppo()]))
    runs = {r.env.id: r for r in expand_runs(cfg) if r.method.learned and r.seed == 0}
    nominal, sat = runs[DI].method, runs[DI_SAT].method
    # tuned over the method's own values, explicit overrides over the tuned ones, key by key
    assert nominal.hyperparams == {
        "n_steps": 64,
        "batch_size": 64,
        "learning_rate": 1e-3,
        "gamma": 0.99,
    }
    assert sat.hyperparams == {**nominal.hyperparams, "gamma": 0.98}
    assert nominal.n_envs == sat.n_envs == 2
    record = {"file": "tuned/PPO.yaml", "trials": 3, "steps": 400, "env": DI}
    assert tuning_record(runs[DI].resolved()["method"]) == record
    assert tuning_record(runs[DI_SAT].resolved()["method"]) == record
    lqr = next(r for r in expand_runs(cfg) if not r.method.learned)
    assert tuning_record(lqr.resolved()["method"]) is None
    assert "tuning" not in lqr.resolved()["method"]

    # the run hash follows the tuned values and the record, not what an override replaces
    def hashes(**tuning) -> dict[str, str]:
        cfg, _ = _load(tmp_path, _config(tmp_path, methods=[_ppo()], tuning=tuning))
        runs = [r for r in expand_runs(cfg) if r.method.learned and r.seed == 0]
        return {r.env.id: config_hash(r.resolved()) for r in runs}

    before = hashes()
    _tuned_file(tmp_path, gamma=0.995)
    after = hashes()
    assert after[DI] != before[DI] and after[DI_SAT] == before[DI_SAT]
    _tuned_file(tmp_path, trials=4, gamma=0.995)
    assert hashes(trials=4)[DI_SAT] != after[DI_SAT]


BAD_TUNED = [
    (
        {"tuned": "tuned/SAC.yaml"},
        r"methods\[1\].tuned: .*tuned/SAC.yaml: cannot read tuned file: No such file",
    ),
    (
        {"name": "A2C", "hyperparams": {"n_steps": 8}},
        r"methods\[1\].tuned: .*tuned/PPO.yaml: learner: tuned for 'PPO'; the method is 'A2C'",
    ),
]


@pytest.mark.parametrize(("changes", "match"), BAD_TUNED)
def test_a_missing_or_foreign_tuned_file_is_refused(tmp_path, changes, match):
    _tuned_file(tmp_path)
    with pytest.raises(ConfigError, match=match):
        _load(tmp_path, _config(tmp_path, methods=[_ppo(**changes)]))


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (
            lambda d: d["envs"][DI].update(hyperparam={}),
            r"PPO.yaml: envs\['lqbench/DoubleIntegrator-v1'\]: unknown key 'hyperparam'; did "
            r"you mean 'hyperparams'\?",
        ),
        (lambda d: d.pop("steps"), r"PPO.yaml: steps: required key is missing"),
        (lambda d: d.update(trials="3"), r"PPO.yaml: trials: expected int; found '3'"),
        (
            lambda d: d["envs"][DI].update(tuned_on="lqbench/CartPole-v1"),
            r"PPO.yaml: envs\['lqbench/DoubleIntegrator-v1'\].tuned_on: 'lqbench/CartPole-v1' "
            r"has no study",
        ),
        (
            lambda d: d["envs"].pop(DI_SAT),
            r"PPO.yaml: envs: no entry for lqbench/DoubleIntegrator-Sat-v1 \(of plant family "
            r"lqbench/DoubleIntegrator; tuned families: \['lqbench/DoubleIntegrator'\]\)",
        ),
        (
            lambda d: d["envs"][DI]["hyperparams"].update(gamma=2.0),
            r"cfg.yaml: methods\[1\].tuned \(tuned/PPO.yaml\): envs\['lqbench/DoubleIntegrator"
            r"-v1'\].hyperparams.gamma: expected a discount in \(0, 1\]; found 2.0",
        ),
    ],
)
def test_a_malformed_tuned_file_names_the_file_and_the_key(tmp_path, edit, match):
    _tuned_file(tmp_path)
    path = tmp_path / "tuned" / "PPO.yaml"
    data = yaml.safe_load(path.read_text())
    edit(data)
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=match):
        _load(tmp_path, _config(tmp_path, methods=[_ppo()]))


def test_equal_tuning_is_enforced_across_the_learned_methods(tmp_path):
    _tuned_file(tmp_path)
    _tuned_file(tmp_path, name="PPO-b.yaml", trials=2)
    other = _ppo(label="PPO-b", tuned="tuned/PPO-b.yaml")
    with pytest.raises(
        ConfigError,
        match=r"methods\[2\].tuned: tuned/PPO-b.yaml was tuned with 2 trials of 400 steps; the "
        r"config's tuning section has 3 trials of 400 steps: every learned method needs the same",
    ):
        _load(tmp_path, _config(tmp_path, methods=[_ppo(), other]))
    # without a tuning section the tuned files must agree with each other
    data = _config(tmp_path, methods=[_ppo(), other])
    del data["tuning"]
    with pytest.raises(ConfigError, match=r"methods\[1\] \(tuned/PPO.yaml\) has 3 trials of 400"):
        _load(tmp_path, data)
    _tuned_file(tmp_path, name="PPO-b.yaml", trials=3)
    cfg, _ = _load(tmp_path, data)
    assert [m.key for m in cfg.methods] == ["LQR", "PPO", "PPO-b"]


def test_a_config_with_tuned_files_runs_only_its_tuned_learners(tmp_path, capsys):
    _tuned_file(tmp_path)
    untuned = {k: v for k, v in _ppo(label="PPO-b").items() if k != "tuned"}
    cfg, path = _load(tmp_path, _config(tmp_path, methods=[_ppo(), untuned]))  # it loads
    runs = expand_runs(cfg)
    refused = r"t: methods: \['PPO-b'\] have no 'tuned' file while \['PPO'\] have one: equal"
    with pytest.raises(ConfigError, match=refused):
        run_sweep(cfg, tmp_path / "runs", runs=runs)
    with pytest.raises(ConfigError, match=refused):  # a selection that holds it
        run_sweep(cfg, tmp_path / "runs", runs=[r for r in runs if r.method.key != "PPO"])
    assert not (tmp_path / "runs").exists()  # refused before anything ran
    # the command line: an untuned learner named is refused (exit 2, the way out in the
    # message); without --method it is left out, with a warning, and the rest runs
    store = ["--runs-dir", str(tmp_path / "runs"), "--no-report"]
    assert main(["run", path, *store, "--method", "PPO-b"]) == 2
    err = capsys.readouterr().err
    assert "have no 'tuned' file while ['PPO'] have one" in err and "(--method PPO)" in err
    assert not (tmp_path / "runs").exists()
    assert main(["run", path, *store, "--env", DI, "--seed", "0"]) == 0
    err = capsys.readouterr().err
    assert "leaving out ['PPO-b']: no tuned file yet, while ['PPO'] have one" in err
    assert sorted(p.name for p in (tmp_path / "runs" / "t").glob("*/*")) == ["LQR", "PPO"]
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs" / "t"), "--out", str(out), "--config", path]) == 0
    text = (out / "report.md").read_text()
    assert "Of those, PPO-b wait for their tuning: a config that names tuned files" in text

    def tuned_column() -> set[str]:
        regret = pd.read_csv(out / "regret.csv", keep_default_na=False)
        return set(regret.loc[regret["method"] == "PPO", "tuned"])

    assert tuned_column() == {"yes (3 trials)"}
    # the report reads what the confirmation chose from the tuned file: a study whose
    # confirmation kept the config's own values says so (the runs stay the config's: the
    # choice is not part of the run hash, the values it gives are)
    _tuned_file(tmp_path, confirmed="config")
    assert main(["report", str(tmp_path / "runs" / "t"), "--out", str(out), "--config", path]) == 0
    assert tuned_column() == {"yes (3 trials; config's values)"}
    assert "yes (3 trials; config's values)" in (out / "report.md").read_text()
    _tuned_file(tmp_path, confirmed="trial 2")
    assert main(["report", str(tmp_path / "runs" / "t"), "--out", str(out), "--config", path]) == 0
    assert tuned_column() == {"yes (3 trials)"}
    shutil.rmtree(tmp_path / "runs")
    # the model-based and the tuned methods run; so does every method of a config that tunes
    # none, or all
    check_tuned_runs(cfg, [r for r in runs if r.method.key != "PPO-b"])
    for methods in ([untuned], [_ppo()]):
        cfg, _ = _load(tmp_path, _config(tmp_path, methods=methods))
        check_tuned_runs(cfg, expand_runs(cfg))
    assert not (tmp_path / "runs").exists()


# the command line


@pytest.mark.parametrize(
    ("extra", "data_change", "match"),
    [
        ([], {"tuning": None}, "tuning: the config has no tuning section"),
        (["--learner", "PPOO"], {}, "--learner 'PPOO' is not a method of the config"),
        (["--learner", "LQR"], {}, "--learner 'LQR' is a model-based controller"),
        (["--trials", "0"], {}, "--trials: expected an integer >= 1; found 0"),
        (["--storage", "postgresql://x/y"], {}, "--storage: expected a sqlite file path"),
        ([], {"tuning": {"trials": 3}}, r"tuning.steps: required key is missing"),
    ],
)
def test_tune_refuses_bad_configs_and_arguments_with_exit_2(
    tmp_path, capsys, extra, data_change, match
):
    data = _config(tmp_path)
    data.update(data_change)
    if data["tuning"] is None:
        del data["tuning"]
    path = write_config(tmp_path, data)
    assert main(["tune", str(path), *extra]) == 2
    err = capsys.readouterr().err
    assert err.startswith("lqbench: config error: ") and match.replace("\\", "") in err
    assert not (tmp_path / "tuned").exists()


def test_tune_refuses_a_learner_without_a_search_space(tmp_path, capsys):
    plain = _toy("tests.experiments.toy_learner:LeastSquaresLQR")
    path = write_config(tmp_path, _config(tmp_path, methods=[plain]))
    assert main(["tune", str(path)]) == 2
    assert "methods[1].name: no search space for tests.experiments.toy_learner:LeastSquares" in (
        capsys.readouterr().err
    )


@pytest.mark.slow
def test_a_tiny_ppo_study_tunes_n_envs_and_writes_the_tuned_file(tmp_path):
    ppo = {
        "name": "PPO",
        "n_envs": 2,
        "total_timesteps": 512,
        "normalize": {"norm_obs": False, "norm_reward": True},
    }
    data = _config(tmp_path, methods=[ppo], tuning={"steps": 512})
    path = write_config(tmp_path, data)
    assert main(["tune", str(path)]) == 0
    tuned = read_tuned_file(tmp_path / "tuned" / "PPO.yaml", "here")
    assert tuned.studies[DI].complete + tuned.studies[DI].pruned == 3
    for entry in tuned.envs.values():
        assert entry.n_envs in (1, 2, 4, 8)
        assert entry.hyperparams["n_steps"] * entry.n_envs <= 512
    data["methods"][1]["tuned"] = "tuned/PPO.yaml"
    cfg = load_config(write_config(tmp_path, data))
    assert all(r.method.tuning["trials"] == 3 for r in expand_runs(cfg) if r.method.learned)
