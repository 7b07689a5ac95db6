"""Start-up: a command imports only its own module, and never Typer's pydantic adapters."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from typer.testing import CliRunner

from uavdsl import __version__
from uavdsl.cli.root import COMMAND_MODULES, _entry, app

ROOT = Path(__file__).resolve().parents[2]
MISSION = ROOT / "missions" / "relay_failure.mission"

PROBE = """
import sys
sys.argv = ["uavdsl", *sys.argv[1:]]
from uavdsl.cli import main
try:
    main()
except SystemExit as exc:
    code = exc.code
heavy = sorted(m for m in ("uavdsl.cli.plan", "uavdsl.cli.render", "uavdsl.cli.simulate",
               "uavdsl.cli.check", "uavdsl.cli.lint", "clingo", "pydantic", "yaml",
               "uavdsl.render", "lark", "typer") if m in sys.modules)
print("LOADED", ",".join(heavy))
"""


def _loaded(*args: str) -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", PROBE, *args], capture_output=True, text=True, cwd=ROOT, check=False
    ).stdout
    line = next(x for x in out.splitlines() if x.startswith("LOADED"))
    return set(filter(None, line.removeprefix("LOADED ").split(",")))


def test_version_imports_no_command_no_front_end_and_not_typer() -> None:
    assert _loaded("--version") == set()


def test_version_says_what_the_typer_option_says() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "uavdsl", "--version"], capture_output=True, text=True, cwd=ROOT
    )
    assert out.returncode == 0
    assert out.stdout == CliRunner().invoke(app, ["--version"]).output == f"uavdsl {__version__}\n"


def test_validate_imports_its_own_module_only() -> None:
    assert _loaded("validate", str(MISSION)) == {"uavdsl.cli.lint", "lark", "typer"}


# Loaded by a file with errors (errors.py words a syntax error), by the JSON and SARIF
# outputs (json), or by nothing at all since the grammar is read through pkgutil.
NOT_FOR_A_VALID_FILE = ("uavdsl.grammar.errors", "json", "importlib.resources", "zipfile")


def test_validate_of_a_valid_file_loads_no_error_wording_json_or_resources() -> None:
    """Run with ``-S`` (the interpreter's path, without the site hooks: a ``.pth`` of some
    environments, certifi's, imports importlib.resources), so that only uavdsl decides."""
    probe = (
        f"import sys; sys.path[:] = {[p for p in sys.path if p]!r}\n"
        + PROBE
        + f"print('ALSO', sorted(m for m in {NOT_FOR_A_VALID_FILE!r} if m in sys.modules))\n"
    )
    out = subprocess.run(
        [sys.executable, "-S", "-c", probe, "validate", str(MISSION)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
    )
    assert "ALSO []" in out.stdout, out.stdout + out.stderr


def test_help_lists_every_command_in_registration_order() -> None:
    result = CliRunner().invoke(app, ["--help"])
    assert result.exit_code == 0, result.output
    names = [n for line in COMMAND_MODULES for n in _entry(line)[1]]
    listed = [w[0] for line in result.output.splitlines() if (w := line.strip("│ ").split())]
    assert [w for w in listed if w in names] == names, result.output


def test_a_registration_line_may_name_its_commands_or_not() -> None:
    assert _entry("uavdsl.cli.lint:validate,lint") == ("uavdsl.cli.lint", ("validate", "lint"))
    assert _entry("uavdsl.cli.export") == ("uavdsl.cli.export", ())


def test_a_bad_choice_is_still_refused_without_pydantic(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["validate", "--format", "xml", str(MISSION)])
    assert result.exit_code == 2
    assert "xml" in result.output


def test_the_cli_runs_without_the_standalone_click_package() -> None:
    """Typer vendors click; a fresh install has no ``click``, and the CLI must not need it."""
    probe = "import sys; sys.modules['click'] = None\n" + PROBE + "print('EXIT', code)\n"
    run = subprocess.run(
        [sys.executable, "-c", probe, "validate", str(MISSION)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
    )
    assert "EXIT 0" in run.stdout, run.stderr
    assert "0 errors in 1 file" in run.stderr
