"""The run store: ``runs/<config>/<env>/<method>/seed<k>/`` with atomic writes."""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from importlib import metadata
from pathlib import Path
from typing import Any

from lqbench.experiments.config import EnvSpec

#: Files of a run directory.
CONFIG_FILE = "config.json"
EPISODES_FILE = "episodes.csv"
COMPLETE_FILE = "complete.json"
MODEL_FILE = "model.zip"

_VERSIONED = ("lqbench", "numpy", "scipy", "gymnasium", "stable_baselines3", "torch")


def atomic_write(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically: temporary file, fsync, rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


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


def is_complete(directory: Path, digest: str) -> bool:
    """True when the run finished with exactly this resolved config."""
    try:
        marker = json.loads((directory / COMPLETE_FILE).read_text())
    except (OSError, ValueError):
        return False
    return marker.get("config_hash") == digest


def library_versions() -> dict[str, str]:
    """Versions of the libraries that determine a run's numbers."""
    versions = {}
    for name in _VERSIONED:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions
