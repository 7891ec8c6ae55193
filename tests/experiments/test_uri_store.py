"""Run stores given as fsspec URIs on the local backend: the tables of a directory store, bit
for bit; resumption; an upload cut short before its marker redone; interleaved attempts never
taken as finished; reports from a URI; the URIs refused with a message.

The sweeps are those of ``test_processes`` (LQR and a least-squares learner, two seeds), in
this process, on ``file://`` (fsspec's local file system through the URI code path) and
``memory://`` (fsspec's in-memory file system) stores. The Ray backend's are in ``test_ray``.
"""

from __future__ import annotations

import hashlib
import json
import sys
import uuid
from collections import Counter
from pathlib import Path

import pytest
import yaml

from lqbench.experiments import uri_store
from lqbench.experiments.cli import main
from lqbench.experiments.config import load_config
from lqbench.experiments.runner import run_sweep
from lqbench.experiments.uri_store import StoreURIError, open_store
from tests.experiments import test_processes, test_robustness
from tests.experiments.test_config import write_config
from tests.experiments.test_pipeline import _assert_same_tables
from tests.experiments.test_processes import _config, _work_log

fsspec = pytest.importorskip("fsspec")

#: The uninterrupted sequential sweep of ``_config`` on a directory store (a fixture).
reference = test_processes.reference
#: The runs of ``_config``, as the log names them.
ALL_RUNS = test_processes.ALL_RUNS
LQR0, LEARNED0 = ALL_RUNS[0], ALL_RUNS[1]
MARKERS = ("trained.json", "complete.json", "failed.json")


@pytest.fixture(params=["file", "memory"])
def store(request, tmp_path):
    """A store URI: ``file://`` on ``tmp_path/runs``, or a fresh ``memory://`` one."""
    if request.param == "file":
        yield f"file://{tmp_path / 'runs'}"
        return
    uri = f"memory://lqbench-{uuid.uuid4().hex}/runs"
    yield uri
    fs, path = open_store(uri)
    if fs.exists(path):
        fs.rm(path, recursive=True)


def _run(root: Path, store: str, report: str = "rep", *extra: str) -> list[str]:
    return [
        "run",
        str(root / "cfg.yaml"),
        "--runs-dir",
        store,
        "--report-dir",
        str(root / report),
        *extra,
    ]


def _on_disk(store: str, root: Path) -> None:
    """Copy a ``memory://`` store to ``root/runs`` (a ``file://`` one is there already)."""
    if store.startswith("memory://"):
        fs, path = open_store(store)
        fs.get(path, str(root / "runs"), recursive=True)


def _files(store: str, run: str) -> dict[str, bytes]:
    """A run's files in the store: name -> bytes."""
    fs, path = open_store(store)
    directory = f"{path}/{run}"
    if not fs.exists(directory):
        return {}
    return {p[len(directory) + 1 :]: fs.cat_file(p) for p in fs.find(directory)}


def test_a_uri_store_gives_the_tables_of_a_directory_store_and_resumes(
    tmp_path, reference, store, capsys
):
    """The same results, bit for bit, and the same content hashes as a directory store; a
    second sweep finds every run finished and rewrites nothing; ``lqbench report URI``
    reports the same tables."""
    write_config(tmp_path, _config(sleep=0.0))
    assert main(_run(tmp_path, store)) == 0
    assert _work_log(capsys.readouterr().err) == Counter(ALL_RUNS)
    before = {run: _files(store, run) for run in ALL_RUNS}
    assert main(_run(tmp_path, store, "rep")) == 0
    assert _work_log(capsys.readouterr().err) == Counter()
    assert {run: _files(store, run) for run in ALL_RUNS} == before
    for run in ALL_RUNS:
        marker = json.loads(before[run]["complete.json"])
        expected = json.loads((reference / "runs" / run / "complete.json").read_text())
        assert marker["status"] == "ok" and marker["config_hash"] == expected["config_hash"]
        assert set(marker["files"]) == set(before[run]) - set(MARKERS)
        assert not [name for name in before[run] if ".tmp" in name or name.endswith(".lock")]
    _on_disk(store, tmp_path)
    _assert_same_tables(tmp_path, reference)
    out = tmp_path / "from-uri"
    assert main(["report", f"{store}/p", "--out", str(out / "rep")]) == 0
    (out / "runs").symlink_to(tmp_path / "runs")
    _assert_same_tables(out, reference)


