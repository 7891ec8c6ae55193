"""Run locks: one process at a time works in a run directory.

The lock of ``runs/<config>/<env>/<method>/seed<k>/`` is the file ``seed<k>.lock`` beside it
(outside the directory, which a rerun wipes), locked with ``flock`` and holding its holder's
pid, host and start time as JSON::

    {"host": "node1", "pid": 4242, "since": "2025-01-31T12:00:00+00:00"}

The kernel releases an ``flock`` when its process dies, however it dies (``kill -9``
included), so a lock file that can be locked is not held: when it still names a holder, that
process died without releasing it, and the lock is broken (taken over) with a warning. A
released lock's file is removed by its holder while still locked; a process that opened it
in the meantime sees, once it gets the lock, that the path no longer names its file, and
starts over, so two processes never both hold a run. ``flock`` needs the store on a local
file system or on NFS with working locks.
"""

from __future__ import annotations

import fcntl
import json
import logging
import os
import socket
import time
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from types import TracebackType

log = logging.getLogger("lqbench")

#: Suffix of a run's lock file, ``seed<k>.lock`` beside ``seed<k>/``.
LOCK_SUFFIX = ".lock"


@dataclass(frozen=True)
class LockHolder:
    """Who holds (or held) a run lock: ``pid`` on ``host`` since ``since`` (ISO 8601)."""

    pid: int
    host: str
    since: str

    def __str__(self) -> str:
        return f"pid {self.pid} on {self.host} since {self.since}"


class LockedRunError(RuntimeError):
    """Another live process holds the run's lock.

    Attributes:
        path: The lock file.
        holder: Its holder, or None when it has not written its name yet.
    """

    def __init__(self, path: Path, holder: LockHolder | None):
        self.path = path
        self.holder = holder
        super().__init__(f"{path}: locked by {holder or 'another process'}")


def lock_path(directory: Path) -> Path:
    """The lock file of a run directory: ``seed<k>.lock`` beside ``seed<k>/``."""
    return directory.with_name(directory.name + LOCK_SUFFIX)


def _parse_holder(text: str) -> LockHolder | None:
    try:
        data = json.loads(text)
        return LockHolder(int(data["pid"]), str(data["host"]), str(data["since"]))
    except (ValueError, KeyError, TypeError):
        return None


def read_holder(path: Path) -> LockHolder | None:
    """The holder named in a lock file, or None (no file, or not written yet)."""
    try:
        return _parse_holder(path.read_text())
    except OSError:
        return None


class RunLock:
    """The lock of one run directory, a context manager (``with RunLock(d, wait=True):``).

    Args:
        directory: The run directory (it need not exist).
        wait: Wait until the lock is free; otherwise raise ``LockedRunError`` at once.
        poll: Seconds between attempts while waiting.
    """

    def __init__(self, directory: Path, wait: bool = False, poll: float = 0.2):
        self.path = lock_path(directory)
        self.wait = wait
        self.poll = poll
        self._fd: int | None = None

    def acquire(self) -> None:
        """Take the lock, breaking it if a dead process left it behind.

        Raises:
            LockedRunError: A live process holds it and ``wait`` is False.
        """
        self.path.parent.mkdir(parents=True, exist_ok=True)
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                os.close(fd)
                if not self.wait:
                    raise LockedRunError(self.path, read_holder(self.path)) from None
                time.sleep(self.poll)
                continue
            except BaseException:
                os.close(fd)
                raise
            try:
                if self._names(fd):
                    self._take(fd)
                    return
            except BaseException:
                os.close(fd)
                raise
            os.close(fd)  # released and removed (or replaced) since we opened it: start over

    def _take(self, fd: int) -> None:
        """Write this process's name into the lock file ``fd`` that it has just locked."""
        left = _parse_holder(os.pread(fd, 4096, 0).decode(errors="replace"))
        if left is not None:
            log.warning("%s: broke the lock left by %s, which no longer runs", self.path, left)
        holder = LockHolder(os.getpid(), socket.gethostname(), datetime.now(UTC).isoformat())
        os.ftruncate(fd, 0)
        os.pwrite(fd, json.dumps(holder.__dict__, sort_keys=True).encode(), 0)
        self._fd = fd

    def _names(self, fd: int) -> bool:
        """True while the lock path still names the open file ``fd``."""
        try:
            on_disk = os.stat(self.path)
        except FileNotFoundError:
            return False
        mine = os.fstat(fd)
        return (on_disk.st_dev, on_disk.st_ino) == (mine.st_dev, mine.st_ino)

    def release(self) -> None:
        """Remove the lock file, then unlock it (removing first: see the module)."""
        if self._fd is None:
            return
        try:
            self.path.unlink(missing_ok=True)
        finally:
            os.close(self._fd)
            self._fd = None

    def __enter__(self) -> RunLock:
        self.acquire()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.release()
