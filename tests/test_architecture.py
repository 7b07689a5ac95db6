"""Layers stay clean: the core never imports the CLI, stages import only earlier ones, and a
module imported at start-up needs nothing the base install lacks."""

from __future__ import annotations

import ast
import sys
import tomllib
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "uavdsl"

# Each stage may import itself, the shared contracts and the stages before it.
SHARED = {
    "uavdsl",
    "uavdsl.diagnostics",
    "uavdsl.documents",
    "uavdsl.limits",
    "uavdsl.model",
    "uavdsl.plan",
}
ORDER = [
    "grammar",
    "fmt",
    "checks",
    "compile",
    "world",
    "solve",
    "runtime",
    "render",
    "export",
    "evaluate",
    "api",
    "lsp",
    "cli",
]
# `python -m uavdsl` is the command line's other door, so it belongs to the CLI layer.
ENTRY_POINT = PACKAGE / "__main__.py"


def imported_modules(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return {n for n in names if n == "uavdsl" or n.startswith("uavdsl.")}


def stage_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ORDER else None


SOURCES = sorted(p for p in PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(PACKAGE.parent)))
def test_modules_import_only_earlier_stages(path: Path) -> None:
    own = "cli" if path == ENTRY_POINT else path.relative_to(PACKAGE).parts[0]
    own_stage = own if own in ORDER else None
    for module in imported_modules(path):
        if module in SHARED:
            continue
        stage = stage_of(module)
        assert stage is not None, f"{module} is neither a stage nor a shared contract"
        if own_stage is None:
            pytest.fail(f"shared contract {path.name} imports the stage module {module}")
        assert ORDER.index(stage) <= ORDER.index(own_stage), (
            f"{own_stage} must not import the later stage {module}"
        )


def test_core_never_imports_the_cli() -> None:
    offenders = [
        str(p.relative_to(PACKAGE.parent))
        for p in SOURCES
        if p.relative_to(PACKAGE).parts[0] != "cli"
        and p != ENTRY_POINT
        and any(m.startswith("uavdsl.cli") for m in imported_modules(p))
    ]
    assert offenders == []


# The distribution that provides each third-party module imported at module level.
DISTRIBUTION = {"clingo": "clingo", "lark": "lark", "typer": "typer", "yaml": "pyyaml"}
# Modules of an optional extra: imported only by code that says which extra to install.
EXTRA_MODULES = {PACKAGE / "lsp" / "server.py": {"pygls", "lsprotocol"}}


def top_level_imports(path: Path) -> set[str]:
    """The top-level packages ``path`` imports when it is imported (not inside functions)."""
    roots: set[str] = set()
    for node in ast.parse(path.read_text(encoding="utf-8")).body:
        if isinstance(node, ast.Import):
            roots.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            roots.add(node.module.split(".")[0])
    return {r for r in roots if r != "uavdsl" and r not in sys.stdlib_module_names}


def test_module_level_imports_are_base_dependencies() -> None:
    """A fresh ``pip install .`` has the base dependencies only (the test extra pulls in more,
    such as the standalone ``click`` that Typer does not need): no module may rely on those."""
    project = tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text(encoding="utf-8"))
    base = {
        d.split(">")[0].split("<")[0].split("=")[0].strip()
        for d in project["project"]["dependencies"]
    }
    offenders = {}
    for path in SOURCES:
        allowed = EXTRA_MODULES.get(path, set())
        for root in top_level_imports(path) - allowed:
            if DISTRIBUTION.get(root) not in base:
                offenders[str(path.relative_to(PACKAGE.parent))] = root
    assert offenders == {}