class Cut(BaseException):
    """The upload's process dying (not an ``Exception``: the runner records those)."""


def _cut_at(monkeypatch, marker: str) -> list[str]:
    """Make the first put of ``marker`` die; the puts done before it are returned."""
    puts: list[str] = []
    real = uri_store._put

    def put(fs, local, remote, data=None):
        if remote.endswith("/" + marker) and not any(p.endswith("/" + marker) for p in puts):
            puts.append(remote)
            raise Cut(remote)
        puts.append(remote)
        real(fs, local, remote, data)

    monkeypatch.setattr(uri_store, "_put", put)
    return puts


@pytest.mark.parametrize("marker", ["complete.json", "trained.json"])
def test_an_upload_cut_before_its_marker_is_redone_by_the_next_sweep(
    tmp_path, reference, store, capsys, monkeypatch, marker
):
    """The upload of the first run to put ``marker`` dies just before: its other files are
    in the store without the marker, so nothing counts it finished (not the sweep, not the
    report); the next sweep redoes it and only it, and gives the reference's tables."""
    write_config(tmp_path, _config(sleep=0.0))
    puts = _cut_at(monkeypatch, marker)
    with pytest.raises(Cut):
        main(_run(tmp_path, store))
    run = LQR0 if marker == "complete.json" else LEARNED0
    assert puts[-1].endswith(f"{run}/{marker}")
    left = _files(store, run)
    assert left and not set(left) & set(MARKERS)  # files, no marker
    done = [r for r in ALL_RUNS if "complete.json" in _files(store, r)]
    capsys.readouterr()
    monkeypatch.undo()
    assert main(_run(tmp_path, store)) == 0
    assert _work_log(capsys.readouterr().err) == Counter(r for r in ALL_RUNS if r not in done)
    assert run not in done
    _on_disk(store, tmp_path)
    _assert_same_tables(tmp_path, reference)


def test_a_run_whose_files_are_not_those_its_marker_names_is_redone(
    tmp_path, reference, store, capsys, monkeypatch
):
    """Two attempts of one run at once: another attempt overwrites a file after this one put
    its marker. The read-back removes the marker, so no sweep takes the mixed files as
    finished; and a run downloaded with such a marker counts as unfinished."""
    write_config(tmp_path, _config(sleep=0.0))
    real = uri_store._read_back

    def overwritten(fs, remote, attempt):
        if remote.endswith(LQR0):  # the other attempt's episodes, other bytes
            fs.pipe_file(f"{remote}/episodes.csv", b"episode_seed,J\n")
        real(fs, remote, attempt)

    monkeypatch.setattr(uri_store, "_read_back", overwritten)
    assert main(_run(tmp_path, store)) == 0
    err = capsys.readouterr().err
    assert "another attempt overwrote episodes.csv; complete.json removed" in err
    assert "complete.json" not in _files(store, LQR0)
    monkeypatch.undo()
    assert main(_run(tmp_path, store)) == 0
    assert _work_log(capsys.readouterr().err) == Counter([LQR0])
    # a training marker over a model it does not name, in a run left to evaluate: the
    # model is not evaluated but trained again
    fs, path = open_store(store)
    learned = f"{path}/{LEARNED0}"
    fs.rm_file(f"{learned}/complete.json")
    fs.pipe_file(f"{learned}/gain.json", b'{"gain": [[0.0, 0.0]]}')
    assert main(_run(tmp_path, store)) == 0
    err = capsys.readouterr().err
    assert "its files are not those its trained.json names" in err
    assert f"{LEARNED0}: trained in " in err and _work_log(err) == Counter([LEARNED0])
    _on_disk(store, tmp_path)
    _assert_same_tables(tmp_path, reference)


