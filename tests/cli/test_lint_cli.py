"""`uavdsl validate` and `uavdsl lint` through the real Typer app: formats and exit codes."""

from __future__ import annotations

import json
import os
import pathlib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import uavdsl.cli.lint as lint_cli
from uavdsl.cli import app

CLEAN = (
    "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
)
WARNS = CLEAN + "relay r1 at (40, 40)\n"
BROKEN = CLEAN + "uav u2 at bh\n"

runner = CliRunner()


def invoke(*args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


@pytest.fixture
def files(tmp_path: Path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    for name, text in (
        ("clean.mission", CLEAN),
        ("warns.mission", WARNS),
        ("broken.mission", BROKEN),
    ):
        (tmp_path / name).write_text(text, encoding="utf-8")
    return tmp_path


def test_validate_a_clean_file_exits_0_with_a_summary_on_stderr(files: Path) -> None:
    result = invoke("validate", "clean.mission")
    assert (result.exit_code, result.stdout) == (0, "")
    assert result.stderr == "0 errors in 1 file (run `uavdsl lint` for warnings)\n"


def test_validate_an_erroneous_file_exits_1_with_carets(files: Path) -> None:
    result = invoke("validate", "broken.mission")
    assert result.exit_code == 1
    assert result.stdout.splitlines()[:4] == [
        "broken.mission:7:11: E102 unknown name `bh`",
        "  |",
        "7 | uav u2 at bh",
        "  |           ^^",
    ]
    assert result.stderr == "1 error in 1 file (run `uavdsl lint` for warnings)\n"


def test_validate_does_not_report_warnings(files: Path) -> None:
    result = invoke("validate", "warns.mission")
    assert (result.exit_code, result.stdout) == (0, "")
    assert "0 warnings" not in result.stderr and "uavdsl lint" in result.stderr


def test_lint_reports_warnings_but_exits_0(files: Path) -> None:
    result = invoke("lint", "warns.mission")
    assert result.exit_code == 0
    assert result.stdout.startswith("warns.mission:7:7: W102 ")
    assert result.stderr == "0 errors, 1 warning in 1 file\n"


def test_lint_strict_fails_on_warnings(files: Path) -> None:
    assert invoke("lint", "--strict", "warns.mission").exit_code == 1
    assert invoke("lint", "--strict", "clean.mission").exit_code == 0


def test_a_directory_is_searched_recursively_and_counted(files: Path) -> None:
    (files / "sub").mkdir()
    (files / "sub" / "more.mission").write_text(CLEAN, encoding="utf-8")
    result = invoke("lint", ".")
    assert result.exit_code == 1
    assert result.stderr == "1 error, 1 warning in 4 files\n"


def test_an_included_fragment_is_checked_as_part_of_its_includer(tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "common").mkdir()
    (tmp_path / "common" / "ranges.mission").write_text("radio range 7\nmove range 3\n")
    main = CLEAN.replace("radio range 7\nmove range 3\n", 'include "common/ranges.mission"\n')
    (tmp_path / "main.mission").write_text(main, encoding="utf-8")
    result = invoke("lint", "--strict", ".")
    assert (result.exit_code, result.stdout) == (0, "")
    assert result.stderr == "0 errors, 0 warnings in 2 files\n"


def test_a_fragment_given_alone_is_a_root_and_needs_a_mission_line(tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "ranges.mission").write_text("radio range 7\nmove range 3\n")
    result = invoke("validate", "ranges.mission")
    assert result.exit_code == 1 and "E201" in result.stdout


def test_a_missing_path_exits_2(files: Path) -> None:
    result = invoke("validate", "clean.mission", "absent.mission")
    assert result.exit_code == 2
    assert "uavdsl: error: absent.mission: no such file or directory" in result.stderr


def test_a_directory_without_missions_exits_2(files: Path) -> None:
    (files / "empty").mkdir()
    result = invoke("lint", "empty")
    assert result.exit_code == 2
    assert "no .mission file in this directory" in result.stderr


def test_a_path_that_is_no_file_or_directory_exits_2() -> None:
    result = invoke("validate", "/dev/null")
    assert result.exit_code == 2
    assert "not a regular file or a directory" in result.stderr


def test_an_unreadable_directory_exits_2(files: Path, monkeypatch) -> None:
    def refuse(self, pattern):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(pathlib.Path, "rglob", refuse)
    result = invoke("lint", ".")
    assert result.exit_code == 2
    assert "uavdsl: error: .: Permission denied" in result.stderr


def refuse_to_open(monkeypatch, name: str) -> None:
    """Make ``open`` and ``os.open`` fail with "permission denied" for paths ending in ``name``."""
    real_open, real_os_open = open, os.open

    def refuse(path, *args, **kwargs):
        if str(path).endswith(name):
            raise PermissionError(13, "Permission denied", str(path))
        return real_open(path, *args, **kwargs)

    def refuse_fd(path, *args, **kwargs):
        if str(path).endswith(name):
            raise PermissionError(13, "Permission denied", str(path))
        return real_os_open(path, *args, **kwargs)

    monkeypatch.setattr("builtins.open", refuse)
    monkeypatch.setattr("os.open", refuse_fd)


def test_an_unreadable_file_exits_2(files: Path, monkeypatch) -> None:
    refuse_to_open(monkeypatch, "clean.mission")
    result = invoke("validate", "clean.mission")
    assert result.exit_code == 2
    assert result.stderr.startswith("uavdsl: error: clean.mission: ")


def test_a_root_that_cannot_be_read_exits_2_even_after_discovery(files: Path, monkeypatch) -> None:
    # Discovery saw the file; the loader then finds it gone: the tool could not run.
    real_stat = os.stat
    seen: list[str] = []

    def vanishing(path, *args, **kwargs):
        if str(path).endswith("clean.mission"):
            seen.append(str(path))
            if len(seen) > 1:  # discovery's stat succeeds, the loader's does not
                raise FileNotFoundError(2, "No such file or directory", str(path))
        return real_stat(path, *args, **kwargs)

    monkeypatch.setattr(os, "stat", vanishing)
    result = invoke("validate", "clean.mission")
    assert result.exit_code == 2
    assert result.stderr == "uavdsl: error: clean.mission: no such file: `clean.mission`\n"


def test_a_root_including_a_directory_exits_1_with_e024_at_the_include(files: Path) -> None:
    (files / "sub.mission").mkdir()
    (files / "main.mission").write_text(CLEAN + 'include "sub.mission"\n', encoding="utf-8")
    result = invoke("validate", "--format", "json", "main.mission")
    assert result.exit_code == 1
    found = [(d["code"], d["file"], d["line"], d["column"]) for d in json.loads(result.stdout)]
    assert found == [("E024", "main.mission", 7, 1)]
    assert "uavdsl: error" not in result.stderr


def test_a_root_including_an_unreadable_file_exits_1(files: Path, monkeypatch) -> None:
    (files / "main.mission").write_text(CLEAN + 'include "locked.mission"\n', encoding="utf-8")
    (files / "locked.mission").write_text("horizon 9\n", encoding="utf-8")
    refuse_to_open(monkeypatch, "locked.mission")
    result = invoke("lint", "main.mission")
    assert result.exit_code == 1
    assert result.stdout.startswith(
        "main.mission:7:1: E024 cannot read `locked.mission`: permission denied\n"
    )


def test_a_bad_option_exits_2(files: Path) -> None:
    assert invoke("lint", "--format", "xml", "clean.mission").exit_code == 2
    assert invoke("lint", "--no-such-option", "clean.mission").exit_code == 2


def test_no_path_at_all_exits_2() -> None:
    assert invoke("validate").exit_code == 2


def test_json_format(files: Path) -> None:
    result = invoke("lint", "--format", "json", "broken.mission", "warns.mission")
    assert result.exit_code == 1 and result.stderr == ""
    items = json.loads(result.stdout)
    assert [(i["file"], i["code"], i["severity"]) for i in items] == [
        ("broken.mission", "E102", "error"),
        ("warns.mission", "W102", "warning"),
    ]


def test_github_format(files: Path) -> None:
    result = invoke("lint", "-f", "github", "broken.mission", "warns.mission")
    assert result.exit_code == 1
    lines = result.stdout.splitlines()
    assert lines[0].startswith("::error file=broken.mission,line=7,col=11,")
    assert lines[1].startswith("::warning file=warns.mission,line=7,col=7,")


def test_sarif_format(files: Path) -> None:
    result = invoke("lint", "--format", "sarif", "broken.mission")
    assert result.exit_code == 1
    log = json.loads(result.stdout)
    (res,) = log["runs"][0]["results"]
    rules = log["runs"][0]["tool"]["driver"]["rules"]
    assert rules[res["ruleIndex"]]["id"] == res["ruleId"] == "E102"


def test_structured_formats_of_a_clean_run_are_still_documents(files: Path) -> None:
    assert json.loads(invoke("lint", "-f", "json", "clean.mission").stdout) == []
    log = json.loads(invoke("lint", "-f", "sarif", "clean.mission").stdout)
    assert log["runs"][0]["results"] == []
    assert invoke("lint", "-f", "github", "clean.mission").stdout == ""


def test_an_internal_error_exits_2_with_one_line_and_no_traceback(files: Path, monkeypatch) -> None:
    def explode(paths, *, lint):
        raise RuntimeError("boom")

    monkeypatch.setattr(lint_cli, "analyze", explode)
    result = invoke("lint", "clean.mission")
    assert result.exit_code == 2
    assert result.stderr.splitlines()[0] == "uavdsl: internal error: RuntimeError: boom"
    assert "Traceback" not in result.stderr + result.stdout


@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    st.one_of(
        st.binary(max_size=200),
        st.text(max_size=200).map(lambda s: s.encode("utf-8")),
        st.tuples(st.integers(0, len(WARNS)), st.integers(0, 20), st.text(max_size=8)).map(
            lambda t: (WARNS[: t[0]] + t[2] + WARNS[t[0] + t[1] :]).encode("utf-8")
        ),
    )
)
def test_no_broken_file_reaches_the_internal_error_handler(tmp_path_factory, data: bytes) -> None:
    path = tmp_path_factory.mktemp("fuzz") / "f.mission"
    path.write_bytes(data)
    for fmt in ("text", "sarif"):
        result = invoke("lint", "--format", fmt, str(path))
        assert result.exit_code in (0, 1), result.stderr
        assert "internal error" not in result.stderr
