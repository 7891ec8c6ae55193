"""The run store: ``runs/<config>/<env>/<method>/seed<k>/`` with atomic writes.

A run is finished when its completion marker holds the content hash of its resolved config;
a learned run whose training marker holds the hash of its resolved training config keeps its
model and is only re-evaluated. A run that raised holds a failure marker instead, with the
stage it failed in, the hash of that stage's config, the exception and the last lines of its
traceback; it stays failed (and is not rerun) until that config changes or a sweep is asked to
retry failed runs. Anything else in a run directory is a crashed run's remains.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import re
import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from importlib import metadata
from pathlib import Path
from typing import Any

from lqbench.experiments.specs import EnvSpec

#: Files of a run directory: the resolved config, the training marker (learned methods), the
#: model and its VecNormalize statistics, the learning curve (summary and per episode), the
#: final evaluation table and, written last, the completion marker; or, for a run that
#: raised, the failure marker.
CONFIG_FILE = "config.json"
TRAINED_FILE = "trained.json"
MODEL_FILE = "model.zip"
NORMALIZE_FILE = "vecnormalize.pkl"
CURVE_FILE = "learning_curve.csv"
CURVE_EPISODES_FILE = "curve_episodes.csv"
EPISODES_FILE = "episodes.csv"
COMPLETE_FILE = "complete.json"
FAILED_FILE = "failed.json"
TENSORBOARD_DIR = "tensorboard"

_VERSIONED = (
    "lqbench",
    "numpy",
    "scipy",
    "gymnasium",
    "stable_baselines3",
    "sb3_contrib",
    "torch",
    "pandas",
)


#: A URI: a scheme of two or more characters (so that a Windows drive is not one) and ``://``.
_URI = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]+://")
#: What ``pathlib.Path`` makes of a URI: it keeps one slash of the two.
_PATH_OF_URI = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]+:/(?!/)")


class StoreURIError(ValueError):
    """A run store URI that cannot be opened (unknown scheme, fsspec or its protocol's
    package not installed), or a URI given as a ``pathlib.Path``."""


def is_uri(store: str | Path) -> bool:
    """True when ``store`` is a URI string (``scheme://...``; ``lqbench.experiments.uri_store``
    opens it with fsspec), not a file system path.

    Raises:
        StoreURIError: ``store`` is a ``pathlib.Path`` made from a URI (``Path("s3://b")``
            reads ``s3:/b``): pass the URI as a string.
    """
    if isinstance(store, Path) and _PATH_OF_URI.match(str(store)):
        raise StoreURIError(
            f"runs_root: expected a URI as a string (a pathlib.Path keeps one slash of its "
            f"'//'); found Path({str(store)!r})"
        )
    return isinstance(store, str) and bool(_URI.match(store))


def atomic_write(path: Path, text: str | bytes) -> None:
    """Write ``text`` (or bytes) to ``path`` atomically: temporary file, fsync, rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb" if isinstance(text, bytes) else "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


@contextmanager
def atomic_file(path: Path) -> Iterator[Path]:
    """A temporary path beside ``path`` for a library to write to (``model.save(tmp)``); on
    success it is fsynced and renamed onto ``path``, on failure removed."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    try:
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_json(path: Path, obj: Any) -> None:
    """Write ``obj`` as indented, key-sorted JSON, atomically."""
    atomic_write(path, json.dumps(obj, indent=2, sort_keys=True) + "\n")


def read_json(path: Path) -> Any:
    """The JSON content of ``path``, or None when it is missing or unreadable (a crashed run)."""
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def config_hash(resolved: dict[str, Any]) -> str:
    """Content hash of a run's resolved config: what decides whether a run is finished."""
    return hashlib.sha256(json.dumps(resolved, sort_keys=True).encode()).hexdigest()[:16]


def env_slug(env: EnvSpec) -> str:
    """Directory name of an env: the id without its namespace, plus a hash of any kwargs."""
    slug = env.id.split("/")[-1]
    if env.kwargs:
        slug += "-" + config_hash(env.kwargs)[:8]
    return slug


def run_dir(runs_root: Path, config_name: str, env: EnvSpec, method: str, seed: int) -> Path:
    """Directory of one run."""
    return runs_root / config_name / env_slug(env) / method / f"seed{seed}"


def stored_with(record: Path, resolved: dict[str, Any]) -> tuple[str, bool]:
    """``(digest, kept)``: the content hash of ``resolved`` and whether the record file of a
    study beside the sweep (online regret, robustness) was written with exactly it."""
    digest = config_hash(resolved)
    marker = read_json(record)
    return digest, isinstance(marker, dict) and marker.get("config_hash") == digest


def completion_marker(directory: Path, digest: str) -> dict[str, Any] | None:
    """The run's completion marker when it finished with exactly this resolved config, else
    None."""
    marker = read_json(directory / COMPLETE_FILE)
    return marker if isinstance(marker, dict) and marker.get("config_hash") == digest else None


def is_complete(directory: Path, digest: str) -> bool:
    """True when the run finished with exactly this resolved config."""
    return completion_marker(directory, digest) is not None


def is_trained(directory: Path, digest: str) -> bool:
    """True when the run's model was trained with exactly this resolved training config."""
    marker = read_json(directory / TRAINED_FILE)
    return isinstance(marker, dict) and marker.get("train_hash") == digest


def failure_marker(directory: Path, stage: str, digest: str) -> dict[str, Any] | None:
    """The run's failure marker when it failed in ``stage`` (``"train"`` or ``"evaluate"``)
    with exactly this config of that stage (``config_hash`` of the resolved training config,
    or of the resolved config), else None."""
    marker = read_json(directory / FAILED_FILE)
    if not isinstance(marker, dict):
        return None
    return marker if marker.get("stage") == stage and marker.get("hash") == digest else None


def library_versions(names: Sequence[str] = _VERSIONED) -> dict[str, str]:
    """Python's version and those of the distributions ``names`` (by default the libraries
    that determine a run's numbers), "not installed" for those that are not."""
    versions = {"python": platform.python_version()}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions
