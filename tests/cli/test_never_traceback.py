"""No mission, however mangled, makes `uavdsl validate` or `uavdsl lint` crash.

The bundled missions are mutated line by line, the way a person editing them
might break them (:mod:`tests.checks.mangle`: lines deleted, duplicated or
swapped, numbers made huge, negative or zero, names replaced by other names,
keywords, over-long words or nothing) and run through the real Typer app.
Every run must end with exit 0 (clean) or 1 (problems found) - never 2, since
the file exists and is readable - without a traceback, without the
internal-error handler, and with a JSON document when JSON was asked for.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from typer.testing import CliRunner

from tests.checks.mangle import mangled
from uavdsl.cli import app

MISSIONS = Path(__file__).resolve().parents[2] / "missions"
BUNDLED = tuple(sorted(MISSIONS.glob("*.mission")))
TEXTS = tuple(p.read_text(encoding="utf-8") for p in BUNDLED)


@pytest.fixture(scope="module")
def project(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of ``missions/`` (its includes must resolve); ``main.mission`` is rewritten."""
    root = tmp_path_factory.mktemp("never_traceback")
    shutil.copytree(MISSIONS, root, dirs_exist_ok=True)
    return root


runner = CliRunner()


def run(*args: str):
    result = runner.invoke(app, list(args))  # exceptions are caught and reported, not raised
    output = result.stdout + result.stderr
    assert result.exception is None or isinstance(result.exception, SystemExit), output
    assert "Traceback" not in output, output
    assert "internal error" not in output, output
    assert result.exit_code in (0, 1), output
    return result


def test_the_bundled_missions_are_the_seeds() -> None:
    assert len(BUNDLED) >= 5


@settings(
    max_examples=100,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(text=mangled(TEXTS))
def test_mangled_missions_never_crash_validate_or_lint(project: Path, text: str) -> None:
    path = project / "main.mission"
    path.write_text(text, encoding="utf-8")
    run("validate", str(path))
    result = run("lint", "--format", "json", str(path))
    diagnostics = json.loads(result.stdout)
    assert isinstance(diagnostics, list)
    assert (result.exit_code == 1) == any(d["severity"] == "error" for d in diagnostics)