def test_download_drops_a_marker_whose_files_differ(tmp_path, caplog):
    fs, path = open_store(f"memory://lqbench-{uuid.uuid4().hex}/run")
    fs.pipe_file(f"{path}/episodes.csv", b"other bytes")
    fs.pipe_file(f"{path}/config.json", b"{}")
    named = {"config.json": hashlib.sha256(b"{}").hexdigest(), "episodes.csv": "0" * 64}
    fs.pipe_file(f"{path}/complete.json", json.dumps({"files": named}).encode())
    fs.pipe_file(f"{path}/.episodes.csv.x.tmp", b"an interrupted write")
    files = uri_store.download(fs, path, tmp_path / "run")
    assert set(files) == {"config.json", "episodes.csv"}
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == ["config.json", "episodes.csv"]
    assert "its files are not those its complete.json names" in caplog.text
    fs.rm(path, recursive=True)


@pytest.mark.parametrize(
    "uri, found",
    [
        ("foo://bucket/runs", "scheme 'foo' fsspec cannot open here: Protocol not known: foo"),
        ("s3://bucket/runs", "scheme 's3' fsspec cannot open here: Install s3fs"),
    ],
)
def test_a_store_uri_fsspec_cannot_open_is_refused_with_a_message(tmp_path, capsys, uri, found):
    if uri.startswith("s3") and _installed("s3fs"):
        pytest.skip("s3fs is installed: s3:// opens")
    write_config(tmp_path, _config(sleep=0.0))
    for backend in ("local", "ray"):
        assert main(_run(tmp_path, uri, "rep", "--backend", backend)) == 2
        err = capsys.readouterr().err
        assert err.startswith("lqbench: --runs-dir: expected a directory path or a URI whose")
        assert f"found {uri!r}, whose {found}" in err and "Traceback" not in err
    assert main(["report", f"{uri}/p"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("lqbench: report: runs_dir: expected a directory path or a URI")
    assert found in err and "Traceback" not in err
    with pytest.raises(StoreURIError, match=rf"^runs_root: expected .*found {uri!r}"):
        run_sweep(load_config(tmp_path / "cfg.yaml"), uri)
    assert not (tmp_path / "rep").exists()


def test_a_uri_as_a_path_and_a_missing_uri_folder_are_refused(tmp_path, capsys):
    write_config(tmp_path, _config(sleep=0.0))
    with pytest.raises(StoreURIError, match=r"^runs_root: expected a URI as a string .*'s3:/b"):
        run_sweep(load_config(tmp_path / "cfg.yaml"), Path("s3://b/runs"))
    missing = f"file://{tmp_path / 'runs' / 'p'}"
    assert main(["report", missing]) == 2
    err = capsys.readouterr().err
    assert f"lqbench: report: run store {missing} does not exist (expected the folder" in err


def test_a_uri_stores_studies_are_run_in_a_local_copy_and_uploaded(tmp_path, capsys):
    """The robustness study of ``lqbench run`` on a ``memory://`` store: computed in the
    local copy, its record uploaded, reported; kept (not rewritten) by the next run."""
    store = f"memory://lqbench-{uuid.uuid4().hex}/runs"
    config = tmp_path / "robust.yaml"
    config.write_text(yaml.safe_dump(test_robustness.STUDY, sort_keys=False))
    args = ["run", str(config), "--runs-dir", store, "--report-dir", str(tmp_path / "report")]
    assert main(args) == 0
    record = "robust/robustness/GraphLaplacian-v0/robustness.json"
    fs, path = open_store(store)
    written = fs.cat_file(f"{path}/{record}")
    assert json.loads(written)["status"] == "ok"
    assert "## Robustness to model error" in (tmp_path / "report" / "report.md").read_text()
    capsys.readouterr()
    assert main(args) == 0
    assert "2 robustness kept" in capsys.readouterr().err
    assert fs.cat_file(f"{path}/{record}") == written
    with pytest.raises(StoreURIError, match=r"^runs_root: a memory:// store exists in this"):
        run_sweep(load_config(config), store, jobs=2)
    fs.rm(path, recursive=True)


def test_a_store_uri_without_fsspec_says_how_to_install_it(tmp_path, capsys, monkeypatch):
    write_config(tmp_path, _config(sleep=0.0))
    monkeypatch.setitem(sys.modules, "fsspec.core", None)  # `import fsspec.core` raises
    assert main(_run(tmp_path, "memory://b/runs")) == 2
    err = capsys.readouterr().err
    assert "lqbench: --runs-dir: a run store URI needs fsspec (pip install" in err


def _installed(name: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(name) is not None
