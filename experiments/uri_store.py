"""Run stores given as fsspec URIs: ``s3://bucket/runs``, ``gs://bucket/runs``, ``file:///...``.

The run code works on local paths only. A sweep whose store is a URI (``--runs-dir`` with a
scheme that fsspec knows) *stages* each run (``lqbench.experiments.runner.staged_run``, with
this module's transfers): it reads the run's markers
through fsspec and skips the run when they say it is finished, as ``locked_run`` does;
otherwise it downloads the run's directory into a private scratch store, runs
``locked_run`` there, and uploads what changed (``upload``), in this order:

1. the markers that the new files make stale are deleted (``complete.json`` and
   ``failed.json`` whenever anything changes; ``trained.json`` when a training file does);
2. the new and changed files are put, and files the run removed are deleted;
3. the markers are put last: ``trained.json``, then ``failed.json`` or ``complete.json``.

Each put is atomic (an object put on an object store; a temporary file renamed into place on
a local or shared file system), so the store holds a marker only once every file it stands
for is there. An attempt that dies (a killed worker, a lost node, an upload cut short) leaves
at most files without their marker, which the next attempt treats as a crashed run's remains:
wiped and redone, as on a local store. Content hashes, markers and resumption are those of a
local store; a store written through a URI is a valid local store once copied to disk.

Run locks (``flock``) do not exist on object stores. What replaces them: one sweep submits
each run once (a retry of a dead worker's task comes after the worker died), and every marker
put here carries ``attempt`` (a unique id) and ``files`` (the sha256 of every file it stands
for: all the run's files for ``complete.json`` and ``failed.json``; all but ``config.json``
and ``episodes.csv`` for ``trained.json``). Two sweeps running one run at once duplicate its
work and their uploads may interleave; an upload therefore reads the run back after putting
its markers and deletes a marker of its own whose files are no longer the ones it names, and
staging a run checks every marker it downloads the same way. So a marker never stands for a
mix of two attempts' files that a later stage builds on: such a run is redone. The one gap:
an attempt killed while it overwrites the files of a run that another attempt has finished,
and never retried, leaves the other's marker over mixed files; the skip check reads markers
only, so the run stays so until its config changes or its marker is deleted. Results do not
depend on which attempt wins: every run seeds itself. Do not run a local-backend sweep
(``flock``) and a URI sweep on the same directory at once. A killed worker's scratch store
stays in its node's temporary folder.

Reports: ``sync_down`` copies a config's runs (without models, normalisation statistics and
TensorBoard logs, which reports never read) into a local folder, and the report is written
from there; ``lqbench run`` also runs the config's online and robustness studies in that
copy and uploads their records (``push``, the record files last).
"""

from __future__ import annotations

import hashlib
import json
import logging
import tempfile
import uuid
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from lqbench.experiments.store import (
    COMPLETE_FILE,
    CONFIG_FILE,
    EPISODES_FILE,
    FAILED_FILE,
    MODEL_FILE,
    NORMALIZE_FILE,
    TENSORBOARD_DIR,
    TRAINED_FILE,
    StoreURIError,
    atomic_write,
    is_uri,
    read_json,
)

log = logging.getLogger("lqbench")

#: A run's markers, in the order they are put.
RUN_MARKERS = (TRAINED_FILE, FAILED_FILE, COMPLETE_FILE)
#: Files of a run that its evaluation writes, which ``trained.json`` does not stand for.
EVALUATION_FILES = (CONFIG_FILE, EPISODES_FILE)
#: Files and folders of a run that reports never read, left out by ``sync_down``.
NOT_REPORTED = (MODEL_FILE, NORMALIZE_FILE, TENSORBOARD_DIR)


def open_store(store: str, argument: str = "runs_root") -> tuple[Any, str]:
    """The fsspec file system of a store URI and the store's path in it.

    Args:
        store: The URI, e.g. ``s3://bucket/runs``.
        argument: Its name in messages (``--runs-dir`` on the command line).

    Raises:
        StoreURIError: fsspec is not installed, the scheme is not one fsspec knows, or the
            package that implements it (s3fs, gcsfs, ...) is not installed.
    """
    try:
        from fsspec.core import url_to_fs
    except ImportError:
        raise StoreURIError(
            f"{argument}: a run store URI needs fsspec (pip install lqbench[ray]); found {store!r}"
        ) from None
    scheme = store.partition("://")[0]
    try:
        fs, path = url_to_fs(store)
    except (ImportError, ValueError) as exc:
        raise StoreURIError(
            f"{argument}: expected a directory path or a URI whose scheme fsspec can open "
            f"(file://, memory://, or s3://, gs://, ... with s3fs, gcsfs, ... installed); found "
            f"{store!r}, whose scheme {scheme!r} fsspec cannot open here: {exc}"
        ) from None
    return fs, path.rstrip("/")


