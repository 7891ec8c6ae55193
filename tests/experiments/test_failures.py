"""A run that raises is recorded as failed and the sweep goes on: the other runs finish, the
report lists the failed runs and shows their cells as failed, and ``lqbench`` exits 1 at the
end naming them. A failed run stays failed until its config changes or ``--retry-failed``."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from lqbench.experiments.cli import main
from lqbench.experiments.runner import TRACEBACK_LINES
from tests.experiments.test_config import DI, write_config
from tests.experiments.toy_learner import GAIN_FILE, NAN_ERROR

FAILING = "tests.experiments.toy_learner:Failing"
RUNS = ("t", "DoubleIntegrator-v1")


def _config(**failing) -> dict:
    """LQR, the failing learner (seed 0 fails) and ZeroInput, on two seeds (the learner's
    two runs, one run of each model-based method): the failing run comes before others in
    config order."""
    hyperparams = {"exploration": 1.0, **failing}
    return {
        "name": "t",
        "envs": [{"id": DI}],
        "methods": [
            {"name": "LQR"},
            {"name": FAILING, "total_timesteps": 200, "hyperparams": hyperparams},
            {"name": "ZeroInput"},
        ],
        "seeds": [0, 1],
        "evaluation": {"episodes": 4, "seed": 1_000_000, "curve_episodes": 2, "frequency": 100},
    }


def _argv(tmp_path, command="run", *extra) -> list[str]:
    argv = [command, str(tmp_path / "cfg.yaml"), "--runs-dir", str(tmp_path / "runs")]
    if command == "run":
        argv += ["--report-dir", str(tmp_path / "rep")]
    return [*argv, *extra]


def _run(tmp_path, method: str, seed: int):
    return tmp_path / "runs" / RUNS[0] / RUNS[1] / method / f"seed{seed}"


def _marker(tmp_path, seed: int = 0) -> dict:
    return json.loads((_run(tmp_path, "Failing", seed) / "failed.json").read_text())


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_failing_run_is_recorded_and_the_sweep_goes_on(tmp_path, capsys, jobs):
    write_config(tmp_path, _config())
    assert main(_argv(tmp_path, "run", "--jobs", str(jobs))) == 1
    err = capsys.readouterr().err
    failed = "t/DoubleIntegrator-v1/Failing/seed0"
    assert f"{failed}: failed: ValueError: Expected parameter loc" in err
    assert "1 of 4 runs failed" in err and err.rstrip().endswith(failed)
    # the failure, in a file of its own: the exception whole, the innermost traceback lines
    marker = _marker(tmp_path)
    assert marker["status"] == "failed" and marker["stage"] == "train"
    assert marker["error"] == f"ValueError: {NAN_ERROR}"
    assert 0 < len(marker["traceback"]) <= TRACEBACK_LINES
    assert "toy_learner.py" in marker["traceback"][-2] and "_fail" in marker["traceback"][-2]
    assert marker["traceback"][-1].strip() == "raise ValueError(NAN_ERROR)"
    assert marker["optimal_cost"] > 0
    assert not (_run(tmp_path, "Failing", 0) / "trained.json").exists()
    # every other run finished, those after the failing one included
    for method, seed in [("LQR", 0), ("Failing", 1), ("ZeroInput", 0)]:
        complete = json.loads((_run(tmp_path, method, seed) / "complete.json").read_text())
        assert complete["status"] == "ok", (method, seed)
    # the report is written: the failed run in its own section, its cells "failed"
    text = (tmp_path / "rep" / "report.md").read_text()
    assert "## Failed runs" in text and "## Failed baselines" not in text
    path = _run(tmp_path, "Failing", 0) / "failed.json"
    assert (
        f"- {DI} / Failing / seed 0, in training: ValueError: Expected parameter loc (Tensor of "
        "shape (2, 1)) of distribution Normal(loc: torch.Size([2, 1]), scale: torch.Size([2, "
        f"1])) to satisfy the constraint Real(), but found invalid values: (`{path}`)"
    ) in text
    assert "| failed (1/2 seeds) |" in text
    table = pd.read_csv(tmp_path / "rep" / "regret.csv").set_index("method")
    assert table.loc["Failing", "status"] == "failed (1/2 seeds)"
    assert table.loc["Failing", "E[J*]"] == table.loc["LQR", "E[J*]"]
    assert pd.isna(table.loc["Failing", "mean regret"])
    assert (table.loc[["LQR", "ZeroInput"], "status"] == "ok").all()
    # the failed seed has no learning curve: it counts as never reaching a threshold
    samples = pd.read_csv(tmp_path / "rep" / "samples.csv").set_index("method")
    assert samples.loc["Failing", "seeds reaching 10%"].endswith("/2")


def test_a_failed_run_stays_failed_until_retried_or_changed(tmp_path, capsys):
    flag = tmp_path / "still-failing"
    flag.touch()
    write_config(tmp_path, _config(while_file=str(flag)))
    assert main(_argv(tmp_path)) == 1
    marker = _run(tmp_path, "Failing", 0) / "failed.json"
    first = marker.stat().st_mtime_ns
    capsys.readouterr()
    # rerun: the failure is on record for this config, so the run is not retried
    assert main(_argv(tmp_path)) == 1
    err = capsys.readouterr().err
    assert (
        "t/DoubleIntegrator-v1/Failing/seed0: failed earlier with this config, not rerun "
        "(--retry-failed reruns it): ValueError: Expected parameter loc"
    ) in err
    assert "1 of 4 runs failed" in err and "`--retry-failed` reruns them" in err
    assert marker.stat().st_mtime_ns == first
    assert "## Failed runs" in (tmp_path / "rep" / "report.md").read_text()
    # evaluating it says that its training failed (not that it has not trained yet)
    assert main(_argv(tmp_path, "evaluate", "--method", "Failing")) == 1
    err = capsys.readouterr().err
    assert "Failing/seed0: failed earlier with this config" in err and "not trained" not in err
    # --retry-failed reruns it (and it fails again while the flag file is there)
    assert main(_argv(tmp_path, "run", "--retry-failed")) == 1
    assert marker.stat().st_mtime_ns != first
    assert "Failing/seed0: failed: ValueError" in capsys.readouterr().err
    # a changed config reruns it without the flag; it now succeeds
    write_config(tmp_path, _config(while_file=str(flag), fail_seed=5))
    assert main(_argv(tmp_path)) == 0
    assert not marker.exists()
    complete = json.loads((marker.parent / "complete.json").read_text())
    assert complete["status"] == "ok"
    text = (tmp_path / "rep" / "report.md").read_text()
    assert "## Failed runs" not in text and "failed (" not in text


def test_a_failed_evaluation_keeps_the_trained_model(tmp_path, capsys):
    flag = tmp_path / "still-failing"
    flag.touch()
    write_config(tmp_path, _config(fail_in="load", while_file=str(flag)))
    run = _run(tmp_path, "Failing", 0)
    assert main(_argv(tmp_path, "train")) == 0  # training is fine
    assert main(_argv(tmp_path, "evaluate")) == 1
    err = capsys.readouterr().err
    assert "1 of 4 runs failed" in err and err.rstrip().endswith(
        "t/DoubleIntegrator-v1/Failing/seed0"
    )
    marker = _marker(tmp_path)
    assert marker["stage"] == "evaluate" and marker["error"] == f"ValueError: {NAN_ERROR}"
    assert (run / "trained.json").exists() and not (run / "complete.json").exists()
    gain = (run / GAIN_FILE).stat().st_mtime_ns
    # `run` writes the report with the failed evaluation and the steps it trained
    assert main(_argv(tmp_path)) == 1
    text = (tmp_path / "rep" / "report.md").read_text()
    assert f"- {DI} / Failing / seed 0, in the final evaluation: ValueError:" in text
    budgets = pd.read_csv(tmp_path / "rep" / "budgets.csv").set_index("method")
    assert budgets.loc["Failing", "steps trained"] == "200"
    # retried, it re-evaluates the stored model without retraining it
    flag.unlink()
    assert main(_argv(tmp_path, "run", "--retry-failed")) == 0
    assert (run / GAIN_FILE).stat().st_mtime_ns == gain
    assert not (run / "failed.json").exists()
    assert json.loads((run / "complete.json").read_text())["status"] == "ok"


def test_a_baseline_that_could_not_be_built_is_built_again_with_retry_failed(
    tmp_path, capsys, monkeypatch
):
    """A model-based controller that raises while it is built is stored as a failed baseline
    (a ``complete.json`` with status "failed"); a plain rerun leaves it, ``--retry-failed``
    builds it again, and once it builds its run is complete."""
    from lqbench.controllers import CONTROLLERS, LQR

    flag = tmp_path / "still-failing"
    flag.touch()

    class Flaky(LQR):
        def __init__(self, problem, *, observe="state", time_aware=False):
            if flag.exists():
                raise ValueError("cannot be built yet (test)")
            super().__init__(problem, observe=observe, time_aware=time_aware)

    monkeypatch.setitem(CONTROLLERS, "Flaky", Flaky)
    config = _config()
    config["methods"] = [{"name": "LQR"}, {"name": "Flaky"}]
    write_config(tmp_path, config)
    assert main(_argv(tmp_path)) == 0
    complete = _run(tmp_path, "Flaky", 0) / "complete.json"
    marker = json.loads(complete.read_text())
    assert marker["status"] == "failed" and "cannot be built yet" in marker["error"]
    first = complete.stat().st_mtime_ns
    flag.unlink()
    assert main(_argv(tmp_path)) == 0  # on record with this config: left as it is
    assert complete.stat().st_mtime_ns == first
    capsys.readouterr()
    assert main(_argv(tmp_path, "run", "--retry-failed")) == 0
    assert json.loads(complete.read_text())["status"] == "ok"
    assert (complete.parent / "episodes.csv").exists()
    assert "## Failed baselines" not in (tmp_path / "rep" / "report.md").read_text()
