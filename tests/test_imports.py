"""The import graph: no cycle between lqbench modules (function-level imports included, so a
cycle cannot hide inside a function), packages depend one way, and every module of
lqbench imports alone in a fresh interpreter."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
import tomllib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _modules() -> dict[str, Path]:
    """Every lqbench module -> its file, from the package folders of pyproject.toml."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    modules = {}
    for package, folder in config["tool"]["setuptools"]["package-dir"].items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            parts = path.relative_to(ROOT / folder).with_suffix("").parts
            if parts[-1] == "__init__":
                parts = parts[:-1]
            modules[".".join((package, *parts))] = path
    return modules


MODULES = _modules()


def _imports(name: str, path: Path) -> set[str]:
    """The lqbench modules that ``name`` imports anywhere in its file (a ``from package
    import module`` counts as importing the module)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{anchor}.{base}" if base else anchor
            found.add(base)
            found |= {f"{base}.{a.name}" for a in node.names}
    return {m for m in found if m in MODULES and m != name}


GRAPH = {name: _imports(name, path) for name, path in MODULES.items()}


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of a directed graph as a path ``[a, b, ..., a]``, or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return [*path[path.index(nxt) :], nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        path.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (found := visit(node)):
            return found
    return None


def test_the_cycle_finder_finds_cycles():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) is None


def test_the_graph_sees_function_level_and_relative_imports(tmp_path):
    (tmp_path / "m.py").write_text(
        "def f():\n    from lqbench.experiments import config\n    from . import specs\n"
    )
    found = _imports("lqbench.experiments.m", tmp_path / "m.py")
    assert found == {
        "lqbench.experiments",
        "lqbench.experiments.config",
        "lqbench.experiments.specs",
    }


def test_no_import_cycle_between_modules():
    """A static proof: the graph of every import statement, wherever it stands, is acyclic."""
    assert "lqbench.experiments.config" in GRAPH and len(GRAPH) > 30
    assert _cycle(GRAPH) is None, f"import cycle: {' -> '.join(_cycle(GRAPH))}"


def test_packages_depend_one_way():
    """lq <- envs <- controllers <- experiments."""

    def top(module: str) -> str:
        return next(
            p for p in sorted(_top_packages(), key=len, reverse=True) if module.startswith(p)
        )

    packages: dict[str, set[str]] = {}
    for name, targets in GRAPH.items():
        packages.setdefault(top(name), set()).update(top(t) for t in targets if top(t) != top(name))
    assert _cycle(packages) is None, f"package cycle: {' -> '.join(_cycle(packages))}"
    assert "lqbench.experiments" not in packages["lqbench.controllers"]
    assert not {"lqbench.experiments", "lqbench.controllers"} & packages["lqbench.envs"]
    assert not packages.get("lqbench.lq"), "the mathematics imports no other lqbench package"


def _top_packages() -> list[str]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    names = list(config["tool"]["setuptools"]["package-dir"])
    return [n for n in names if not any(n.startswith(f"{o}.") for o in names)]


@pytest.mark.slow  # about 40 s on 2 cores: interpreters importing torch
def test_every_module_imports_alone():
    """Each in its own fresh interpreter, a few at a time (an import that only works after
    some other module was imported first fails here)."""

    def imports_alone(name: str) -> str | None:
        result = subprocess.run(
            [sys.executable, "-c", f"import {name}"],
            cwd=ROOT,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            timeout=300,
        )
        return result.stdout.strip().splitlines()[-1] if result.returncode else None

    with ThreadPoolExecutor(max_workers=2 * (os.cpu_count() or 1)) as pool:
        outcomes = dict(zip(MODULES, pool.map(imports_alone, MODULES), strict=True))
    failed = {name: line for name, line in outcomes.items() if line is not None}
    assert MODULES and not failed, failed


def test_the_command_line_parses_arguments_before_importing_the_libraries():
    """``lqbench --help`` must answer at once: the CLI module and the experiments package
    import neither torch, SB3, gymnasium nor SciPy until a command runs; attribute access on
    the package still gives every public name."""
    code = (
        "import sys, lqbench.experiments.cli, lqbench.experiments as e\n"
        "heavy = [m for m in ('torch', 'stable_baselines3', 'gymnasium', 'scipy', 'mujoco')"
        " if m in sys.modules]\n"
        "print(heavy)\n"
        "assert all(getattr(e, name) is not None for name in e.__all__)\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"
