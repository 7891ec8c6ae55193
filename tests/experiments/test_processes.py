"""The processes of a sweep: pool workers die with their parent, and run locks keep two sweeps
(or a sweep and the leftovers of a dead one) from working in the same run.

The sweeps here are tiny (LQR and a least-squares learner that sleeps), run as ``lqbench``
subprocesses where a process must be killed or two must run at once. Every wait is bounded,
and every process a test starts is killed at its end if it still runs.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from collections import Counter
from pathlib import Path

import pytest

from lqbench.experiments import locks
from lqbench.experiments.cli import main
from lqbench.experiments.locks import LockedRunError, RunLock, lock_path, read_holder
from tests.experiments.test_config import DI, write_config
from tests.experiments.test_pipeline import _assert_same_tables

ROOT = Path(__file__).resolve().parents[2]
PACED = "tests.experiments.toy_learner:PacedLeastSquaresLQR"
RUNS = Path("p") / "DoubleIntegrator-v1"
PROC = Path("/proc")
linux_only = pytest.mark.skipif(
    not (PROC / "self" / "stat").exists(), reason="reads the process table from /proc"
)


def _config(sleep: float) -> dict:
    """LQR and the paced learner (``sleep`` seconds per run, same results whatever it is) on
    two seeds: ``ALL_RUNS``."""
    return {
        "name": "p",
        "envs": [{"id": DI}],
        "methods": [
            {"name": "LQR"},
            {"name": PACED, "total_timesteps": 200, "hyperparams": {"sleep": sleep}},
        ],
        "seeds": [0, 1],
        "evaluation": {"episodes": 4, "seed": 1_000_000, "curve_episodes": 2, "frequency": 100},
    }


#: The three runs of ``_config``, as the log names them: LQR once (a model-based method runs
#: on the first seed alone), the learner on both seeds.
ALL_RUNS = [
    "p/DoubleIntegrator-v1/LQR/seed0",
    *(f"p/DoubleIntegrator-v1/PacedLeastSquaresLQR/seed{s}" for s in (0, 1)),
]


def _argv(root: Path, report: str = "rep", *extra: str) -> list[str]:
    return [
        "run",
        str(root / "cfg.yaml"),
        "--runs-dir",
        str(root / "runs"),
        "--report-dir",
        str(root / report),
        *extra,
    ]


class Child:
    """A Python subprocess (the tests' modules importable) whose output (stdout and stderr)
    a thread collects, so that no read can block a test.

    Args:
        args: Arguments of the interpreter.
        stdin: Give it a pipe as stdin (``close_stdin`` closes it).
        session: Start it in a session (and process group) of its own, as a terminal runs a
            command: ``ctrl_c`` then signals it and every process it started.
    """

    def __init__(self, *args: str, stdin: bool = False, session: bool = False):
        # A shell's background job ignores SIGINT, and an ignored signal stays ignored across
        # exec; a handled one is reset to the default. So that ``ctrl_c`` acts on the child as
        # on a terminal's foreground job, handle SIGINT here while it starts.
        previous = signal.signal(signal.SIGINT, signal.default_int_handler) if session else None
        try:
            self.popen = subprocess.Popen(
                [sys.executable, *args],
                env={**os.environ, "PYTHONPATH": str(ROOT)},
                stdin=subprocess.PIPE if stdin else subprocess.DEVNULL,
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                text=True,
                start_new_session=session,
            )
        finally:
            if session:
                signal.signal(signal.SIGINT, previous)
        self.pid = self.popen.pid
        self.lines: list[str] = []
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        for line in self.popen.stdout:
            self.lines.append(line)

    @property
    def output(self) -> str:
        """Everything it printed so far."""
        return "".join(self.lines)

    def running(self) -> bool:
        """True until it exits."""
        return self.popen.poll() is None

    def wait(self, timeout: float) -> int:
        """Its exit status, once it exits and its output is read (fails after ``timeout``)."""
        status = self.popen.wait(timeout=timeout)
        self._reader.join(timeout=timeout)
        return status

    def close_stdin(self) -> None:
        """Close its stdin (a ``sys.stdin.read()`` there returns)."""
        self.popen.stdin.close()

    def ctrl_c(self) -> None:
        """What a terminal's Ctrl-C does: SIGINT to its process group (``session=True``)."""
        os.killpg(self.pid, signal.SIGINT)

    def kill(self) -> None:
        """``kill -9`` it if it still runs."""
        if self.running():
            self.popen.kill()
        self.popen.wait(timeout=10)


def _lqbench(*args: str) -> Child:
    """``lqbench ARGS`` in a subprocess."""
    return Child("-m", "lqbench.experiments.cli", *args)


def _stat(pid: int) -> tuple[str, int, int] | None:
    """(state, ppid, start time) of a process from /proc, or None when it is gone."""
    try:
        fields = (PROC / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    return fields[0], int(fields[1]), int(fields[19])


def _descendants(pid: int) -> dict[int, int]:
    """Every live descendant of ``pid``: pid -> start time (which tells a reused pid)."""
    children: dict[int, list[int]] = {}
    for entry in PROC.iterdir():
        if entry.name.isdigit() and (stat := _stat(int(entry.name))) is not None:
            children.setdefault(stat[1], []).append(int(entry.name))
    found, todo = {}, [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            if (stat := _stat(child)) is not None:
                found[child] = stat[2]
                todo.append(child)
    return found


def _alive(processes: dict[int, int]) -> list[int]:
    """The processes (pid -> start time) still running (a zombie has finished)."""
    alive = []
    for pid, start in processes.items():
        stat = _stat(pid)
        if stat is not None and stat[2] == start and stat[0] not in "ZX":
            alive.append(pid)
    return alive


def _kill(processes: dict[int, int]) -> None:
    """Kill those of the processes this test started that still run."""
    for pid in _alive(processes):
        os.kill(pid, signal.SIGKILL)


def _wait_until(condition, timeout: float, what: str, process: Child | None = None):
    """Poll ``condition()`` until it is truthy and return its value; fail after ``timeout``
    seconds, or when ``process`` ends first."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if value := condition():
            return value
        if process is not None and not process.running():
            process.wait(timeout=10)
            pytest.fail(f"{what}: the process ended first:\n{process.output}")
        time.sleep(0.05)
    pytest.fail(f"{what}: not within {timeout} s")


def _work_log(stderr: str) -> Counter:
    """How many times each run was trained or evaluated, from an ``lqbench`` log."""
    return Counter(re.findall(r"lqbench: (\S+): (?:trained|evaluated) in ", stderr))


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted sweep, sequential (the paced learner's sleep changes no result, so
    here it does not sleep)."""
    root = tmp_path_factory.mktemp("reference")
    write_config(root, _config(sleep=0.0))
    assert main(_argv(root)) == 0
    return root


def test_a_run_lock_excludes_other_holders_and_is_removed_on_release(tmp_path):
    run = tmp_path / "p" / "env" / "LQR" / "seed0"
    with RunLock(run):
        holder = read_holder(lock_path(run))
        assert holder is not None and holder.pid == os.getpid()
        # a lock belongs to an open file: a second one fails, even in the same process
        with pytest.raises(LockedRunError, match=rf"locked by pid {os.getpid()} on "):
            RunLock(run).acquire()
    assert not lock_path(run).exists()
    assert not run.exists()  # the lock lives beside the run directory, never inside it
    with RunLock(run):
        pass


def test_a_lock_released_while_another_process_opens_it_is_not_held_twice(tmp_path, monkeypatch):
    """Between opening the lock file and locking it, its holder releases it (removing the
    file) and a third process locks a new file at the same path: locking the old, removed
    file must not count as holding the run, which the third process holds."""
    run = tmp_path / "seed0"
    first, third = RunLock(run), RunLock(run)
    first.acquire()
    real = locks.fcntl.flock
    interleaved = []

    def flock(fd: int, operation: int) -> None:
        if not interleaved:
            interleaved.append(fd)
            first.release()
            third.acquire()
        real(fd, operation)

    monkeypatch.setattr(locks.fcntl, "flock", flock)
    with pytest.raises(LockedRunError, match=rf"locked by pid {os.getpid()} on "):
        RunLock(run).acquire()
    assert interleaved and lock_path(run).exists()
    third.release()
    assert not lock_path(run).exists()


def test_a_stale_lock_is_broken_with_a_message(tmp_path, capsys):
    """The lock file of a process that died without releasing it names a dead holder and is
    not locked: the next sweep takes it over, says so, runs the run and removes it."""
    write_config(tmp_path, {**_config(0.0), "methods": [{"name": "LQR"}], "seeds": [0]})
    dead = Child("-c", "import os; print(os.getpid())")
    assert dead.wait(timeout=60) == 0
    pid = int(dead.output)
    lock = lock_path(tmp_path / "runs" / RUNS / "LQR" / "seed0")
    lock.parent.mkdir(parents=True)
    lock.write_text(json.dumps({"host": "h", "pid": pid, "since": "2020-01-01T00:00:00"}))
    assert main(_argv(tmp_path)) == 0
    err = capsys.readouterr().err
    assert f"broke the lock left by pid {pid} on h since 2020-01-01T00:00:00" in err
    assert (tmp_path / "runs" / RUNS / "LQR" / "seed0" / "complete.json").is_file()
    assert not lock.exists()


@pytest.mark.slow
def test_a_sweep_leaves_a_locked_run_alone_and_waits_for_it(tmp_path):
    """Another process holds the lock of LQR seed0: the sweep says so, never writes into that
    run while it is locked, does the other run, and does the locked one once it is free."""
    write_config(tmp_path, {**_config(0.0), "methods": [{"name": "LQR"}, {"name": "ZeroInput"}]})
    run = tmp_path / "runs" / RUNS / "LQR" / "seed0"
    lock_path(run).parent.mkdir(parents=True)
    holder = Child(  # another process holding the lock, until its stdin closes
        "-c",
        "import fcntl, json, os, sys\n"
        f"fd = os.open({str(lock_path(run))!r}, os.O_RDWR | os.O_CREAT)\n"
        "fcntl.flock(fd, fcntl.LOCK_EX)\n"
        "os.write(fd, json.dumps({'host': 'h', 'pid': os.getpid(), 'since': 's'}).encode())\n"
        "print('held', flush=True)\n"
        "sys.stdin.read()",
        stdin=True,
    )
    sweep = None
    try:
        _wait_until(lambda: holder.lines, 30, "the lock", holder)
        sweep = _lqbench(*_argv(tmp_path))
        line = _wait_until(
            lambda: next((x for x in sweep.lines if "locked by" in x), None),
            60,
            "the sweep's message about the locked run",
            sweep,
        )
        assert f"p/DoubleIntegrator-v1/LQR/seed0: locked by pid {holder.pid} on h" in line
        other = run.parent.parent / "ZeroInput" / "seed0" / "complete.json"
        _wait_until(other.is_file, 60, "the other run", sweep)
        time.sleep(0.5)
        assert sweep.running() and not run.exists()  # waiting, and nothing written
        holder.close_stdin()  # releases the lock
        assert holder.wait(timeout=10) == 0
        assert sweep.wait(timeout=60) == 0, sweep.output
    finally:
        holder.kill()
        if sweep is not None:
            sweep.kill()
    assert (run / "complete.json").is_file() and not lock_path(run).exists()
    assert "LQR/seed0: evaluated in" in sweep.output


@linux_only
@pytest.mark.slow
def test_killing_the_parent_kills_its_workers_and_a_rerun_completes_the_sweep(tmp_path, reference):
    """``kill -9`` of ``lqbench run --jobs 2`` while its workers train: the workers and the
    multiprocessing resource tracker are gone within seconds; a rerun started at once
    breaks the dead workers' locks and gives the tables of the uninterrupted sweep."""
    write_config(tmp_path, _config(sleep=2.0))
    parent = _lqbench(*_argv(tmp_path, "rep", "--jobs", "2"))
    sweep: dict[int, int] = {}
    rerun = None
    try:
        paced = tmp_path / "runs" / RUNS / "PacedLeastSquaresLQR"
        _wait_until(
            lambda: list(paced.glob("seed*/config.json")), 60, "a worker in a learned run", parent
        )
        sweep = _descendants(parent.pid)
        assert len(sweep) >= 3, sweep  # two workers and the resource tracker
        parent.kill()
        rerun = _lqbench(*_argv(tmp_path, "rep", "--jobs", "2"))
        _wait_until(lambda: not _alive(sweep), 10, f"the end of the sweep's processes {sweep}")
        assert rerun.wait(timeout=120) == 0, rerun.output
    finally:
        parent.kill()
        if rerun is not None:
            rerun.kill()
        _kill(sweep)
    assert "broke the lock left by pid" in rerun.output
    assert not list((tmp_path / "runs").glob("**/*.lock"))
    _assert_same_tables(tmp_path, reference)


@linux_only
def test_ctrl_c_ends_a_sweep_at_once_and_leaves_its_queued_runs_to_the_next(tmp_path):
    """Ctrl-C of ``lqbench run --jobs 2`` while its two workers train: the running runs are
    interrupted, the queued ones never start (leaving a process pool would run them all
    first), every process ends, and a rerun completes the sweep."""
    cfg = {**_config(sleep=3.0), "seeds": list(range(6))}
    write_config(tmp_path, cfg)
    paced = tmp_path / "runs" / RUNS / "PacedLeastSquaresLQR"
    argv = _argv(tmp_path, "rep", "--jobs", "2")
    parent, rerun, sweep = Child("-m", "lqbench.experiments.cli", *argv, session=True), None, {}
    try:
        _wait_until(
            lambda: len(list(paced.glob("seed*/config.json"))) >= 2, 60, "two learned runs", parent
        )
        sweep = _descendants(parent.pid)
        parent.ctrl_c()
        assert parent.wait(timeout=30) != 0
        _wait_until(lambda: not _alive(sweep), 10, f"the end of the sweep's processes {sweep}")
        started = sorted(p.parent.name for p in paced.glob("seed*/config.json"))
        rerun = _lqbench(*argv)
        assert rerun.wait(timeout=120) == 0, rerun.output
    finally:
        parent.kill()
        if rerun is not None:
            rerun.kill()
        _kill(sweep)
    assert len(started) <= 3, (started, parent.output)  # of 6; the two running, or one more
    done = _work_log(rerun.output)
    assert sum(n for run, n in done.items() if "PacedLeastSquaresLQR" in run) >= 3
    assert len(list(paced.glob("seed*/complete.json"))) == 6


@pytest.mark.slow
def test_two_sweeps_on_one_store_share_its_runs(tmp_path, reference):
    """A second ``lqbench run`` started while the first works in a run: every run is trained
    or evaluated by exactly one of them (neither writes into the other's runs), both
    finish, and both reports have the tables of a single uninterrupted sweep."""
    write_config(tmp_path, _config(sleep=2.0))
    paced = tmp_path / "runs" / RUNS / "PacedLeastSquaresLQR" / "seed0"
    first = _lqbench(*_argv(tmp_path, "rep"))
    second = None
    try:
        _wait_until(lambda: (paced / "config.json").exists(), 60, "the first sweep", first)
        second = _lqbench(*_argv(tmp_path, "rep2"))
        status = [process.wait(timeout=120) for process in (first, second)]
    finally:
        for process in (first, second):
            if process is not None:
                process.kill()
    errs = [first.output, second.output]
    assert status == [0, 0], errs
    work = _work_log(errs[0]) + _work_log(errs[1])
    assert work == Counter(ALL_RUNS), errs
    for run in ALL_RUNS:
        marker = json.loads((tmp_path / "runs" / run / "complete.json").read_text())
        assert marker["status"] == "ok"
    store = tmp_path / "runs"
    assert not list(store.glob("**/*.lock")) and not list(store.glob("**/*.tmp*"))
    _assert_same_tables(tmp_path, reference)
    (tmp_path / "rep").rename(tmp_path / "rep1")
    (tmp_path / "rep2").rename(tmp_path / "rep")
    _assert_same_tables(tmp_path, reference)


@linux_only
@pytest.mark.parametrize(
    "setup",
    [
        pytest.param("assert workers.set_parent_death_signal()", id="parent-death-signal"),
        pytest.param("workers.watch_parent(os.getppid(), interval=0.1)", id="watchdog"),
    ],
)
def test_each_way_alone_ends_a_worker_whose_parent_died(setup):
    """The parent-death signal alone, and the portable watchdog alone: a process that set
    it up exits within seconds of its parent's ``kill -9``."""
    child = (
        "import os, time\n"
        "from lqbench.experiments import workers\n"
        f"{setup}\n"
        "print(os.getpid(), flush=True)\n"
        "time.sleep(60)"
    )
    parent_code = (
        "import subprocess, sys, time\n"
        f"subprocess.Popen([sys.executable, '-c', {child!r}])\n"
        "time.sleep(60)"
    )
    parent = Child("-c", parent_code)
    watched: dict[int, int] = {}
    try:
        pid = int(_wait_until(lambda: parent.lines, 30, "the watching process", parent)[0])
        watched = {pid: _stat(pid)[2]}
        parent.kill()
        _wait_until(lambda: not _alive(watched), 10, "the end of the orphaned process")
    finally:
        parent.kill()
        _kill(watched)
