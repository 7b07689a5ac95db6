"""`uavdsl fmt` through the real Typer app: rewriting, --check, --diff, errors and exit codes."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from uavdsl.cli import app

ROOT = Path(__file__).resolve().parents[2]
CANONICAL = (
    "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
)
UGLY = CANONICAL.replace("(0, 0)", "( 0,0 )").replace("uav u1", "uav   u1")
BROKEN = "mission m\nbase hb at (0,0\n"

runner = CliRunner()


def invoke(*args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


@pytest.fixture
def files(tmp_path: Path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    for name, text in (("clean.mission", CANONICAL), ("ugly.mission", UGLY)):
        (tmp_path / name).write_text(text, encoding="utf-8")
    (tmp_path / "broken.mission").write_bytes(BROKEN.encode())
    return tmp_path


def test_fmt_rewrites_a_file_and_reports_it(files: Path) -> None:
    result = invoke("fmt", "ugly.mission", "clean.mission")
    assert result.exit_code == 0
    assert (files / "ugly.mission").read_text() == CANONICAL
    assert result.stderr == "reformatted ugly.mission\n1 file reformatted, 1 unchanged\n"


def test_fmt_twice_changes_nothing_the_second_time(files: Path) -> None:
    invoke("fmt", "ugly.mission")
    result = invoke("fmt", "--check", "ugly.mission")
    assert result.exit_code == 0
    assert result.stdout == ""


def test_check_lists_the_files_that_would_change_and_exits_1(files: Path) -> None:
    result = invoke("fmt", "--check", "clean.mission", "ugly.mission")
    assert result.exit_code == 1
    assert result.stdout == "would reformat ugly.mission\n"
    assert (files / "ugly.mission").read_text() == UGLY


def test_check_exits_0_when_every_file_is_canonical(files: Path) -> None:
    result = invoke("fmt", "--check", "clean.mission")
    assert (result.exit_code, result.stdout) == (0, "")


def test_diff_prints_a_unified_diff_and_writes_nothing(files: Path) -> None:
    result = invoke("fmt", "--diff", "ugly.mission")
    assert result.exit_code == 1
    assert result.stdout.splitlines() == [
        "--- ugly.mission (original)",
        "+++ ugly.mission (formatted)",
        "@@ -1,6 +1,6 @@",
        " mission m",
        " radio range 7",
        " move range 3",
        "-base hb at ( 0,0 )",
        "+base hb at (0, 0)",
        " target t1 at (3, 0)",
        "-uav   u1 at hb",
        "+uav u1 at hb",
    ]
    assert (files / "ugly.mission").read_text() == UGLY


def test_a_file_with_a_syntax_error_is_left_untouched_with_the_error_shown(files: Path) -> None:
    result = invoke("fmt", "broken.mission", "ugly.mission")
    assert result.exit_code == 1
    assert (files / "broken.mission").read_bytes() == BROKEN.encode()
    assert "broken.mission:2:16: E014 unclosed parenthesis" in result.stderr
    assert "2 | base hb at (0,0" in result.stderr
    assert (files / "ugly.mission").read_text() == CANONICAL


def test_a_file_that_is_not_utf8_is_a_problem_in_the_file(files: Path) -> None:
    (files / "latin.mission").write_bytes(b"mission caf\xe9\n")
    result = invoke("fmt", "latin.mission")
    assert result.exit_code == 1
    assert "E001" in result.stderr
    assert (files / "latin.mission").read_bytes() == b"mission caf\xe9\n"


def test_a_missing_path_means_the_tool_cannot_run(files: Path) -> None:
    result = invoke("fmt", "nowhere.mission", "ugly.mission")
    assert result.exit_code == 2
    assert "uavdsl: error: nowhere.mission:" in result.stderr


def test_a_directory_is_searched_for_mission_files(files: Path) -> None:
    (files / "sub").mkdir()
    (files / "sub" / "deep.mission").write_text(UGLY)
    (files / "broken.mission").unlink()
    result = invoke("fmt", "--check", ".")
    assert result.exit_code == 1
    assert sorted(result.stdout.splitlines()) == [
        "would reformat sub/deep.mission",
        "would reformat ugly.mission",
    ]


def test_a_byte_order_mark_and_windows_line_breaks_survive(files: Path) -> None:
    (files / "win.mission").write_bytes(b"\xef\xbb\xbf" + UGLY.replace("\n", "\r\n").encode())
    assert invoke("fmt", "win.mission").exit_code == 0
    assert (files / "win.mission").read_bytes() == (
        b"\xef\xbb\xbf" + CANONICAL.replace("\n", "\r\n").encode()
    )


def test_the_bundled_missions_pass_the_check(monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    result = invoke("fmt", "--check", "missions")
    assert (result.exit_code, result.stdout) == (0, "")


def test_the_pre_commit_hook_runs_the_check_on_mission_files() -> None:
    hooks = {h["id"]: h for h in yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())}
    assert hooks["uavdsl-fmt"]["entry"] == "uavdsl fmt --check"
    assert hooks["uavdsl-fmt"]["files"] == r"\.mission$"


def test_a_dash_formats_stdin_to_stdout() -> None:
    result = runner.invoke(app, ["fmt", "-"], input=UGLY)
    assert (result.exit_code, result.stdout) == (0, CANONICAL)
    assert runner.invoke(app, ["fmt", "--check", "-"], input=UGLY).exit_code == 1
    assert runner.invoke(app, ["fmt", "--check", "-"], input=CANONICAL).exit_code == 0


def test_stdin_with_a_syntax_error_prints_nothing_on_stdout() -> None:
    result = runner.invoke(app, ["fmt", "-"], input=BROKEN)
    assert (result.exit_code, result.stdout) == (1, "")
    assert "<stdin>:2:16: E014" in result.stderr