def store_join(store: str, *parts: str) -> str:
    """``store/part/...`` for a URI or a path in a file system."""
    return "/".join([store.rstrip("/"), *parts])


def sha256(path: Path) -> str:
    """The hex sha256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def manifest(directory: Path) -> dict[str, str]:
    """Every file under ``directory`` (posix names relative to it) -> its sha256."""
    if not directory.is_dir():
        return {}
    return {
        p.relative_to(directory).as_posix(): sha256(p)
        for p in sorted(directory.rglob("*"))
        if p.is_file()
    }


def _remote_files(fs: Any, remote: str) -> list[str]:
    """Names (relative, posix) of every file under ``remote``; none when it does not exist."""
    if not fs.isdir(remote):
        return []
    root = fs._strip_protocol(remote).rstrip("/") + "/"
    return sorted(p[len(root) :] for p in fs.find(remote) if p.startswith(root))


def _temporary(name: str) -> bool:
    """True for a temporary file that an interrupted atomic write left (``.<name>.*.tmp``)."""
    base = name.rpartition("/")[2]
    return base.startswith(".") and ".tmp" in base


def _scope(marker: str, names: Iterable[str]) -> list[str]:
    """The files (of ``names``) that a marker stands for."""
    left_out = set(RUN_MARKERS) | (set(EVALUATION_FILES) if marker == TRAINED_FILE else set())
    return sorted(n for n in names if n not in left_out)


def _stands_for(marker: Any, files: Mapping[str, str]) -> bool:
    """True when a marker without a manifest (a local sweep's), or one whose every named file
    has the named hash in ``files``."""
    named = marker.get("files") if isinstance(marker, dict) else None
    return not isinstance(named, dict) or all(files.get(n) == h for n, h in named.items())


def download(fs: Any, remote: str, directory: Path, skip: Iterable[str] = ()) -> dict[str, str]:
    """Copy the files under ``remote`` into ``directory`` and drop each run marker there
    whose files are not those it names (two attempts' uploads interleaved).

    Args:
        skip: Top-level names (files or folders) not to copy.

    Returns:
        The ``manifest`` of what ``directory`` holds afterwards.
    """
    skipped = set(skip)
    for name in _remote_files(fs, remote):
        if name.split("/")[0] not in skipped and not _temporary(name):
            (directory / name).parent.mkdir(parents=True, exist_ok=True)
            fs.get_file(store_join(remote, name), str(directory / name))
    files = manifest(directory)
    for marker in RUN_MARKERS:
        if marker in files and not _stands_for(read_json(directory / marker), files):
            log.warning(
                "%s: its files are not those its %s names (two attempts' uploads "
                "interleaved); the run counts as unfinished",
                remote,
                marker,
            )
            (directory / marker).unlink()
            del files[marker]
    return files


def _put(fs: Any, local: Path | None, remote: str, data: bytes | None = None) -> None:
    """Put a file (or ``data``) at ``remote`` atomically: an object put is; a file on a local
    or shared file system is written beside it, fsynced and renamed into place."""
    from fsspec.implementations.local import LocalFileSystem

    if isinstance(fs, LocalFileSystem):
        atomic_write(Path(remote), data if data is not None else local.read_bytes())
    elif data is not None:
        fs.pipe_file(remote, data)
    else:
        fs.put_file(str(local), remote)


def _stamped(directory: Path, marker: str, files: Mapping[str, str], attempt: str) -> bytes:
    """A marker's JSON with this attempt's id and the hashes of the files it stands for."""
    content = read_json(directory / marker)
    content = content if isinstance(content, dict) else {}
    stamp = {"attempt": attempt, "files": {n: files[n] for n in _scope(marker, files)}}
    return (json.dumps({**content, **stamp}, indent=2, sort_keys=True) + "\n").encode()


def upload(fs: Any, directory: Path, remote: str, before: Mapping[str, str]) -> bool:
    """Make ``remote`` hold what the run ``directory`` holds, given that it held ``before``
    (a ``manifest``) when it was downloaded: stale markers deleted first, markers put last,
    each marker stamped (``_stamped``), then read back (see the module).

    Returns:
        False when nothing changed (nothing was written), else True.
    """
    after = manifest(directory)
    changed = {n for n, h in after.items() if before.get(n) != h}
    gone = set(before) - set(after)
    if not changed and not gone:
        return False
    touched = changed | gone
    # deleting a marker is always safe (the run is then redone), even one this upload did not
    # download: another attempt's, whose files these puts may overwrite
    stale = [COMPLETE_FILE, FAILED_FILE]
    stale += [TRAINED_FILE] if _scope(TRAINED_FILE, touched) or TRAINED_FILE in touched else []
    for marker in stale:
        if fs.exists(store_join(remote, marker)):
            fs.rm_file(store_join(remote, marker))
    for name in sorted(changed - set(RUN_MARKERS)):
        _put(fs, directory / name, store_join(remote, name))
    for name in sorted(gone - set(RUN_MARKERS)):
        if fs.exists(store_join(remote, name)):
            fs.rm_file(store_join(remote, name))
    attempt = uuid.uuid4().hex
    for marker in RUN_MARKERS:
        if marker in after and (marker in changed or marker in stale):
            _put(fs, None, store_join(remote, marker), _stamped(directory, marker, after, attempt))
    _read_back(fs, remote, attempt)
    return True


def _read_back(fs: Any, remote: str, attempt: str) -> None:
    """Delete each marker of ``attempt`` at ``remote`` whose files another attempt has
    overwritten since (sweeps that ran the run at once)."""
    for marker in RUN_MARKERS:
        try:
            content = json.loads(fs.cat_file(store_join(remote, marker)))
        except (OSError, ValueError):
            continue
        if not isinstance(content, dict) or content.get("attempt") != attempt:
            continue
        named = content.get("files", {})
        for name, digest in named.items():
            try:
                same = hashlib.sha256(fs.cat_file(store_join(remote, name))).hexdigest() == digest
            except OSError:
                same = False
            if not same:
                log.warning("%s: another attempt overwrote %s; %s removed", remote, name, marker)
                fs.rm_file(store_join(remote, marker))
                break


def sync_down(store: str, config_name: str, local_root: Path, argument: str = "runs_root") -> dict:
    """Copy a config's runs, ``store/<config_name>/``, into ``local_root/<config_name>/``,
    without what reports never read (``NOT_REPORTED``).

    Returns:
        The ``manifest`` of the copy (what ``push`` compares against).
    """
    fs, root = open_store(store, argument)
    remote = store_join(root, config_name)
    for name in _remote_files(fs, remote):
        parts = name.split("/")
        if parts[-1] in NOT_REPORTED or TENSORBOARD_DIR in parts[:-1] or _temporary(name):
            continue
        target = local_root / config_name / name
        target.parent.mkdir(parents=True, exist_ok=True)
        fs.get_file(store_join(remote, name), str(target))
    return manifest(local_root / config_name)


def push(
    store: str,
    config_name: str,
    local_root: Path,
    before: Mapping[str, str],
    folders: Iterable[str],
) -> None:
    """Upload what changed in the given folders of a ``sync_down`` copy (the studies'), each
    folder's ``.json`` records after its other files.

    Args:
        before: The copy's ``manifest`` as ``sync_down`` returned it.
        folders: Top-level folders of the config's store, e.g. ``("online", "robustness")``.
    """
    fs, root = open_store(store)
    after = manifest(local_root / config_name)
    inside = tuple(f"{folder}/" for folder in folders)
    changed = [n for n, h in after.items() if n.startswith(inside) and before.get(n) != h]
    for name in sorted(changed, key=lambda n: (n.endswith(".json"), n)):
        _put(fs, local_root / config_name / name, store_join(root, config_name, name))


class LocalCopy:
    """A config's runs on local disk, a context manager: the store itself for a directory
    store; for a URI store a temporary ``sync_down`` copy, removed on leaving, whose study
    folders ``push`` uploads.

    Args:
        store: The run store (a directory or a URI).
        config_name: The config whose runs to copy (``store/<config_name>/``).
        argument: The store's name in messages (``--runs-dir`` on the command line).

    Attributes:
        root: The local run store holding ``<config_name>/`` (set on entering).
    """

    def __init__(self, store: str | Path, config_name: str, argument: str = "runs_root"):
        self.store, self.config_name, self.argument = store, config_name, argument
        self.uri = is_uri(store)
        self.root = Path(store)
        self._tmp: tempfile.TemporaryDirectory | None = None
        self._before: dict[str, str] = {}

    def __enter__(self) -> LocalCopy:
        if self.uri:
            self._tmp = tempfile.TemporaryDirectory(prefix="lqbench-store-")
            self.root = Path(self._tmp.name)
            self._before = sync_down(str(self.store), self.config_name, self.root, self.argument)
        return self

    def __exit__(self, *exc_info: object) -> None:
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def push(self, folders: Iterable[str]) -> None:
        """Upload what changed in these top-level folders of the config's copy (nothing to do
        for a directory store)."""
        if self.uri:
            push(str(self.store), self.config_name, self.root, self._before, folders)


def folder_problem(uri: str, argument: str = "runs_dir") -> str | None:
    """Why the URI of a config's runs is not a folder (``"does not exist"``, ``"is not a
    folder"``), or None.

    Raises:
        StoreURIError: fsspec cannot open the URI (``open_store``).
    """
    fs, path = open_store(uri, argument)
    if fs.isdir(path):
        return None
    return "is not a folder" if fs.exists(path) else "does not exist"
